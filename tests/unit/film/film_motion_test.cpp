// The film's motion AOV: the means of the motion to the previous frame and to the next of the
// samples that hit something, misses left out (not counted as 0), a non-finite motion in either
// direction dropping its sample, the channels only when asked.
#include <limits>

#include <gtest/gtest.h>

#include "renderer/film/film.h"

namespace versor {
namespace {

// A sample that hit, moving by (mx, my) from the previous frame and by (nx, ny) to the next.
FilmSample hitSample(float mx, float my, float nx = 0.0f, float ny = 0.0f) {
    FilmSample s;
    s.radiance = {1, 1, 1};
    s.motion = ScreenMotion{{mx, my}, {nx, ny}};
    return s;
}

float channel(const Image& image, int x, int y, const char* name) { return image.at(x, y, image.channelIndex(name)); }

TEST(FilmMotion, IsTheMeanOverTheSamplesThatHitAndZeroWhereNoneDid) {
    Film film(2, 1, {.motion = true});
    film.addSample(0, 0, hitSample(1.0f, -2.0f, 5.0f, 0.5f));
    film.addSample(0, 0, FilmSample{});  // a miss: no motion, not counted
    film.addSample(0, 0, hitSample(3.0f, -4.0f, 7.0f, 1.5f));
    film.addSample(1, 0, FilmSample{});
    const Image image = film.toImage();
    EXPECT_EQ(channel(image, 0, 0, "motion.X"), 2.0f);
    EXPECT_EQ(channel(image, 0, 0, "motion.Y"), -3.0f);
    EXPECT_EQ(channel(image, 0, 0, "motionNext.X"), 6.0f);
    EXPECT_EQ(channel(image, 0, 0, "motionNext.Y"), 1.0f);
    for (const char* name : {"motion.X", "motion.Y", "motionNext.X", "motionNext.Y"})
        EXPECT_EQ(channel(image, 1, 0, name), 0.0f) << name;
    EXPECT_EQ(film.sampleCount(0, 0), 3u);
}

TEST(FilmMotion, ANonFiniteMotionDropsItsSample) {
    Film film(1, 1, {.motion = true});
    film.addSample(0, 0, hitSample(1.0f, 1.0f));
    EXPECT_FALSE(film.addSample(0, 0, hitSample(std::numeric_limits<float>::quiet_NaN(), 0.0f)));
    EXPECT_FALSE(film.addSample(0, 0, hitSample(0.0f, std::numeric_limits<float>::infinity())));
    EXPECT_FALSE(film.addSample(0, 0, hitSample(0.0f, 0.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f)));
    EXPECT_FALSE(film.addSample(0, 0, hitSample(0.0f, 0.0f, 0.0f, -std::numeric_limits<float>::infinity())));
    EXPECT_EQ(film.nonFiniteSampleCount(0, 0), 4u);
    EXPECT_EQ(channel(film.toImage(), 0, 0, "motion.X"), 1.0f);
    // Without the AOV the motion is not looked at.
    Film plain(1, 1);
    EXPECT_TRUE(plain.addSample(0, 0, hitSample(std::numeric_limits<float>::quiet_NaN(), 0.0f)));
}

TEST(FilmMotion, ChannelsFollowDepthOnlyWhenEnabled) {
    EXPECT_EQ(Film::channelNames({.depth = true, .variance = true, .motion = true}),
              (std::vector<std::string>{"R", "G", "B", "A", "Z", "motion.X", "motion.Y", "motionNext.X", "motionNext.Y",
                                        "variance.R", "variance.G", "variance.B"}));
    EXPECT_EQ(Film::channelNames({.depth = true}), (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
}

}  // namespace
}  // namespace versor
