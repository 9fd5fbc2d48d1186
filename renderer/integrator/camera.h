// The perspective camera: turns a raster position, a lens sample and a shutter time into a
// world-space primary ray, with an optional thin lens for depth of field and optional motion
// over the shutter. Ray generation runs in double precision (the camera transform is double)
// and rounds to float once at the end.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "renderer/math/mat3.h"
#include "renderer/math/mat4.h"
#include "renderer/math/trs_transform.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

/// A primary ray in world space. The direction is unit length. A point at distance t along the
/// ray has camera-space depth t * depthPerUnitDistance (see Camera::depth).
struct CameraRay {
    /// Where the ray starts: the camera position, or a point on the lens.
    Vec3f origin;
    /// Unit direction in world space.
    Vec3f direction;
    /// Cosine between the direction and the camera's viewing axis: depth gained per unit of t.
    float depthPerUnitDistance = 1.0f;
};

/// Thin-lens parameters, in scene units. An aperture radius of 0 is a pinhole camera (everything
/// in focus, focusDistance unused). The aperture is a radius rather than an f-number because the
/// camera has no sensor size, so a focal length (needed to turn an f-number into a radius) would
/// be a made-up number; radius = focalLength / (2 * fNumber) converts if a scene wants one.
struct ThinLens {
    double apertureRadius = 0.0;
    /// Distance from the lens to the plane in perfect focus, along the viewing axis.
    double focusDistance = 1.0;
};

/// A perspective camera, or an orthographic one (parallel rays along the view axis from an
/// image `orthographicHeight` tall in scene units: product and CAD views).
///
/// Camera space follows glTF/OpenGL: the camera sits at its origin looking down -z, with +x to
/// the right of the image and +y up. Raster space has (0, 0) at the TOP-LEFT corner of the image,
/// x to the right and y DOWN, in pixels, so pixel (i, j) covers [i, i+1) x [j, j+1) and its
/// centre is (i + 0.5, j + 0.5). The vertical field of view spans the full image height.
///
/// Depth AOV convention: depth is camera-space planar depth, the distance of a point in front of
/// the camera's z = 0 plane along the viewing axis (-z), not the distance to the eye. It is
/// positive in front of the camera and the same for every lens position (all lens points lie in
/// the z = 0 plane).
///
/// Motion: a camera given shutter steps (setMotion) is at a different pose for each ray time,
/// interpolated like Embree interpolates moving instances, so the camera and the objects move
/// alike. Its worldFromCamera() (and position, forward, depth) is then the shutter centre's.
class Camera {
public:
    /// worldFromCamera must be a rotation and a translation (no scale, shear or mirror, bottom
    /// row 0 0 0 1; checked to 1e-6); verticalFovDegrees in (0, 180); width and height >= 1.
    /// Throws versor::Error naming the bad parameter and its value.
    /// An orthographicHeight above 0 makes it orthographic: verticalFovDegrees is then unused
    /// and the lens must be a pinhole; a negative or non-finite height is an error.
    Camera(const Mat4& worldFromCamera, double verticalFovDegrees, int width, int height, ThinLens lens = {},
           double orthographicHeight = 0.0);

    /// Makes the camera move over the shutter: steps[k] is worldFromCamera at ray time
    /// k / (steps.size() - 1), for 2 to 129 uniform steps (0 = shutter open, 1 = close), as
    /// motionSteps gives them. Each must be rigid like the constructor's transform (scale 1
    /// within 1e-6, a finite non-zero rotation, which is normalized here). Between steps k and
    /// k + 1, at f = time * (steps - 1) - k, the rotation is slerped on the shorter arc and the
    /// translation lerped: what Embree does for moving instances (InstancedScene::
    /// setInstanceMotion). worldFromCamera() becomes the pose at time 0.5, the shutter centre,
    /// which the EXR header then records. Throws versor::Error naming the bad step; the camera is
    /// then unchanged.
    void setMotion(std::span<const TrsTransform> steps);

    /// True once setMotion was given steps.
    bool isMoving() const { return !m_motion.empty(); }

    /// worldFromCamera at shutter time `time` (clamped to [0, 1]; NaN counts as 0): the
    /// interpolated pose of a moving camera, worldFromCamera() of a still one.
    Mat4 worldFromCameraAt(float time) const;

