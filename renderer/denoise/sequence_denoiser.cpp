#include "renderer/denoise/sequence_denoiser.h"

#include <chrono>
#include <deque>
#include <optional>

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include "renderer/core/error.h"
#include "renderer/core/seconds_since.h"
#include "renderer/denoise/denoise_channels.h"
#include "renderer/denoise/denoised_file.h"
#include "renderer/denoise/nfor_denoiser.h"
#include "renderer/denoise/temporal_filter.h"
#include "renderer/image/exr_header_reader.h"
#include "renderer/image/image_reader.h"

namespace versor {

namespace {

// One file of the sequence, read and denoised by itself.
struct LoadedFrame {
    std::size_t index = 0;  // in the inputs
    int number = 0;         // the header's frame number
    ExrHeader header;
    Image image;
    SequenceFrame frame;
    double seconds = 0;  // denoising it by itself
};

LoadedFrame load(const std::string& path, std::size_t index, const DenoiseSettings& settings) {
    LoadedFrame loaded{index, 0, readExrHeader(path), readImage(path), {}, 0};
    loaded.number = frameNumberIn(loaded.header, path);
    DenoiseInput input;
    try {
        loaded.frame.motion = frameMotionOf(loaded.image);
        input = denoiseInputOf(loaded.image, settings.threads);
    } catch (const Error& e) {
        throw IoError(path, e.what());
    }
    const auto start = std::chrono::steady_clock::now();
    loaded.frame.width = input.width;
    loaded.frame.height = input.height;
    loaded.frame.denoised = denoiseFrameWithError(input, settings);
    loaded.seconds = secondsSince(start);
    return loaded;
}

}  // namespace

int frameNumberIn(const ExrHeader& header, const std::string& path) {
    const auto number = header.attributes.find("frame");
    if (number == header.attributes.end() || !std::holds_alternative<int>(number->second))
        throw IoError(path, "no integer \"frame\" attribute in its header (a frame written by versor render has one)");
    return std::get<int>(number->second);
}

bool denoiseSequenceFiles(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
                          const DenoiseSettings& settings, const SequenceDenoiseCallbacks& callbacks) {
    if (inputs.size() != outputs.size())
        throw Error(fmt::format("{} frames to denoise but {} outputs", inputs.size(), outputs.size()));
    tbb::task_arena arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic);
    // The frames read and still needed: from kTemporalRadius before the next one to write to
    // kTemporalRadius after it.
    std::deque<LoadedFrame> window;
    std::size_t nextToRead = 0;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        if (callbacks.cancelled && callbacks.cancelled()) return false;
        while (nextToRead < inputs.size() && nextToRead <= i + std::size_t(kTemporalRadius)) {
            window.push_back(load(inputs[nextToRead], nextToRead, settings));
            const LoadedFrame& first = window.front();
            const LoadedFrame& last = window.back();
            if (last.image.width() != first.image.width() || last.image.height() != first.image.height())
                throw IoError(inputs[last.index],
                              fmt::format("its {} x {} pixels differ from the {} x {} of {}, in the same sequence",
                                          last.image.width(), last.image.height(), first.image.width(),
                                          first.image.height(), inputs[first.index]));
            ++nextToRead;
        }
        while (window.front().index + std::size_t(kTemporalRadius) < i) window.pop_front();
        const auto start = std::chrono::steady_clock::now();
        // The centre and its neighbours as far as the frame numbers run on one by one.
        std::size_t centre = 0;
        while (window[centre].index != i) ++centre;
        std::size_t first = centre, last = centre;
        while (first > 0 && window[first - 1].number + 1 == window[first].number) --first;
        while (last + 1 < window.size() && window[last + 1].number == window[last].number + 1) ++last;
        const std::string frameRange = fmt::format("{}-{}", window[first].number, window[last].number);
        std::vector<const SequenceFrame*> frames;
        for (std::size_t k = first; k <= last; ++k) frames.push_back(&window[k].frame);
        const RgbPlanes denoised = arena.execute([&] { return temporalFilter(frames, centre - first); });
        const double seconds = window[centre].seconds + secondsSince(start);
        const DenoiseRecord record{std::string(kTemporalDenoiserName), seconds, frameRange};
        const Image written = writeDenoisedFrame(outputs[i], window[centre].image, window[centre].header, denoised,
                                                 record, arena.max_concurrency());
        if (callbacks.frameDone) callbacks.frameDone({i, outputs[i], &written, seconds}, inputs.size());
    }
    return true;
}

}  // namespace versor
