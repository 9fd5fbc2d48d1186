#include "renderer/integrator/camera.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"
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

void checkRigid(const Mat4& m) {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(m(i, j)))
                throw Error(fmt::format("camera: worldFromCamera has a non-finite entry at row {}, column {}: {}", i,
                                        j, m(i, j)));
    if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0)
        throw Error(fmt::format("camera: worldFromCamera must be affine with bottom row (0, 0, 0, 1), found ({}, {}, "
                                "{}, {})",
                                m(3, 0), m(3, 1), m(3, 2), m(3, 3)));
    const Mat3 r = m.linear();
    const Vec3 c[3] = {r.column(0), r.column(1), r.column(2)};
    for (int i = 0; i < 3; ++i)
        if (std::abs(length(c[i]) - 1.0) > kRigidTolerance)
            throw Error(fmt::format("camera: worldFromCamera must be a rotation and translation only, but column {} "
                                    "of its linear part has length {} (a scale); expected 1",
                                    i, length(c[i])));
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (std::abs(dot(c[i], c[j])) > kRigidTolerance)
                throw Error(fmt::format("camera: worldFromCamera must be a rotation and translation only, but columns "
                                        "{} and {} of its linear part have dot product {} (a shear); expected 0",
                                        i, j, dot(c[i], c[j])));
    if (determinant(r) < 0.0)
        throw Error("camera: worldFromCamera must be a rotation and translation only, but its linear part is a "
                    "mirror (determinant -1)");
}

}  // namespace

Camera::Camera(const Mat4& worldFromCamera, double verticalFovDegrees, int width, int height, ThinLens lens)
    : m_worldFromCamera(worldFromCamera), m_rotation(worldFromCamera.linear()),
      m_verticalFovDegrees(verticalFovDegrees), m_width(width), m_height(height), m_lens(lens) {
    checkRigid(worldFromCamera);
    if (!(verticalFovDegrees > 0.0 && verticalFovDegrees < 180.0))
        throw Error(fmt::format("camera: vertical field of view must be in (0, 180) degrees, found {}",
                                verticalFovDegrees));
    if (width < 1 || height < 1)
        throw Error(fmt::format("camera: image size must be at least 1 x 1 pixels, found {} x {}", width, height));
    if (!(std::isfinite(lens.apertureRadius) && lens.apertureRadius >= 0.0))
        throw Error(fmt::format("camera: aperture radius must be finite and >= 0, found {}", lens.apertureRadius));
    if (lens.apertureRadius > 0.0 && !(std::isfinite(lens.focusDistance) && lens.focusDistance > 0.0))
        throw Error(fmt::format("camera: focus distance must be finite and > 0 with a thin lens, found {}",
                                lens.focusDistance));
    m_halfHeight = std::tan(verticalFovDegrees * (std::numbers::pi / 360.0));
    m_halfWidth = m_halfHeight * double(width) / double(height);
}

CameraRay Camera::generateRay(const Vec2& raster, const Vec2f& lensSample) const {
    // The point of the z = -1 plane this raster position sees; raster y runs down, camera y up.
    const Vec3 onPlane{(2.0 * raster.x / m_width - 1.0) * m_halfWidth, (1.0 - 2.0 * raster.y / m_height) * m_halfHeight,
                       -1.0};
    Vec3 origin{0.0, 0.0, 0.0};
    Vec3 direction = onPlane;
    if (m_lens.apertureRadius > 0.0) {
        // Every ray through the lens from this raster position meets the pinhole ray's point on
        // the focus plane z = -focusDistance.
        const Vec2f disk = sampleUniformDiskConcentric(lensSample);
        origin = {m_lens.apertureRadius * disk.x, m_lens.apertureRadius * disk.y, 0.0};
        direction = onPlane * m_lens.focusDistance - origin;
    }
    direction = normalize(direction);
    CameraRay ray;
    ray.origin = Vec3f(transformPoint(m_worldFromCamera, origin));
    ray.direction = Vec3f(normalize(m_rotation * direction));
    ray.depthPerUnitDistance = float(-direction.z);
    return ray;
}

double Camera::depth(const Vec3& worldPoint) const {
    return dot(worldPoint - position(), forward());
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
