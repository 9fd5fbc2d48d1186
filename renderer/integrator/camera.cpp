#include "renderer/integrator/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "renderer/animation/animated_transform.h"
#include "renderer/core/error.h"
#include "renderer/math/quaternion_interpolation.h"
#include "renderer/math/rotation_matrix.h"
#include "renderer/sampling/warp.h"

namespace versor {
namespace {

// How far from a rotation a camera transform may be: loose enough for matrices written with
// single-precision digits, tight enough that no visible scale or shear gets through.
constexpr double kRigidTolerance = 1e-6;

// up is rejected when sin(angle to the view direction) is below this (about 0.001 degrees):
// closer to parallel the image's roll is decided by rounding noise.
constexpr double kParallelSine = 1e-5;

std::string formatVec(const Vec3& v) { return fmt::format("({}, {}, {})", v.x, v.y, v.z); }

// `what` names the transform in messages, e.g. "camera: worldFromCamera".
void checkRigid(const Mat4& m, const std::string& what) {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(m(i, j)))
                throw Error(fmt::format("{} has a non-finite entry at row {}, column {}: {}", what, i, j, m(i, j)));
    if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0)
        throw Error(fmt::format("{} must be affine with bottom row (0, 0, 0, 1), found ({}, {}, {}, {})", what, m(3, 0),
                                m(3, 1), m(3, 2), m(3, 3)));
    const Mat3 r = m.linear();
    const Vec3 c[3] = {r.column(0), r.column(1), r.column(2)};
    for (int i = 0; i < 3; ++i)
        if (std::abs(length(c[i]) - 1.0) > kRigidTolerance)
            throw Error(
                fmt::format("{} must be a rotation and translation only, but column {} of its linear part "
                            "has length {} (a scale); expected 1",
                            what, i, length(c[i])));
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (std::abs(dot(c[i], c[j])) > kRigidTolerance)
                throw Error(
                    fmt::format("{} must be a rotation and translation only, but columns {} and {} of its "
                                "linear part have dot product {} (a shear); expected 0",
                                what, i, j, dot(c[i], c[j])));
    if (determinant(r) < 0.0)
        throw Error(
            fmt::format("{} must be a rotation and translation only, but its linear part is a mirror "
                        "(determinant -1)",
                        what));
}

}  // namespace

Camera::Camera(const Mat4& worldFromCamera, double verticalFovDegrees, int width, int height, ThinLens lens,
               double orthographicHeight)
    : m_worldFromCamera(worldFromCamera), m_rotation(worldFromCamera.linear()),
      m_verticalFovDegrees(verticalFovDegrees), m_width(width), m_height(height), m_lens(lens),
      m_orthographicHeight(orthographicHeight) {
    if (!(std::isfinite(orthographicHeight) && orthographicHeight >= 0.0))
        throw Error(fmt::format("camera: orthographic height must be finite and >= 0, found {}", orthographicHeight));
    if (orthographicHeight > 0.0 && lens.apertureRadius > 0.0)
        throw Error("camera: an orthographic camera has no lens; its aperture must be 0");
    checkRigid(worldFromCamera, "camera: worldFromCamera");
    if (!(verticalFovDegrees > 0.0 && verticalFovDegrees < 180.0))
        throw Error(
            fmt::format("camera: vertical field of view must be in (0, 180) degrees, found {}", verticalFovDegrees));
    if (width < 1 || height < 1)
        throw Error(fmt::format("camera: image size must be at least 1 x 1 pixels, found {} x {}", width, height));
    if (!(std::isfinite(lens.apertureRadius) && lens.apertureRadius >= 0.0))
        throw Error(fmt::format("camera: aperture radius must be finite and >= 0, found {}", lens.apertureRadius));
    if (lens.apertureRadius > 0.0 && !(std::isfinite(lens.focusDistance) && lens.focusDistance > 0.0))
        throw Error(fmt::format("camera: focus distance must be finite and > 0 with a thin lens, found {}",
                                lens.focusDistance));
    m_halfHeight =
        isOrthographic() ? 0.5 * orthographicHeight : std::tan(verticalFovDegrees * (std::numbers::pi / 360.0));
    m_halfWidth = m_halfHeight * double(width) / double(height);
}

void Camera::setMotion(std::span<const TrsTransform> steps) {
    if (steps.size() < 2 || steps.size() > std::size_t(kMaxMotionSteps))
        throw Error(fmt::format("camera: motion needs 2 to {} time steps, found {}", kMaxMotionSteps, steps.size()));
    std::vector<TrsTransform> checked(steps.begin(), steps.end());
    for (std::size_t k = 0; k < checked.size(); ++k) {
        const std::string what = fmt::format("camera: motion step {} of {}", k, checked.size());
        TrsTransform& step = checked[k];
        if (!isFinite(step.rotation) || lengthSquared(step.rotation) == 0.0)
            throw Error(fmt::format("{}: rotation is {}; expected a finite, non-zero quaternion", what,
                                    toString(step.rotation)));
        step.rotation = normalize(step.rotation, what);
        checkRigid(toMatrix(step), what);
        // On the hemisphere of the step before: the same rotation, and slerp's shorter arc is
        // then the one between the stored keys.
        if (k > 0 && dot(checked[k - 1].rotation, step.rotation) < 0.0) step.rotation = -step.rotation;
    }
    m_motion = std::move(checked);
    const Pose centre = poseAt(0.5f);
    m_rotation = centre.rotation;
    m_worldFromCamera = Mat4::affine(centre.rotation, centre.position);
}

