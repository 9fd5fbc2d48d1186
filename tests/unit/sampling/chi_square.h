// A chi-square goodness-of-fit harness for sampling routines against their densities, as in
// pbrt-v4 (src/pbrt/bsdfs_test.cpp) and Mitsuba 3 (python/mitsuba/chi2.py): directions drawn by
// a sampler are counted on a (cos theta, phi) grid of the sphere, the density the routine claims
// is integrated numerically over each cell, cells expecting fewer than five samples are pooled,
// and Pearson's statistic gets an exact p-value from the regularized incomplete gamma function.
// Samples the routine declines (nullopt) form a cell of their own, which must hold the mass the
// density leaves out; a count in a cell of zero density fails outright.
//
// The grid's pole is chosen per test (the axis of a lobe, the centre of a light), and its
// rings are equal in s = sin(theta / 2) = sqrt((1 - cos theta) / 2) rather than in cos theta,
// so they crowd towards the pole: a narrow lobe spans many cells instead of falling into one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor::chi_square {

/// How many chi-square tests the suite runs (each routine at each setting, not counting the
/// self-checks), and the family-wise significance level: each test rejects at
/// kSignificance / kTestCount (Bonferroni), so a correct suite fails by chance with odds below
/// 1 in 100 for any seed, and the fixed seeds make it deterministic besides.
inline constexpr int kTestCount = 51;
inline constexpr double kSignificance = 0.01;
inline constexpr double kTestSignificance = kSignificance / kTestCount;

/// The grid: `rings` rings around `pole` (equal in sin(theta / 2)), each cut into `sectors`
/// cells of equal phi.
struct Grid {
    Vec3f pole{0.0f, 0.0f, 1.0f};
    int rings = 40;
    int sectors = 40;
};

/// Counts of sampled directions per grid cell, plus the samples the routine declined.
struct Histogram {
    Grid grid;
    std::vector<std::uint64_t> counts;  // ring-major: ring * sectors + sector
    std::uint64_t declined = 0;
    std::uint64_t total = 0;
};

/// A routine under test: a direction from u in [0, 1)^2, or nullopt when it declines.
using Sampler = std::function<std::optional<Vec3f>(const Vec2f& u)>;
/// The solid-angle density the routine claims for a unit direction.
using Density = std::function<double(const Vec3f& w)>;

/// Draws `sampleCount` directions with uniform u from a Mersenne Twister seeded with `seed`.
Histogram sampleHistogram(const Sampler& sampler, const Grid& grid, std::size_t sampleCount, std::uint32_t seed);

/// The outcome of one test.
struct Outcome {
    double statistic = 0.0;
    int degreesOfFreedom = 0;
    double pValue = 1.0;
    /// The density's integral over the sphere (should be at most 1; the rest is declined).
    double integral = 0.0;
    /// Why it failed outright (a sample in a cell of zero density), else empty.
    std::string impossibleSample;

    /// True when the fit is rejected at kTestSignificance.
    bool rejected() const { return pValue < kTestSignificance; }
    /// The figures, for a failure message.
    std::string describe() const;
};

/// Tests `histogram` against `density`, integrated over each cell by composite Simpson's rule
/// with `steps` (even) intervals per side in (sin(theta / 2), phi).
Outcome test(const Histogram& histogram, const Density& density, int steps = 8);

/// Pearson's test of observed counts against expected counts, with pooling of the cells that
/// expect fewer than five; for discrete choices (a dielectric's reflect or refract).
Outcome testCounts(const std::vector<double>& observed, const std::vector<double>& expected);

/// Q(a, x), the regularized upper incomplete gamma function: the chi-square p-value of
/// statistic 2x with 2a degrees of freedom.
double upperIncompleteGammaQ(double a, double x);

}  // namespace versor::chi_square
