// Fuzz target: the OpenEXR check `--resume` makes of a frame on disk
// (renderer/sequence/frame_resume.h, over renderer/image/exr_file_check.h). It promises never to
// throw for anything about the file; every byte string must come back as a state.
#include <cstddef>
#include <cstdint>

#include "renderer/sequence/frame_resume.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = versor::fuzz::writeInput("frame.exr", versor::fuzz::asText(data, size));
    const versor::FrameStatus status = versor::inspectExistingFrame(path.string(), "fuzz-key");
    if (status.state == versor::FrameState::Missing) __builtin_trap();  // the file is there
    return 0;
}
