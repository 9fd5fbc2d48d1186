// A ray in world space, single precision like everything Embree traces.
#pragma once

#include "renderer/math/vec3.h"

namespace versor {

/// The half-line origin + t * direction. direction need not be unit length; distances t are in
/// units of |direction|. Motion blur will add a `float time` in [0, 1] here (Embree's ray time).
struct Ray {
    Vec3f origin;
    Vec3f direction;
};

}  // namespace versor
