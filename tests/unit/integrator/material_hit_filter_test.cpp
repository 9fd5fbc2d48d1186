// MaterialHitFilter's blend decision: a number uniform in [0, 1) that depends on every part of
// the ray's identity and on the triangle, and on nothing else (the same candidate, the same
// number: Embree may ask twice).
#include "renderer/integrator/material_hit_filter.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>

namespace versor {
namespace {

CandidateHit candidate(std::uint64_t pixel, std::uint32_t sample, std::uint32_t segment, bool shadowRay,
                       std::uint32_t instance, std::uint32_t primitive) {
    CandidateHit c;
    c.key = {pixel, sample, segment};
    c.shadowRay = shadowRay;
    c.instance = InstanceId{instance};
    c.primitive = primitive;
    c.barycentrics = {0.25f, 0.5f};
    return c;
}

TEST(MaterialHitFilter, BlendDrawsAreUniformInTheUnitInterval) {
    constexpr int kDraws = 1 << 16;
    int belowQuarter = 0;
    double sum = 0;
    for (int i = 0; i < kDraws; ++i) {
        const float u = MaterialHitFilter::blendDraw(candidate(0x9e37 + i / 64, std::uint32_t(i % 64), 0, false, 0, 0));
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        sum += u;
        belowQuarter += u < 0.25f;
    }
    // Standard deviations: 0.0011 for the mean, 0.0017 for the fraction.
    EXPECT_NEAR(sum / kDraws, 0.5, 0.006);
    EXPECT_NEAR(double(belowQuarter) / kDraws, 0.25, 0.009);
}

TEST(MaterialHitFilter, BlendDrawsDependOnEveryPartOfTheRayAndTriangleAndOnNothingElse) {
    const CandidateHit base = candidate(12345, 6, 2, false, 3, 40);
    const float draw = MaterialHitFilter::blendDraw(base);
    CandidateHit elsewhere = base;
    elsewhere.barycentrics = {0.7f, 0.1f};
    elsewhere.backFace = true;
    EXPECT_EQ(MaterialHitFilter::blendDraw(elsewhere), draw) << "one decision per ray and triangle";
    std::set<float> draws{draw};
    for (const CandidateHit& other : {candidate(12346, 6, 2, false, 3, 40), candidate(12345, 7, 2, false, 3, 40),
                                      candidate(12345, 6, 3, false, 3, 40), candidate(12345, 6, 2, true, 3, 40),
                                      candidate(12345, 6, 2, false, 4, 40), candidate(12345, 6, 2, false, 3, 41)})
        draws.insert(MaterialHitFilter::blendDraw(other));
    EXPECT_EQ(draws.size(), 7u);
}

}  // namespace
}  // namespace versor
