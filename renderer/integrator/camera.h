// The perspective camera: turns a raster position and a lens sample into a world-space primary
// ray, with an optional thin lens for depth of field. Ray generation runs in double precision
// (the camera transform is double) and rounds to float once at the end.
#pragma once

#include "renderer/math/mat3.h"
#include "renderer/math/mat4.h"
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

/// A perspective camera.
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
class Camera {
public:
    /// worldFromCamera must be a rotation and a translation (no scale, shear or mirror, bottom
    /// row 0 0 0 1; checked to 1e-6); verticalFovDegrees in (0, 180); width and height >= 1.
    /// Throws versor::Error naming the bad parameter and its value.
    Camera(const Mat4& worldFromCamera, double verticalFovDegrees, int width, int height, ThinLens lens = {});

    /// The world-space ray through raster position `raster`; lensSample in [0, 1)^2 picks the
    /// point on the lens (concentric disk map) and is ignored by a pinhole camera. With a thin
    /// lens, every ray for one raster position passes through the same point of the focus plane.
    CameraRay generateRay(const Vec2& raster, const Vec2f& lensSample) const;

    /// Camera-space depth (see the class comment) of a world-space point.
    double depth(const Vec3& worldPoint) const;

    /// The worldFromCamera transform of a camera at `position` looking at `target`, with `up`
    /// (any vector not parallel to the view direction) giving the image's up direction. Throws
    /// versor::Error when position == target, up is zero, up is parallel to the view direction
    /// (angle below ~0.001 degrees), or an input is not finite.
    static Mat4 lookAt(const Vec3& position, const Vec3& target, const Vec3& up);

    /// The camera-to-world transform it was made with.
    const Mat4& worldFromCamera() const { return m_worldFromCamera; }
    /// Image width in pixels.
    int width() const { return m_width; }
    /// Image height in pixels.
    int height() const { return m_height; }
    /// Full vertical field of view in degrees.
    double verticalFovDegrees() const { return m_verticalFovDegrees; }
    /// The thin-lens parameters (aperture 0: pinhole).
    const ThinLens& lens() const { return m_lens; }
    /// The camera's position in world space.
    Vec3 position() const { return m_worldFromCamera.translation(); }
    /// The unit viewing direction in world space (the image of camera -z).
    Vec3 forward() const;

private:
    Mat4 m_worldFromCamera;
    Mat3 m_rotation;
    double m_verticalFovDegrees;
    int m_width, m_height;
    ThinLens m_lens;
    // Half-extents of the image on the camera-space plane z = -1.
    double m_halfWidth, m_halfHeight;
};

}  // namespace versor
