// Helpers shared by the light tests: a seeded uniform generator, Pearson's chi-square test with
// a stated critical value, and Monte Carlo means with their standard errors.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "renderer/lights/emissive_triangle.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor::lights_test {

/// Uniform floats in [0, 1) from a seeded Mersenne Twister: the top 24 bits of each draw, so
/// the value is exact and never 1 (std::generate_canonical<float> can return 1).
class UniformRng {
public:
    explicit UniformRng(std::uint32_t seed) : m_engine(seed) {}
    float next() { return float(m_engine() >> 8) * 0x1p-24f; }
    Vec2f next2() {
        const float a = next();
        return {a, next()};
    }

private:
    std::mt19937 m_engine;
};

/// Pearson's statistic sum (O - E)^2 / E over the bins with positive probability, after pooling
/// bins whose expected count is below 5 (where the chi-square approximation breaks down).
struct ChiSquare {
    double statistic = 0.0;
    std::size_t degreesOfFreedom = 0;
};

inline ChiSquare chiSquare(const std::vector<std::uint64_t>& counts, const std::vector<double>& probabilities) {
    double total = 0.0;
    for (std::uint64_t c : counts) total += double(c);
    ChiSquare result;
    double pooledObserved = 0.0, pooledExpected = 0.0;
    std::size_t bins = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) {
        if (probabilities[i] <= 0.0) continue;
        const double expected = probabilities[i] * total;
        if (expected < 5.0) {
            pooledObserved += double(counts[i]);
            pooledExpected += expected;
            continue;
        }
        result.statistic += (double(counts[i]) - expected) * (double(counts[i]) - expected) / expected;
        ++bins;
    }
    if (pooledExpected > 0.0) {
        result.statistic += (pooledObserved - pooledExpected) * (pooledObserved - pooledExpected) / pooledExpected;
        ++bins;
    }
    result.degreesOfFreedom = bins > 0 ? bins - 1 : 0;
    return result;
}

/// The chi-square value exceeded with probability 1e-6 for k degrees of freedom, by the
/// Wilson-Hilferty cube-root normal approximation (z = 4.753 is the normal 1 - 1e-6 quantile).
/// With a fixed seed a test either always passes or always fails; a correct sampler fails with
/// odds of about one in a million seeds, while a sampler a few percent off fails at N ~ 1e5.
inline double chiSquareCritical(std::size_t k) {
    const double d = double(k), z = 4.753;
    const double c = 1.0 - 2.0 / (9.0 * d) + z * std::sqrt(2.0 / (9.0 * d));
    return d * c * c * c;
}

/// Running mean and standard error of a Monte Carlo estimator.
class Estimate {
public:
    void add(double x) {
        ++m_n;
        m_sum += x;
        m_sumSquares += x * x;
    }
    double mean() const { return m_sum / double(m_n); }
    double standardError() const {
        const double m = mean();
        return std::sqrt(std::max(0.0, m_sumSquares / double(m_n) - m * m) / double(m_n - 1));
    }

private:
    std::uint64_t m_n = 0;
    double m_sum = 0.0, m_sumSquares = 0.0;
};

/// The square [-a, a] x [-a, a] in the plane y = h as two triangles (instance 7, primitives 0
/// and 1) whose geometric normal is -y: a one-sided version lights what lies below it.
inline std::vector<EmissiveTriangle> squareEmitter(float a, float h, const Rgb& radiance, bool twoSided) {
    const Vec3f c00{-a, h, -a}, c10{a, h, -a}, c11{a, h, a}, c01{-a, h, a};
    return {{c00, c10, c11, radiance, twoSided, 7, 0}, {c00, c11, c01, radiance, twoSided, 7, 1}};
}

/// Form factor from a differential area to a parallel a x b rectangle at distance c whose
/// corner lies on the element's normal (Howell, "A Catalog of Radiation Heat Transfer
/// Configuration Factors", B-3 / C-11):
///   F = 1/(2 pi) [ A/sqrt(1+A^2) atan(B/sqrt(1+A^2)) + B/sqrt(1+B^2) atan(A/sqrt(1+B^2)) ],
/// A = a/c, B = b/c. A Lambertian emitter of radiance L then gives irradiance pi L F.
inline double cornerRectangleFormFactor(double a, double b, double c) {
    const double x = a / c, y = b / c;
    const double sx = std::sqrt(1.0 + x * x), sy = std::sqrt(1.0 + y * y);
    return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2.0 * 3.14159265358979323846);
}

/// The same quantity for any convex polygon by Lambert's formula: E / L = 1/2 sum_i theta_i
/// (n . unit(v_i x v_{i+1})), v_i the vertices relative to the receiver, theta_i the angle
/// between v_i and v_{i+1}. Independent of the formula above; the tests check they agree.
inline double polygonIrradianceOverRadiance(const std::vector<Vec3>& vertices, const Vec3& point, const Vec3& normal) {
    double sum = 0.0;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const Vec3 v0 = normalize(vertices[i] - point), v1 = normalize(vertices[(i + 1) % vertices.size()] - point);
        const double theta = std::acos(std::clamp(dot(v0, v1), -1.0, 1.0));
        sum += theta * dot(normal, normalize(cross(v0, v1)));
    }
    return std::abs(0.5 * sum);
}

/// Ray-triangle intersection (Moller-Trumbore, double precision): the distance along the unit
/// direction, or a negative value for a miss.
inline double intersectTriangle(const Vec3& origin, const Vec3& direction, const EmissiveTriangle& t) {
    const Vec3 p0(t.p0), e1 = Vec3(t.p1) - p0, e2 = Vec3(t.p2) - p0;
    const Vec3 p = cross(direction, e2);
    const double det = dot(e1, p);
    if (std::abs(det) < 1e-300) return -1.0;
    const Vec3 s = origin - p0;
    const double b1 = dot(s, p) / det;
    const Vec3 q = cross(s, e1);
    const double b2 = dot(direction, q) / det;
    if (b1 < 0.0 || b2 < 0.0 || b1 + b2 > 1.0) return -1.0;
    return dot(e2, q) / det;
}

}  // namespace versor::lights_test
