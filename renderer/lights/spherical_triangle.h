// Solid-angle (spherical-triangle) sampling of a triangle seen from a point: directions
// uniformly distributed over the solid angle the triangle subtends (Arvo 1995, "Stratified
// sampling of spherical triangles", in the form of pbrt-v4's SampleSphericalTriangle). Unlike
// uniform area sampling its density has no 1/d^2 or cos(theta_light) factor, which is what
// makes large lights close to the receiver noisy; the area lights use it where it pays.
#pragma once

#include <optional>

#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

/// Solid angle (sr) that the triangle p0 p1 p2 subtends at p, by Van Oosterom and Strackee's
/// formula in double precision: Omega = 2 atan2(|a . (b x c)|, |a||b||c| + (a.b)|c| + (a.c)|b|
/// + (b.c)|a|), with a, b, c the vertices relative to p. 0 for a degenerate configuration (p on
/// the triangle's plane or at a vertex). Out of line, so every caller gets the same bits.
double sphericalTriangleSolidAngle(const Vec3f& p, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2);

/// A point on the triangle p0 p1 p2, as the barycentric weights (of p0, of p1) of a point
/// whose direction from p is uniformly distributed over the triangle's solid angle, from u in
/// [0, 1)^2. nullopt where the construction is numerically degenerate (p on the triangle's
/// plane, a vanishing edge as seen from p); callers keep it for solid angles well inside
/// (0, 2 pi), where it is accurate. The weights are clamped onto the triangle.
std::optional<Vec2f> sampleSphericalTriangle(const Vec3f& p, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2,
                                             const Vec2f& u);

}  // namespace versor
