#include "renderer/film/convergence.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace versor {

namespace {

// r^2 of a quantity whose mean over n samples has `meanSquared` as its squared length, and whose
// halves' means differ by a vector of squared length `differenceSquared`.
double relativeSquared(double differenceSquared, double meanSquared, double nA, double nB) {
    const double n = nA + nB;
    const double meanVariance = differenceSquared * nA * nB / (n * n);
    if (meanVariance == 0) return 0;  // every sample alike, black ones too
    return meanSquared > 0 ? meanVariance / meanSquared : std::numeric_limits<double>::infinity();
}

}  // namespace

double relativeErrorSquared(const Film& film, int x, int y) {
    const double n = film.sampleCount(x, y);
    const double nA = film.firstHalfSampleCount(x, y);
    const double nB = n - nA;
    if (nA == 0 || nB == 0) return std::numeric_limits<double>::infinity();
    const Vec3& sum = film.radianceSum(x, y);
    const Vec3& sumA = film.firstHalfRadianceSum(x, y);
    const Vec3 difference = sumA / nA - (sum - sumA) / nB;
    const Vec3 mean = sum / n;
    const double radiance = relativeSquared(dot(difference, difference), dot(mean, mean), nA, nB);
    if (!film.options().shadowCatcher) return radiance;
    // A shadow catcher's samples are black: its shadow's noise is that of the share of the light
    // that still arrives, lit / unshadowed (film.h; the background is multiplied by it), each
    // half's ratio of its sums against the other's. No light at all in both halves is no shadow.
    const double litA = film.firstHalfCatcherLitSum(x, y), litB = film.catcherLitSum(x, y) - litA;
    const double unshadowedA = film.firstHalfCatcherUnshadowedSum(x, y);
    const double unshadowedB = film.catcherUnshadowedSum(x, y) - unshadowedA;
    if (unshadowedA <= 0 && unshadowedB <= 0) return radiance;
    if (unshadowedA <= 0 || unshadowedB <= 0) return std::numeric_limits<double>::infinity();
    const double keptA = litA / unshadowedA, keptB = litB / unshadowedB;
    const double kept = (litA + litB) / (unshadowedA + unshadowedB);
    return std::max(radiance, relativeSquared((keptA - keptB) * (keptA - keptB), kept * kept, nA, nB));
}

std::uint64_t stopConvergedPixels(const Film& film, double threshold, std::vector<std::uint8_t>& active) {
    const int width = film.width(), height = film.height();
    assert(active.size() == std::size_t(width) * std::size_t(height));
    std::vector<double> errors(active.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) errors[std::size_t(y) * width + x] = relativeErrorSquared(film, x, y);
    // Decide from the errors of this round only, so that no pixel's verdict depends on the order
    // in which its neighbours were decided.
    const double limit = threshold * threshold;
    std::uint64_t left = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            std::uint8_t& pixel = active[std::size_t(y) * width + x];
            if (!pixel) continue;
            double sum = 0;
            int count = 0;
            for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny)
                for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx) {
                    sum += errors[std::size_t(ny) * width + nx];
                    ++count;
                }
            if (sum / count < limit)
                pixel = 0;
            else
                ++left;
        }
    return left;
}

}  // namespace versor