    /// The world-space ray through raster position `raster` at shutter time `time` (see
    /// worldFromCameraAt; a still camera ignores it); lensSample in [0, 1)^2 picks the point on
    /// the lens (concentric disk map) and is ignored by a pinhole camera. With a thin lens,
    /// every ray for one raster position passes through the same point of the focus plane.
    CameraRay generateRay(const Vec2& raster, const Vec2f& lensSample, float time = 0.0f) const;

    /// Camera-space depth (see the class comment) of a world-space point.
    double depth(const Vec3& worldPoint) const;

    /// The raster position (see the class comment) at which the camera at worldFromCamera()
    /// sees a world-space point through its centre of projection: the inverse of generateRay
    /// for a pinhole. nullopt for a point that is not in front of the camera (camera-space
    /// z >= 0 for a perspective camera, z > 0 for an orthographic one).
    std::optional<Vec2> rasterPosition(const Vec3& worldPoint) const;

    /// The worldFromCamera transform of a camera at `position` looking at `target`, with `up`
    /// (any vector not parallel to the view direction) giving the image's up direction. Throws
    /// versor::Error when position == target, up is zero, up is parallel to the view direction
    /// (angle below ~0.001 degrees), or an input is not finite.
    static Mat4 lookAt(const Vec3& position, const Vec3& target, const Vec3& up);

    /// The camera-to-world transform it was made with; for a moving camera, the pose at the
    /// shutter centre (time 0.5).
    const Mat4& worldFromCamera() const { return m_worldFromCamera; }
    /// Image width in pixels.
    int width() const { return m_width; }
    /// Image height in pixels.
    int height() const { return m_height; }
    /// Full vertical field of view in degrees.
    double verticalFovDegrees() const { return m_verticalFovDegrees; }
    /// The angle one pixel spans at the image centre, in radians: the spread of a ray cone
    /// through a pixel (Akenine-Moller et al. 2019, eq. 30: atan(2 tan(fov / 2) / height)).
    double pixelSpreadAngle() const;
    /// The width of one pixel where its rays start: 0 for a perspective camera, whose rays start
    /// at a point; an orthographic camera's pixel, in scene units (its ray cone's width, which
    /// does not spread).
    double pixelWidthAtCamera() const;
    /// True for an orthographic camera.
    bool isOrthographic() const { return m_orthographicHeight > 0.0; }
    /// The image's height in scene units (orthographic), 0 for a perspective camera.
    double orthographicHeight() const { return m_orthographicHeight; }
    /// The thin-lens parameters (aperture 0: pinhole).
    const ThinLens& lens() const { return m_lens; }
    /// The camera's position in world space.
    Vec3 position() const { return m_worldFromCamera.translation(); }
    /// The unit viewing direction in world space (the image of camera -z).
    Vec3 forward() const;

private:
    // The rotation and position of a moving camera at `time`.
    struct Pose {
        Mat3 rotation;
        Vec3 position;
    };
    Pose poseAt(float time) const;
    CameraRay rayFrom(const Mat3& rotation, const Vec3& position, const Vec2& raster, const Vec2f& lensSample) const;
    __attribute__((noinline, cold)) CameraRay orthographicRayFrom(const Mat3& rotation, const Vec3& position,
                                                                  const Vec2& raster) const;
    // The point of the camera-space plane z = -1 (perspective; z = 0 orthographic, which
    // ignores z) that raster position `raster` sees; raster y runs down, camera y up.
    Vec3 planePoint(const Vec2& raster) const {
        return {(2.0 * raster.x / m_width - 1.0) * m_halfWidth, (1.0 - 2.0 * raster.y / m_height) * m_halfHeight, -1.0};
    }

    Mat4 m_worldFromCamera;
    Mat3 m_rotation;
    // Shutter steps of a moving camera (unit, sign-chained rotations); empty for a still one.
    std::vector<TrsTransform> m_motion;
    double m_verticalFovDegrees;
    int m_width, m_height;
    ThinLens m_lens;
    // Orthographic: the image's height in scene units; 0 for a perspective camera.
    double m_orthographicHeight = 0.0;
    // Half-extents of the image on the camera-space plane z = -1 (perspective) or z = 0
    // (orthographic, in scene units).
    double m_halfWidth, m_halfHeight;
};

}  // namespace versor
