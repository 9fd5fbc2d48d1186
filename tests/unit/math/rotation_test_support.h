// Seeded random rotations and comparisons shared by the rotation library's tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>

#include "renderer/core/error.h"
#include "renderer/math/quaternion.h"

namespace versor::rotation_test {

/// Deterministic uniform numbers: mt19937_64 is specified bit for bit by the standard, and the
/// conversion to [0, 1) is ours (std::uniform_real_distribution is implementation-defined).
class Random {
public:
    explicit Random(std::uint64_t seed) : m_engine(seed) {}

    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1p-53; }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    /// A rotation uniformly distributed on SO(3) (Shoemake, "Uniform random rotations",
    /// Graphics Gems III): a uniform point on the unit 3-sphere.
    Quaternion rotation() {
        const double u1 = uniform(), a = 2 * std::numbers::pi * uniform(), b = 2 * std::numbers::pi * uniform();
        const double r1 = std::sqrt(1 - u1), r2 = std::sqrt(u1);
        return {r1 * std::sin(a), r1 * std::cos(a), r2 * std::sin(b), r2 * std::cos(b)};
    }

    /// A uniformly distributed unit vector.
    Vec3 direction() {
        const double z = uniform(-1, 1), phi = 2 * std::numbers::pi * uniform();
        const double r = std::sqrt(1 - z * z);
        return {r * std::cos(phi), r * std::sin(phi), z};
    }

    /// A vector with components uniform in [-scale, scale).
    Vec3 vector(double scale = 1) { return {uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)}; }

private:
    std::mt19937_64 m_engine;
};

/// Expects |a - b| <= tolerance component-wise.
inline void expectNear(const Quaternion& a, const Quaternion& b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance) << a << " vs " << b;
    EXPECT_NEAR(a.y, b.y, tolerance) << a << " vs " << b;
    EXPECT_NEAR(a.z, b.z, tolerance) << a << " vs " << b;
    EXPECT_NEAR(a.w, b.w, tolerance) << a << " vs " << b;
}

/// Expects a to equal b or -b (the same rotation) component-wise within tolerance.
inline void expectNearUpToSign(const Quaternion& a, const Quaternion& b, double tolerance) {
    expectNear(a, dot(a, b) < 0 ? -b : b, tolerance);
}

/// Expects |a - b| <= tolerance component-wise.
inline void expectNear(const Vec3& a, const Vec3& b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

/// Runs f and expects a MathError whose message contains every one of `parts`.
template <typename F, typename... Parts>
void expectMathError(F&& f, const Parts&... parts) {
    try {
        f();
        ADD_FAILURE() << "expected a MathError";
    } catch (const MathError& e) {
        const std::string message = e.what();
        const auto expectPart = [&](const auto& part) {
            EXPECT_NE(message.find(part), std::string::npos) << "missing \"" << part << "\" in: " << message;
        };
        (expectPart(parts), ...);
    }
}

}  // namespace versor::rotation_test
