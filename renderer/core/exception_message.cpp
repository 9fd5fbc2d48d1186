#include "renderer/core/exception_message.h"

#include <new>

namespace versor {

std::string describeException(const std::exception& e) {
    if (dynamic_cast<const std::bad_alloc*>(&e)) return "out of memory (an allocation failed)";
    return e.what();
}

}  // namespace versor
