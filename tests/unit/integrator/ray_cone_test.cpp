#include "renderer/integrator/ray_cone.h"

#include <gtest/gtest.h>

namespace versor {
namespace {

TEST(RayCone, FootprintIsTheConeWidthOnTheSurfaceInTextureLengths) {
    // A cone 2 wide meeting the surface head on covers 2 of it; a quarter texture length each.
    EXPECT_EQ(textureFootprint(2.0f, 1.0f, 0.25f), 0.5f);
    // At 60 degrees from the normal it covers twice as much, from either side.
    EXPECT_EQ(textureFootprint(2.0f, 0.5f, 0.25f), 1.0f);
    EXPECT_EQ(textureFootprint(2.0f, -0.5f, 0.25f), 1.0f);
    // Grazing, it stops growing at kMinFootprintCosine rather than reaching infinity.
    EXPECT_EQ(textureFootprint(2.0f, 0.0f, 0.25f), 2.0f / kMinFootprintCosine * 0.25f);
    // No uvs, or the camera ray itself: no footprint.
    EXPECT_EQ(textureFootprint(2.0f, 1.0f, 0.0f), 0.0f);
    EXPECT_EQ(textureFootprint(0.0f, 1.0f, 0.25f), 0.0f);
}

}  // namespace
}  // namespace versor
