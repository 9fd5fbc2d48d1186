// Writing a denoised frame back to an EXR file as the frame it came from was: its header, its
// pixel types and compression, with R, G, B the denoised colour, noisy.R/G/B the rendered one
// (withDenoisedColour), and the denoiser named in the header. Shared by `versor denoise` and the
// sequence denoiser, so that a frame denoised either way has the same file.
#pragma once

#include <optional>
#include <string>

#include "renderer/denoise/denoise_input.h"
#include "renderer/image/exr_header_reader.h"
#include "renderer/image/image.h"

namespace versor {

/// What the header says of the denoising.
struct DenoiseRecord {
    /// versor:denoiser: kDenoiserName, or kTemporalDenoiserName (sequence_denoiser.h).
    std::string denoiser;
    /// versor:denoiseSeconds.
    double seconds = 0;
    /// versor:denoiseFrames, the frames whose samples went into it ("12-16"), for a temporal one.
    std::optional<std::string> frames;
};

/// Writes `frame` (as read, with `header` read from its file) to `path` atomically, with R, G, B
/// replaced by `denoised`; compresses on `threads` threads; returns the image written. Throws
/// IoError as writeExr does.
Image writeDenoisedFrame(const std::string& path, const Image& frame, const ExrHeader& header,
                         const RgbPlanes& denoised, const DenoiseRecord& record, int threads);

}  // namespace versor
