// The shared core of Distribution1D and Distribution2D: a normalized CDF table in double
// precision and the inverse-CDF search over it. A distribution is *defined* by its table: bin i
// has probability cdf[i+1] - cdf[i], and every probability or density the distributions report
// is computed from those differences, so what they sample and what they report agree exactly.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <span>
#include <string_view>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor::piecewise {

/// The largest float below 1: sample values and remapped uniforms stay in [0, 1).
inline constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

/// Clamps a uniform sample into [0, 1). Samplers may round up to exactly 1; NaN becomes 0 so a
/// bad sample cannot index out of range.
inline float clampUniform(float u) {
    assert(!(u < 0.0f) && !(u > 1.0f));
    if (!(u >= 0.0f)) return 0.0f;
    return std::min(u, kOneMinusEpsilon);
}

/// Writes the normalized running sum of `weights` into `cdf` (weights.size() + 1 entries,
/// cdf[0] = 0, cdf[n] = 1 exactly) and returns the weight sum. All-zero weights give the
/// uniform table (and return 0). Throws Error naming `what` and the index for a negative or
/// non-finite weight, or for an empty list.
template <typename T>
double buildCdf(std::span<const T> weights, std::span<double> cdf, std::string_view what) {
    const std::size_t n = weights.size();
    if (n == 0) throw Error(fmt::format("{}: no weights given (at least one is needed)", what));
    assert(cdf.size() == n + 1);
    double sum = 0.0;
    cdf[0] = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = double(weights[i]);
        if (!(w >= 0.0) || !std::isfinite(w))
            throw Error(fmt::format("{}: weight {} is {}; weights must be finite and non-negative", what, i, w));
        sum += w;
        cdf[i + 1] = sum;
    }
    if (!std::isfinite(sum)) throw Error(fmt::format("{}: the weights sum to infinity", what));
    if (sum == 0.0) {
        // Uniform: sampling still returns valid points with finite, normalized densities, and a
        // caller whose weights are all zero (a black image) sees zero contribution anyway.
        for (std::size_t i = 1; i < n; ++i) cdf[i] = double(i) / double(n);
    } else {
        // Division by a positive constant is monotonic under rounding, so the table stays sorted.
        for (std::size_t i = 1; i < n; ++i) cdf[i] /= sum;
    }
    cdf[n] = 1.0;
    return sum;
}

/// The bin i with cdf[i] <= u < cdf[i+1], for u in [0, 1). Such a bin always has positive width:
/// upper_bound skips every empty bin.
inline std::size_t findInterval(std::span<const double> cdf, float u) {
    const auto it = std::upper_bound(cdf.begin(), cdf.end(), double(u));
    return std::size_t(it - cdf.begin()) - 1;
}

/// Where u falls inside bin i, rescaled to [0, 1): a fresh uniform sample for the caller.
inline double remapInBin(std::span<const double> cdf, std::size_t i, float u) {
    return (double(u) - cdf[i]) / (cdf[i + 1] - cdf[i]);
}

/// Rounds a value meant to lie in [0, 1) to float without letting rounding reach 1.
inline float toUnitFloat(double x) { return std::min(float(x), kOneMinusEpsilon); }

/// The bin of x among n equal bins of [0, 1), as the pdf lookups compute it.
inline std::size_t binOf(float x, std::size_t n) { return std::min(std::size_t(double(x) * double(n)), n - 1); }

/// Rounds x = (i + t) / n, a point of bin i, to float without rounding it into a neighbouring
/// bin (a bin edge like 1/3 is not a float), so a lookup of the sampled point finds the bin, and
/// the density, that sampling reported.
inline float toFloatInBin(double x, std::size_t i, std::size_t n) {
    float f = toUnitFloat(x);
    if (binOf(f, n) > i)
        f = std::nextafter(f, 0.0f);
    else if (binOf(f, n) < i)
        f = std::nextafter(f, 1.0f);
    return f;
}

}  // namespace versor::piecewise
