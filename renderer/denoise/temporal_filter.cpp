#include "renderer/denoise/temporal_filter.h"

#include <algorithm>
#include <array>
#include <cmath>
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
// Where a pixel of the centre frame shows its surface point in a neighbour: the four pixels
// around the point (pixel centres at + 0.5) and their bilinear weights, or none.
struct Correspondence {
    float x = 0, y = 0;  // the point, in the neighbour's pixel coordinates
    std::array<std::int32_t, 4> pixels{};
    std::array<float, 4> weights{};
    bool valid = false;
};
using Correspondences = std::vector<Correspondence>;

void checkFrame(const SequenceFrame& frame, int width, int height) {
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    if (frame.width != width || frame.height != height)
        throw Error(fmt::format("the frames to denoise together differ in size: {} x {} and {} x {}", width, height,
                                frame.width, frame.height));
    auto check = [&](const Plane& plane, const char* what) {
        if (plane.size() != pixels)
            throw Error(
                fmt::format("temporal filter input {} has {} values for {} pixels", what, plane.size(), pixels));
    };
    for (int c = 0; c < 3; ++c) {
        check(frame.denoised.colour[c], "colour");
        check(frame.denoised.variance[c], "variance");
    }
    const FrameMotion& m = frame.motion;
    for (const Plane* motion : {&m.toPreviousX, &m.toPreviousY, &m.toNextX, &m.toNextY}) check(*motion, "motion");
}

// The bilinear taps of the point (x, y) in an image of width x height (those past the edge
// replicate it); false for a point outside the image.
bool bilinearTaps(float x, float y, int width, int height, Correspondence& c) {
    // Written so that a NaN fails too.
    if (!(x >= 0.0f && x < float(width) && y >= 0.0f && y < float(height))) return false;
    const float u = x - 0.5f, v = y - 0.5f;
    const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
    const float fx = u - float(x0), fy = v - float(y0);
    const int xs[2] = {std::max(x0, 0), std::min(x0 + 1, width - 1)};
    const int ys[2] = {std::max(y0, 0), std::min(y0 + 1, height - 1)};
    c.x = x;
    c.y = y;
    for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 2; ++i) {
            c.pixels[std::size_t(j * 2 + i)] = ys[j] * width + xs[i];
            c.weights[std::size_t(j * 2 + i)] = (i ? fx : 1.0f - fx) * (j ? fy : 1.0f - fy);
        }
    }
    return true;
}

// The bilinear value of `plane` at `c`.
float sample(const Plane& plane, const Correspondence& c) {
    float sum = 0.0f;
    for (std::size_t i = 0; i < 4; ++i) sum += c.weights[i] * plane[std::size_t(c.pixels[i])];
    return sum;
}

// The point `here` of `from` carried to `to` (the frame after `from` when `forward`, else the
// one before) by `from`'s motion there; valid if each of its taps in `to` is of a surface whose
// own vector back to `from` returns within kMaxRoundTripPixels of `here` (not so across an
// occlusion or an edge, or past the image's border).
Correspondence step(const SequenceFrame& from, const SequenceFrame& to, bool forward, const Correspondence& here) {
    const float x = here.x + sample(forward ? from.motion.toNextX : from.motion.toPreviousX, here);
    const float y = here.y + sample(forward ? from.motion.toNextY : from.motion.toPreviousY, here);
    Correspondence there;
    if (!bilinearTaps(x, y, from.width, from.height, there)) return there;
    const Plane& backX = forward ? to.motion.toPreviousX : to.motion.toNextX;
    const Plane& backY = forward ? to.motion.toPreviousY : to.motion.toNextY;
    for (std::size_t i = 0; i < 4; ++i) {
        if (there.weights[i] == 0.0f) continue;
        const std::size_t q = std::size_t(there.pixels[i]);
        const float rx = x + backX[q] - here.x, ry = y + backY[q] - here.y;
        if (!(rx * rx + ry * ry <= kMaxRoundTripPixels * kMaxRoundTripPixels)) return there;
    }
    there.valid = true;
    return there;
}

// `previous` (the centre's correspondences in frame `from`) carried one frame further, to `to`.
Correspondences chain(const Correspondences& previous, const SequenceFrame& from, const SequenceFrame& to,
                      bool forward) {
    Correspondences next(previous.size());
    tbb::parallel_for(std::size_t(0), previous.size(), [&](std::size_t p) {
        if (previous[p].valid) next[p] = step(from, to, forward, previous[p]);
    });
    return next;
}

// The centre's weighted sums of its neighbours' colours, and of the weights.
struct NeighbourSums {
    RgbPlanes colour;
    Plane weight;
    explicit NeighbourSums(std::size_t pixels) : weight(pixels, 0.0f) {
        for (Plane& plane : colour) plane.assign(pixels, 0.0f);
    }
};

