#include "renderer/batch/batch_estimate.h"

#include <algorithm>
#include <cmath>

#include "renderer/render/sequence_renderer.h"

namespace versor {

namespace {

std::uint64_t samplesOf(const OutputSettings& output) {
    return std::uint64_t(output.width) * std::uint64_t(output.height) * std::uint64_t(output.samplesPerPixel);
}

}  // namespace

OutputSettings probeOutput(const OutputSettings& output) {
    const std::uint64_t full = samplesOf(output);
    const std::uint64_t target = std::min(full, std::clamp(full / 16, kProbeMinSamples, kProbeMaxSamples));
    OutputSettings probe = output;
    // Fewer pixels first, at the frame's own samples per pixel: what a pixel costs beside its
    // samples (its film, its first hit's share) then weighs as in the frame. One factor for both
    // sides keeps the view and its aspect.
    const double scale = std::sqrt(double(target) / double(full));
    const int width = int(std::lround(output.width * scale)), height = int(std::lround(output.height * scale));
    probe.width = std::max(std::min(output.width, kProbeMinSide), width);
    probe.height = std::max(std::min(output.height, kProbeMinSide), height);
    // Held at the smallest size, fewer samples per pixel instead.
    if (probe.width > width || probe.height > height) {
        const std::uint64_t pixels = std::uint64_t(probe.width) * std::uint64_t(probe.height);
        probe.samplesPerPixel =
            int(std::clamp<std::uint64_t>(target / pixels, 1, std::uint64_t(output.samplesPerPixel)));
    }
    return probe;
}

std::optional<JobEstimate> estimateJob(Scene scene, double loadSeconds, std::int32_t firstFrame, std::size_t frameCount,
                                       const std::atomic<bool>* cancel) {
    const std::uint64_t fullSamples = samplesOf(scene.output);
    scene.output = probeOutput(scene.output);
    const std::optional<FrameProbe> probe = probeFrame(scene, firstFrame, cancel);
    if (!probe) return std::nullopt;
    // The probe's nominal samples, not those it took: with adaptive sampling its pixels stop
    // early as the frame's will, and the frame's time scales with the probe's, pixel for pixel.
    const double samples = double(std::max<std::uint64_t>(samplesOf(scene.output), 1));
    const double perFrame = probe->placeSeconds + probe->statistics.renderSeconds * double(fullSamples) / samples;
    JobEstimate estimate;
    estimate.seconds = loadSeconds + probe->worldSeconds + perFrame * double(frameCount);
    estimate.probeWidth = scene.output.width;
    estimate.probeHeight = scene.output.height;
    estimate.probeSamplesPerPixel = scene.output.samplesPerPixel;
    estimate.probeSeconds = probe->worldSeconds + probe->placeSeconds + probe->statistics.renderSeconds;
    return estimate;
}

}  // namespace versor
