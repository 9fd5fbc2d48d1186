// Fuzz target: the frame-list grammar ("1-240x2,300", renderer/sequence/frame_list.h). Any text
// either parses or throws versor::Error; a list that parses must come back unchanged through
// formatFrameList, as the header promises, and checkFramesInRange must answer without crashing.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/sequence/frame_list.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::int32_t> frames;
    try {
        frames = versor::parseFrameList(versor::fuzz::asText(data, size), "--frames");
    } catch (const versor::Error&) {
        return 0;
    }
    if (versor::parseFrameList(versor::formatFrameList(frames)) != frames) __builtin_trap();
    try {
        versor::checkFramesInRange(frames, 1, 240, versor::fuzz::asText(data, size), "--frames");
    } catch (const versor::Error&) {}
    return 0;
}
