// A scene's unit must not change its image: the same scene with every length multiplied by k
// (camera, translations, scales, pivots, point lights' positions, their intensities by k^2 so
// that irradiance stays the same) must render the same picture, whether it was modelled in
// kilometres or in millimetres. Every absolute length hidden in the renderer (a ray epsilon, a
// light-sampling bound, a clamp) breaks this at some scale; these tests render three scenes at
// scales from 1e-4 to 1e4 and require each to agree with its unit-scale render within the noise
// its variance AOV reports, over the whole image and over every 8x8 tile.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

using nlohmann::json;

const std::string kScenes = std::string(VERSOR_SOURCE_DIR) + "/scenes";

json readJson(const std::string& path) {
    std::ifstream in(path);
    return json::parse(in);
}

void scaleVector(json& v, double k) {
    for (json& x : v) x = x.get<double>() * k;
}

// The scene `scene` with every length multiplied by k. Only the keys the scenes below use are
// handled; anything else would make the scaled scene a different scene, so it fails the test.
json scaled(json scene, double k) {
    json& camera = scene["camera"];
    for (const char* key : {"position", "look_at"})
        if (camera.contains(key)) scaleVector(camera[key], k);
    for (const char* key : {"focus_distance", "aperture"})
        if (camera.contains(key)) camera[key] = camera[key].get<double>() * k;
    for (json& object : scene["objects"]) {
        json& scale = object["scale"];
        if (scale.is_null()) scale = 1.0;
        if (scale.is_array())
            scaleVector(scale, k);
        else
            scale = scale.get<double>() * k;
        // A point x goes to t + p + R S (x - p): with S' = k S, t' = k t + (k - 1) p keeps
        // t' + p + R S' (x - p) = k (t + p + R S (x - p)).
        json translation = object.value("translation", json::array({0, 0, 0}));
        EXPECT_TRUE(translation.is_array()) << "an animated translation is not scaled here";
        const json pivot = object.value("pivot", json::array({0, 0, 0}));
        for (int i = 0; i < 3; ++i)
            translation[i] = k * translation[i].get<double>() + (k - 1) * pivot[i].get<double>();
        object["translation"] = translation;
    }
    if (scene.contains("lights"))
        for (json& light : scene["lights"]) {
            if (light["type"] != "point") continue;
            scaleVector(light["position"], k);
            scaleVector(light["intensity"], k * k);
        }
    return scene;
}

// The scene `scene` moved as a whole by `offset` (camera and objects; no point lights here).
json translated(json scene, const Vec3& offset) {
    json& camera = scene["camera"];
    for (const char* key : {"position", "look_at"})
        for (int i = 0; i < 3; ++i) camera[key][i] = camera[key][i].get<double>() + offset[i];
    for (json& object : scene["objects"]) {
        json translation = object.value("translation", json::array({0, 0, 0}));
        for (int i = 0; i < 3; ++i) translation[i] = translation[i].get<double>() + offset[i];
        object["translation"] = translation;
    }
    EXPECT_FALSE(scene.contains("lights"));
    return scene;
}

struct Settings {
    int width, height, spp;
};

Image render(const json& document, const Settings& settings) {
    Scene scene = loadSceneFromString(document.dump(), "scaled.json", kScenes);
    scene.output.width = settings.width;
    scene.output.height = settings.height;
    scene.output.samplesPerPixel = settings.spp;
    scene.output.aovs.variance = true;
    return test::renderImage(scene, 2);
}

// Sums of a channel and of its variance over the pixels [x0, x1) x [y0, y1).
struct Sums {
    double value = 0, variance = 0;
};
Sums sums(const Image& image, int channel, int varianceChannel, int x0, int y0, int x1, int y1) {
    Sums s;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            s.value += image.at(x, y, channel);
            s.variance += image.at(x, y, varianceChannel);
        }
    return s;
}

// The two images' mean colours over the image and over every 8x8 tile differ by at most
// `sigmas` standard errors of the difference of two independent renders (the sum of both
// variance AOVs). Both renders use the same seed, so renders that agree differ far less.
void expectSameImage(const Image& unit, const Image& other, const std::string& otherName) {
    const char* names[3] = {"R", "G", "B"};
    const char* variances[3] = {"variance.R", "variance.G", "variance.B"};
    constexpr double kImageSigmas = 4.0, kTileSigmas = 5.0;
    constexpr int kTile = 8;
    for (int c = 0; c < 3; ++c) {
        const int value = unit.channelIndex(names[c]), variance = unit.channelIndex(variances[c]);
        const auto difference = [&](int x0, int y0, int x1, int y1, double sigmas, const std::string& where) {
            const Sums a = sums(unit, value, variance, x0, y0, x1, y1);
            const Sums b = sums(other, value, variance, x0, y0, x1, y1);
            const double n = double(x1 - x0) * (y1 - y0);
            const double standardError = std::sqrt(a.variance + b.variance) / n;
            EXPECT_LE(std::abs(a.value - b.value) / n, sigmas * standardError + 1e-7)
                << otherName << ", channel " << names[c] << ", " << where << ": mean " << a.value / n
                << " as modelled, " << b.value / n << " " << otherName;
        };
        difference(0, 0, unit.width(), unit.height(), kImageSigmas, "whole image");
        for (int y = 0; y + kTile <= unit.height(); y += kTile)
            for (int x = 0; x + kTile <= unit.width(); x += kTile)
                difference(x, y, x + kTile, y + kTile, kTileSigmas, fmt::format("tile at ({}, {})", x, y));
    }
}

void expectSameImageAtEveryScale(const std::string& sceneFile, const Settings& settings) {
    const json scene = readJson(kScenes + "/" + sceneFile);
    const Image unit = render(scene, settings);
    for (const double k : {1e-4, 1e-2, 1e2, 1e4}) {
        SCOPED_TRACE(fmt::format("{} at scale {}", sceneFile, k));
        expectSameImage(unit, render(scaled(scene, k), settings), fmt::format("at scale {}", k));
    }
}

TEST(ScaleInvariance, CornellBoxRendersTheSameAtEveryScale) {
    expectSameImageAtEveryScale("cornell-box.json", {48, 48, 32});
}

// Glass, metal, a lamp close to the floor and a constant environment.
TEST(ScaleInvariance, StillLifeRendersTheSameAtEveryScale) {
    expectSameImageAtEveryScale("still-life.json", {64, 40, 32});
}

// An OBJ model turned on a turntable (its first frame) under two area lights.
TEST(ScaleInvariance, TurntableRendersTheSameAtEveryScale) {
    expectSameImageAtEveryScale("turntable-knot.json", {64, 48, 16});
}

// Far from the origin every object still keeps 13 or more bits of precision, so the image must
// hold: rays start pushed off their surface by hundreds of ulps there, and a shadow ray aimed
// along the unpushed direction would end beyond the lamp it aims at (15% darker before).
TEST(ScaleInvariance, CornellBoxRendersTheSameFarFromTheOrigin) {
    const json scene = readJson(kScenes + "/cornell-box.json");
    const Settings settings{48, 48, 32};
    expectSameImage(render(scene, settings), render(translated(scene, {1000, -500, 300}), settings),
                    "moved to (1000, -500, 300)");
}

TEST(ScaleInvariance, StillLifeRendersTheSameFarFromTheOrigin) {
    const json scene = readJson(kScenes + "/still-life.json");
    const Settings settings{64, 40, 32};
    expectSameImage(render(scene, settings), render(translated(scene, {-700, 200, 900}), settings),
                    "moved to (-700, 200, 900)");
}

}  // namespace
}  // namespace versor
