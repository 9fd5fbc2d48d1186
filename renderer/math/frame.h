// An orthonormal shading frame around a unit normal, for moving directions between world space
// and the local space where BSDFs are written (normal = +z). Written once over the float lane
// type (renderer/math/lanes.h): Frame for one path, BasicFrame<Float8> for eight.
#pragma once

#include "renderer/math/lanes.h"
#include "renderer/math/vec3.h"

namespace versor {

template <typename F>
struct BasicFrame {
    Vector3<F> tangent, bitangent, normal;

    /// A right-handed frame (tangent x bitangent = normal) around unit n, continuous except at
    /// n.z = -1; branchless construction of Duff et al., "Building an Orthonormal Basis,
    /// Revisited" (JCGT 2017).
    static BasicFrame fromNormal(const Vector3<F>& n) {
        const F sign = copySign(1.0f, n.z);
        const F a = -1.0f / (sign + n.z);
        const F b = n.x * n.y * a;
        return {{1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
    }

    Vector3<F> toLocal(const Vector3<F>& v) const { return {dot(v, tangent), dot(v, bitangent), dot(v, normal)}; }
    Vector3<F> toWorld(const Vector3<F>& v) const { return tangent * v.x + bitangent * v.y + normal * v.z; }
};

using Frame = BasicFrame<float>;

}  // namespace versor
