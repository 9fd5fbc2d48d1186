// An orthonormal shading frame around a unit normal, for moving directions between world space
// and the local space where BSDFs are written (normal = +z).
#pragma once

#include <cmath>

#include "renderer/math/vec3.h"

namespace versor {

struct Frame {
    Vec3f tangent, bitangent, normal;

    /// A right-handed frame (tangent x bitangent = normal) around unit n, continuous except at
    /// n.z = -1; branchless construction of Duff et al., "Building an Orthonormal Basis,
    /// Revisited" (JCGT 2017).
    static Frame fromNormal(const Vec3f& n) {
        const float sign = std::copysign(1.0f, n.z);
        const float a = -1.0f / (sign + n.z);
        const float b = n.x * n.y * a;
        return {{1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
    }

    Vec3f toLocal(const Vec3f& v) const { return {dot(v, tangent), dot(v, bitangent), dot(v, normal)}; }
    Vec3f toWorld(const Vec3f& v) const { return tangent * v.x + bitangent * v.y + normal * v.z; }
};

}  // namespace versor
