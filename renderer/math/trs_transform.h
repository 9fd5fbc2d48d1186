// A transform kept as its parts: translation, rotation (a unit quaternion), per-axis scale and
// the pivot they turn and scale about, so that each part can be interpolated on its own (slerp
// the rotation, lerp the rest) before the parts are multiplied into the object-to-world matrix.
#pragma once

#include "renderer/math/mat4.h"
#include "renderer/math/quaternion.h"
#include "renderer/math/rotation_matrix.h"
#include "renderer/math/vec3.h"

namespace versor {

struct TrsTransform {
    Vec3 translation{0, 0, 0};
    /// Unit length.
    Quaternion rotation = Quaternion::identity();
    Vec3 scale{1, 1, 1};
    /// The object-space point that rotation and scale keep in place (USD's and Maya's pivot):
    /// with the identity rotation and unit scale it changes nothing, whatever its value.
    Vec3 pivot{0, 0, 0};

    friend constexpr bool operator==(const TrsTransform&, const TrsTransform&) = default;
};

/// The matrix T * P * R * S * P^-1, P the translation by the pivot: move the pivot to the
/// origin, scale, rotate, move it back, then translate (column vectors). So x maps to
/// t + p + R S (x - p); with p = 0 this is T * R * S.
inline Mat4 toMatrix(const TrsTransform& t) {
    Mat3 rs = toMat3(t.rotation);
    for (int row = 0; row < 3; ++row) {
        rs.m[row][0] *= t.scale.x;
        rs.m[row][1] *= t.scale.y;
        rs.m[row][2] *= t.scale.z;
    }
    return Mat4::affine(rs, t.translation + (t.pivot - rs * t.pivot));
}

/// The parts of toMatrix(parent) * toMatrix(child), for a parent without a pivot (a glTF node):
/// rotation Rp Rc (normalized), scale Sp * Sc per axis, the child's pivot, and the translation
/// that puts it all in place. The product has such parts only when the parent's scale is
/// uniform or the child's rotation is the identity (a non-uniform scale above a rotation
/// shears, which no TrsTransform holds); the caller ensures one of them.
inline TrsTransform composeTrs(const TrsTransform& parent, const TrsTransform& child) {
    const Vec3 scaledChildOffset{parent.scale.x * (child.translation.x + child.pivot.x),
                                 parent.scale.y * (child.translation.y + child.pivot.y),
                                 parent.scale.z * (child.translation.z + child.pivot.z)};
    TrsTransform composed;
    composed.rotation = normalize(parent.rotation * child.rotation);
    composed.scale = {parent.scale.x * child.scale.x, parent.scale.y * child.scale.y, parent.scale.z * child.scale.z};
    composed.pivot = child.pivot;
    // x -> tp + Rp Sp (tc + p + Rc Sc (x - p)): the composed pivot form's translation t solves
    // t + p = tp + Rp Sp (tc + p).
    composed.translation = parent.translation + rotate(parent.rotation, scaledChildOffset) - child.pivot;
    return composed;
}

}  // namespace versor