// Adds neighbour `other`, whose points `to` gives, to `sums`; not at a pixel where `except`
// (if given) leads to the same point, already counted (a still surface's motion and its own
// pixel).
void gather(const SequenceFrame& centre, const SequenceFrame& other, const Correspondences& to,
            const Correspondences* except, NeighbourSums& sums) {
    const int width = centre.width, height = centre.height;
    const DenoisedColour& here = centre.denoised;
    const DenoisedColour& there = other.denoised;
    // Each pixel's correspondence's colour, and the distance between the two.
    const std::size_t pixels = to.size();
    const auto usable = [&](std::size_t p) {
        if (!to[p].valid) return false;
        return !(except && (*except)[p].valid && (*except)[p].x == to[p].x && (*except)[p].y == to[p].y);
    };
    RgbPlanes value;
    for (Plane& plane : value) plane.assign(pixels, 0.0f);
    Plane distance(pixels, 0.0f);
    tbb::parallel_for(std::size_t(0), pixels, [&](std::size_t p) {
        if (!usable(p)) return;
        float sum = 0.0f;
        for (int c = 0; c < 3; ++c) {
            value[c][p] = sample(there.colour[c], to[p]);
            sum +=
                channelDistance(here.colour[c][p], value[c][p], here.variance[c][p], sample(there.variance[c], to[p]));
        }
        distance[p] = sum * (1.0f / 3.0f);
    });
    // The patch's mean over the pixels that have a correspondence; a pixel without one gets no
    // weight whatever its patch.
    tbb::parallel_for(0, height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
            if (!usable(p)) continue;
            float sum = 0.0f;
            int count = 0;
            for (int dy = std::max(0, y - kPatchRadius); dy <= std::min(height - 1, y + kPatchRadius); ++dy) {
                for (int dx = std::max(0, x - kPatchRadius); dx <= std::min(width - 1, x + kPatchRadius); ++dx) {
                    const std::size_t o = std::size_t(dy) * std::size_t(width) + std::size_t(dx);
                    if (!usable(o)) continue;
                    sum += distance[o];
                    ++count;
                }
            }
            const float w =
                negativeExp(std::max(sum / float(count), 0.0f) * (1.0f / (kTemporalBandwidth * kTemporalBandwidth)));
            for (int c = 0; c < 3; ++c) sums.colour[c][p] += w * value[c][p];
            sums.weight[p] += w;
        }
    });
}

// The same-pixel search's candidates, the same for every neighbour: the pixels (ox, oy) away
// from each pixel's own, |ox|, |oy| <= 1, in rows of oy; those inside the image.
std::vector<Correspondences> samePixelSearch(int width, int height) {
    std::vector<Correspondences> candidates;
    for (int oy = -1; oy <= 1; ++oy) {
        for (int ox = -1; ox <= 1; ++ox) {
            Correspondences& shifted = candidates.emplace_back(std::size_t(width) * std::size_t(height));
            for (std::size_t p = 0; p < shifted.size(); ++p) {
                const float x = float(p % std::size_t(width)) + 0.5f + float(ox);
                const float y = float(p / std::size_t(width)) + 0.5f + float(oy);
                shifted[p].valid = bilinearTaps(x, y, width, height, shifted[p]);
            }
        }
    }
    return candidates;
}

}  // namespace

RgbPlanes temporalFilter(std::span<const SequenceFrame* const> window, std::size_t centre) {
    if (centre >= window.size()) throw Error("temporal filter: the centre frame is not in the window");
    const SequenceFrame& here = *window[centre];
    const int width = here.width, height = here.height;
    for (const SequenceFrame* frame : window) checkFrame(*frame, width, height);
    const std::size_t pixels = std::size_t(width) * std::size_t(height);

    NeighbourSums sums(pixels);
    const std::vector<Correspondences> search = samePixelSearch(width, height);
    const Correspondences& identity = search[4];  // (0, 0)
    for (const bool forward : {false, true}) {
        Correspondences to = identity;
        std::size_t from = centre;
        for (int distance = 1; distance <= kTemporalRadius; ++distance) {
            if (forward ? from + 1 >= window.size() : from == 0) break;
            const std::size_t next = forward ? from + 1 : from - 1;
            to = chain(to, *window[from], *window[next], forward);
            gather(here, *window[next], to, nullptr, sums);
            for (const Correspondences& candidate : search) gather(here, *window[next], candidate, &to, sums);
            from = next;
        }
    }

    RgbPlanes result;
    for (int c = 0; c < 3; ++c) {
        result[c].resize(pixels);
        for (std::size_t p = 0; p < pixels; ++p)
            result[c][p] = (here.denoised.colour[c][p] + sums.colour[c][p]) / (1.0f + sums.weight[p]);
    }
    return result;
}

}  // namespace versor
