#include "renderer/scene/rotation_text.h"

#include <utility>

#include "renderer/scene/json_document.h"
#include "renderer/scene/scene_reading.h"

namespace versor {

Quaternion parseRotationText(std::string text, std::string name) {
    const JsonDocument document = JsonDocument::fromString(std::move(text), std::move(name));
    return readRotation(document.root());
}

}  // namespace versor
