// Helpers for the BSDF tests: directions from spherical angles, seeded random unit vectors and
// a midpoint quadrature over the sphere.
#pragma once

#include <cmath>
#include <numbers>
#include <random>

#include "renderer/math/frame.h"
#include "renderer/math/vec3.h"
#include "renderer/sampling/warp.h"

namespace versor::test {

/// The unit direction with polar angle thetaDegrees from +z and azimuth phiDegrees from +x.
inline Vec3f direction(double thetaDegrees, double phiDegrees) {
    const double t = thetaDegrees * std::numbers::pi / 180.0, p = phiDegrees * std::numbers::pi / 180.0;
    return Vec3f(Vec3{std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)});
}

/// Seeded uniform random directions on the sphere.
class RandomDirections {
public:
    explicit RandomDirections(unsigned seed) : m_rng(seed) {}
    Vec3f next() { return sampleUniformSphere({m_u(m_rng), m_u(m_rng)}); }
    Vec2f next2D() { return {m_u(m_rng), m_u(m_rng)}; }
    float next1D() { return m_u(m_rng); }

private:
    std::mt19937 m_rng;
    std::uniform_real_distribution<float> m_u{0.0f, 1.0f};
};

/// Midpoint-rule integral of f(w) over the unit sphere, in rings around `pole`. Ring k sits at
/// 1 - z = 2 s^4 for s = (k + 1/2) / rings (dw = dz dphi, dz = 8 s^3 ds): rings crowd towards the
/// pole, so a narrow lobe centred there (a GGX lobe of alpha 0.01 spans 1 - z ~ 1e-4) is still
/// resolved by many rings while the rule stays exact for constants. Accumulates in double.
template <typename F>
double integrateSphere(F&& f, const Vec3f& pole, int rings, int phiSteps) {
    const Frame frame = Frame::fromNormal(pole);
    double sum = 0.0;
    for (int k = 0; k < rings; ++k) {
        const double s = (k + 0.5) / rings, s3 = s * s * s;
        const double z = 1.0 - 2.0 * s3 * s;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        double ring = 0.0;
        for (int j = 0; j < phiSteps; ++j) {
            const double phi = 2.0 * std::numbers::pi * (j + 0.5) / phiSteps;
            const Vec3f local(Vec3{r * std::cos(phi), r * std::sin(phi), z});
            ring += double(f(frame.toWorld(local)));
        }
        sum += ring * 8.0 * s3;
    }
    return sum / rings * (2.0 * std::numbers::pi / phiSteps);
}

/// Relative difference |a - b| / max(|a|, |b|), 0 when both are 0.
inline double relativeDifference(double a, double b) {
    const double m = std::max(std::abs(a), std::abs(b));
    return m == 0.0 ? 0.0 : std::abs(a - b) / m;
}

}  // namespace versor::test
