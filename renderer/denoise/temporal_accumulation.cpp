#include "renderer/denoise/temporal_accumulation.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "renderer/core/error.h"
#include "renderer/denoise/negative_exp.h"
#include "renderer/denoise/pixel_distance.h"

namespace versor {

namespace {

// The patch compared between the centre and a neighbour: 3 x 3.
constexpr int kPatchRadius = 1;
// No correspondence.
constexpr std::int32_t kNone = -1;

// For each pixel of the centre frame, the pixel of a neighbour showing the same surface point,
// or kNone.
using Correspondences = std::vector<std::int32_t>;

void checkFrame(const SequenceFrame& frame, int width, int height) {
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    if (frame.input.width != width || frame.input.height != height)
        throw Error(fmt::format("the frames to denoise together differ in size: {} x {} and {} x {}", width, height,
                                frame.input.width, frame.input.height));
    auto check = [&](const Plane& plane, const char* what) {
        if (plane.size() != pixels)
            throw Error(
                fmt::format("temporal denoiser input {} has {} values for {} pixels", what, plane.size(), pixels));
    };
    for (int c = 0; c < 3; ++c) {
        check(frame.input.halfA[c], "half A");
        check(frame.input.halfB[c], "half B");
        check(frame.input.variance[c], "variance");
    }
    for (const Plane* motion : {&frame.toPreviousX, &frame.toPreviousY, &frame.toNextX, &frame.toNextY})
        check(*motion, "motion");
}

// The pixel of `to` (the frame after `from` when `forward`, else the one before) that pixel p of
// `from` moves into, if the way back by `to`'s opposite vector lands within
// kMaxRoundTripPixels of p's centre; kNone otherwise (and past the image's edge).
std::int32_t step(const SequenceFrame& from, const SequenceFrame& to, bool forward, std::int32_t p) {
    const int width = from.input.width, height = from.input.height;
    const float x = float(p % width) + 0.5f, y = float(p / width) + 0.5f;
    const Plane& outX = forward ? from.toNextX : from.toPreviousX;
    const Plane& outY = forward ? from.toNextY : from.toPreviousY;
    const float tx = x + outX[std::size_t(p)], ty = y + outY[std::size_t(p)];
    // Written so that a NaN fails too.
    if (!(tx >= 0.0f && tx < float(width) && ty >= 0.0f && ty < float(height))) return kNone;
    const int qx = std::min(int(tx), width - 1), qy = std::min(int(ty), height - 1);
    const std::int32_t q = qy * width + qx;
    const Plane& backX = forward ? to.toPreviousX : to.toNextX;
    const Plane& backY = forward ? to.toPreviousY : to.toNextY;
    const float rx = float(qx) + 0.5f + backX[std::size_t(q)] - x;
    const float ry = float(qy) + 0.5f + backY[std::size_t(q)] - y;
    if (!(rx * rx + ry * ry <= kMaxRoundTripPixels * kMaxRoundTripPixels)) return kNone;
    return q;
}

// `previous` (the centre's correspondences in frame `from`) carried one frame further, to `to`.
Correspondences chain(const Correspondences& previous, const SequenceFrame& from, const SequenceFrame& to,
                      bool forward) {
    Correspondences next(previous.size(), kNone);
    tbb::parallel_for(std::size_t(0), previous.size(), [&](std::size_t p) {
        if (previous[p] != kNone) next[p] = step(from, to, forward, previous[p]);
    });
    return next;
}

// What one half of the centre gathers from its neighbours: weighted sums of colour and of
// variance (the weights squared), and of the weights.
struct HalfSums {
    RgbPlanes colour, variance;
    Plane weight;
    explicit HalfSums(std::size_t pixels) : weight(pixels, 0.0f) {
        for (int c = 0; c < 3; ++c) {
            colour[c].assign(pixels, 0.0f);
            variance[c].assign(pixels, 0.0f);
        }
    }
};

// Adds neighbour `other`, whose pixels `to` gives, to the sums of the centre's half A (when
// `halfA`) or B, weighted by the distances of the other half (of both frames).
void gatherHalf(const SequenceFrame& centre, const SequenceFrame& other, const Correspondences& to, bool halfA,
                HalfSums& sums) {
    const int width = centre.input.width, height = centre.input.height;
    const RgbPlanes& guideHere = halfA ? centre.input.halfB : centre.input.halfA;
    const RgbPlanes& guideThere = halfA ? other.input.halfB : other.input.halfA;
    const RgbPlanes& valueThere = halfA ? other.input.halfA : other.input.halfB;
    const RgbPlanes& varianceHere = centre.input.variance;
    const RgbPlanes& varianceThere = other.input.variance;
    // Each pixel's distance to its correspondence (a half's variance is twice the pixel's).
    Plane distance(to.size(), 0.0f);
    tbb::parallel_for(std::size_t(0), to.size(), [&](std::size_t p) {
        if (to[p] == kNone) return;
        const std::size_t q = std::size_t(to[p]);
        float sum = 0.0f;
        for (int c = 0; c < 3; ++c)
            sum += channelDistance(guideHere[c][p], guideThere[c][q], 2.0f * varianceHere[c][p],
                                   2.0f * varianceThere[c][q]);
        distance[p] = sum * (1.0f / 3.0f);
    });
    // The patch's mean over the pixels that have a correspondence; a pixel without one gets no
    // weight whatever its patch.
    tbb::parallel_for(0, height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
            if (to[p] == kNone) continue;
            float sum = 0.0f;
            int count = 0;
            for (int dy = std::max(0, y - kPatchRadius); dy <= std::min(height - 1, y + kPatchRadius); ++dy) {
                for (int dx = std::max(0, x - kPatchRadius); dx <= std::min(width - 1, x + kPatchRadius); ++dx) {
                    const std::size_t o = std::size_t(dy) * std::size_t(width) + std::size_t(dx);
                    if (to[o] == kNone) continue;
                    sum += distance[o];
                    ++count;
                }
            }
            const float w =
                negativeExp(std::max(sum / float(count), 0.0f) * (1.0f / (kTemporalBandwidth * kTemporalBandwidth)));
            const std::size_t q = std::size_t(to[p]);
            for (int c = 0; c < 3; ++c) {
                sums.colour[c][p] += w * valueThere[c][q];
                sums.variance[c][p] += w * w * varianceThere[c][q];
            }
            sums.weight[p] += w;
        }
    });
}

}  // namespace

