// The memory one frame needs while it renders and is written, checked before the first frame
// so that a resolution too large for the machine (65536x65536 is 4.3 billion pixels) is an
// error that says how much it would take, not a std::bad_alloc half-way through.
#pragma once

#include <cstdint>
#include <string_view>

#include "renderer/scene/scene.h"

namespace versor {

/// The bytes a frame of `output`'s size, AOVs and preview needs at once: the film's per-pixel
/// sums (renderer/film/film.h: counts, double radiance and alpha sums, the AOVs' sums), the
/// float image made from it, the EXR encoder's half-float copy and the preview's pixels, and
/// with `denoise` the denoiser's planes and the denoised image.
std::uint64_t frameMemoryBytes(const OutputSettings& output);

/// Throws versor::Error when frameMemoryBytes(output) is more than `available` bytes, with
/// both figures and the resolution in the message.
void checkFrameMemory(const OutputSettings& output, std::uint64_t available);

}  // namespace versor
