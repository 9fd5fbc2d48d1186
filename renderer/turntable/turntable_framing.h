// Framing a model on a turntable: where the model goes, where the camera stands and where the
// ground is, all from the model's bounding box, so that the model fills the frame at every turn
// angle whatever its size and the image's aspect ratio.
//
// The model turns about its bounding box's centre: the scene gives the object that centre as its
// pivot and the centre's negative as its translation (scenes/README.md, "objects"), so the centre
// sits at the world origin, on the spin axis, whatever the OBJ's own origin. The model is never
// rotated or scaled at rest. What turns is then bounded by the box's own bounding sphere.
#pragma once

#include "renderer/math/vec3.h"
#include "renderer/turntable/model_bounds.h"

namespace versor {

/// What the framing depends on.
struct FramingRequest {
    ModelBounds bounds;
    /// The spin axis (any non-zero length), world space; it passes through the box centre.
    Vec3 axis{0, 1, 0};
    /// The camera's height above the horizontal plane through the pivot, as an angle seen from the
    /// pivot, in degrees, in (-90, 90).
    double elevationDegrees = 20;
    /// The camera's vertical field of view in degrees, in (0, 179].
    double verticalFovDegrees = 30;
    /// Image size, for the aspect ratio.
    int width = 320;
    int height = 240;
    /// How much larger than the turning sphere the frame is on its limiting side: the sphere's
    /// angular radius is asin(sin(half field of view) / (1 + margin)).
    double margin = 0.05;
};

/// Where everything goes, in world space (y up). The pivot, the box centre, is the world origin.
struct TurntableFraming {
    /// The model object's pivot, in model coordinates: its box centre. The model's translation
    /// is its negative (rotation identity, scale 1), which puts the pivot at the world origin.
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
    /// The lowest height any point of the box reaches over a whole turn: where the ground goes.
    double groundHeight = 0;
};

/// Frames the model (see the file comment). The camera is at the elevation above the +z side of
/// the pivot, looking at it, at the distance where the turning sphere fills the vertical or the
/// horizontal field of view, whichever is narrower, but for the margin. The caller guarantees the
/// request's ranges (the command line checks them); the box must not be a single point.
TurntableFraming frameTurntable(const FramingRequest& request);

/// The horizontal field of view, in degrees, of an image of aspect width / height whose vertical
/// one is `verticalFovDegrees`.
double horizontalFovDegrees(double verticalFovDegrees, int width, int height);

}  // namespace versor
