#include "renderer/denoise/nfor_denoiser.h"

#include <algorithm>
#include <array>
#include <cstdint>

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/core/error.h"
#include "renderer/denoise/negative_exp.h"
#include "renderer/denoise/padded_planes.h"
#include "renderer/denoise/patch_distance.h"
#include "renderer/denoise/window_regression.h"

namespace versor {

namespace {

constexpr std::array<float, 2> kBandwidths = {0.5f, 1.0f};
// Tiles of regression centres. Tiles of one phase (the parity of their column and row) are
// 64 pixels apart, more than the two window radii by which their writes could overlap, so
// they run in parallel; the four phases run one after another.
constexpr int kTileSize = 64;
// A pixel whose windows give it less weight than this gets a regression of its own.
constexpr float kMinimumWeight = 1.0f;

using BandwidthPlanes = std::array<RgbPlanes, kBandwidths.size()>;

struct TileScratch {
    CentreBlock block;
    std::vector<float> distances;
    std::vector<float> weights;
    WindowRegression regression;
};

void weightsFromDistances(const float* distances, std::size_t count, float bandwidth, std::vector<float>& weights) {
    weights.resize(count);
    const float inverse = 1.0f / (bandwidth * bandwidth);
    for (std::size_t i = 0; i < count; ++i) weights[i] = negativeExp(std::max(distances[i], 0.0f) * inverse);
}

void checkInput(const DenoiseInput& input, const DenoiseSettings& settings) {
    const std::size_t pixels = std::size_t(input.width) * std::size_t(input.height);
    if (input.width <= 0 || input.height <= 0)
        throw Error(fmt::format("cannot denoise an image of {} x {} pixels", input.width, input.height));
    if (2 * settings.windowRadius >= kTileSize || settings.patchRadius < 0 || settings.centreStride < 1)
        throw Error(fmt::format("denoiser settings out of range: window radius {}, patch radius {}, stride {}",
                                settings.windowRadius, settings.patchRadius, settings.centreStride));
    if (input.features.size() > std::size_t(kMaxDenoiseFeatures))
        throw Error(
            fmt::format("the denoiser takes at most {} features, got {}", kMaxDenoiseFeatures, input.features.size()));
    auto check = [&](const Plane& plane, const char* what) {
        if (plane.size() != pixels)
            throw Error(fmt::format("denoiser input {} has {} values for {} pixels", what, plane.size(), pixels));
    };
    for (int c = 0; c < 3; ++c) {
        check(input.halfA[c], "half A");
        check(input.halfB[c], "half B");
        check(input.variance[c], "variance");
    }
    for (const Plane& feature : input.features) check(feature, "feature");
}

// Runs body(y) for every row y < height, in parallel.
template <typename Body>
void forEachRow(int height, const Body& body) {
    tbb::parallel_for(0, height, [&](int y) { body(y); });
}

// Sets `planes` to `pixels` zeros, a plane a task: planes of a frame's size, which the thread
// that first touches them pages in.
void zero(const std::vector<Plane*>& planes, std::size_t pixels) {
    tbb::parallel_for(std::size_t(0), planes.size(), [&](std::size_t i) { planes[i]->assign(pixels, 0.0f); });
}

// Filters `colour` (one half) with regressions weighted by `guide` (the other half and the
// halves' variance), at every bandwidth, into `filtered`; `sums` is the pass's scratch, whose
// weight planes the next pass reuses and whose sum planes become `filtered`.
void regressionPass(const RgbPlanes& colour, const PaddedPlanes& guide, const DenoiseInput& input,
                    const DenoiseSettings& settings, std::vector<PredictionSums>& sums, BandwidthPlanes& filtered) {
    const int width = input.width, height = input.height;
    const int radius = settings.windowRadius, patch = settings.patchRadius, stride = settings.centreStride;
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    std::vector<Plane*> planes;
    for (PredictionSums& s : sums) {
        for (Plane& plane : s.sum) planes.push_back(&plane);
        planes.push_back(&s.weight);
    }
    zero(planes, pixels);
    tbb::enumerable_thread_specific<TileScratch> scratch;

    const int tileColumns = (width + kTileSize - 1) / kTileSize;
    const int tileRows = (height + kTileSize - 1) / kTileSize;
    for (int phase = 0; phase < 4; ++phase) {
        std::vector<std::array<int, 2>> tiles;
        for (int ty = phase / 2; ty < tileRows; ty += 2)
            for (int tx = phase % 2; tx < tileColumns; tx += 2) tiles.push_back({tx, ty});
        tbb::parallel_for(std::size_t(0), tiles.size(), [&](std::size_t t) {
            TileScratch& s = scratch.local();
            s.block.xs.clear();
            s.block.ys.clear();
            const int x0 = tiles[t][0] * kTileSize, y0 = tiles[t][1] * kTileSize;
            for (int x = (x0 + stride - 1) / stride * stride; x < std::min(width, x0 + kTileSize); x += stride)
                s.block.xs.push_back(x);
            for (int y = (y0 + stride - 1) / stride * stride; y < std::min(height, y0 + kTileSize); y += stride)
                s.block.ys.push_back(y);
            if (s.block.size() == 0) return;
            blockPatchDistances(guide, s.block, radius, patch, s.distances);
            const std::size_t offsets = std::size_t(2 * radius + 1) * std::size_t(2 * radius + 1);
            std::size_t centre = 0;
            for (int y : s.block.ys) {
                for (int x : s.block.xs) {
                    s.regression.gather(colour, input.features, width, height, x, y, radius);
                    for (std::size_t k = 0; k < kBandwidths.size(); ++k) {
                        weightsFromDistances(&s.distances[centre * offsets], offsets, kBandwidths[k], s.weights);
                        s.regression.fitAndSpread(s.weights, sums[k]);
                    }
                    ++centre;
                }
            }
        });
    }

    // Pixels the grid's windows serve poorly: a regression centred on each, for itself only,
    // a tile's together (they lie along edges, so their patches share most rows). A row of
    // tiles is searched at a time, each tile's pixels in reading order.
    std::vector<std::vector<std::array<int, 2>>> poorlyServed(std::size_t(tileColumns) * std::size_t(tileRows));
    tbb::parallel_for(0, tileRows, [&](int ty) {
        for (int y = ty * kTileSize; y < std::min(height, (ty + 1) * kTileSize); ++y) {
            for (int x = 0; x < width; ++x) {
                const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
                bool poor = false;
                for (const PredictionSums& s : sums) poor = poor || s.weight[p] < kMinimumWeight;
                if (poor) poorlyServed[std::size_t(ty) * tileColumns + std::size_t(x / kTileSize)].push_back({x, y});
            }
        }
    });
    tbb::parallel_for(std::size_t(0), poorlyServed.size(), [&](std::size_t t) {
        const std::vector<std::array<int, 2>>& centres = poorlyServed[t];
        if (centres.empty()) return;
        TileScratch& s = scratch.local();
        scatteredPatchDistances(guide, centres, radius, patch, s.distances);
        const std::size_t offsets = std::size_t(2 * radius + 1) * std::size_t(2 * radius + 1);
        for (std::size_t i = 0; i < centres.size(); ++i) {
            const auto [x, y] = centres[i];
            const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
            s.regression.gather(colour, input.features, width, height, x, y, radius);
            for (std::size_t k = 0; k < kBandwidths.size(); ++k) {
                if (!(sums[k].weight[p] < kMinimumWeight)) continue;
                weightsFromDistances(&s.distances[i * offsets], offsets, kBandwidths[k], s.weights);
                const std::array<float, 3> own = s.regression.fitAtCentre(s.weights);
                for (int c = 0; c < 3; ++c) sums[k].sum[c][p] += own[c];
                sums[k].weight[p] += 1.0f;
            }
        }
    });

    // The filtered colour, in place of the sums.
    for (std::size_t k = 0; k < kBandwidths.size(); ++k) {
        forEachRow(height, [&](int y) {
            const std::size_t first = std::size_t(y) * std::size_t(width);
            const float* weight = sums[k].weight.data() + first;
            for (int c = 0; c < 3; ++c) {
                float* sum = sums[k].sum[c].data() + first;
                const float* own = colour[c].data() + first;
                for (int x = 0; x < width; ++x) sum[x] = own[x] + sum[x] / weight[x];
            }
        });
        for (int c = 0; c < 3; ++c) filtered[k][c] = std::move(sums[k].sum[c]);
    }
}

// The mean of `plane` over the (2 kSelectionRadius + 1)^2 box around each pixel, clipped to
// the image, into `result`: a horizontal pass (into `across`), then a vertical one.
void boxMean(const Plane& plane, int width, int height, Plane& across, Plane& result) {
    const int r = kSelectionRadius;
    across.resize(plane.size());
    result.resize(plane.size());
    forEachRow(height, [&](int y) {
        const float* row = &plane[std::size_t(y) * width];
        for (int x = 0; x < width; ++x) {
            float sum = 0.0f;
            const int x0 = std::max(0, x - r), x1 = std::min(width - 1, x + r);
            for (int i = x0; i <= x1; ++i) sum += row[i];
            across[std::size_t(y) * width + x] = sum / float(x1 - x0 + 1);
        }
    });
    forEachRow(height, [&](int y) {
        const int y0 = std::max(0, y - r), y1 = std::min(height - 1, y + r);
        for (int x = 0; x < width; ++x) {
            float sum = 0.0f;
            for (int i = y0; i <= y1; ++i) sum += across[std::size_t(i) * width + x];
            result[std::size_t(y) * width + x] = sum / float(y1 - y0 + 1);
        }
    });
}

DenoisedColour denoiseInArena(const DenoiseInput& input, const DenoiseSettings& settings) {
    const int width = input.width, height = input.height;
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    BandwidthPlanes filteredA, filteredB;
    {
        // The guide of the pass that filters half A: half B and the halves' variance (a half's
        // mean has half the samples, so twice the variance of the whole pixel's mean). Half B's
        // pass then gets half A's colour in the same planes.
        PaddedPlanes guide({&input.halfB[0], &input.halfB[1], &input.halfB[2], &input.variance[0], &input.variance[1],
                            &input.variance[2]},
                           width, height, settings.windowRadius + settings.patchRadius);
        for (int c = 0; c < 3; ++c) guide.copy(std::size_t(3 + c), input.variance[c], 2.0f);
        std::vector<PredictionSums> sums(kBandwidths.size());
        regressionPass(input.halfA, guide, input, settings, sums, filteredA);
        for (int c = 0; c < 3; ++c) guide.copy(std::size_t(c), input.halfA[c]);
        regressionPass(input.halfB, guide, input, settings, sums, filteredB);
    }

    DenoisedColour result;
    // Scratch planes, reused from channel to channel.
    Plane estimate, across, choice;
    std::array<Plane, kBandwidths.size()> error;
    for (int c = 0; c < 3; ++c) {
        for (std::size_t k = 0; k < kBandwidths.size(); ++k) {
            estimate.resize(pixels);
            forEachRow(height, [&](int y) {
                for (std::size_t p = std::size_t(y) * width; p < std::size_t(y + 1) * width; ++p) {
                    const float a = input.halfA[c][p], b = input.halfB[c][p];
                    const float fa = filteredA[k][c][p], fb = filteredB[k][c][p];
                    const float halfVariance = 2.0f * input.variance[c][p];
                    const float errorA = (b - fa) * (b - fa) - halfVariance;
                    const float errorB = (a - fb) * (a - fb) - halfVariance;
                    estimate[p] = 0.5f * (errorA + errorB) - 0.25f * (fa - fb) * (fa - fb);
                }
            });
            boxMean(estimate, width, height, across, error[k]);
        }
        choice.resize(pixels);
        forEachRow(height, [&](int y) {
            for (std::size_t p = std::size_t(y) * width; p < std::size_t(y + 1) * width; ++p)
                choice[p] = error[0][p] < error[1][p] ? 0.0f : 1.0f;
        });
        Plane& smoothChoice = error[0];
        boxMean(choice, width, height, across, smoothChoice);
        // The colour in place of the sharper bandwidth's filtered A, the variance of the mean
        // in place of its filtered B, and that averaged over the box in place of the smoother
        // bandwidth's filtered B.
        Plane& colour = filteredA[0][c];
        Plane& halvesApart = filteredB[0][c];
        forEachRow(height, [&](int y) {
            for (std::size_t p = std::size_t(y) * width; p < std::size_t(y + 1) * width; ++p) {
                const float s = smoothChoice[p];
                const float a = filteredA[0][c][p] + s * (filteredA[1][c][p] - filteredA[0][c][p]);
                const float b = filteredB[0][c][p] + s * (filteredB[1][c][p] - filteredB[0][c][p]);
                colour[p] = 0.5f * (a + b);
                // The mean of two independent estimates varies by a quarter of their squared
                // difference.
                halvesApart[p] = 0.25f * (a - b) * (a - b);
            }
        });
        result.colour[c] = std::move(colour);
        boxMean(halvesApart, width, height, across, filteredB[1][c]);
        result.variance[c] = std::move(filteredB[1][c]);
    }
    return result;
}

}  // namespace

DenoisedColour denoiseFrameWithError(const DenoiseInput& input, const DenoiseSettings& settings) {
    checkInput(input, settings);
    tbb::task_arena arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic);
    return arena.execute([&] { return denoiseInArena(input, settings); });
}

RgbPlanes denoiseFrame(const DenoiseInput& input, const DenoiseSettings& settings) {
    return std::move(denoiseFrameWithError(input, settings).colour);
}

}  // namespace versor
