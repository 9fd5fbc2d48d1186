// AreaBoundsLanes against LightBounds::importance, light by light and bit by bit: the lanes are
// a second writing of the same arithmetic (light selection reads them), so a drift of either
// shows here, named by the light and the receiver.
#include "renderer/lights/area_bounds_lanes.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <vector>

#include <fmt/format.h>

#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

using lights_test::UniformRng;

Vec3f uniformIn(UniformRng& rng, float extent) {
    const float x = rng.next(), y = rng.next(), z = rng.next();
    return Vec3f{x, y, z} * (2.0f * extent) - Vec3f{extent, extent, extent};
}

// Triangles of many shapes and sizes, one-sided and two-sided, some tiny and some large, so
// that receivers fall inside and outside their bounding spheres, in front and behind.
std::vector<LightBounds> someTriangleLights(std::size_t count, std::uint32_t seed) {
    UniformRng rng(seed);
    std::vector<LightBounds> lights;
    for (std::size_t i = 0; i < count; ++i) {
        const Vec3f p0 = uniformIn(rng, 2.0f);
        const float size = i % 3 == 0 ? 1e-3f : (i % 3 == 1 ? 0.5f : 3.0f);
        EmissiveTriangle t{
            p0, p0 + uniformIn(rng, size), p0 + uniformIn(rng, size), Rgb{1.0f + float(i), 2, 0.5f}, i % 2 == 1,
            0,  std::uint32_t(i)};
        lights.push_back(LightBounds::area(AreaLight(t)));
    }
    return lights;
}

void expectSameBits(const std::vector<LightBounds>& lights, const Vec3f& p, const Vec3f& n) {
    AreaBoundsLanes lanes;
    for (const LightBounds& light : lights) lanes.add(light);
    ASSERT_EQ(lanes.size(), lights.size());
    std::vector<float> weights(lights.size() + 4, -1.0f);
    lanes.importance(p, n, weights.data());
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const float expected = lights[i].importance(p, n);
        ASSERT_EQ(std::bit_cast<std::uint32_t>(weights[i]), std::bit_cast<std::uint32_t>(expected))
            << fmt::format("light {} of {} at p = ({}, {}, {}), n = ({}, {}, {}): lanes {}, one by one {}", i,
                           lights.size(), p.x, p.y, p.z, n.x, n.y, n.z, weights[i], expected);
    }
    // Nothing is written past the lights.
    for (std::size_t i = lights.size(); i < weights.size(); ++i) EXPECT_EQ(weights[i], -1.0f);
}

TEST(AreaBoundsLanes, GiveLightBoundsImportanceToTheBitForRandomReceivers) {
    // 1, 3, 4, 5 and 9 lights: a group partly used, exactly full, and more than one.
    for (const std::size_t count : {1u, 3u, 4u, 5u, 9u}) {
        const std::vector<LightBounds> lights = someTriangleLights(count, 7 + std::uint32_t(count));
        UniformRng rng(100 + std::uint32_t(count));
        for (int k = 0; k < 500; ++k) {
            const Vec3f p = uniformIn(rng, 4.0f);
            const Vec3f n = normalize(uniformIn(rng, 1.0f) + Vec3f{0.0f, 1e-3f, 0.0f});
            expectSameBits(lights, p, n);
            expectSameBits(lights, p, Vec3f{});  // a receiver without a normal (a medium)
        }
    }
}

TEST(AreaBoundsLanes, GiveLightBoundsImportanceToTheBitAtTheEdgeCases) {
    // A one-sided square facing down at y = 1 (two triangles) and a two-sided triangle.
    std::vector<LightBounds> lights;
    for (const EmissiveTriangle& t : lights_test::squareEmitter(1.0f, 1.0f, {3, 2, 1}, false))
        lights.push_back(LightBounds::area(AreaLight(t)));
    lights.push_back(LightBounds::area(AreaLight({{-1, 1, 2}, {1, 1, 2}, {0, 1, 3}, {0.5f, 4, 0.5f}, true, 8, 0})));
    const Vec3f up{0, 1, 0};
    const std::vector<Vec3f> receivers = {
        {0, 0, 0},            // below the square, facing it
        {0, 1, 0},            // in the square's plane, inside its bounding sphere
        {0, 2, 0},            // behind the one-sided square
        {0.2f, 1.0f, 0.1f},   // on the light itself
        {40, 0.999f, 0},      // far off, almost in the plane: grazing
        {0, 1e-38f, 0},       // a denormal coordinate
        {1e6f, -1e6f, 1e6f},  // far away: tiny estimates
    };
    const std::vector<Vec3f> normals = {up, -up, {1, 0, 0}, normalize(Vec3f{1, 1e-4f, 0}), Vec3f{}};
    for (const Vec3f& p : receivers)
        for (const Vec3f& n : normals) expectSameBits(lights, p, n);
}

}  // namespace
}  // namespace versor
