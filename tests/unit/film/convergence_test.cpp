#include "renderer/film/convergence.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace versor {
namespace {

FilmSample grey(float v) {
    FilmSample s;
    s.radiance = {v, v, v};
    return s;
}

TEST(HalfSamples, EveryBlockOfFourIndicesPutsTwoLowestBitNeighboursInEachHalf) {
    for (std::uint32_t block = 0; block < 4096; block += 4) {
        EXPECT_EQ(isFirstHalfSample(block), isFirstHalfSample(block + 1)) << block;
        EXPECT_EQ(isFirstHalfSample(block + 2), isFirstHalfSample(block + 3)) << block;
        EXPECT_NE(isFirstHalfSample(block), isFirstHalfSample(block + 2)) << block;
    }
    // Not the even indices: those would be one half of the pixel's first dimension.
    EXPECT_TRUE(isFirstHalfSample(0));
    EXPECT_TRUE(isFirstHalfSample(1));
    EXPECT_FALSE(isFirstHalfSample(2));
    EXPECT_FALSE(isFirstHalfSample(8));  // 0b1000: one odd bit
    EXPECT_TRUE(isFirstHalfSample(10));  // 0b1010: two
}

TEST(Convergence, RelativeErrorComesFromTheDifferenceOfTheHalves) {
    Film film(1, 1, {.halves = true});
    // Samples 0, 1 are the first half (mean 1), 2, 3 the second (mean 3): the mean's variance is
    // (1 - 3)^2 / 4 per channel, 3 in all, over |mean|^2 = 3 * 2^2.
    for (const float v : {1.0f, 1.0f, 3.0f, 3.0f}) film.addSample(0, 0, grey(v));
    EXPECT_EQ(film.firstHalfSampleCount(0, 0), 2u);
    EXPECT_DOUBLE_EQ(relativeErrorSquared(film, 0, 0), 0.25);
}

TEST(Convergence, UnequalHalvesAreWeighedByTheirCounts) {
    Film film(1, 1, {.halves = true});
    // Indices 0, 1, 2: halves of 2 (mean 2) and 1 (mean 5), n = 3: (2 - 5)^2 * 2 * 1 / 9 = 2 per
    // channel, over the mean 3 squared.
    for (const float v : {2.0f, 2.0f, 5.0f}) film.addSample(0, 0, grey(v));
    EXPECT_DOUBLE_EQ(relativeErrorSquared(film, 0, 0), 2.0 / 9.0);
}

TEST(Convergence, ADroppedSampleKeepsTheIndexOfTheNext) {
    Film film(1, 1, {.halves = true});
    film.addSample(0, 0, grey(std::numeric_limits<float>::quiet_NaN()));  // index 0, dropped
    film.addSample(0, 0, grey(1.0f));                                     // index 1: first half
    film.addSample(0, 0, grey(1.0f));                                     // index 2: second half
    EXPECT_EQ(film.samplesTaken(0, 0), 3u);
    EXPECT_EQ(film.firstHalfSampleCount(0, 0), 1u);
    EXPECT_EQ(relativeErrorSquared(film, 0, 0), 0.0);
}

TEST(Convergence, AHalfWithoutSamplesIsUnknownAndABlackPixelHasConverged) {
    Film film(2, 1, {.halves = true});
    film.addSample(0, 0, grey(1.0f));
    film.addSample(0, 0, grey(1.0f));  // both in the first half
    EXPECT_TRUE(std::isinf(relativeErrorSquared(film, 0, 0)));
    for (int i = 0; i < 4; ++i) film.addSample(1, 0, grey(0.0f));
    EXPECT_EQ(relativeErrorSquared(film, 1, 0), 0.0);
}

TEST(Convergence, AShadowCatchersShadowCountsThoughItsSamplesAreBlack) {
    Film film(1, 1, {.shadowCatcher = true, .halves = true});
    // Caught samples see black before the catcher; the share of the light that still arrives is
    // 1/4 in the first half and 3/4 in the second: r^2 = (1/2)^2 / 4 / (1/2)^2 for the shadow,
    // 0 for the radiance.
    for (const float lit : {1.0f, 1.0f, 3.0f, 3.0f}) {
        FilmSample sample = grey(0.0f);
        sample.catcher = {true, {0.5f, 0.5f, 0.5f}, lit, 4.0f};
        film.addSample(0, 0, sample);
    }
    EXPECT_DOUBLE_EQ(relativeErrorSquared(film, 0, 0), 0.25);
    // Unshadowed light whose one-sample estimates vary, but every one unblocked: no shadow, and
    // nothing to wait for.
    Film open(1, 1, {.shadowCatcher = true, .halves = true});
    for (const float light : {1.0f, 5.0f, 2.0f, 7.0f}) {
        FilmSample sample = grey(0.0f);
        sample.catcher = {true, {0.5f, 0.5f, 0.5f}, light, light};
        open.addSample(0, 0, sample);
    }
    EXPECT_EQ(relativeErrorSquared(open, 0, 0), 0.0);
}

TEST(Convergence, ANoisyPixelKeepsItsWindowSampling) {
    Film film(5, 5, {.halves = true});
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) {
            const bool noisy = x == 2 && y == 2;
            for (const float v : {1.0f, 1.0f, noisy ? 9.0f : 1.0f, noisy ? 9.0f : 1.0f}) film.addSample(x, y, grey(v));
        }
    std::vector<std::uint8_t> active(25, 1);
    // The centre's r^2 = (8^2 / 4) / 5^2 = 0.64, 0.071 averaged over a window of nine: above 0.2^2.
    EXPECT_EQ(stopConvergedPixels(film, 0.2, active), 9u);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x)
            EXPECT_EQ(active[std::size_t(y) * 5 + x], std::abs(x - 2) <= 1 && std::abs(y - 2) <= 1) << x << ", " << y;
    // A converged pixel stays stopped, whatever the threshold.
    EXPECT_EQ(stopConvergedPixels(film, 1e-9, active), 9u);
    EXPECT_EQ(active[0], 0);
}

TEST(Convergence, ThePooledErrorIsComparedWithTheThreshold) {
    Film film(1, 1, {.halves = true});
    for (const float v : {1.0f, 1.0f, 3.0f, 3.0f}) film.addSample(0, 0, grey(v));  // r = 0.5
    std::vector<std::uint8_t> active(1, 1);
    EXPECT_EQ(stopConvergedPixels(film, 0.5, active), 1u);  // not below
    EXPECT_EQ(stopConvergedPixels(film, 0.5001, active), 0u);
}

}  // namespace
}  // namespace versor
