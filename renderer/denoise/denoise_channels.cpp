#include "renderer/denoise/denoise_channels.h"

#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/core/error.h"
#include "renderer/core/plural.h"
#include "renderer/image/noisy_colour.h"

namespace versor {

namespace {

// Runs body() on `threads` threads (0: all of the machine's).
template <typename Body>
void runOn(int threads, const Body& body) {
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute(body);
}

Plane planeOf(const Image& image, int channel) {
    Plane plane(std::size_t(image.width()) * std::size_t(image.height()));
    const std::span<const float> data = image.data();
    const std::size_t stride = std::size_t(image.channelCount());
    for (std::size_t p = 0; p < plane.size(); ++p) plane[p] = data[p * stride + std::size_t(channel)];
    return plane;
}

// "no halfA.R, Z channels (`whatHasThem` has them)" for channels an image lacks.
void throwIfMissing(const std::vector<std::string>& missing, std::string_view whatHasThem) {
    if (missing.empty()) return;
    throw Error(fmt::format("no {} {} ({} has them)", fmt::join(missing, ", "), nounFor(missing.size(), "channel"),
                            whatHasThem));
}

}  // namespace

const std::vector<std::string>& denoiseInputChannels() {
    static const std::vector<std::string> channels = {
        "halfA.R",    "halfA.G",  "halfA.B",  "halfB.R",  "halfB.G",  "halfB.B",  "variance.R", "variance.G",
        "variance.B", "albedo.R", "albedo.G", "albedo.B", "normal.X", "normal.Y", "normal.Z",   "Z"};
    return channels;
}

const std::vector<std::string>& motionChannels() {
    static const std::vector<std::string> channels = {"motion.X", "motion.Y", "motionNext.X", "motionNext.Y"};
    return channels;
}

std::vector<std::string> missingDenoiseChannels(const Image& image) {
    std::vector<std::string> missing;
    for (const std::string& name : denoiseInputChannels())
        if (!image.findChannel(name)) missing.push_back(name);
    return missing;
}

std::vector<std::string> missingTemporalChannels(const Image& image) {
    std::vector<std::string> missing = missingDenoiseChannels(image);
    for (const std::string& name : motionChannels())
        if (!image.findChannel(name)) missing.push_back(name);
    return missing;
}

DenoiseInput denoiseInputOf(const Image& image, int threads) {
    throwIfMissing(missingDenoiseChannels(image), "a frame rendered with --denoise or \"denoise\": true");
    DenoiseInput input;
    input.width = image.width();
    input.height = image.height();
    input.features.resize(7);
    // The planes in the order of denoiseInputChannels().
    std::vector<Plane*> planes;
    for (RgbPlanes* rgb : {&input.halfA, &input.halfB, &input.variance})
        for (Plane& plane : *rgb) planes.push_back(&plane);
    for (Plane& plane : input.features) planes.push_back(&plane);
    std::vector<std::size_t> channels;
    for (const std::string& name : denoiseInputChannels()) channels.push_back(std::size_t(image.channelIndex(name)));
    const std::size_t width = std::size_t(image.width()), stride = std::size_t(image.channelCount());
    const std::span<const float> data = image.data();
    runOn(threads, [&] {
        // Each plane allocated (and so paged in) by a thread of its own, then filled a row of
        // pixels at a time, the image read once.
        tbb::parallel_for(std::size_t(0), planes.size(),
                          [&](std::size_t k) { planes[k]->resize(width * std::size_t(image.height())); });
        tbb::parallel_for(0, image.height(), [&](int y) {
            const std::size_t first = std::size_t(y) * width;
            for (std::size_t k = 0; k < planes.size(); ++k) {
                float* to = planes[k]->data() + first;
                const float* from = data.data() + first * stride + channels[k];
                for (std::size_t x = 0; x < width; ++x) to[x] = from[x * stride];
            }
        });
    });
    return input;
}

FrameMotion frameMotionOf(const Image& image) {
    throwIfMissing(missingTemporalChannels(image),
                   "a frame of a sequence rendered with --denoise-temporal or \"denoise\": \"temporal\"");
    return {planeOf(image, image.channelIndex("motion.X")), planeOf(image, image.channelIndex("motion.Y")),
            planeOf(image, image.channelIndex("motionNext.X")), planeOf(image, image.channelIndex("motionNext.Y"))};
}

Image withDenoisedColour(const Image& image, const RgbPlanes& denoised, int threads) {
    std::vector<std::string> names = image.channelNames();
    if (!hasNoisyColour(image)) {
        const auto after = std::find(names.begin(), names.end(), image.findChannel("A") ? "A" : "B");
        names.insert(after + 1, kNoisyColourChannels.begin(), kNoisyColourChannels.end());
    }
    Image result(image.width(), image.height(), names);
    // Where each of the result's channels comes from: its own in `image`, or (noisy.R/G/B
    // being new) the colour as it was.
    std::vector<std::size_t> source;
    for (const std::string& name : names) {
        const std::optional<int> own = image.findChannel(name);
        source.push_back(std::size_t(own ? *own : image.channelIndex(name.substr(name.rfind('.') + 1))));
    }
    const std::array<std::size_t, 3> rgb = {std::size_t(result.channelIndex("R")),
                                            std::size_t(result.channelIndex("G")),
                                            std::size_t(result.channelIndex("B"))};
    const std::size_t width = std::size_t(image.width());
    const std::size_t from = std::size_t(image.channelCount()), to = names.size();
    const std::span<const float> in = image.data();
    const std::span<float> out = result.data();
    runOn(threads, [&] {
        tbb::parallel_for(0, image.height(), [&](int y) {
            for (std::size_t p = std::size_t(y) * width; p < std::size_t(y + 1) * width; ++p) {
                const float* pixel = in.data() + p * from;
                float* written = out.data() + p * to;
                for (std::size_t c = 0; c < to; ++c) written[c] = pixel[source[c]];
                for (std::size_t c = 0; c < 3; ++c) written[rgb[c]] = denoised[c][p];
            }
        });
    });
    return result;
}

}  // namespace versor
