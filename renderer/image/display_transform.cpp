#include "renderer/image/display_transform.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <iterator>
#include <sstream>

#include <OpenColorIO/OpenColorIO.h>
#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/image/versor_ocio_config.h"

namespace OCIO = OCIO_NAMESPACE;

namespace versor {

namespace {

// Where the compiled-in config came from, for every message about it.
constexpr std::string_view kConfigName = "renderer/image/ocio/versor.ocio (compiled into versor)";

// The half-float maximum: larger values (and +infinity) are white in both views, and OCIO's
// ACES transforms are not made for values near the float maximum.
constexpr float kLargestInput = 65504.0f;

constexpr const char* kDisplay = "sRGB";

// The config of `text`, validated, with the display and both views. Throws Error naming `name`.
OCIO::ConstConfigRcPtr loadConfig(std::string_view text, std::string_view name) {
    OCIO::ConstConfigRcPtr config;
    try {
        std::istringstream stream{std::string(text)};
        config = OCIO::Config::CreateFromStream(stream);
        config->validate();
    } catch (const std::exception& e) {
        throw Error(fmt::format("{}: not a usable OpenColorIO config: {}", name, e.what()));
    }
    for (const std::string_view view : kDisplayViewNames) {
        bool found = false;
        for (int i = 0; i < config->getNumViews(kDisplay); ++i) found = found || view == config->getView(kDisplay, i);
        if (!found) throw Error(fmt::format("{}: the display \"{}\" has no view \"{}\"", name, kDisplay, view));
    }
    return config;
}

// One CPU processor per view, made on first use and shared: OCIO processors are safe to apply
// from several threads at once.
OCIO::ConstCPUProcessorRcPtr makeProcessor(DisplayView view) {
    const OCIO::ConstConfigRcPtr config = loadConfig(shippedOcioConfig(), kConfigName);
    try {
        OCIO::DisplayViewTransformRcPtr transform = OCIO::DisplayViewTransform::Create();
        transform->setSrc(OCIO::ROLE_SCENE_LINEAR);
        transform->setDisplay(kDisplay);
        transform->setView(std::string(displayViewName(view)).c_str());
        return config->getProcessor(transform)->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_DEFAULT);
    } catch (const std::exception& e) {
        throw Error(fmt::format("{}: cannot make the \"{}\" view: {}", kConfigName, displayViewName(view), e.what()));
    }
}

const OCIO::ConstCPUProcessorRcPtr& processor(DisplayView view) {
    static const OCIO::ConstCPUProcessorRcPtr standard = makeProcessor(DisplayView::Standard);
    static const OCIO::ConstCPUProcessorRcPtr filmic = makeProcessor(DisplayView::Filmic);
    return view == DisplayView::Standard ? standard : filmic;
}

float saneInput(float v) { return std::isnan(v) ? 0.0f : std::clamp(v, -kLargestInput, kLargestInput); }

template <typename Code>
std::vector<Code> quantise(std::span<const float> values, double top) {
    std::vector<Code> codes(values.size());
    std::transform(values.begin(), values.end(), codes.begin(), [top](float v) {
        const double clamped = v > 0.0f ? std::min(double(v), 1.0) : 0.0;  // NaN gives 0
        return static_cast<Code>(std::floor(clamped * top + 0.5));
    });
    return codes;
}

}  // namespace

std::string_view shippedOcioConfig() { return kVersorOcioConfig; }

void checkOcioConfig(std::string_view text, std::string_view name) { loadConfig(text, name); }

std::string_view displayViewName(DisplayView view) { return kDisplayViewNames[static_cast<int>(view)]; }

std::optional<DisplayView> parseDisplayView(std::string_view name) {
    for (std::size_t i = 0; i < std::size(kDisplayViewNames); ++i)
        if (kDisplayViewNames[i] == name) return static_cast<DisplayView>(i);
    return std::nullopt;
}

DisplayPixels toDisplay(const Image& image, const DisplayOptions& options, DisplayAlpha alpha) {
    if (!std::isfinite(options.exposure))
        throw Error(fmt::format("exposure must be a finite number of stops, got {}", options.exposure));
    const std::array<int, 3> rgb = image.rgbChannels();
    const int alphaChannel = alpha == DisplayAlpha::Keep ? image.findChannel("A").value_or(-1) : -1;
    const bool withAlpha = alphaChannel >= 0;
    const auto scale = static_cast<float>(std::exp2(options.exposure));

    const std::size_t pixels = std::size_t(image.width()) * std::size_t(image.height());
    std::vector<float> colour(pixels * 3);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(image.width()) + std::size_t(x);
            const float a = withAlpha ? image.at(x, y, alphaChannel) : 1.0f;
            for (int c = 0; c < 3; ++c) {
                const float premultiplied = image.at(x, y, rgb[std::size_t(c)]);
                const float straight = !withAlpha ? premultiplied : a > 0.0f ? premultiplied / a : 0.0f;
                colour[i * 3 + std::size_t(c)] = saneInput(saneInput(straight) * scale);
            }
        }
    if (pixels > 0) {
        OCIO::PackedImageDesc desc(colour.data(), image.width(), image.height(), 3);
        processor(options.view)->apply(desc);
    }

    DisplayPixels result;
    result.width = image.width();
    result.height = image.height();
    result.channels = withAlpha ? 4 : 3;
    if (!withAlpha) {
        result.values = std::move(colour);
        return result;
    }
    result.values.resize(pixels * 4);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(image.width()) + std::size_t(x);
            std::copy_n(colour.begin() + std::ptrdiff_t(i * 3), 3, result.values.begin() + std::ptrdiff_t(i * 4));
            result.values[i * 4 + 3] = std::clamp(saneInput(image.at(x, y, alphaChannel)), 0.0f, 1.0f);
        }
    return result;
}

std::vector<std::uint8_t> displayCodes8(std::span<const float> values) { return quantise<std::uint8_t>(values, 255.0); }

std::vector<std::uint16_t> displayCodes16(std::span<const float> values) {
    return quantise<std::uint16_t>(values, 65535.0);
}

}  // namespace versor
