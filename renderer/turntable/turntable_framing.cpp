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

// Whether q turns each coordinate axis onto one (a quarter-turn rotation such as --up's): then
// a box turns into a box, and its centre into the turned box's centre.
bool mapsAxesOntoAxes(const Quaternion& q) {
    for (const Vec3& axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
        const Vec3 r = rotate(q, axis);
        const double largest = std::max({std::abs(r.x), std::abs(r.y), std::abs(r.z)});
        if (std::abs(largest - 1.0) > 1e-12) return false;
    }
    return true;
}

Vec3 boxCentre(const std::vector<Vec3>& points) {
    Vec3 lower = points.front(), upper = points.front();
    for (const Vec3& p : points) {
        lower = {std::min(lower.x, p.x), std::min(lower.y, p.y), std::min(lower.z, p.z)};
        upper = {std::max(upper.x, p.x), std::max(upper.y, p.y), std::max(upper.z, p.z)};
    }
    return 0.5 * (lower + upper);
}

}  // namespace

double horizontalFovDegrees(double verticalFovDegrees, int width, int height) {
    const double aspect = double(width) / double(height);
    return 2.0 * std::atan(aspect * std::tan(0.5 * verticalFovDegrees * kRadiansPerDegree)) / kRadiansPerDegree;
}

double verticalFovOfFocalLength(double focalLengthMm, int width, int height) {
    const double halfFilm = 18.0 / focalLengthMm;  // tan of the half angle across the longer side
    const double halfVertical = width >= height ? halfFilm * double(height) / double(width) : halfFilm;
    return 2.0 * std::atan(halfVertical) / kRadiansPerDegree;
}

TurntableFraming frameTurntable(const FramingRequest& request) {
    assert(!request.points.empty() && !request.spinAngles.empty() && length(request.axis) > 0 && request.width > 0 &&
           request.height > 0);
    TurntableFraming framing;
    framing.axis = normalize(request.axis);
    framing.verticalFovDegrees = request.verticalFovDegrees;
    const Vec3& a = framing.axis;

    // The points in the studio's orientation, about the centre of their box there: the pivot.
    std::vector<Vec3> points;
    points.reserve(request.points.size());
    for (const Vec3& v : request.points) points.push_back(rotate(request.rest, v));
    const Vec3 pivot = boxCentre(points);
    framing.modelPivot =
        mapsAxesOntoAxes(request.rest) ? boxCentre(request.points) : rotate(conjugate(request.rest), pivot);

    framing.groundHeight = std::numeric_limits<double>::infinity();
    for (Vec3& p : points) {
        p -= pivot;
        framing.radius = std::max(framing.radius, length(p));
        framing.groundHeight = std::min(framing.groundHeight, lowestHeight(p, a));
    }
    // Turned back, a coordinate that is 0 comes out as rounding noise (1e-16): written into the
    // scene file as 0, which moves the pivot by far less than the model's own float spacing.
    for (int i = 0; i < 3; ++i) {
        double& c = framing.modelPivot[std::size_t(i)];
        if (std::abs(c) < 1e-12 * framing.radius) c = 0.0;
    }

    // The camera at distance d along w looks at the pivot; a point p lands at (x, y) = (p.right,
    // p.up) over the depth d - p.w, and stays within the frame less the margin when |x| <=
    // (d - p.w) tan(half horizontal) (1 - margin), and the same vertically: d >= p.w + |x| / that.
    const double elevation = request.elevationDegrees * kRadiansPerDegree;
    const Vec3 towardsCamera{0, std::sin(elevation), std::cos(elevation)};
    const Vec3 cameraUp{0, std::cos(elevation), -std::sin(elevation)};
    const double fill = 1.0 - request.margin;
    const double tanVertical = std::tan(0.5 * request.verticalFovDegrees * kRadiansPerDegree) * fill;
    const double tanHorizontal =
        std::tan(0.5 * horizontalFovDegrees(request.verticalFovDegrees, request.width, request.height) *
                 kRadiansPerDegree) *
        fill;
    double distance = 0;
    for (const double angle : request.spinAngles) {
        const Quaternion spin = quaternionFromAxisAngle(a, angle);
        for (const Vec3& p : points) {
            const Vec3 q = rotate(spin, p);
            const double depth = dot(q, towardsCamera);
            distance = std::max(
                {distance, depth + std::abs(q.x) / tanHorizontal, depth + std::abs(dot(q, cameraUp)) / tanVertical});
        }
    }
    // Never on a point of the model (one on the view axis asks for no room at all).
    distance = std::max(distance, 1e-3 * framing.radius);

    framing.cameraPosition = distance * towardsCamera;
    framing.lookAt = Vec3{0, 0, 0};
    framing.up = Vec3{0, 1, 0};
    return framing;
}

}  // namespace versor
