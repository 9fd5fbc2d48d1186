// Fuzz target: how `versor compare` reads its inputs (renderer/compare/comparison.cpp): the
// image through OpenImageIO (renderer/image/image_reader.h), then, for an image that read, the
// samples-per-pixel header attribute through OpenEXR. A bad file is an IoError, never a crash
// or another exception.
#include <cstddef>
#include <cstdint>

#include "renderer/compare/comparison.h"
#include "renderer/core/error.h"
#include "renderer/image/image_reader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = versor::fuzz::writeInput("test.exr", versor::fuzz::asText(data, size));
    try {
        versor::readImage(path.string());
    } catch (const versor::Error&) {
        return 0;
    }
    versor::exrSamplesPerPixel(path.string());
    return 0;
}
