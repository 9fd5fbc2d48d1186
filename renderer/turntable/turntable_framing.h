// Framing a model on a turntable: where the model goes, where the camera stands and where the
// ground is, from the model's own vertices, so that the model fills the frame at every frame's
// turn angle whatever its shape, size and the image's aspect ratio.
//
// The model is first turned by its rest rotation (which model axis is up, and any rotation the
// user asks for), then spun about the studio's axis through its pivot: the centre of its box in
// the studio's orientation. The scene gives the object that pivot (in model coordinates), the
// pivot's negative as its translation and the rest rotation as its rotation (scenes/README.md,
// "objects"), so the pivot sits at the world origin, on the spin axis, whatever the OBJ's origin.
#pragma once

#include <vector>

#include "renderer/math/quaternion.h"
#include "renderer/math/vec3.h"

namespace versor {

/// What the framing depends on.
struct FramingRequest {
    /// The model's points (the vertices its faces use), in its own coordinates; not empty.
    std::vector<Vec3> points;
    /// Model coordinates to the studio's orientation (y up), before the spin.
    Quaternion rest = Quaternion::identity();
    /// The spin axis (any non-zero length), world space; it passes through the pivot.
    Vec3 axis{0, 1, 0};
    /// The spin angle of every frame, radians: the model must be in frame at each.
    std::vector<double> spinAngles{0.0};
    /// The camera's height above the horizontal plane through the pivot, as an angle seen from the
    /// pivot, in degrees, in (-90, 90).
    double elevationDegrees = 20;
    /// The camera's vertical field of view in degrees, in (0, 179].
    double verticalFovDegrees = 30;
    /// Image size, for the aspect ratio.
    int width = 320;
    int height = 240;
    /// The room left on the tightest side: the model reaches at most 1 - margin of the way from
    /// the image centre to the edge there (on the image plane), in [0, 0.9].
    double margin = 0.05;
};

/// Where everything goes, in world space (y up). The pivot is the world origin.
struct TurntableFraming {
    /// The model object's pivot, in model coordinates: the centre of its box in the studio's
    /// orientation, turned back. The model's translation is its negative and its rotation the
    /// request's rest rotation, which puts the pivot at the world origin.
    Vec3 modelPivot;
    /// The unit spin axis.
    Vec3 axis;
    /// Radius of the sphere about the origin that holds the model at every turn angle.
    double radius = 0;
    /// The camera: position, the point it looks at (the origin) and up.
    Vec3 cameraPosition;
    Vec3 lookAt;
    Vec3 up{0, 1, 0};
    double verticalFovDegrees = 30;
    /// The lowest height any point of the model reaches over a whole turn: where the ground goes.
    double groundHeight = 0;
};

/// Frames the model (see the file comment). The camera is at the elevation above the +z side of
/// the pivot, looking at it, at the least distance from which every point at every spin angle
/// projects within the frame less the margin: exact at those angles (between them, at most the
/// chord a point travels between two angles can cross the margin). The caller guarantees the
/// request's ranges (the command line checks them) and that the points are not all one point.
TurntableFraming frameTurntable(const FramingRequest& request);

/// The horizontal field of view, in degrees, of an image of aspect width / height whose vertical
/// one is `verticalFovDegrees`.
double horizontalFovDegrees(double verticalFovDegrees, int width, int height);

/// The vertical field of view, in degrees, of a lens of `focalLengthMm` on a 36 mm wide film,
/// the film's 36 mm spanning the image's longer side (Blender's "Auto" sensor fit).
double verticalFovOfFocalLength(double focalLengthMm, int width, int height);

}  // namespace versor