Camera::Pose Camera::poseAt(float time) const {
    const double clamped = time > 0.0f ? std::min(double(time), 1.0) : 0.0;
    // Embree's time segments: step k at k / (n - 1); time 1 is the end of the last segment.
    const double segments = double(m_motion.size() - 1);
    const double scaled = clamped * segments;
    const double segment = std::min(std::floor(scaled), segments - 1.0);
    const double f = scaled - segment;
    const TrsTransform& a = m_motion[std::size_t(segment)];
    const TrsTransform& b = m_motion[std::size_t(segment) + 1];
    return {toMat3(slerp(a.rotation, b.rotation, f)), (1.0 - f) * a.translation + f * b.translation};
}

Mat4 Camera::worldFromCameraAt(float time) const {
    if (m_motion.empty()) return m_worldFromCamera;
    const Pose pose = poseAt(time);
    return Mat4::affine(pose.rotation, pose.position);
}

CameraRay Camera::generateRay(const Vec2& raster, const Vec2f& lensSample, float time) const {
    if (m_motion.empty()) return rayFrom(m_rotation, m_worldFromCamera.translation(), raster, lensSample);
    const Pose pose = poseAt(time);
    return rayFrom(pose.rotation, pose.position, raster, lensSample);
}

CameraRay Camera::rayFrom(const Mat3& rotation, const Vec3& position, const Vec2& raster,
                          const Vec2f& lensSample) const {
    // The orthographic camera is tested first and kept out of line: tested after the plane
    // point, its branch cost every perspective ray 32 instructions (benchmarks/README.md).
    if (isOrthographic()) [[unlikely]]
        return orthographicRayFrom(rotation, position, raster);
    const Vec3 onPlane = planePoint(raster);
    Vec3 direction = onPlane;
    CameraRay ray;
    if (m_lens.apertureRadius > 0.0) {
        // Every ray through the lens from this raster position meets the pinhole ray's point on
        // the focus plane z = -focusDistance.
        const Vec2f disk = sampleUniformDiskConcentric(lensSample);
        const Vec3 origin{m_lens.apertureRadius * disk.x, m_lens.apertureRadius * disk.y, 0.0};
        direction = onPlane * m_lens.focusDistance - origin;
        ray.origin = Vec3f(rotation * origin + position);
    } else {
        // A pinhole's rays start at the camera's position itself.
        ray.origin = Vec3f(position);
    }
    // The direction is rotated before it is normalized, so its two lengths (camera and world
    // space; equal for an exact rotation) are independent: neither square root and division
    // waits for the other.
    const Vec3 world = rotation * direction;
    ray.direction = Vec3f(world * (1.0 / length(world)));
    ray.depthPerUnitDistance = float(-direction.z / length(direction));
    return ray;
}

CameraRay Camera::orthographicRayFrom(const Mat3& rotation, const Vec3& position, const Vec2& raster) const {
    // From the raster position's point of the z = 0 plane (half-extents in scene units),
    // straight down -z.
    const Vec3 onPlane = planePoint(raster);
    CameraRay ray;
    ray.origin = Vec3f(rotation * Vec3{onPlane.x, onPlane.y, 0.0} + position);
    const Vec3 world = rotation * Vec3{0.0, 0.0, -1.0};
    ray.direction = Vec3f(world * (1.0 / length(world)));
    ray.depthPerUnitDistance = 1.0f;
    return ray;
}

double Camera::pixelSpreadAngle() const {
    return isOrthographic() ? 0.0 : std::atan(2.0 * m_halfHeight / double(m_height));
}

double Camera::pixelWidthAtCamera() const { return isOrthographic() ? m_orthographicHeight / double(m_height) : 0.0; }

double Camera::depth(const Vec3& worldPoint) const { return dot(worldPoint - position(), forward()); }

std::optional<Vec2> Camera::rasterPosition(const Vec3& worldPoint) const {
    const Vec3 local = transpose(m_rotation) * (worldPoint - position());
    if (isOrthographic() ? local.z > 0.0 : local.z >= 0.0) return std::nullopt;
    // The point of the z = -1 plane (perspective) or z = 0 plane (orthographic) rayFrom starts
    // from, and the raster position it came from.
    const double scale = isOrthographic() ? 1.0 : -1.0 / local.z;
    const double x = local.x * scale / m_halfWidth, y = local.y * scale / m_halfHeight;
    return Vec2{(x + 1.0) * 0.5 * m_width, (1.0 - y) * 0.5 * m_height};
}

Vec3 Camera::forward() const { return -normalize(m_rotation.column(2)); }

Mat4 Camera::lookAt(const Vec3& position, const Vec3& target, const Vec3& up) {
    if (!isFinite(position) || !isFinite(target) || !isFinite(up))
        throw Error(fmt::format("lookAt: inputs must be finite, found position {}, target {}, up {}",
                                formatVec(position), formatVec(target), formatVec(up)));
    const Vec3 view = target - position;
    if (lengthSquared(view) == 0.0)
        throw Error(fmt::format("lookAt: position and target are the same point {}; the view direction is undefined",
                                formatVec(position)));
    if (lengthSquared(up) == 0.0) throw Error("lookAt: up is the zero vector; expected a direction such as (0, 1, 0)");
    const Vec3 forward = normalize(view);
    const Vec3 side = cross(forward, normalize(up));
    if (length(side) < kParallelSine)
        throw Error(fmt::format("lookAt: up {} is parallel to the view direction {}; choose an up vector that is not",
                                formatVec(up), formatVec(forward)));
    const Vec3 right = normalize(side);
    const Vec3 trueUp = cross(right, forward);
    // Camera axes in world space: +x = right, +y = up, +z = backwards (the camera looks down -z).
    return Mat4::affine(Mat3::fromColumns(right, trueUp, -forward), position);
}

}  // namespace versor
