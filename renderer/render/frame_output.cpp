#include "renderer/render/frame_output.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "renderer/core/git_revision.h"
#include "renderer/core/seconds_since.h"
#include "renderer/core/version.h"
#include "renderer/denoise/denoise_channels.h"
#include "renderer/denoise/nfor_denoiser.h"
#include "renderer/image/display_image_file.h"
#include "renderer/image/exr_writer.h"
#include "renderer/math/degrees.h"

namespace versor {

Mat4 openExrWorldToCamera(const Camera& camera) {
    Mat4 flipZ = Mat4::identity();
    flipZ.m[2][2] = -1.0;
    return flipZ * inverseAffine(camera.worldFromCamera());
}

Mat4 openExrWorldToNdc(const Camera& camera) {
    if (camera.isOrthographic()) {
        // x_ndc = x / width + 1/2 and y_ndc = 1/2 - y / height in camera space, w = 1.
        const double height = camera.orthographicHeight();
        const double width = height * camera.width() / camera.height();
        Mat4 projection = Mat4::identity();
        projection.m[0] = {1.0 / width, 0.0, 0.0, 0.5};
        projection.m[1] = {0.0, -1.0 / height, 0.0, 0.5};
        return projection * openExrWorldToCamera(camera);
    }
    const double tanHalfHeight = std::tan(degreesToRadians(camera.verticalFovDegrees()) / 2.0);
    const double tanHalfWidth = tanHalfHeight * camera.width() / camera.height();
    // With w = z (depth in front of the camera): x_ndc = (x / (z tanHalfWidth) + 1) / 2 and
    // y_ndc = (1 - y / (z tanHalfHeight)) / 2, y pointing down the image.
    Mat4 projection{};
    projection.m[0] = {0.5 / tanHalfWidth, 0.0, 0.5, 0.0};
    projection.m[1] = {0.0, -0.5 / tanHalfHeight, 0.5, 0.0};
    projection.m[2] = {0.0, 0.0, 1.0, 0.0};
    projection.m[3] = {0.0, 0.0, 1.0, 0.0};
    return projection * openExrWorldToCamera(camera);
}

std::string previewPath(const std::string& exrPath) {
    return std::filesystem::path(exrPath).replace_extension(".png").string();
}

bool hasPreview(const std::string& framePath, const OutputSettings& output) {
    return output.preview && !displayFileFormatOf(framePath);
}

void writePreviewIfAsked(const std::string& exrPath, const Image& image, const OutputSettings& output) {
    if (hasPreview(exrPath, output))
        writeDisplayImage(previewPath(exrPath), DisplayFileFormat::Png, image, output.display);
}

void writeFrame(const std::string& exrPath, const RenderedFrame& frame, const Camera& camera,
                const OutputSettings& output, const FrameMetadata& metadata) {
    writeFrameUncommitted(exrPath, frame, camera, output, metadata)->commit();
}

std::unique_ptr<AtomicFile> writeFrameUncommitted(const std::string& exrPath, const RenderedFrame& frame,
                                                  const Camera& camera, const OutputSettings& output,
                                                  const FrameMetadata& metadata) {
    Image image = frame.film.toImage();
    const std::optional<DisplayFileFormat> picture = displayFileFormatOf(exrPath);
    ExrWriteOptions options;
    options.pixelType = output.pixelType;
    options.compression = output.compression;
    options.threads = std::max(1, metadata.statistics.threads);
    for (const std::string& name : image.channelNames())
        if (name == "Z" || name == "spp" || name.starts_with("normal.") || name.starts_with("variance.") ||
            name.starts_with("motion.") || name.starts_with("motionNext."))
            options.channelPixelTypes[name] = ExrPixelType::Float;
    std::optional<double> denoiseSeconds;
    if (output.denoise != DenoiseMode::Off) {
        const auto start = std::chrono::steady_clock::now();
        // The denoiser reads the values the EXR will hold, so that `versor denoise` of the file
        // gives the same R, G, B again.
        if (!picture) roundHalfChannels(image, options);
        DenoiseSettings settings;
        settings.threads = std::max(1, metadata.statistics.threads);
        image = withDenoisedColour(image, denoiseFrame(denoiseInputOf(image, settings.threads), settings),
                                   settings.threads);
        denoiseSeconds = secondsSince(start);
    }
    if (picture) return writeDisplayImageUncommitted(exrPath, *picture, image, output.display);

    const FrameStatistics& stats = metadata.statistics;
    options.attributes = {
        {"software", std::string("Versor ") + kVersion},
        {"versor:version", std::string(kVersion)},
        {"versor:gitRevision", std::string(kGitRevision)},
        {"versor:scene", metadata.scenePath},
        {"versor:sceneHash", metadata.sceneHash},
        {"versor:renderKey", metadata.renderKey},
        // An EXR number is at most 32 bits: a seed beyond that is written as its decimal text.
        {"versor:seed", metadata.seed <= std::uint64_t(std::numeric_limits<std::int32_t>::max())
                            ? ExrAttributeValue(static_cast<int>(metadata.seed))
                            : ExrAttributeValue(std::to_string(metadata.seed))},
        {"versor:maxDepth", metadata.maxDepth},
        {"versor:resolution", fmt::format("{}x{}", metadata.width, metadata.height)},
        {"versor:threads", stats.threads},
        {"versor:embree", metadata.embree},
        {"frame", metadata.frame},
        {"time", metadata.time},
        {"samplesPerPixel", metadata.samplesPerPixel},
        {"renderTimeSeconds", static_cast<float>(stats.renderSeconds)},
        {"worldToCamera", openExrWorldToCamera(camera)},
        {"worldToNDC", openExrWorldToNdc(camera)},
    };
    if (!metadata.commandLine.empty()) options.attributes["versor:commandLine"] = metadata.commandLine;
    options.attributes["versor:objectCount"] = static_cast<int>(metadata.objectNames.size());
    options.attributes["versor:objects"] = std::vector<std::string>(
        metadata.objectNames.begin(),
        metadata.objectNames.begin() + std::ptrdiff_t(std::min(metadata.objectNames.size(), kMaxObjectNamesInHeader)));
    if (metadata.timeLimitSeconds > 0) {
        options.attributes["versor:timeLimit"] = metadata.timeLimitSeconds;
        options.attributes["versor:timeLimited"] = stats.timeLimited ? 1 : 0;
    }
    if (metadata.adaptive.enabled()) {
        const double pixels = double(metadata.width) * double(metadata.height);
        options.attributes["versor:noiseThreshold"] = metadata.adaptive.noiseThreshold;
        options.attributes["versor:minSpp"] = metadata.adaptive.minSamples(metadata.samplesPerPixel);
        options.attributes["versor:meanSpp"] = static_cast<float>(double(stats.samples) / pixels);
    }
    if (denoiseSeconds) {
        options.attributes["versor:denoiser"] = std::string(kDenoiserName);
        options.attributes["versor:denoiseSeconds"] = static_cast<float>(*denoiseSeconds);
    }
    std::unique_ptr<AtomicFile> exr = writeExrUncommitted(exrPath, image, options);
    writePreviewIfAsked(exrPath, image, output);
    return exr;
}

}  // namespace versor
