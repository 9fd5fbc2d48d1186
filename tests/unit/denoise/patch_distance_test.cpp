#include "renderer/denoise/patch_distance.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

namespace versor {
namespace {

constexpr int kWidth = 23, kHeight = 19, kRadius = 3, kPatch = 2;

struct Guide {
    std::vector<Plane> planes;
    PaddedPlanes padded;
};

Guide randomGuide(float varianceScale) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    std::vector<Plane> planes(kGuidePlanes, Plane(kWidth * kHeight));
    for (int i = 0; i < kGuidePlanes; ++i)
        for (float& v : planes[i]) v = i < 3 ? uniform(random) : varianceScale * uniform(random);
    std::vector<const Plane*> pointers;
    for (const Plane& p : planes) pointers.push_back(&p);
    PaddedPlanes padded(pointers, kWidth, kHeight, kRadius + kPatch);
    return {std::move(planes), std::move(padded)};
}

TEST(PatchDistance, ABlockAndScatteredCentresGiveTheSameBits) {
    const Guide guide = randomGuide(0.01f);
    // Centres in the corners and the middle, with windows and patches past every edge.
    const CentreBlock block{{0, 3, 11, 22}, {0, 9, 18}};
    std::vector<float> blockDistances, scattered;
    blockPatchDistances(guide.padded, block, kRadius, kPatch, blockDistances);
    const std::size_t offsets = (2 * kRadius + 1) * (2 * kRadius + 1);
    // The same centres scattered, in another order, and some alone.
    for (const std::vector<std::array<int, 2>>& centres :
         {std::vector<std::array<int, 2>>{{22, 18}, {0, 0}, {11, 9}, {3, 18}},
          std::vector<std::array<int, 2>>{{3, 9}}}) {
        scatteredPatchDistances(guide.padded, centres, kRadius, kPatch, scattered);
        for (std::size_t c = 0; c < centres.size(); ++c) {
            const std::size_t i = std::find(block.xs.begin(), block.xs.end(), centres[c][0]) - block.xs.begin();
            const std::size_t j = std::find(block.ys.begin(), block.ys.end(), centres[c][1]) - block.ys.begin();
            for (std::size_t o = 0; o < offsets; ++o)
                ASSERT_EQ(blockDistances[(j * block.xs.size() + i) * offsets + o], scattered[c * offsets + o])
                    << "centre " << centres[c][0] << "," << centres[c][1] << " offset " << o;
        }
    }
}

TEST(PatchDistance, APixelIsNoFartherThanZeroFromItself) {
    const Guide guide = randomGuide(0.01f);
    std::vector<float> distances;
    scatteredPatchDistances(guide.padded, {{10, 10}}, kRadius, kPatch, distances);
    const std::size_t self = kRadius * (2 * kRadius + 1) + kRadius;
    EXPECT_LE(distances[self], 0.0f);
    // Random colours with little noise are far apart everywhere else.
    for (std::size_t o = 0; o < distances.size(); ++o) {
        if (o == self) continue;
        EXPECT_GT(distances[o], 1.0f) << o;
    }
}

TEST(PatchDistance, DoesNotDependOnTheImagesBrightness) {
    // No constant sets a scale: colours times s and variances times s^2 give the same distances
    // (s a power of two, so the scaling itself is exact).
    Guide dim = randomGuide(0.01f);
    Guide bright = randomGuide(0.01f);
    for (int i = 0; i < kGuidePlanes; ++i)
        for (float& v : bright.planes[i]) v *= i < 3 ? 1024.0f : 1024.0f * 1024.0f;
    std::vector<const Plane*> pointers;
    for (const Plane& p : bright.planes) pointers.push_back(&p);
    const PaddedPlanes brightPadded(pointers, kWidth, kHeight, kRadius + kPatch);
    std::vector<float> a, b;
    scatteredPatchDistances(dim.padded, {{5, 7}, {20, 2}}, kRadius, kPatch, a);
    scatteredPatchDistances(brightPadded, {{5, 7}, {20, 2}}, kRadius, kPatch, b);
    EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace versor
