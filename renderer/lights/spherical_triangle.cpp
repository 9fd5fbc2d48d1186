// Spherical-triangle sampling: see the header. The construction follows pbrt-v4 (Pharr, Jakob
// and Humphreys, "Physically Based Rendering", 4th ed., section 6.5.4).
#include "renderer/lights/spherical_triangle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace versor {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

float safeSqrt(float x) { return std::sqrt(std::max(0.0f, x)); }
float safeAsin(float x) { return std::asin(std::clamp(x, -1.0f, 1.0f)); }

// The angle between unit vectors, accurate near 0 and pi where acos(dot) is not.
float angleBetween(const Vec3f& a, const Vec3f& b) {
    if (dot(a, b) < 0.0f) return kPi - 2.0f * safeAsin(length(a + b) / 2.0f);
    return 2.0f * safeAsin(length(b - a) / 2.0f);
}

// The part of v orthogonal to the unit vector w.
Vec3f gramSchmidt(const Vec3f& v, const Vec3f& w) { return v - w * dot(v, w); }

}  // namespace

double sphericalTriangleSolidAngle(const Vec3f& p, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2) {
    const Vec3 a = Vec3(p0) - Vec3(p), b = Vec3(p1) - Vec3(p), c = Vec3(p2) - Vec3(p);
    const double la = length(a), lb = length(b), lc = length(c);
    const double numerator = std::abs(dot(a, cross(b, c)));
    const double denominator = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    // atan2 puts a negative denominator (a solid angle above pi) in the right half-turn.
    const double omega = 2.0 * std::atan2(numerator, denominator);
    return std::isfinite(omega) ? omega : 0.0;
}

std::optional<Vec2f> sampleSphericalTriangle(const Vec3f& p, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2,
                                             const Vec2f& u) {
    const Vec3f va = p0 - p, vb = p1 - p, vc = p2 - p;
    const float la = length(va), lb = length(vb), lc = length(vc);
    if (!(la > 0.0f) || !(lb > 0.0f) || !(lc > 0.0f)) return std::nullopt;
    const Vec3f a = va / la, b = vb / lb, c = vc / lc;

    // Normals of the great circles through each pair of vertices.
    Vec3f nab = cross(a, b), nbc = cross(b, c), nca = cross(c, a);
    const float lab = length(nab), lbc = length(nbc), lca = length(nca);
    if (!(lab > 0.0f) || !(lbc > 0.0f) || !(lca > 0.0f)) return std::nullopt;
    nab /= lab;
    nbc /= lbc;
    nca /= lca;

    // The spherical triangle's interior angles; its area is alpha + beta + gamma - pi.
    const float alpha = angleBetween(nab, -nca);
    const float beta = angleBetween(nbc, -nab);
    const float gamma = angleBetween(nca, -nbc);

    // u.x chooses the sub-triangle a b' c' of area u.x * A; find cos of the arc b'..a.
    const float areaPlusPi = std::lerp(kPi, alpha + beta + gamma, u.x);
    const float cosAlpha = std::cos(alpha), sinAlpha = std::sin(alpha);
    const float sinArea = std::sin(areaPlusPi), cosArea = std::cos(areaPlusPi);
    const float sinPhi = sinArea * cosAlpha - cosArea * sinAlpha;
    const float cosPhi = cosArea * cosAlpha + sinArea * sinAlpha;
    const float k1 = cosPhi + cosAlpha;
    const float k2 = sinPhi - sinAlpha * dot(a, b);
    const float cosBp = (k2 + (k2 * cosPhi - k1 * sinPhi) * cosAlpha) / ((k2 * sinPhi + k1 * cosPhi) * sinAlpha);
    if (!std::isfinite(cosBp)) return std::nullopt;
    const float cosB = std::clamp(cosBp, -1.0f, 1.0f);
    const float sinB = safeSqrt(1.0f - cosB * cosB);
    const Vec3f ca = gramSchmidt(c, a);
    const float lca2 = length(ca);
    if (!(lca2 > 0.0f)) return std::nullopt;
    const Vec3f cp = a * cosB + ca * (sinB / lca2);

    // u.y places the direction on the arc from b to c', uniformly in the sub-triangle's area.
    const float cosTheta = 1.0f - u.y * (1.0f - dot(cp, b));
    const float sinTheta = safeSqrt(1.0f - cosTheta * cosTheta);
    const Vec3f cpb = gramSchmidt(cp, b);
    const float lcpb = length(cpb);
    const Vec3f w = lcpb > 0.0f ? b * cosTheta + cpb * (sinTheta / lcpb) : b;

    // Where the ray p + t w crosses the triangle's plane (Moller-Trumbore).
    const Vec3f e1 = p1 - p0, e2 = p2 - p0;
    const Vec3f s1 = cross(w, e2);
    const float divisor = dot(s1, e1);
    if (!(divisor != 0.0f)) return std::nullopt;
    const float inverse = 1.0f / divisor;
    const Vec3f s = p - p0;
    float b1 = std::clamp(dot(s, s1) * inverse, 0.0f, 1.0f);
    float b2 = std::clamp(dot(w, cross(s, e1)) * inverse, 0.0f, 1.0f);
    if (!std::isfinite(b1) || !std::isfinite(b2)) return std::nullopt;
    if (b1 + b2 > 1.0f) {
        const float sum = b1 + b2;
        b1 /= sum;
        b2 /= sum;
    }
    // Weights of p0 and p1 (the point is b0 p0 + b1 p1 + (1 - b0 - b1) p2).
    return Vec2f{std::max(0.0f, 1.0f - b1 - b2), b1};
}

}  // namespace versor
