// Helpers for tests that render small scenes: load a scene from JSON text, render its frame
// into an Image without writing files, and check its mean against a known answer.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "renderer/image/image.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/render_world.h"
#include "renderer/render/scene_renderer.h"
#include "renderer/scene/scene_loader.h"

namespace versor::test {

inline Scene sceneFromJson(const std::string& json) {
    return loadSceneFromString(json, "test.json", std::string(VERSOR_SOURCE_DIR) + "/tests/data/render");
}

/// The frame of `scene`, rendered with `threads` workers.
inline Image renderImage(const Scene& scene, int threads = 0) {
    const RenderWorld world(scene);
    FrameRenderOptions options = frameOptions(scene);
    options.threads = threads;
    return renderFrame(world, makeCamera(scene), options)->film.toImage();
}

/// Checks that the pixels covered by geometry (A = 1) have channel means `expected` within
/// `sigmas` standard errors of the mean over all those pixels (from the variance layer), and
/// returns how many there were.
inline int expectCoveredPixelsNear(const Image& image, const Rgb& expected, double sigmas = 5.0) {
    const char* names[3] = {"R", "G", "B"};
    const char* variances[3] = {"variance.R", "variance.G", "variance.B"};
    const int alpha = image.channelIndex("A");
    int covered = 0;
    for (int c = 0; c < 3; ++c) {
        const int value = image.channelIndex(names[c]), variance = image.channelIndex(variances[c]);
        double sum = 0, varianceSum = 0;
        covered = 0;
        for (int y = 0; y < image.height(); ++y) {
            for (int x = 0; x < image.width(); ++x) {
                if (image.at(x, y, alpha) != 1.0f) continue;
                sum += image.at(x, y, value);
                varianceSum += image.at(x, y, variance);
                ++covered;
            }
        }
        // Pixels are independent: the variance of their mean is the sum of variances / n^2.
        const double mean = sum / covered, standardError = std::sqrt(varianceSum) / covered;
        EXPECT_NEAR(mean, expected[c], sigmas * standardError + 1e-6) << "channel " << names[c];
    }
    return covered;
}

}  // namespace versor::test
