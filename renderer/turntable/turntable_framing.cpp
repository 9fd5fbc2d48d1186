#include "renderer/turntable/turntable_framing.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace versor {

namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

// The lowest height the point p (relative to the pivot) reaches turning about the unit axis a:
// p = p_par + p_perp turns into p_par + cos t p_perp + sin t (a x p_perp), whose y is
// p_par.y + cos t p_perp.y + sin t (a x p_perp).y, at least p_par.y - |(p_perp.y, (a x p_perp).y)|.
double lowestHeight(const Vec3& p, const Vec3& a) {
    const Vec3 along = dot(p, a) * a;
    const Vec3 across = p - along;
    return along.y - std::hypot(across.y, cross(a, across).y);
}

}  // namespace

double horizontalFovDegrees(double verticalFovDegrees, int width, int height) {
    const double aspect = double(width) / double(height);
    return 2.0 * std::atan(aspect * std::tan(0.5 * verticalFovDegrees * kRadiansPerDegree)) / kRadiansPerDegree;
}

TurntableFraming frameTurntable(const FramingRequest& request) {
    assert(length(request.axis) > 0 && request.width > 0 && request.height > 0);
    TurntableFraming framing;
    framing.axis = normalize(request.axis);
    framing.verticalFovDegrees = request.verticalFovDegrees;
    const Vec3& a = framing.axis;

    // The pivot is the box centre, in model coordinates; translating by its negative puts it at
    // the world origin, and the spin turns about it.
    const Vec3 pivot = request.bounds.centre();
    framing.modelPivot = pivot;

    framing.groundHeight = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 8; ++i) {
        const Vec3 p = request.bounds.corner(i) - pivot;
        // Turning about an axis through the pivot keeps every distance to it: the sphere through
        // the farthest corner holds the whole box (and so the mesh) at every angle.
        framing.radius = std::max(framing.radius, length(p));
        framing.groundHeight = std::min(framing.groundHeight, lowestHeight(p, a));
    }

    // The sphere's silhouette is a circle about the view axis of angular radius asin(r / d); it
    // must fit in the narrower half field of view, less the margin.
    const double halfVertical = 0.5 * request.verticalFovDegrees * kRadiansPerDegree;
    const double halfHorizontal =
        0.5 * horizontalFovDegrees(request.verticalFovDegrees, request.width, request.height) * kRadiansPerDegree;
    const double limiting = std::min(halfVertical, halfHorizontal);
    const double distance = framing.radius * (1.0 + request.margin) / std::sin(limiting);

    const double elevation = request.elevationDegrees * kRadiansPerDegree;
    framing.cameraPosition = distance * Vec3{0, std::sin(elevation), std::cos(elevation)};
    framing.lookAt = Vec3{0, 0, 0};
    framing.up = Vec3{0, 1, 0};
    return framing;
}

}  // namespace versor
