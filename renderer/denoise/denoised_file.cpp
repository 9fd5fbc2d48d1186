#include "renderer/denoise/denoised_file.h"

#include <fmt/format.h>

#include "renderer/denoise/denoise_channels.h"
#include "renderer/image/exr_writer.h"

namespace versor {

Image writeDenoisedFrame(const std::string& path, const Image& frame, const ExrHeader& header,
                         const RgbPlanes& denoised, const DenoiseRecord& record, int threads) {
    ExrWriteOptions options;
    options.attributes = header.attributes;
    options.attributes["versor:denoiser"] = record.denoiser;
    options.attributes["versor:denoiseSeconds"] = static_cast<float>(record.seconds);
    if (record.frames)
        options.attributes["versor:denoiseFrames"] = *record.frames;
    else
        options.attributes.erase("versor:denoiseFrames");
    options.compression = header.compression;
    options.channelPixelTypes = header.channelPixelTypes;
    // noisy.R/G/B are new in a frame denoised for the first time: stored as its colour was.
    for (const char* channel : {"R", "G", "B"})
        if (const auto type = header.channelPixelTypes.find(channel); type != header.channelPixelTypes.end())
            options.channelPixelTypes.emplace(fmt::format("noisy.{}", channel), type->second);
    options.threads = threads;
    Image written = withDenoisedColour(frame, denoised, threads);
    writeExr(path, written, options);
    return written;
}

}  // namespace versor
