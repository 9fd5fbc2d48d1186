#include "renderer/turntable/contact_sheet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/image/image_reader.h"
#include "renderer/image/png_writer.h"

namespace versor {

namespace {

// The background between thumbnails: a dark neutral grey (sRGB code).
constexpr std::uint8_t kBackground = 28;

// The weights of the input samples 0..inSize-1 that output sample `out` of outSize covers: the
// interval [out, out + 1) * inSize / outSize, each input pixel weighted by its overlap.
struct Footprint {
    int first = 0;
    std::vector<double> weights;
};

std::vector<Footprint> footprints(int inSize, int outSize) {
    std::vector<Footprint> result(static_cast<std::size_t>(outSize));
    const double scale = double(inSize) / double(outSize);
    for (int o = 0; o < outSize; ++o) {
        const double begin = o * scale, end = (o + 1) * scale;
        Footprint& f = result[std::size_t(o)];
        f.first = int(std::floor(begin));
        const int last = std::min(inSize - 1, int(std::ceil(end)) - 1);
        for (int i = f.first; i <= last; ++i)
            f.weights.push_back((std::min(end, double(i + 1)) - std::max(begin, double(i))) / scale);
    }
    return result;
}

}  // namespace

std::vector<std::size_t> evenlySpaced(std::size_t count, std::size_t wanted) {
    if (wanted == 0 || wanted > count) wanted = count;
    std::vector<std::size_t> indices;
    for (std::size_t k = 0; k < wanted; ++k) indices.push_back(k * count / wanted);
    return indices;
}

ContactSheetLayout layoutContactSheet(std::size_t count, int frameWidth, int frameHeight,
                                      const ContactSheetOptions& options) {
    count = std::max<std::size_t>(count, 1);
    ContactSheetLayout layout;
    double best = 1e300;
    for (std::size_t columns = 1; columns <= count; ++columns) {
        const std::size_t rows = (count + columns - 1) / columns;
        const double aspect = double(columns * std::size_t(frameWidth)) / double(rows * std::size_t(frameHeight));
        // Near 3:2, and an empty cell costs about as much as a 10% worse aspect.
        const double cost = std::abs(std::log(aspect / 1.5)) + 0.1 * double(columns * rows - count);
        if (cost < best) {
            best = cost;
            layout.columns = int(columns);
            layout.rows = int(rows);
        }
    }
    const int room = std::max(1, (options.maxWidth - options.gutter * (layout.columns + 1)) / layout.columns);
    layout.thumbWidth = std::min(frameWidth, room);
    layout.thumbHeight = std::max(1, int(std::lround(double(frameHeight) * layout.thumbWidth / frameWidth)));
    layout.width = layout.columns * layout.thumbWidth + options.gutter * (layout.columns + 1);
    layout.height = layout.rows * layout.thumbHeight + options.gutter * (layout.rows + 1);
    return layout;
}

Image downscale(const Image& image, int width, int height) {
    const int channels = image.channelCount();
    const std::vector<Footprint> across = footprints(image.width(), width);
    const std::vector<Footprint> down = footprints(image.height(), height);
    // Rows first (width shrinks), then columns; the sums run in double.
    std::vector<double> rows(std::size_t(image.height()) * std::size_t(width) * std::size_t(channels));
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c) {
                double sum = 0;
                const Footprint& f = across[std::size_t(x)];
                for (std::size_t k = 0; k < f.weights.size(); ++k)
                    sum += f.weights[k] * image.at(f.first + int(k), y, c);
                rows[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)] =
                    sum;
            }
    Image result(width, height, image.channelNames());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c) {
                double sum = 0;
                const Footprint& f = down[std::size_t(y)];
                for (std::size_t k = 0; k < f.weights.size(); ++k)
                    sum += f.weights[k] * rows[(std::size_t(f.first + int(k)) * std::size_t(width) + std::size_t(x)) *
                                                   std::size_t(channels) +
                                               std::size_t(c)];
                result.at(x, y, c) = float(sum);
            }
    return result;
}

void layOverCheckerboard(Image& image) {
    const std::optional<int> alpha = image.findChannel("A");
    if (!alpha) return;
    const std::array<int, 3> rgb = image.rgbChannels();
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const float a = image.at(x, y, *alpha);
            if (a == 1.0f) continue;
            const float check = (x / kCheckerSize + y / kCheckerSize) % 2 == 0 ? 0.1f : 0.2f;
            for (const int c : rgb) image.at(x, y, c) += (1.0f - a) * check;
        }
}

ContactSheetResult writeContactSheet(const std::vector<std::string>& framePaths, const std::string& sheetPath,
                                     const ContactSheetOptions& options) {
    if (framePaths.empty()) throw Error(fmt::format("{}: a contact sheet needs at least one frame", sheetPath));
    ContactSheetResult result;
    result.shown = evenlySpaced(framePaths.size(), options.maxThumbnails);
    std::vector<std::uint8_t> sheet;
    int frameWidth = 0, frameHeight = 0;
    for (std::size_t cell = 0; cell < result.shown.size(); ++cell) {
        const std::string& path = framePaths[result.shown[cell]];
        const Image frame = readImage(path);
        if (cell == 0) {
            frameWidth = frame.width();
            frameHeight = frame.height();
            result.layout = layoutContactSheet(result.shown.size(), frameWidth, frameHeight, options);
            sheet.assign(std::size_t(result.layout.width) * std::size_t(result.layout.height) * 3, kBackground);
        } else if (frame.width() != frameWidth || frame.height() != frameHeight) {
            throw Error(fmt::format("{}: the frame is {}x{}, the sheet's first frame ({}) {}x{}", path, frame.width(),
                                    frame.height(), framePaths[result.shown[0]], frameWidth, frameHeight));
        }
        const ContactSheetLayout& layout = result.layout;
        Image small = downscale(frame, layout.thumbWidth, layout.thumbHeight);
        layOverCheckerboard(small);
        const std::vector<std::uint8_t> thumb =
            displayCodes8(toDisplay(small, options.display, DisplayAlpha::Drop).values);
        const int left = options.gutter + int(cell) % layout.columns * (layout.thumbWidth + options.gutter);
        const int top = options.gutter + int(cell) / layout.columns * (layout.thumbHeight + options.gutter);
        for (int y = 0; y < layout.thumbHeight; ++y)
            std::copy_n(thumb.begin() + std::ptrdiff_t(y) * layout.thumbWidth * 3, layout.thumbWidth * 3,
                        sheet.begin() + (std::ptrdiff_t(top + y) * layout.width + left) * 3);
    }
    writePng(sheetPath, result.layout.width, result.layout.height, 3, sheet);
    return result;
}

}  // namespace versor
