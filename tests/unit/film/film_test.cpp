#include "renderer/film/film.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

FilmSample radianceSample(float r, float g, float b) {
    FilmSample s;
    s.radiance = {r, g, b};
    return s;
}

float channel(const Image& image, int x, int y, const char* name) { return image.at(x, y, image.channelIndex(name)); }

TEST(Film, PixelIsTheMeanOfItsSamples) {
    Film film(2, 1);
    for (const float v : {1.0f, 2.0f, 3.0f, 4.0f}) film.addSample(1, 0, radianceSample(v, 2 * v, 0.5f));
    const Image image = film.toImage();
    EXPECT_EQ(channel(image, 1, 0, "R"), 2.5f);
    EXPECT_EQ(channel(image, 1, 0, "G"), 5.0f);
    EXPECT_EQ(channel(image, 1, 0, "B"), 0.5f);
    EXPECT_EQ(channel(image, 0, 0, "R"), 0.0f);  // no samples: 0
    EXPECT_EQ(film.sampleCount(1, 0), 4u);
}

TEST(Film, VarianceIsTheVarianceOfTheMean) {
    Film film(1, 1, {.variance = true});
    for (const float v : {1.0f, 2.0f, 3.0f, 4.0f}) film.addSample(0, 0, radianceSample(v, 7.0f, 2 * v));
    const Image image = film.toImage();
    // s^2 = ((1.5^2 + 0.5^2) * 2) / 3 = 5/3, and s^2 / n = 5/12.
    EXPECT_EQ(channel(image, 0, 0, "variance.R"), float(5.0 / 12.0));
    EXPECT_EQ(channel(image, 0, 0, "variance.G"), 0.0f);
    EXPECT_EQ(channel(image, 0, 0, "variance.B"), float(4 * 5.0 / 12.0));
}

// Samples with a large common offset: sum(x^2) - sum(x)^2 / n would cancel catastrophically
// (in float it gives garbage); Welford's update keeps the answer.
TEST(Film, VarianceStaysAccurateWithALargeMean) {
    Film film(1, 1, {.variance = true});
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> noise(-1.0f, 1.0f);
    std::vector<double> values;
    for (int i = 0; i < 1000; ++i) {
        const float v = 1e6f + noise(rng) * 0.01f;
        values.push_back(v);
        film.addSample(0, 0, radianceSample(v, v, v));
    }
    double mean = 0;
    for (const double v : values) mean += v;
    mean /= double(values.size());
    double squares = 0;
    for (const double v : values) squares += (v - mean) * (v - mean);
    const double expected = squares / double(values.size() - 1) / double(values.size());
    EXPECT_NEAR(channel(film.toImage(), 0, 0, "variance.R"), expected, expected * 1e-6);
}

TEST(Film, VarianceIsZeroBelowTwoSamples) {
    Film film(2, 1, {.variance = true});
    film.addSample(0, 0, radianceSample(5.0f, 5.0f, 5.0f));
    const Image image = film.toImage();
    EXPECT_EQ(channel(image, 0, 0, "variance.R"), 0.0f);
    EXPECT_EQ(channel(image, 1, 0, "variance.R"), 0.0f);
}

TEST(Film, NonFiniteSamplesAreDroppedAndCounted) {
    Film film(2, 1, {.normal = true, .depth = true, .variance = true});
    FilmSample good = radianceSample(1.0f, 1.0f, 1.0f);
    good.depth = 2.0f;
    film.addSample(0, 0, good);
    EXPECT_FALSE(film.addSample(0, 0, radianceSample(kNan, 1.0f, 1.0f)));
    EXPECT_FALSE(film.addSample(0, 0, radianceSample(1.0f, kInf, 1.0f)));
    EXPECT_FALSE(film.addSample(0, 0, radianceSample(1.0f, 1.0f, -kInf)));
    FilmSample badNormal = good;
    badNormal.normal = {0.0f, kNan, 1.0f};
    EXPECT_FALSE(film.addSample(0, 0, badNormal));
    FilmSample badDepth = good;
    badDepth.depth = kNan;
    EXPECT_FALSE(film.addSample(1, 0, badDepth));
    FilmSample good3 = radianceSample(3.0f, 3.0f, 3.0f);
    EXPECT_TRUE(film.addSample(0, 0, good3));  // a miss: depth +inf is not an error

    EXPECT_EQ(film.nonFiniteSampleCount(), 5u);
    EXPECT_EQ(film.nonFiniteSampleCount(0, 0), 4u);
    EXPECT_EQ(film.nonFiniteSampleCount(1, 0), 1u);
    EXPECT_EQ(film.sampleCount(0, 0), 2u);
    const Image image = film.toImage();
    EXPECT_EQ(channel(image, 0, 0, "R"), 2.0f);  // (1 + 3) / 2: the bad samples left no trace
    EXPECT_EQ(channel(image, 0, 0, "variance.R"), 1.0f);
    for (const float v : image.data()) EXPECT_TRUE(std::isfinite(v));
}

