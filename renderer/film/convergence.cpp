#include "renderer/film/convergence.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace versor {

double relativeErrorSquared(const Film& film, int x, int y) {
    const double n = film.sampleCount(x, y);
    const double nA = film.firstHalfSampleCount(x, y);
    const double nB = n - nA;
    if (nA == 0 || nB == 0) return std::numeric_limits<double>::infinity();
    const Vec3& sum = film.radianceSum(x, y);
    const Vec3& sumA = film.firstHalfRadianceSum(x, y);
    const Vec3 difference = sumA / nA - (sum - sumA) / nB;
    const double meanVariance = dot(difference, difference) * nA * nB / (n * n);
    if (meanVariance == 0) return 0;  // every sample alike, black ones too
    const Vec3 mean = sum / n;
    const double meanSquared = dot(mean, mean);
    return meanSquared > 0 ? meanVariance / meanSquared : std::numeric_limits<double>::infinity();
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