DenoiseInput temporalDenoiseInput(std::span<const SequenceFrame* const> window, std::size_t centre) {
    if (centre >= window.size()) throw Error("temporal denoiser: the centre frame is not in the window");
    const SequenceFrame& here = *window[centre];
    const int width = here.input.width, height = here.input.height;
    for (const SequenceFrame* frame : window) checkFrame(*frame, width, height);
    const std::size_t pixels = std::size_t(width) * std::size_t(height);

    HalfSums sumsA(pixels), sumsB(pixels);
    Correspondences identity(pixels);
    for (std::size_t p = 0; p < pixels; ++p) identity[p] = std::int32_t(p);
    for (const bool forward : {false, true}) {
        Correspondences to = identity;
        std::size_t from = centre;
        for (int distance = 1; distance <= kTemporalRadius; ++distance) {
            if (forward ? from + 1 >= window.size() : from == 0) break;
            const std::size_t next = forward ? from + 1 : from - 1;
            to = chain(to, *window[from], *window[next], forward);
            gatherHalf(here, *window[next], to, true, sumsA);
            gatherHalf(here, *window[next], to, false, sumsB);
            from = next;
        }
    }

    DenoiseInput result;
    result.width = width;
    result.height = height;
    result.features = here.input.features;
    for (int c = 0; c < 3; ++c) {
        result.halfA[c].resize(pixels);
        result.halfB[c].resize(pixels);
        result.variance[c].resize(pixels);
        for (std::size_t p = 0; p < pixels; ++p) {
            const float weightA = 1.0f + sumsA.weight[p], weightB = 1.0f + sumsB.weight[p];
            result.halfA[c][p] = (here.input.halfA[c][p] + sumsA.colour[c][p]) / weightA;
            result.halfB[c][p] = (here.input.halfB[c][p] + sumsB.colour[c][p]) / weightB;
            // The variance of each half's weighted mean, in the units of the pixel's (a half's
            // is twice it); the result's is the mean of the two halves'.
            const float varianceA = (here.input.variance[c][p] + sumsA.variance[c][p]) / (weightA * weightA);
            const float varianceB = (here.input.variance[c][p] + sumsB.variance[c][p]) / (weightB * weightB);
            result.variance[c][p] = 0.5f * (varianceA + varianceB);
        }
    }
    return result;
}

}  // namespace versor
