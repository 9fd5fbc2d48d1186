// Next-event estimation at a surface whose BSDF refracts through a rough interface: the light
// sampler is given no receiver side (a light behind the surface may be chosen), and a light
// behind it is gathered, through the BSDF's refraction, instead of being dropped as it is for an
// opaque surface. Without both, BSDF-sampled paths through the surface would carry MIS weights
// below 1 that no light sample makes up for.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>

#include "renderer/integrator/bsdf.h"
#include "renderer/integrator/shading_step.h"
#include "renderer/lights/light_sample.h"

namespace versor {
namespace {

// One light, below the surface at the origin (whose normal is +z), recording the receiver
// normal the shading step passes to light selection.
struct LightBelow {
    mutable std::optional<Vec3f> normalGiven;
    std::optional<LightSample> sample(const Vec3f&, const Vec3f& normal, const Vec2f&) const {
        normalGiven = normal;
        LightSample s;
        s.radiance = {1.0f, 1.0f, 1.0f};
        s.wi = normalize(Vec3f{0.1f, 0.2f, -1.0f});
        s.distance = 2.0f;
        s.pdf = 0.5f;
        s.lightPoint = s.wi * 2.0f;
        s.lightNormal = -s.wi;
        s.lightCoordinateScale = 1.0f;
        return s;
    }
};

struct FixedSampler {
    float value1D(std::uint32_t) const { return 0.5f; }
    Vec2f point2D(std::uint32_t) const { return {0.3f, 0.6f}; }
};

ShadowRayLanes<float> lightSampleThrough(const PrincipledParameters& p, bool twoSided, const LightBelow& light) {
    const ShadingPointLanes<float> point{
        {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, 1.0f, normalize(Vec3f{-0.3f, 0.1f, 1.0f}),
        {1.0f, 1.0f, 1.0f}};
    const Bsdf bsdf = PrincipledBsdf(p);
    return shadeSurface(point, bsdf, twoSided, light, FixedSampler{}, 0, 100).shadowRay;
}

TEST(TransmissionLightSampling, ARoughRefractionGathersLightFromBehindTheSurface) {
    PrincipledParameters glass;
    glass.baseColor = {1.0f, 1.0f, 1.0f};
    glass.roughness = 0.5f;
    glass.transmission = 1.0f;
    const LightBelow light;
    const ShadowRayLanes<float> ray = lightSampleThrough(glass, false, light);
    ASSERT_TRUE(light.normalGiven.has_value());
    EXPECT_EQ(*light.normalGiven, Vec3f{}) << "a refracting surface has no side to choose lights by";
    EXPECT_TRUE(ray.traced);
    EXPECT_GT(ray.unoccluded.x, 0.0f);
    EXPECT_LT(ray.direction.z, 0.0f);
}

TEST(TransmissionLightSampling, AnOpaqueSurfaceStillIgnoresLightFromBehind) {
    PrincipledParameters opaque;
    opaque.roughness = 0.5f;
    const LightBelow light;
    const ShadowRayLanes<float> ray = lightSampleThrough(opaque, true, light);
    ASSERT_TRUE(light.normalGiven.has_value());
    EXPECT_EQ(*light.normalGiven, (Vec3f{0.0f, 0.0f, 1.0f}));
    EXPECT_FALSE(ray.traced);
}

}  // namespace
}  // namespace versor
