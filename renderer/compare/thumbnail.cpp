#include "renderer/compare/thumbnail.h"

#include <algorithm>

#include "renderer/image/display_transform.h"
#include "renderer/image/png_encoder.h"

namespace versor {

Image shrinkColour(const Image& image, int maxSide) {
    const std::array<int, 3> channels = image.rgbChannels();
    const int factor = std::max(1, (std::max(image.width(), image.height()) + maxSide - 1) / maxSide);
    const int width = (image.width() + factor - 1) / factor, height = (image.height() + factor - 1) / factor;
    Image shrunk(width, height, {"R", "G", "B"});
    std::vector<int> counts(std::size_t(width) * std::size_t(height), 0);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            for (int c = 0; c < 3; ++c) shrunk.at(x / factor, y / factor, c) += image.at(x, y, channels[c]);
            ++counts[std::size_t(y / factor) * std::size_t(width) + std::size_t(x / factor)];
        }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                shrunk.at(x, y, c) /= float(counts[std::size_t(y) * std::size_t(width) + std::size_t(x)]);
    return shrunk;
}

std::vector<unsigned char> colourThumbnailPng(const Image& image, int maxSide) {
    const Image shrunk = shrinkColour(image, maxSide);
    // The default (filmic) view at exposure 0, as the preview PNGs: thumbnails are for telling
    // images apart at a glance, and a highlight clipped flat would hide the difference.
    const DisplayPixels display = toDisplay(shrunk, {}, DisplayAlpha::Drop);
    return encodePng(shrunk.width(), shrunk.height(), 3, displayCodes8(display.values), PngCompression::Small);
}

std::string base64(std::span<const unsigned char> bytes) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string text;
    text.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t b0 = bytes[i], b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0,
                            b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const std::uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
        text += kAlphabet[(triple >> 18) & 63];
        text += kAlphabet[(triple >> 12) & 63];
        text += i + 1 < bytes.size() ? kAlphabet[(triple >> 6) & 63] : '=';
        text += i + 2 < bytes.size() ? kAlphabet[triple & 63] : '=';
    }
    return text;
}

}  // namespace versor
