#include "tools/denoise_command.h"

#include <chrono>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/run_inputs.h"
#include "renderer/core/seconds_since.h"
#include "renderer/denoise/denoise_channels.h"
#include "renderer/denoise/denoised_file.h"
#include "renderer/denoise/nfor_denoiser.h"
#include "renderer/image/exr_header_reader.h"
#include "renderer/image/image_reader.h"
#include "renderer/render/tile_scheduler.h"
#include "renderer/scene/scene_overrides.h"
#include "tools/number_range.h"
#include "tools/override_options.h"

namespace versor::tools {

CLI::App* DenoiseCommand::attach(CLI::App& app) {
    CLI::App* sub = app.add_subcommand(
        "denoise",
        "Denoise a frame rendered with --denoise again (its halfA/halfB, variance, albedo, normal and Z "
        "channels): R, G, B become the denoised colour, noisy.R/G/B keep the rendered one, every other channel "
        "and the header stay");
    sub->add_option("input", input, "The EXR frame to denoise")->required();
    sub->add_option("-o,--output", output, "Where to write the denoised EXR (not the input itself)")
        ->required()
        ->check(frameFileValidator(FrameFormats::ExrOnly));
    sub->add_option("--threads", threads, "Threads to use (0 = all)")->check(numberRange(0, kMaxThreadsOverride));
    sub->add_flag("-q,--quiet", quiet, "Print nothing but errors");
    return sub;
}

int DenoiseCommand::run() const {
    const auto start = std::chrono::steady_clock::now();
    registerRunInput(input);
    const ExrHeader header = readExrHeader(input);
    const Image image = readImage(input);
    DenoiseInput denoiseInput;
    try {
        denoiseInput = denoiseInputOf(image);
    } catch (const Error& e) {
        throw IoError(input, e.what());
    }
    DenoiseSettings settings;
    settings.threads = resolveThreadCount(threads.value_or(0));
    const RgbPlanes denoised = denoiseFrame(denoiseInput, settings);
    const double seconds = secondsSince(start);
    writeDenoisedFrame(output, image, header, denoised, {std::string(kDenoiserName), seconds, std::nullopt},
                       settings.threads);
    if (!quiet) fmt::print(stderr, "versor: denoised {} in {:.2f} s: wrote {}\n", input, seconds, output);
    return 0;
}

}  // namespace versor::tools
