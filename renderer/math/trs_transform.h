// A transform kept as its parts: translation, rotation (a unit quaternion) and per-axis scale,
// so that each part can be interpolated on its own (slerp the rotation, lerp the rest) before
// the parts are multiplied into the object-to-world matrix.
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

    friend constexpr bool operator==(const TrsTransform&, const TrsTransform&) = default;
};

/// The matrix T * R * S: scale first, then rotate, then translate (column vectors).
inline Mat4 toMatrix(const TrsTransform& t) {
    Mat3 rs = toMat3(t.rotation);
    for (int row = 0; row < 3; ++row) {
        rs.m[row][0] *= t.scale.x;
        rs.m[row][1] *= t.scale.y;
        rs.m[row][2] *= t.scale.z;
    }
    return Mat4::affine(rs, t.translation);
}

}  // namespace versor
