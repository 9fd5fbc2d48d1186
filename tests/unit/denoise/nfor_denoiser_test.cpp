#include "renderer/denoise/nfor_denoiser.h"

#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

constexpr int kWidth = 64, kHeight = 48;

// An input whose halves are truth(x, y, c) plus independent normal noise of standard deviation
// `halfNoise`, with the variance that noise has (a half's is twice the pixel's), and features
// feature(x, y, f).
DenoiseInput noisyInput(const std::function<float(int, int, int)>& truth, float halfNoise,
                        const std::function<float(int, int, int)>& feature, unsigned seed = 1) {
    std::mt19937 random(seed);
    std::normal_distribution<float> noise(0.0f, halfNoise);
    DenoiseInput input;
    input.width = kWidth;
    input.height = kHeight;
    const std::size_t pixels = kWidth * kHeight;
    for (int c = 0; c < 3; ++c) {
        input.halfA[c].resize(pixels);
        input.halfB[c].resize(pixels);
        input.variance[c].assign(pixels, 0.5f * halfNoise * halfNoise);
    }
    input.features.assign(7, Plane(pixels));
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const std::size_t p = std::size_t(y) * kWidth + x;
            for (int c = 0; c < 3; ++c) {
                input.halfA[c][p] = truth(x, y, c) + noise(random);
                input.halfB[c][p] = truth(x, y, c) + noise(random);
            }
            for (int f = 0; f < 7; ++f) input.features[f][p] = feature(x, y, f);
        }
    }
    return input;
}

float mean(const Plane& plane) {
    double sum = 0;
    for (float v : plane) sum += v;
    return float(sum / double(plane.size()));
}

TEST(NforDenoiser, GivesAConstantImageBackToTheBit) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    // Features and variances that vary at random: nothing but the colour is constant.
    DenoiseInput input = noisyInput([](int, int, int c) { return 0.37f + 0.1f * float(c); }, 0.0f,
                                    [&](int, int, int) { return uniform(random); });
    for (RgbPlanes* planes : {&input.variance})
        for (Plane& plane : *planes)
            for (float& v : plane) v = 0.01f * uniform(random);
    const RgbPlanes result = denoiseFrame(input);
    for (int c = 0; c < 3; ++c)
        for (std::size_t p = 0; p < result[c].size(); ++p) ASSERT_EQ(result[c][p], input.halfA[c][p]) << p;
}

// The root-mean-square error against `truth` of `result`'s pixels with x in [x0, x1), all rows
// and channels.
double rmsError(const RgbPlanes& result, const std::function<float(int, int, int)>& truth, int x0, int x1) {
    double sum = 0;
    int count = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c, ++count) {
                const double e = result[c][std::size_t(y) * kWidth + x] - truth(x, y, c);
                sum += e * e;
            }
    return std::sqrt(sum / count);
}

TEST(NforDenoiser, KeepsTheEdgeBetweenTwoFlatRegions) {
    // Dark left of column 29, bright from it on; the albedo shows the same edge.
    const auto side = [](int x) { return x < 29; };
    const auto truth = [&](int x, int, int) { return side(x) ? 0.1f : 0.9f; };
    const float halfNoise = 0.05f;
    const DenoiseInput input =
        noisyInput(truth, halfNoise, [&](int x, int, int f) { return f < 3 ? (side(x) ? 0.25f : 0.75f) : 0.5f; });
    const RgbPlanes result = denoiseFrame(input);
    float worst = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(result[c][std::size_t(y) * kWidth + x] - truth(x, y, c)));
    // A blur across the edge would leave an error of 0.4 beside it; no pixel is off by a tenth of
    // the step. The pixels beside the edge match only pixels beside it (their patches straddle
    // it), so they keep more noise than the rest, but less than the noisy image's
    // 0.05 / sqrt(2) = 0.035.
    EXPECT_LT(worst, 0.08f);
    const double noisy = halfNoise / std::sqrt(2.0);
    EXPECT_LT(rmsError(result, truth, 27, 31), 0.6 * noisy);
    EXPECT_LT(rmsError(result, truth, 0, 24), 0.25 * noisy);
    EXPECT_LT(rmsError(result, truth, 34, kWidth), 0.25 * noisy);
}