TEST(Film, DisabledAovsDoNotCauseDrops) {
    Film film(1, 1);
    FilmSample s = radianceSample(1.0f, 1.0f, 1.0f);
    s.normal = {kNan, kNan, kNan};
    s.albedo = {kInf, 0.0f, 0.0f};
    s.depth = kNan;
    EXPECT_TRUE(film.addSample(0, 0, s));
    EXPECT_EQ(film.nonFiniteSampleCount(), 0u);
}

TEST(Film, AovChannelsArePresentOnlyWhenEnabled) {
    EXPECT_EQ(Film(1, 1).toImage().channelNames(), (std::vector<std::string>{"R", "G", "B", "A"}));
    EXPECT_EQ(Film(1, 1, {.depth = true}).toImage().channelNames(),
              (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
    const std::vector<std::string> all = {"R",        "G",          "B",          "A",         "albedo.R",
                                          "albedo.G", "albedo.B",   "normal.X",   "normal.Y",  "normal.Z",
                                          "Z",        "variance.R", "variance.G", "variance.B"};
    const Film film(1, 1, {.albedo = true, .normal = true, .depth = true, .variance = true});
    EXPECT_EQ(film.toImage().channelNames(), all);
    EXPECT_EQ(Film::channelNames(film.options()), all);
}

TEST(Film, AlphaIsTheCoverageOfTheSamples) {
    Film film(1, 1);
    FilmSample hit = radianceSample(1, 1, 1);
    FilmSample miss = hit;
    miss.alpha = 0.0f;
    film.addSample(0, 0, hit);
    film.addSample(0, 0, miss);
    film.addSample(0, 0, miss);
    film.addSample(0, 0, miss);
    EXPECT_EQ(channel(film.toImage(), 0, 0, "A"), 0.25f);
}

// A catcher's samples: a miss's alpha and radiance, and what they caught.
FilmSample caughtSample(const Rgb& background, float lit, float unshadowed) {
    FilmSample s;
    s.alpha = 0.0f;
    s.catcher = {true, background, lit, unshadowed};
    return s;
}

TEST(Film, ShadowCatcherOpacityIsOneMinusTheRatioOfThePixelsSums) {
    Film film(3, 1, {.shadowCatcher = true});
    const Rgb background{0.2f, 0.4f, 0.8f};
    // Pixel 0: light samples of unequal weight. The ratio of sums keeps 3 / (3 + 1) = 0.75 of
    // the light; the mean of the samples' own ratios (1 and 0) would say 0.5.
    film.addSample(0, 0, caughtSample(background, 3, 3));
    film.addSample(0, 0, caughtSample(background, 0, 1));
    // Pixel 1: half its samples on the model (alpha 1, radiance 1), half on the catcher in full shadow.
    FilmSample model = radianceSample(1, 1, 1);
    film.addSample(1, 0, model);
    film.addSample(1, 0, caughtSample(background, 0, 2));
    // Pixel 2: no light arrives at all, so there is no shadow.
    film.addSample(2, 0, caughtSample(background, 0, 0));
    const Image image = film.toImage();
    EXPECT_FLOAT_EQ(channel(image, 0, 0, "A"), 0.25f);
    EXPECT_FLOAT_EQ(channel(image, 0, 0, "B"), 0.8f * 0.75f);
    EXPECT_FLOAT_EQ(channel(image, 1, 0, "A"), 1.0f);
    EXPECT_FLOAT_EQ(channel(image, 1, 0, "R"), 0.5f);
    EXPECT_EQ(channel(image, 2, 0, "A"), 0.0f);
    EXPECT_FLOAT_EQ(channel(image, 2, 0, "G"), 0.4f);
}

TEST(Film, AlbedoAndNormalAreMeansAndDepthAveragesHitsOnly) {
    Film film(2, 1, {.albedo = true, .normal = true, .depth = true});
    FilmSample hit = radianceSample(0, 0, 0);
    hit.albedo = {0.5f, 0.25f, 1.0f};
    hit.normal = {0.0f, 1.0f, 0.0f};
    hit.depth = 3.0f;
    FilmSample nearer = hit;
    nearer.normal = {1.0f, 0.0f, 0.0f};
    nearer.depth = 5.0f;
    FilmSample miss = radianceSample(0, 0, 0);  // albedo 0, normal 0, depth kFilmMissDepth
    film.addSample(0, 0, hit);
    film.addSample(0, 0, nearer);
    film.addSample(0, 0, miss);
    film.addSample(0, 0, miss);
    film.addSample(1, 0, miss);
    const Image image = film.toImage();
    EXPECT_EQ(channel(image, 0, 0, "albedo.R"), 0.25f);  // (0.5 + 0.5 + 0 + 0) / 4
    EXPECT_EQ(channel(image, 0, 0, "normal.X"), 0.25f);  // not renormalised
    EXPECT_EQ(channel(image, 0, 0, "normal.Y"), 0.25f);
    EXPECT_EQ(channel(image, 0, 0, "Z"), 4.0f);  // (3 + 5) / 2 over the two hits
    EXPECT_EQ(channel(image, 1, 0, "Z"), 0.0f);  // every sample missed
}

// Fills a film with seeded per-pixel sample streams, visiting pixels in the given order.
void fill(Film& film, const std::vector<int>& pixelOrder, int samplesPerPixel) {
    for (const int p : pixelOrder) {
        std::mt19937 rng(static_cast<unsigned>(p));  // the pixel's samples depend on the pixel only
        std::exponential_distribution<float> radiance(2.0f);
        for (int s = 0; s < samplesPerPixel; ++s) {
            FilmSample sample = radianceSample(radiance(rng), radiance(rng), radiance(rng));
            sample.depth = 1.0f + radiance(rng);
            film.addSample(p % film.width(), p / film.width(), sample);
        }
    }
}

TEST(Film, ImageIsBitIdenticalWhateverThePixelOrderAndThreads) {
    const FilmOptions options{.albedo = true, .depth = true, .variance = true};
    const int width = 24, height = 16, spp = 16;
    std::vector<int> rowOrder(width * height);
    for (int i = 0; i < width * height; ++i) rowOrder[i] = i;
    Film reference(width, height, options);
    fill(reference, rowOrder, spp);

    // Four "tiles" (quadrants), each filled by its own thread, in reverse pixel order.
    Film tiled(width, height, options);
    std::vector<std::thread> threads;
    for (int tile = 0; tile < 4; ++tile) {
        std::vector<int> order;
        for (int y = (tile / 2) * height / 2; y < (tile / 2 + 1) * height / 2; ++y)
            for (int x = (tile % 2) * width / 2; x < (tile % 2 + 1) * width / 2; ++x) order.push_back(y * width + x);
        std::reverse(order.begin(), order.end());
        threads.emplace_back([&tiled, order, spp] { fill(tiled, order, spp); });
    }
    for (std::thread& t : threads) t.join();

    const Image a = reference.toImage(), b = tiled.toImage();
    ASSERT_EQ(a.data().size(), b.data().size());
    EXPECT_EQ(std::memcmp(a.data().data(), b.data().data(), a.data().size() * sizeof(float)), 0);
}

TEST(Film, EnablingVarianceLeavesTheRadianceBitsUnchanged) {
    std::vector<int> order(8 * 8);
    for (int i = 0; i < 64; ++i) order[i] = i;
    Film plain(8, 8), withVariance(8, 8, {.variance = true});
    fill(plain, order, 33);
    fill(withVariance, order, 33);
    const Image a = plain.toImage(), b = withVariance.toImage();
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            for (int c = 0; c < 3; ++c) ASSERT_EQ(a.at(x, y, c), b.at(x, y, c));
}

TEST(Film, RejectsANonPositiveSize) {
    EXPECT_THROW(Film(0, 4), Error);
    EXPECT_THROW(Film(4, -1), Error);
}

TEST(Film, SppChannelCountsTheSamplesKept) {
    Film film(2, 1, {.sampleCount = true});
    for (int i = 0; i < 5; ++i) film.addSample(0, 0, radianceSample(1, 1, 1));
    film.addSample(0, 0, radianceSample(kNan, 1, 1));  // dropped: not counted
    film.addSample(1, 0, radianceSample(1, 1, 1));
    const Image image = film.toImage();
    EXPECT_EQ(image.channelNames().back(), "spp");
    EXPECT_EQ(channel(image, 0, 0, "spp"), 5.0f);
    EXPECT_EQ(channel(image, 1, 0, "spp"), 1.0f);
}

}  // namespace
}  // namespace versor
