// The photo studio around a turntable: a ground disk under the model and three area lights
// (key, fill, rim) placed relative to the camera and sized by the model's turning sphere, so a
// 1 mm model and a 1 km one are lit alike. Nothing in the studio moves; only the model turns.
#pragma once

#include <string>
#include <vector>

#include "renderer/math/quaternion.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec3.h"
#include "renderer/turntable/turntable_framing.h"

namespace versor {

/// A one-sided emissive rectangle (the built-in "rectangle" shape: side 1 in its xz plane,
/// emitting towards its +y) aimed at the pivot.
struct StudioLight {
    std::string name;
    Vec3 position;
    /// Turns the rectangle's +y onto the direction from `position` to the pivot, with its x axis
    /// horizontal.
    Quaternion rotation = Quaternion::identity();
    /// The rectangle's sides (its scale along x and z).
    double width = 1;
    double depth = 1;
    /// Emitted radiance, chosen for the irradiance the light gives the pivot (see studioSetup).
    Rgb radiance;
};

/// The ground and the lights.
struct StudioSetup {
    /// The ground disk's centre (under the pivot, at the framing's ground height) and radius.
    Vec3 groundCentre;
    double groundRadius = 1;
    /// Key (front left, high), fill (front right, low, weak) and rim (behind, high).
    std::vector<StudioLight> lights;
};

/// The studio for `framing`. A light at distance D from the pivot with area A facing it gives
/// the pivot an irradiance of about L A / D^2; radiances are chosen for fixed irradiances (key
/// 3, fill 0.9, rim 2.5 W/m^2) and D and the sides scale with the turning sphere's radius, so the
/// exposure does not depend on the model's size. Every light is outside the camera's field of
/// view.
StudioSetup studioSetup(const TurntableFraming& framing);

/// The rotation taking +y to the unit vector `direction` and +x to a horizontal vector (+x
/// itself when `direction` is vertical).
Quaternion aimRectangle(const Vec3& direction);

}  // namespace versor