TEST(NforDenoiser, KeepsTheMeanOfANoisyFlatRegionAndLowersItsError) {
    const float halfNoise = 0.2f;
    const DenoiseInput input =
        noisyInput([](int, int, int) { return 0.5f; }, halfNoise, [](int, int, int) { return 0.5f; });
    const RgbPlanes result = denoiseFrame(input);
    const double pixels = kWidth * kHeight;
    // The noisy mean of the halves has a standard error of 0.2 / sqrt(2 * pixels) = 0.0025 over
    // the image; the denoised mean is held to four of them.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean(result[c]), 0.5f, 4 * halfNoise / std::sqrt(2 * pixels)) << c;
    double noisyError = 0, denoisedError = 0;
    for (int c = 0; c < 3; ++c) {
        for (std::size_t p = 0; p < result[c].size(); ++p) {
            const double noisy = 0.5 * (input.halfA[c][p] + input.halfB[c][p]) - 0.5;
            noisyError += noisy * noisy;
            denoisedError += (result[c][p] - 0.5) * (result[c][p] - 0.5);
        }
    }
    EXPECT_LT(denoisedError, noisyError / 20);
}

TEST(NforDenoiser, FollowsASmoothGradientThroughTheFeatures) {
    // Colour a linear function of a feature that varies across the image: first order fits it.
    const auto truth = [](int x, int y, int) { return 0.2f + 0.5f * float(x * y) / float(kWidth * kHeight); };
    const DenoiseInput input = noisyInput(truth, 0.02f, [&](int x, int y, int) { return truth(x, y, 0); });
    const RgbPlanes result = denoiseFrame(input);
    // The noisy image's error is 0.02 / sqrt(2) = 0.014.
    EXPECT_LT(rmsError(result, truth, 0, kWidth), 0.3 * 0.014);
}

TEST(NforDenoiser, ScalesWithTheImagesBrightnessExactly) {
    // A frame 1024 times brighter (variance 1024^2 times) denoises to 1024 times the result: no
    // constant in the denoiser sets a brightness scale.
    const auto truth = [](int x, int y, int c) { return 0.1f + 0.01f * float((x + 2 * y + c) % 17); };
    const auto feature = [](int x, int y, int f) { return float((x / 8 + y / 8 + f) % 3); };
    DenoiseInput input = noisyInput(truth, 0.05f, feature);
    DenoiseInput bright = input;
    for (int c = 0; c < 3; ++c) {
        for (float& v : bright.halfA[c]) v *= 1024.0f;
        for (float& v : bright.halfB[c]) v *= 1024.0f;
        for (float& v : bright.variance[c]) v *= 1024.0f * 1024.0f;
    }
    const RgbPlanes result = denoiseFrame(input), brightResult = denoiseFrame(bright);
    for (int c = 0; c < 3; ++c)
        for (std::size_t p = 0; p < result[c].size(); ++p) ASSERT_EQ(brightResult[c][p], 1024.0f * result[c][p]) << p;
}

TEST(NforDenoiser, GivesTheSameBitsAtAnyThreadCount) {
    const DenoiseInput input = noisyInput([](int x, int y, int c) { return float((x ^ y) & 7) * 0.1f + float(c); },
                                          0.1f, [](int x, int y, int f) { return float(((x ^ y) >> 1) + f); });
    DenoiseSettings one, two;
    one.threads = 1;
    two.threads = 2;
    EXPECT_EQ(denoiseFrame(input, one), denoiseFrame(input, two));
}

TEST(NforDenoiser, RefusesPlanesOfTheWrongSize) {
    DenoiseInput input = noisyInput([](int, int, int) { return 0.5f; }, 0.1f, [](int, int, int) { return 0.0f; });
    input.variance[1].pop_back();
    EXPECT_THROW(denoiseFrame(input), Error);
}

}  // namespace
}  // namespace versor
