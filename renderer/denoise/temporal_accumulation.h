// The temporal half of the sequence denoiser: before a frame is denoised (nfor_denoiser.h), the
// samples of its neighbouring frames are added to its two halves where they show the same
// surface, so that the denoiser sees up to 2 kTemporalRadius + 1 frames' samples, and two
// consecutive frames share most of theirs: the residual error that a per-frame denoiser leaves
// in a different place every frame (seen as flicker) is then largely the same in both.
//
// For each pixel p of the centre frame and each neighbour n (frames centre - kTemporalRadius ..
// centre + kTemporalRadius, within the window):
// 1. The correspondence: p is followed frame by frame by the motion AOV (motion.X/Y towards the
//    previous frame, motionNext.X/Y towards the next: renderer/render/motion_vectors.h) to the
//    pixel its surface point falls in, and from there back by the other frame's opposite vector;
//    a step whose way back lands more than kMaxRoundTripPixels from where it started (an
//    occlusion, an edge, the image's border) ends the chain, and n gets no weight at p.
// 2. The weight: the non-local-means distance (pixel_distance.h) between the 3 x 3 patch of the
//    centre around p and the corresponding pixels of n, in units of their noise, so that a
//    change of shading (a highlight that moves over the surface, a shadow) is not averaged in;
//    w = exp(-max(D, 0) / kTemporalBandwidth^2). As the denoiser's regressions are, half A is
//    weighted by the distances of half B and half B by those of half A.
// 3. Each half becomes the weighted mean of its own value (weight 1) and its correspondences',
//    and the variance that of the resulting mean. The features stay the centre frame's own.
// Deterministic: each pixel's result depends on the frames alone, not on threads.
#pragma once

#include <cstddef>
#include <span>

#include "renderer/denoise/denoise_input.h"

namespace versor {

/// Frames either side of the centre whose samples are added to it.
inline constexpr int kTemporalRadius = 2;
/// How far (in pixels) a correspondence's way back may land from where it started.
inline constexpr float kMaxRoundTripPixels = 1.0f;
/// The k of a neighbour's weight exp(-max(D, 0) / k^2).
inline constexpr float kTemporalBandwidth = 1.0f;

/// One frame of a sequence as the temporal denoiser reads it.
struct SequenceFrame {
    DenoiseInput input;
    /// The motion AOV: to the previous frame (motion.X/Y) and to the next (motionNext.X/Y).
    Plane toPreviousX, toPreviousY, toNextX, toNextY;
};

/// The denoiser's input for `window[centre]`: its halves with the samples of the other frames of
/// `window` added (see above), its variance that of the result, its features its own. `window`
/// holds consecutive frames of one sequence in order, all of the same size (at most
/// kTemporalRadius either side of the centre count; others are ignored). Throws versor::Error
/// for frames of different sizes or planes of the wrong length.
DenoiseInput temporalDenoiseInput(std::span<const SequenceFrame* const> window, std::size_t centre);

}  // namespace versor
