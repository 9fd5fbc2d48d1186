// The framing through the real loader: the scene the turntable writes is loaded like any scene
// file, and the model's box corners are projected through its camera over the turn.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "renderer/geometry/obj_loader.h"
#include "renderer/scene/scene_loader.h"
#include "renderer/turntable/scene_json_format.h"
#include "renderer/turntable/turntable_framing.h"
#include "renderer/turntable/turntable_scene.h"
#include "tests/unit/turntable/turntable_test_support.h"

namespace versor {
namespace {

using test::project;
using test::Projected;

struct Case {
    double size;
    Vec3 centre;
    Vec3 axis;
    int width, height;
    double elevation;
};

// Loads the turntable of a box of `c.size` (2 x 1 x 0.5 times it) centred at `c.centre`.
Scene loadTurntable(const test::TempDir& dir, const Case& c, TurntableScene& built) {
    const Vec3 half = 0.5 * c.size * Vec3{2, 1, 0.5};
    test::writeText(dir.file("box.obj"), test::boxObj(c.centre - half, c.centre + half));
    TurntableSpec spec;
    spec.modelPath = "box.obj";
    spec.outputPattern = "box.####.exr";
    spec.frames = 24;
    spec.axis = c.axis;
    spec.width = c.width;
    spec.height = c.height;
    spec.elevationDegrees = c.elevation;
    built = buildTurntableScene(spec, loadObj(dir.file("box.obj")), "box.obj");
    return loadSceneFromString(formatSceneJson(built.document), "box.json", dir.path().string());
}

void expectFramed(const Case& c) {
    SCOPED_TRACE(fmt::format("size {}, centre ({}, {}, {}), axis ({}, {}, {}), {}x{}, elevation {}", c.size, c.centre.x,
                             c.centre.y, c.centre.z, c.axis.x, c.axis.y, c.axis.z, c.width, c.height, c.elevation));
    test::TempDir dir;
    TurntableScene built;
    const Scene scene = loadTurntable(dir, c, built);
    ASSERT_EQ(scene.objects.size(), 5u);
    const SceneObject& model = scene.objects[1];
    // At every frame the corners stay within the frame less the margin, and the farthest reaches
    // exactly that far on its side: the framing is tight, not a bounding sphere's.
    const double fill = 1.0 - TurntableSpec{}.margin;
    for (int frame = 1; frame <= 24; ++frame) {
        const Mat4 worldFromObject = toMatrix(model.worldFromObject.at(frame));
        double widest = 0;
        for (int i = 0; i < 8; ++i) {
            const Projected p = project(scene, frame, transformPoint(worldFromObject, built.bounds.corner(i)));
            ASSERT_TRUE(p.inFront);
            widest = std::max({widest, std::abs(p.x), std::abs(p.y)});
        }
        EXPECT_LE(widest, fill + 1e-9) << "frame " << frame;
        if (frame == 1) {
            EXPECT_GE(widest, 0.5 * fill) << "a speck in the middle of the frame";
        }
    }
    // Between frames a corner may cross into the margin, never out of the frame.
    for (double frame = 1; frame <= 24.75; frame += 0.25) {
        const Mat4 worldFromObject = toMatrix(model.worldFromObject.at(frame));
        for (int i = 0; i < 8; ++i) {
            const Projected p = project(scene, frame, transformPoint(worldFromObject, built.bounds.corner(i)));
            ASSERT_TRUE(p.inside()) << "corner " << i << " at frame " << frame << " lands at (" << p.x << ", " << p.y
                                    << ")";
        }
    }
    // The tightest frame of the turn touches the margin.
    double tightest = 0;
    for (int frame = 1; frame <= 24; ++frame) {
        const Mat4 worldFromObject = toMatrix(model.worldFromObject.at(frame));
        for (int i = 0; i < 8; ++i) {
            const Projected p = project(scene, frame, transformPoint(worldFromObject, built.bounds.corner(i)));
            tightest = std::max({tightest, std::abs(p.x), std::abs(p.y)});
        }
    }
    EXPECT_NEAR(tightest, fill, 1e-9);
}

TEST(TurntableFraming, BoxCornersStayInFrameAtEveryTurnAngleAndSize) {
    for (double size : {1e-3, 1.0, 1e3})
        for (const auto& [w, h] : {std::pair{320, 240}, {120, 400}, {800, 200}})
            expectFramed({size, size * Vec3{0, 5, 0}, {0, 1, 0}, w, h, 20});
}

TEST(TurntableFraming, BoxCornersStayInFrameForEveryAxisAndElevation) {
    for (const Vec3& axis : {Vec3{0, 1, 0}, Vec3{1, 0, 0}, Vec3{0, 0, 1}, Vec3{1, 1, 0}})
        for (double elevation : {0.0, 35.0, 80.0}) expectFramed({1.0, {0, 0, 0}, axis, 320, 240, elevation});
}

TEST(TurntableFraming, ModelFarFromItsOriginTurnsInPlaceAboutItsCentre) {
    const Case offset{1.0, {30, 5, -20}, {0, 1, 0}, 320, 240, 20};
    expectFramed(offset);  // corners in frame at every angle, and the frame filled
    test::TempDir dir;
    TurntableScene built;
    const Scene scene = loadTurntable(dir, offset, built);
    EXPECT_EQ(built.framing.modelPivot, offset.centre);
    // The loaded object keeps its box centre at the world origin through the whole turn.
    const AnimatedTransform& model = scene.objects[1].worldFromObject;
    for (int frame = 1; frame <= 24; ++frame) {
        const Vec3 centre = transformPoint(toMatrix(model.at(frame)), offset.centre);
        EXPECT_NEAR(length(centre), 0.0, 1e-12) << "frame " << frame;
    }
}

TEST(TurntableFraming, AnyModelGetsItsOwnBoundingSphere) {
    for (const Vec3& lower : {Vec3{-1, -0.5, -0.25}, Vec3{4, -7, 2}}) {
        const ModelBounds box{lower, lower + Vec3{2, 1, 0.5}};
        const TurntableFraming framing = frameTurntable(test::boxRequest(box, {0, 1, 0}, 20));
        EXPECT_DOUBLE_EQ(framing.radius, std::sqrt(1 + 0.25 + 0.0625));
        EXPECT_EQ(framing.lookAt, (Vec3{0, 0, 0}));
        EXPECT_NEAR(std::atan2(framing.cameraPosition.y, framing.cameraPosition.z) * 180 / std::numbers::pi, 20.0,
                    1e-12);
    }
}

TEST(TurntableFraming, GroundTouchesTheBoxBottomForAVerticalAxis) {
    const ModelBounds box{{2, 4.5, -2.25}, {4, 5.5, -1.75}};
    const TurntableFraming framing = frameTurntable(test::boxRequest(box, {0, 2, 0}, 20));
    EXPECT_EQ(framing.groundHeight, -0.5);
    EXPECT_EQ(box.lower.y - framing.modelPivot.y, framing.groundHeight);
}

TEST(TurntableFraming, GroundStaysUnderATumblingModelAndTouchesIt) {
    const ModelBounds box{{-1, -0.5, -0.25}, {1, 0.5, 0.25}};
    const Vec3 axis = normalize(Vec3{1, 0, 1});
    const TurntableFraming framing = frameTurntable(test::boxRequest(box, axis, 20));
    double lowest = 1e30;
    for (int step = 0; step < 3600; ++step) {
        const Quaternion q = quaternionFromAxisAngleDegrees(axis, step * 0.1);
        for (int i = 0; i < 8; ++i) lowest = std::min(lowest, rotate(q, box.corner(i) - framing.modelPivot).y);
    }
    EXPECT_GE(lowest, framing.groundHeight - 1e-12);
    EXPECT_NEAR(lowest, framing.groundHeight, 1e-5);
    EXPECT_LT(framing.groundHeight, -0.5);  // lower than the box's bottom at rest
}

TEST(TurntableFraming, RestRotationStandsAZUpModelOnTheGroundAndTurnsAboutItsCentre) {
    // 0.4 x 0.2 x 1.5, z up, its base at z = 2: standing, 1.5 tall about its centre.
    const ModelBounds box{{-0.2, -0.1, 2}, {0.2, 0.1, 3.5}};
    FramingRequest request = test::boxRequest(box, {0, 1, 0}, 20);
    request.rest = quaternionFromAxisAngleDegrees({1, 0, 0}, -90);
    const TurntableFraming framing = frameTurntable(request);
    EXPECT_NEAR(framing.groundHeight, -0.75, 1e-12);
    EXPECT_EQ(framing.modelPivot, box.centre()) << "a quarter turn maps the box onto a box: the same centre";
    // Taller than wide: the height limits, and the top and bottom reach the margin exactly.
    const double tanHalf = std::tan(15.0 * std::numbers::pi / 180.0);
    const double d = length(framing.cameraPosition);
    const Vec3 w = framing.cameraPosition / d;
    const Vec3 up = normalize(cross(w, cross(Vec3{0, 1, 0}, w)));
    double highest = 0;
    for (int i = 0; i < 8; ++i) {
        const Vec3 p = rotate(request.rest, box.corner(i) - framing.modelPivot);
        highest = std::max(highest, std::abs(dot(p, up)) / (d - dot(p, w)) / tanHalf);
    }
    EXPECT_NEAR(highest, 1.0 - request.margin, 1e-12);
}

TEST(TurntableFraming, FocalLengthSpansTheLongerSideOfA36mmFilm) {
    const double degrees = 180.0 / std::numbers::pi;
    EXPECT_NEAR(verticalFovOfFocalLength(50, 320, 240), 2 * std::atan(18.0 / 50 * 0.75) * degrees, 1e-12);
    EXPECT_NEAR(verticalFovOfFocalLength(50, 240, 320), 2 * std::atan(18.0 / 50) * degrees, 1e-12);
    EXPECT_NEAR(horizontalFovDegrees(verticalFovOfFocalLength(35, 1920, 1080), 1920, 1080),
                2 * std::atan(18.0 / 35) * degrees, 1e-9);
}

}  // namespace
}  // namespace versor
