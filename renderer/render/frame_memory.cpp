#include "renderer/render/frame_memory.h"

#include <algorithm>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/input_file.h"
#include "renderer/denoise/nfor_denoiser.h"
#include "renderer/denoise/sequence_denoiser.h"

namespace versor {

std::uint64_t frameMemoryBytes(const OutputSettings& output) {
    const FilmOptions aovs = filmOptionsOf(output);
    // Film: two 32-bit counts, a double Vec3 radiance sum and a double alpha sum, then the
    // AOVs' double sums (Vec3 for variance, albedo and normal; a sum and a 32-bit hit count
    // for depth; two Vec2 sums, to the previous frame and to the next, and a 32-bit hit count
    // for motion).
    std::uint64_t film = 4 + 4 + 24 + 8;
    if (aovs.variance) film += 24;
    if (aovs.albedo) film += 24;
    if (aovs.normal) film += 24;
    if (aovs.depth) film += 8 + 4;
    if (aovs.motion) film += 16 + 16 + 4;
    // A shadow catcher's: a 32-bit count, a double Vec3 background sum, two double light sums.
    if (aovs.shadowCatcher) film += 4 + 24 + 8 + 8;
    // Adaptive sampling's and the denoiser's: a double Vec3 sum and a 32-bit count of the first
    // half-set (and a shadow catcher's two double light sums of it); adaptive sampling's pixel
    // active flag and spp channel.
    const bool adaptive = output.adaptive.enabled();
    if (adaptive || aovs.halves) film += 24 + 4 + (aovs.shadowCatcher ? 16 : 0);
    if (adaptive) film += 1;
    const bool sampleCount = adaptive || aovs.sampleCount;
    const std::uint64_t channels = 4 + (aovs.albedo ? 3 : 0) + (aovs.normal ? 3 : 0) + (aovs.depth ? 1 : 0) +
                                   (aovs.motion ? 4 : 0) + (aovs.variance ? 3 : 0) + (sampleCount ? 1 : 0) +
                                   (aovs.halfChannels ? 6 : 0);
    std::uint64_t image = 4 * channels;
    // The denoiser's planes at their most (kDenoiserBytesPerPixel), and the denoised image with
    // noisy.R/G/B beside the rendered one.
    if (output.denoise != DenoiseMode::Off) image += kDenoiserBytesPerPixel + 4 * (channels + 3);
    const std::uint64_t encoder = 2 * channels;  // at most every channel as half
    const std::uint64_t preview = output.preview ? 4 : 0;
    const std::uint64_t pixels = std::uint64_t(output.width) * std::uint64_t(output.height);
    const std::uint64_t render = film + image + encoder + preview;
    // The temporal pass runs after the last frame, on the files (noisy.R/G/B among them).
    if (output.denoise == DenoiseMode::Temporal)
        return pixels * std::max(render, sequenceDenoiseBytesPerPixel(channels + 3) + preview);
    return pixels * render;
}

void checkFrameMemory(const OutputSettings& output, std::uint64_t available) {
    const std::uint64_t needed = frameMemoryBytes(output);
    if (needed <= available) return;
    throw Error(
        fmt::format("a {}x{} frame needs about {} of memory (the film, its AOVs, the image and the encoder's "
                    "buffers), and {} is available; render it smaller (--resolution) or with fewer AOVs",
                    output.width, output.height, formatBytes(needed), formatBytes(available)));
}

}  // namespace versor
