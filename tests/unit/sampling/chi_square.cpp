// chi_square.h: the histogram over the sphere, the integration of the density per cell, and
// Pearson's test with its p-value.
#include "tests/unit/sampling/chi_square.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "renderer/math/frame.h"

namespace versor::chi_square {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMinExpected = 5.0;  // below it, Pearson's statistic is not chi-square distributed

// The direction at (s, phi) of the grid: cos theta = 1 - 2 s^2 around the pole.
Vec3f gridDirection(const Frame& frame, double s, double phi) {
    const double z = 1.0 - 2.0 * s * s;
    const double r = 2.0 * s * std::sqrt(std::max(0.0, 1.0 - s * s));  // sin theta
    return frame.toWorld(Vec3f(Vec3{r * std::cos(phi), r * std::sin(phi), z}));
}

// Simpson weights 1, 4, 2, 4, ..., 4, 1 over `steps` (even) intervals.
double simpsonWeight(int i, int steps) {
    if (i == 0 || i == steps) return 1.0;
    return i % 2 ? 4.0 : 2.0;
}

// Integral of density over the cell (ring, sector): dw = 4 s ds dphi.
double cellMass(const Density& density, const Frame& frame, const Grid& grid, int ring, int sector, int steps) {
    const double s0 = double(ring) / grid.rings, ds = 1.0 / grid.rings / steps;
    const double phi0 = kTwoPi * sector / grid.sectors, dphi = kTwoPi / grid.sectors / steps;
    double sum = 0.0;
    for (int i = 0; i <= steps; ++i) {
        const double s = s0 + i * ds;
        double row = 0.0;
        for (int j = 0; j <= steps; ++j)
            row += simpsonWeight(j, steps) * density(gridDirection(frame, s, phi0 + j * dphi));
        sum += simpsonWeight(i, steps) * row * 4.0 * s;
    }
    return sum * (ds / 3.0) * (dphi / 3.0);
}

// Q(a, x) by its continued fraction (modified Lentz), for x >= a + 1.
double gammaQContinuedFraction(double a, double x) {
    constexpr double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 100000; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < 1e-15) break;
    }
    return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

// P(a, x) by its series, for x < a + 1.
double gammaPSeries(double a, double x) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 100000; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::abs(term) < std::abs(sum) * 1e-16) break;
    }
    return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

}  // namespace

double upperIncompleteGammaQ(double a, double x) {
    if (!(x > 0.0)) return 1.0;
    if (x == std::numeric_limits<double>::infinity()) return 0.0;
    return x < a + 1.0 ? 1.0 - gammaPSeries(a, x) : gammaQContinuedFraction(a, x);
}

std::string Outcome::describe() const {
    if (!impossibleSample.empty()) return impossibleSample;
    return fmt::format(
        "chi-square {:.1f} with {} degrees of freedom, p = {:.3g} (rejected below {:.3g}); "
        "the density integrates to {:.5f}",
        statistic, degreesOfFreedom, pValue, kTestSignificance, integral);
}

Histogram sampleHistogram(const Sampler& sampler, const Grid& grid, std::size_t sampleCount, std::uint32_t seed) {
    Histogram h;
    h.grid = grid;
    h.counts.assign(std::size_t(grid.rings) * std::size_t(grid.sectors), 0);
    h.total = sampleCount;
    const Frame frame = Frame::fromNormal(grid.pole);
    std::mt19937 engine(seed);
    // The top 24 bits: exact floats in [0, 1), never 1.
    const auto uniform = [&] { return float(engine() >> 8) * 0x1p-24f; };
    for (std::size_t n = 0; n < sampleCount; ++n) {
        const float u0 = uniform();
        const std::optional<Vec3f> w = sampler({u0, uniform()});
        if (!w) {
            ++h.declined;
            continue;
        }
        const Vec3f local = frame.toLocal(*w);
        const double z = std::clamp(double(local.z), -1.0, 1.0);
        const double s = std::sqrt((1.0 - z) / 2.0);
        double phi = std::atan2(double(local.y), double(local.x));
        if (phi < 0.0) phi += kTwoPi;
        const int ring = std::min(int(s * grid.rings), grid.rings - 1);
        const int sector = std::min(int(phi / kTwoPi * grid.sectors), grid.sectors - 1);
        ++h.counts[std::size_t(ring) * std::size_t(grid.sectors) + std::size_t(sector)];
    }
    return h;
}

Outcome test(const Histogram& histogram, const Density& density, int steps) {
    const Grid& grid = histogram.grid;
    const Frame frame = Frame::fromNormal(grid.pole);
    std::vector<double> observed, expected;
    double integral = 0.0;
    for (int ring = 0; ring < grid.rings; ++ring)
        for (int sector = 0; sector < grid.sectors; ++sector) {
            const double mass = cellMass(density, frame, grid, ring, sector, steps);
            integral += mass;
            observed.push_back(
                double(histogram.counts[std::size_t(ring) * std::size_t(grid.sectors) + std::size_t(sector)]));
            expected.push_back(mass * double(histogram.total));
        }
    // What the density leaves out is what the routine must decline.
    observed.push_back(double(histogram.declined));
    expected.push_back(std::max(0.0, 1.0 - integral) * double(histogram.total));
    Outcome outcome = testCounts(observed, expected);
    outcome.integral = integral;
    return outcome;
}

Outcome testCounts(const std::vector<double>& observed, const std::vector<double>& expected) {
    Outcome outcome;
    double pooledObserved = 0.0, pooledExpected = 0.0;
    int cells = 0;
    for (std::size_t i = 0; i < observed.size(); ++i) {
        if (expected[i] < kMinExpected) {
            pooledObserved += observed[i];
            pooledExpected += expected[i];
            continue;
        }
        outcome.statistic += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
        ++cells;
    }
    if (pooledExpected > 0.0) {
        outcome.statistic += (pooledObserved - pooledExpected) * (pooledObserved - pooledExpected) / pooledExpected;
        ++cells;
    } else if (pooledObserved > 0.0) {
        outcome.impossibleSample = fmt::format("{} samples fell where the density is zero", pooledObserved);
        outcome.pValue = 0.0;
        return outcome;
    }
    outcome.degreesOfFreedom = std::max(1, cells - 1);
    outcome.pValue = upperIncompleteGammaQ(0.5 * outcome.degreesOfFreedom, 0.5 * outcome.statistic);
    return outcome;
}

}  // namespace versor::chi_square
