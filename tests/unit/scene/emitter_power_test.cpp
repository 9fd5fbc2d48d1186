// Emissive materials given in watts: every object using one emits that power, pi A L (twice
// for two-sided) over its own world-space area A, whatever its size; a power and a radiance
// together are an error at the key.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "renderer/math/mat4.h"
#include "renderer/math/trs_transform.h"
#include "renderer/scene/scene_loader.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

Scene loadWith(const std::string& materials, const std::string& objects) {
    return loadSceneFromString(R"({"camera": {}, "materials": )" + materials + R"(, "objects": )" + objects + "}",
                               "t.json", ".");
}

// The world-space area of object i's triangles at the first frame, from the loaded mesh.
double objectArea(const Scene& scene, std::size_t i) {
    const SceneObject& object = scene.objects[i];
    const Mat4 m = toMatrix(object.worldFromObject.at(scene.animation.firstFrame));
    const TriangleMesh& mesh = scene.meshes[object.mesh].mesh;
    double area = 0.0;
    for (const Triangle& t : mesh.triangles) {
        const Vec3 p0 = transformPoint(m, Vec3(mesh.positions[t[0]])),
                   p1 = transformPoint(m, Vec3(mesh.positions[t[1]])),
                   p2 = transformPoint(m, Vec3(mesh.positions[t[2]]));
        area += 0.5 * length(cross(p1 - p0, p2 - p0));
    }
    return area;
}

const EmissiveMaterial& emitterOf(const Scene& scene, std::size_t i) {
    return std::get<EmissiveMaterial>(scene.materials[scene.objects[i].slotMaterials[0]].model);
}

TEST(EmitterPower, EveryObjectEmitsThePowerOverItsOwnArea) {
    const Scene scene = loadWith(
        R"({"lamp": {"type": "emissive", "power": 100},
            "strip": {"type": "emissive", "power": [10, 20, 30], "two_sided": true},
            "glow": {"type": "emissive", "radiance": [1, 2, 3]}})",
        R"([{"shape": "rectangle", "material": "lamp", "scale": 0.5},
            {"shape": "rectangle", "material": "lamp", "scale": [2, 1, 3], "translation": [4, 0, 0]},
            {"shape": "box", "material": "strip", "scale": 0.25},
            {"shape": "sphere", "material": "glow"}])");
    const double pi = std::numbers::pi;
    for (std::size_t i : {0, 1}) {
        const double area = objectArea(scene, i);
        EXPECT_NEAR(pi * area * emitterOf(scene, i).radiance.x, 100.0, 1e-4) << "object " << i;
    }
    EXPECT_NE(scene.objects[0].slotMaterials[0], scene.objects[1].slotMaterials[0]) << "a copy per object";
    EXPECT_NEAR(emitterOf(scene, 0).radiance.x / emitterOf(scene, 1).radiance.x, 6.0 / 0.25, 1e-4)
        << "radiance goes as 1 / area";
    const EmissiveMaterial& strip = emitterOf(scene, 2);
    EXPECT_TRUE(strip.twoSided);
    const double stripArea = objectArea(scene, 2);
    EXPECT_NEAR(2.0 * pi * stripArea * strip.radiance.x, 10.0, 1e-4) << "two-sided: half to each face";
    EXPECT_NEAR(2.0 * pi * stripArea * strip.radiance.z, 30.0, 1e-4);
    EXPECT_EQ(emitterOf(scene, 3).radiance, (Rgb{1, 2, 3})) << "a radiance stays as it is";
}

TEST(EmitterPower, RadianceAndPowerAreOneOrTheOther) {
    const SceneError error = test::sceneErrorOf([] {
        loadWith(R"({"lamp": {"type": "emissive", "power": 100, "radiance": [1, 1, 1]}})",
                 R"([{"shape": "rectangle", "material": "lamp"}])");
    });
    EXPECT_EQ(error.pointer(), "/materials/lamp/power") << error.what();
    EXPECT_NE(error.message().find("either \"radiance\" or \"power\", not both"), std::string::npos) << error.what();
    const SceneError negative = test::sceneErrorOf([] {
        loadWith(R"({"lamp": {"type": "emissive", "power": -1}})", R"([{"shape": "rectangle", "material": "lamp"}])");
    });
    EXPECT_EQ(negative.pointer(), "/materials/lamp/power") << negative.what();
}

}  // namespace
}  // namespace versor
