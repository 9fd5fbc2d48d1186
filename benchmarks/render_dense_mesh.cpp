#include "benchmarks/render_dense_mesh.h"

#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "renderer/math/vec3.h"

namespace versor::bench {

namespace {

// The (2, 3) torus knot around a core circle of radius 2 in the xy plane, before scaling:
// c(t) = ((2 + cos 3t) cos 2t, (2 + cos 3t) sin 2t, sin 3t), t in [0, 2 pi).
Vec3 knotPoint(double t) {
    const double r = 2.0 + std::cos(3.0 * t);
    return {r * std::cos(2.0 * t), r * std::sin(2.0 * t), std::sin(3.0 * t)};
}

// Unit vector from the core circle to the knot: never parallel to the knot's tangent, so
// Gram-Schmidt against the tangent gives a ring frame that is periodic in t (no seam, unlike
// parallel transport, and no flips, unlike Frenet frames).
Vec3 awayFromCore(double t) {
    return {std::cos(3.0 * t) * std::cos(2.0 * t), std::cos(3.0 * t) * std::sin(2.0 * t), std::sin(3.0 * t)};
}

constexpr double kScale = 1.0 / 3.5;       // the knot reaches radius 3 + 1.12 tube: fit in 1
constexpr double kTubeRadius = 0.4;        // before kScale
constexpr double kRippleAmplitude = 0.12;  // relative to the tube radius
constexpr double kRipplesAlong = 90.0;     // ripple periods along the whole knot
constexpr double kRipplesAround = 6.0;     // ripple periods around the tube

}  // namespace

TriangleMesh makeTorusKnotMesh(int segments, int sides) {
    assert(segments >= 3 && sides >= 3);
    TriangleMesh mesh;
    mesh.name = "torus knot (generated)";
    const auto nSegments = static_cast<std::uint32_t>(segments);
    const auto nSides = static_cast<std::uint32_t>(sides);
    mesh.positions.reserve(std::size_t(nSegments) * nSides);
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    const double dt = kTwoPi / segments;
    for (std::uint32_t i = 0; i < nSegments; ++i) {
        const double t = i * dt;
        const Vec3 centre = knotPoint(t);
        // Central difference: the tangent to within O(dt^2), periodic like the knot.
        const Vec3 tangent = normalize(knotPoint(t + 1e-4) - knotPoint(t - 1e-4));
        const Vec3 away = awayFromCore(t);
        const Vec3 normal = normalize(away - tangent * dot(away, tangent));
        const Vec3 binormal = cross(tangent, normal);
        for (std::uint32_t j = 0; j < nSides; ++j) {
            const double phi = j * (kTwoPi / sides);
            const double ripple = std::sin(kRipplesAlong * t) * std::sin(kRipplesAround * phi);
            const double radius = kTubeRadius * (1.0 + kRippleAmplitude * ripple);
            const Vec3 p = (centre + (normal * std::cos(phi) + binormal * std::sin(phi)) * radius) * kScale;
            mesh.positions.push_back(Vec3f(float(p.x), float(p.y), float(p.z)));
        }
    }
    mesh.triangles.reserve(2 * std::size_t(nSegments) * nSides);
    for (std::uint32_t i = 0; i < nSegments; ++i) {
        const std::uint32_t i1 = (i + 1) % nSegments;
        for (std::uint32_t j = 0; j < nSides; ++j) {
            const std::uint32_t j1 = (j + 1) % nSides;
            const std::uint32_t a = i * nSides + j, b = i1 * nSides + j, c = i1 * nSides + j1, d = i * nSides + j1;
            // With ring direction r = d/dphi, tangent x r points into the tube (tangent x normal
            // is the binormal): wind (a, c, b) so that (p1 - p0) x (p2 - p0) points out.
            mesh.triangles.push_back({a, c, b});
            mesh.triangles.push_back({a, d, c});
        }
    }
    // Area-weighted vertex normals: the sum of the unnormalised face normals around each vertex.
    mesh.normals.assign(mesh.positions.size(), Vec3f(0, 0, 0));
    for (const Triangle& tri : mesh.triangles) {
        const Vec3f& p0 = mesh.positions[tri[0]];
        const Vec3f n = cross(mesh.positions[tri[1]] - p0, mesh.positions[tri[2]] - p0);
        for (std::uint32_t v : tri) mesh.normals[v] += n;
    }
    for (Vec3f& n : mesh.normals) n = normalize(n);
    return mesh;
}

}  // namespace versor::bench
