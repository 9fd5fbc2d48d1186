// A ray in world space, single precision like everything Embree traces.
#pragma once

#include "renderer/math/vec3.h"

namespace versor {

/// The half-line origin + t * direction at an instant of the shutter. direction need not be unit
/// length; distances t are in units of |direction|.
struct Ray {
    Vec3f origin;
    Vec3f direction;
    /// When the ray is traced, in [0, 1]: Embree's ray time, 0 at shutter open and 1 at shutter
    /// close. Moving instances are hit where they are at this time; static ones ignore it, so
    /// without motion blur it stays 0 and nothing changes.
    float time = 0.0f;
};

}  // namespace versor
