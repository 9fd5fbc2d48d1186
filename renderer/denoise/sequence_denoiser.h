// Denoising the frames of a sequence each with its neighbours (nfor_denoiser.h for each frame
// by itself, then temporal_filter.h) from their files, as the renderer wrote them with the motion AOV and the
// denoiser's channels: after a sequence is rendered (--denoise-temporal), or later over a
// sequence rendered by a batch or a farm (`versor denoise --temporal`).
//
// The files are read in order and each once, holding at most 2 kTemporalRadius + 1 frames; a
// frame's neighbours are the files before and after it whose header's frame number is one
// more (or less) than the one next to them, so a gap in the numbering (a frame not rendered, a
// different sequence) is a window's edge, never a wrong pair. Each frame is written, atomically,
// once the last file it needs has been read, so an output may be its own input; the temporal
// denoiser reads only the samples (halves, variance), the features and the motion, never R, G,
// B, so doing it again gives the same bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/denoise/denoise_settings.h"
#include "renderer/denoise/nfor_denoiser.h"
#include "renderer/denoise/temporal_filter.h"
#include "renderer/image/exr_header_reader.h"
#include "renderer/image/image.h"

namespace versor {

/// What a header names the temporal denoiser (versor:denoiser); versor:denoiseFrames then says
/// which frames went into it.
inline constexpr std::string_view kTemporalDenoiserName = "NFOR temporal";

/// The most memory the pass holds at once, per pixel, for frames whose files have `channels`
/// channels: 2 kTemporalRadius + 1 frames read (each as an image and as the 10 planes of its
/// SequenceFrame), the denoiser's planes for the frame being read (kDenoiserBytesPerPixel),
/// temporalFilter's scratch (52 planes' worth: four sets of correspondences, the sums, one
/// candidate's values and distances; counted from the code) and the frame being written.
inline constexpr std::uint64_t sequenceDenoiseBytesPerPixel(std::uint64_t channels) {
    return (2 * kTemporalRadius + 1) * 4 * (channels + 10) + kDenoiserBytesPerPixel + 4 * 52 + 4 * channels;
}

struct SequenceDenoisedFrame {
    std::size_t index = 0;  ///< in the inputs
    std::string path;       ///< where it was written
    /// The frame as written.
    const Image* written = nullptr;
    double seconds = 0;
};

struct SequenceDenoiseCallbacks {
    /// After each frame of `count`.
    std::function<void(const SequenceDenoisedFrame&, std::size_t count)> frameDone;
    /// Checked before each frame: true stops the pass (frames written stay).
    std::function<bool()> cancelled;
};

/// The frame number in `header`, read from the file at `path` (its "frame" attribute). Throws
/// IoError naming `path` when it has none.
int frameNumberIn(const ExrHeader& header, const std::string& path);

/// Denoises `inputs` (EXR frames of one sequence, in frame order) with their neighbours, writing
/// frame i to outputs[i] (which may be inputs[i]); returns false when cancelled. Throws IoError
/// naming the file for one that cannot be read, lacks a channel (missingTemporalChannels) or a
/// frame number, or differs in size from the others, before anything is written for it.
bool denoiseSequenceFiles(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
                          const DenoiseSettings& settings, const SequenceDenoiseCallbacks& callbacks = {});

}  // namespace versor
