// The probe's size: a sixteenth of the frame's samples within [kProbeMinSamples, kProbeMaxSamples],
// fewer pixels first (the view and the samples per pixel kept), fewer samples per pixel only at
// the smallest size, and a small frame probed whole.
#include "renderer/batch/batch_estimate.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace versor {
namespace {

OutputSettings output(int width, int height, int spp) {
    OutputSettings o;
    o.width = width;
    o.height = height;
    o.samplesPerPixel = spp;
    return o;
}

std::uint64_t samplesOf(const OutputSettings& o) {
    return std::uint64_t(o.width) * std::uint64_t(o.height) * std::uint64_t(o.samplesPerPixel);
}

TEST(ProbeOutput, ReducesPixelsFirstKeepingTheAspectAndSamplesPerPixel) {
    const OutputSettings probe = probeOutput(output(512, 512, 16));  // 4 Mi samples: a sixteenth
    EXPECT_EQ(probe.width, 128);
    EXPECT_EQ(probe.height, 128);
    EXPECT_EQ(probe.samplesPerPixel, 16);
    const OutputSettings wide = probeOutput(output(1920, 1080, 64));  // capped at kProbeMaxSamples
    EXPECT_EQ(wide.samplesPerPixel, 64);
    EXPECT_NEAR(double(wide.width) / wide.height, 1920.0 / 1080.0, 0.02);
    EXPECT_NEAR(double(samplesOf(wide)), double(kProbeMaxSamples), 0.02 * double(kProbeMaxSamples));
}

TEST(ProbeOutput, FewerSamplesPerPixelOnlyAtTheSmallestSize) {
    const OutputSettings probe = probeOutput(output(128, 128, 4096));
    EXPECT_EQ(probe.width, kProbeMinSide);
    EXPECT_EQ(probe.height, kProbeMinSide);
    EXPECT_EQ(probe.samplesPerPixel, 128);
    EXPECT_EQ(samplesOf(probe), kProbeMaxSamples);
}

TEST(ProbeOutput, ProbesASmallFrameWhole) {
    const OutputSettings probe = probeOutput(output(16, 16, 2));
    EXPECT_EQ(probe.width, 16);
    EXPECT_EQ(probe.height, 16);
    EXPECT_EQ(probe.samplesPerPixel, 2);
    // Under kProbeMinSamples the probe takes them all, whatever the sixteenth would be.
    EXPECT_EQ(samplesOf(probeOutput(output(100, 100, 6))), std::uint64_t(60000));
}

}  // namespace
}  // namespace versor
