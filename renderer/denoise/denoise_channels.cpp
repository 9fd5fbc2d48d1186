#include "renderer/denoise/denoise_channels.h"

#include <algorithm>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "renderer/core/error.h"
#include "renderer/core/plural.h"
#include "renderer/image/noisy_colour.h"

namespace versor {

namespace {

Plane planeOf(const Image& image, int channel) {
    Plane plane(std::size_t(image.width()) * std::size_t(image.height()));
    const std::span<const float> data = image.data();
    const std::size_t stride = std::size_t(image.channelCount());
    for (std::size_t p = 0; p < plane.size(); ++p) plane[p] = data[p * stride + std::size_t(channel)];
    return plane;
}

RgbPlanes rgbPlanesOf(const Image& image, const char* layer, const char* x, const char* y, const char* z) {
    return {planeOf(image, image.channelIndex(fmt::format("{}.{}", layer, x))),
            planeOf(image, image.channelIndex(fmt::format("{}.{}", layer, y))),
            planeOf(image, image.channelIndex(fmt::format("{}.{}", layer, z)))};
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

DenoiseInput denoiseInputOf(const Image& image) {
    throwIfMissing(missingDenoiseChannels(image), "a frame rendered with --denoise or \"denoise\": true");
    DenoiseInput input;
    input.width = image.width();
    input.height = image.height();
    input.halfA = rgbPlanesOf(image, "halfA", "R", "G", "B");
    input.halfB = rgbPlanesOf(image, "halfB", "R", "G", "B");
    input.variance = rgbPlanesOf(image, "variance", "R", "G", "B");
    for (RgbPlanes rgb : {rgbPlanesOf(image, "albedo", "R", "G", "B"), rgbPlanesOf(image, "normal", "X", "Y", "Z")})
        for (Plane& plane : rgb) input.features.push_back(std::move(plane));
    input.features.push_back(planeOf(image, image.channelIndex("Z")));
    return input;
}

FrameMotion frameMotionOf(const Image& image) {
    throwIfMissing(missingTemporalChannels(image),
                   "a frame of a sequence rendered with --denoise-temporal or \"denoise\": \"temporal\"");
    return {planeOf(image, image.channelIndex("motion.X")), planeOf(image, image.channelIndex("motion.Y")),
            planeOf(image, image.channelIndex("motionNext.X")), planeOf(image, image.channelIndex("motionNext.Y"))};
}

Image withDenoisedColour(const Image& image, const RgbPlanes& denoised) {
    std::vector<std::string> names = image.channelNames();
    if (!hasNoisyColour(image)) {
        const auto after = std::find(names.begin(), names.end(), image.findChannel("A") ? "A" : "B");
        names.insert(after + 1, kNoisyColourChannels.begin(), kNoisyColourChannels.end());
    }
    Image result(image.width(), image.height(), names);
    // Where each of the result's channels comes from: its own in `image`, or (noisy.R/G/B
    // being new) the colour as it was.
    std::vector<int> source;
    for (const std::string& name : names) {
        const std::optional<int> own = image.findChannel(name);
        source.push_back(own ? *own : image.channelIndex(name.substr(name.rfind('.') + 1)));
    }
    const std::array<int, 3> rgb = {result.channelIndex("R"), result.channelIndex("G"), result.channelIndex("B")};
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const std::size_t p = std::size_t(y) * std::size_t(image.width()) + std::size_t(x);
            for (std::size_t c = 0; c < names.size(); ++c) result.at(x, y, int(c)) = image.at(x, y, source[c]);
            for (std::size_t c = 0; c < 3; ++c) result.at(x, y, rgb[c]) = denoised[c][p];
        }
    }
    return result;
}

}  // namespace versor
