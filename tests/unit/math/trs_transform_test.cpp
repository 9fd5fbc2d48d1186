// TrsTransform's matrix: T * P * R * S * P^-1, checked against the product of its factors, and
// the pivot's defining properties (it stays put; without rotation and scale it changes nothing).
#include "renderer/math/trs_transform.h"

#include <gtest/gtest.h>

#include "renderer/math/quaternion.h"

namespace versor {
namespace {

Mat4 translationMatrix(const Vec3& t) { return Mat4::affine(Mat3::identity(), t); }

Mat4 scaleMatrix(const Vec3& s) {
    Mat3 m = Mat3::identity();
    m.m[0][0] = s.x;
    m.m[1][1] = s.y;
    m.m[2][2] = s.z;
    return Mat4::affine(m, {0, 0, 0});
}

TrsTransform tilted(const Vec3& pivot) {
    return {{1.5, -2, 0.25}, quaternionFromAxisAngleDegrees({1, 2, -0.5}, 37), {2, 0.5, -1.25}, pivot};
}

TEST(TrsTransform, MatrixIsTranslateThenPivotedRotateAndScale) {
    const TrsTransform t = tilted({3, -1, 7});
    const Mat4 expected = translationMatrix(t.translation) * translationMatrix(t.pivot) *
                          Mat4::affine(toMat3(t.rotation), {0, 0, 0}) * scaleMatrix(t.scale) *
                          translationMatrix(-t.pivot);
    const Mat4 m = toMatrix(t);
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) EXPECT_NEAR(m.m[row][col], expected.m[row][col], 1e-14) << row << ", " << col;
}

TEST(TrsTransform, ThePivotLandsOnTranslationPlusPivot) {
    const TrsTransform t = tilted({3, -1, 7});
    const Vec3 moved = transformPoint(toMatrix(t), t.pivot);
    EXPECT_NEAR(length(moved - (t.translation + t.pivot)), 0.0, 1e-14);
}

TEST(TrsTransform, ZeroPivotIsTheClassicTrs) {
    TrsTransform t = tilted({0, 0, 0});
    const Mat4 m = toMatrix(t);
    EXPECT_EQ(m.translation(), t.translation);
    // And with no rotation or scale any pivot leaves just the translation.
    t.rotation = Quaternion::identity();
    t.scale = {1, 1, 1};
    t.pivot = {1e3, -7, 0.1};
    EXPECT_EQ(toMatrix(t), translationMatrix(t.translation));
}

}  // namespace
}  // namespace versor
