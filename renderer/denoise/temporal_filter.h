// The temporal half of the sequence denoiser: each frame, denoised by itself (nfor_denoiser.h),
// is averaged with its neighbouring frames' denoised colour where they show the same surface
// and agree within the error the denoiser estimates for both. What a per-frame denoiser leaves
// wrong lies in a different place every frame and is seen as flicker; two consecutive frames
// filtered so share most of their inputs, so most of it is gone.
//
// For each pixel p of the centre frame and each neighbour n (frames centre - kTemporalRadius ..
// centre + kTemporalRadius, within the window), two candidates:
// 1. The surface's point: p is followed frame by frame by the motion AOV (motion.X/Y towards
//    the previous frame, motionNext.X/Y towards the next: renderer/render/motion_vectors.h) to
//    the point its surface shows in n, read there bilinearly from the four pixels around it. A
//    step is kept only if each of those pixels' own vector back returns within
//    kMaxRoundTripPixels of where the step started: across an occlusion, an edge between
//    surfaces that move apart, or the image's border, it does not. This is the match for what
//    moves with the surface (a texture, an edge).
// 2. The same pixel p of n and the 8 around it, where the motion did not already lead: the
//    match for what stays on the screen while the surface moves under it, which on a model
//    turning under still lights is most of its shading (the mug of
//    benchmarks/temporal_flicker.sh: the frame-to-frame difference after following the surface
//    is a third of the one without, and smaller still with half its motion), and, a pixel
//    aside, for an edge that moved less than the surface.
// Each candidate's weight is the non-local-means distance (pixel_distance.h) between the
// centre's 3 x 3 patch around p and the candidate's, in units of the two frames' remaining
// variance (DenoisedColour::variance), so that a real change is not averaged in:
// w = exp(-max(D, 0) / kTemporalBandwidth^2). The result is the weighted mean of p's own value
// (weight 1) and the candidates'.
// Deterministic: each pixel's result depends on the frames alone, not on threads.
#pragma once

#include <cstddef>
#include <span>

#include "renderer/denoise/denoise_input.h"
#include "renderer/denoise/nfor_denoiser.h"

namespace versor {

/// Frames either side of the centre that it is averaged with.
inline constexpr int kTemporalRadius = 2;
/// How far (in pixels) a correspondence's way back may land from where it started.
inline constexpr float kMaxRoundTripPixels = 1.0f;
/// The k of a neighbour's weight exp(-max(D, 0) / k^2).
inline constexpr float kTemporalBandwidth = 1.0f;

/// The motion AOV of a frame: to the previous frame (motion.X/Y) and to the next (motionNext.X/Y).
struct FrameMotion {
    Plane toPreviousX, toPreviousY, toNextX, toNextY;
};

/// One frame of a sequence as the temporal filter reads it.
struct SequenceFrame {
    int width = 0;
    int height = 0;
    /// The frame denoised by itself, and the error the denoiser estimates for it.
    DenoisedColour denoised;
    FrameMotion motion;
};

/// The colour of `window[centre]` averaged with the other frames of `window` (see above).
/// `window` holds consecutive frames of one sequence in order, all of the same size (only
/// kTemporalRadius either side of the centre count). Throws versor::Error for frames of
/// different sizes or planes of the wrong length.
RgbPlanes temporalFilter(std::span<const SequenceFrame* const> window, std::size_t centre);

}  // namespace versor
