#include "tools/denoise_command.h"

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/plural.h"
#include "renderer/core/run_inputs.h"
#include "renderer/core/seconds_since.h"
#include "renderer/core/usage_error.h"
#include "renderer/denoise/denoise_channels.h"
#include "renderer/denoise/denoised_file.h"
#include "renderer/denoise/nfor_denoiser.h"
#include "renderer/denoise/sequence_denoiser.h"
#include "renderer/image/exr_header_reader.h"
#include "renderer/image/image_reader.h"
#include "renderer/render/tile_scheduler.h"
#include "renderer/scene/scene_overrides.h"
#include "renderer/sequence/output_pattern.h"
#include "tools/interrupt.h"
#include "tools/number_range.h"
#include "tools/override_options.h"

namespace versor::tools {

CLI::App* DenoiseCommand::attach(CLI::App& app) {
    CLI::App* sub = app.add_subcommand(
        "denoise",
        "Denoise a frame rendered with --denoise again (its halfA/halfB, variance, albedo, normal and Z "
        "channels): R, G, B become the denoised colour, noisy.R/G/B keep the rendered one, every other channel "
        "and the header stay");
    sub->add_option("input", inputs, "The EXR frame to denoise (with --temporal: the frames, in any order)")
        ->required();
    sub->add_option("-o,--output", output,
                    "Where to write the denoised EXR (not the input itself); with --temporal a pattern whose "
                    "#### (or %04d) is each frame's number, e.g. clean/shot.####.exr")
        ->required()
        ->check(frameFileValidator(FrameFormats::ExrOnly));
    sub->add_flag("--temporal", temporal,
                  fmt::format("Denoise frames of one sequence rendered with --denoise-temporal each with its "
                              "neighbours (up to {} frames either side, by the frame numbers in their headers)",
                              kTemporalRadius));
    sub->add_option("--threads", threads, "Threads to use (0 = all)")->check(numberRange(0, kMaxThreadsOverride));
    sub->add_flag("-q,--quiet", quiet, "Print nothing but errors");
    return sub;
}

int DenoiseCommand::run() const {
    if (temporal) return runTemporal();
    if (inputs.size() != 1)
        throw UsageError(
            fmt::format("expected one frame to denoise, found {} (--temporal denoises a sequence)", inputs.size()));
    const std::string& input = inputs.front();
    const auto start = std::chrono::steady_clock::now();
    registerRunInput(input);
    const ExrHeader header = readExrHeader(input);
    const Image image = readImage(input);
    DenoiseSettings settings;
    settings.threads = resolveThreadCount(threads.value_or(0));
    DenoiseInput denoiseInput;
    try {
        denoiseInput = denoiseInputOf(image, settings.threads);
    } catch (const Error& e) {
        throw IoError(input, e.what());
    }
    const RgbPlanes denoised = denoiseFrame(denoiseInput, settings);
    const double seconds = secondsSince(start);
    writeDenoisedFrame(output, image, header, denoised, {std::string(kDenoiserName), seconds, std::nullopt},
                       settings.threads);
    if (!quiet) fmt::print(stderr, "versor: denoised {} in {:.2f} s: wrote {}\n", input, seconds, output);
    return 0;
}

int DenoiseCommand::runTemporal() const {
    const auto start = std::chrono::steady_clock::now();
    const OutputPattern pattern = [&] {
        try {
            return OutputPattern::parse(output, "--output");
        } catch (const Error& e) {
            throw UsageError(e.what());
        }
    }();
    if (!pattern.hasFramePlaceholder())
        throw UsageError(
            fmt::format("--output \"{}\": with --temporal, expected a pattern with #### (or %04d) for "
                        "each frame's number",
                        output));
    // The frames in the order of their numbers, each written to its number's file.
    std::vector<std::pair<int, std::string>> frames;
    for (const std::string& input : inputs) {
        registerRunInput(input);
        frames.emplace_back(frameNumberIn(readExrHeader(input), input), input);
    }
    std::sort(frames.begin(), frames.end());
    for (std::size_t i = 1; i < frames.size(); ++i)
        if (frames[i].first == frames[i - 1].first)
            throw UsageError(
                fmt::format("{} and {} are both frame {}", frames[i - 1].second, frames[i].second, frames[i].first));
    std::vector<std::string> in, out;
    for (const auto& [number, path] : frames) {
        in.push_back(path);
        out.push_back(pattern.framePath(number));
    }
    DenoiseSettings settings;
    settings.threads = resolveThreadCount(threads.value_or(0));
    SequenceDenoiseCallbacks callbacks;
    callbacks.cancelled = [&] { return installInterruptHandler().load(); };
    callbacks.frameDone = [&](const SequenceDenoisedFrame& frame, std::size_t count) {
        if (!quiet)
            fmt::print(stderr, "versor: denoised {} with its neighbours ({}/{}) in {:.2f} s: wrote {}\n",
                       in[frame.index], frame.index + 1, count, frame.seconds, frame.path);
    };
    if (!denoiseSequenceFiles(in, out, settings, callbacks)) {
        fmt::print(stderr, "versor: interrupted; the frames written are complete\n");
        return 130;
    }
    if (!quiet)
        fmt::print(stderr, "versor: denoised {} in {:.1f} s\n", plural(in.size(), "frame"), secondsSince(start));
    return 0;
}

}  // namespace versor::tools
