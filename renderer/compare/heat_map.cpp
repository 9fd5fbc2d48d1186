#include "renderer/compare/heat_map.h"

#include <algorithm>
#include <cmath>

#include "renderer/image/png_writer.h"

namespace versor {

namespace {

// matplotlib's viridis at t = 0, 0.1, ..., 1 (entries 0, 26, 51, ..., 255 of its 256-entry
// table), sRGB-encoded. Linear interpolation between these stays within 1/255 of the table.
constexpr double kViridis[11][3] = {
    {0.267004, 0.004874, 0.329415}, {0.282623, 0.140926, 0.457517}, {0.253935, 0.265254, 0.529983},
    {0.206756, 0.371758, 0.553117}, {0.163625, 0.471133, 0.558148}, {0.127568, 0.566949, 0.550556},
    {0.134692, 0.658636, 0.517649}, {0.266941, 0.748751, 0.440573}, {0.477504, 0.821444, 0.318195},
    {0.741388, 0.873449, 0.149561}, {0.993248, 0.906157, 0.143936},
};

}  // namespace

std::array<std::uint8_t, 3> viridis(double t) {
    t = std::isnan(t) ? 1.0 : std::clamp(t, 0.0, 1.0);
    const double position = t * 10;
    const int i = std::min(int(position), 9);
    const double f = position - i;
    std::array<std::uint8_t, 3> rgb;
    for (int c = 0; c < 3; ++c) {
        const double v = kViridis[i][c] + f * (kViridis[i + 1][c] - kViridis[i][c]);
        rgb[c] = std::uint8_t(std::floor(255 * v + 0.5));
    }
    return rgb;
}

std::vector<std::uint8_t> heatMapRgb8(std::span<const float> ratios) {
    std::vector<std::uint8_t> pixels;
    pixels.reserve(ratios.size() * 3);
    for (const float ratio : ratios) {
        const std::array<std::uint8_t, 3> rgb = viridis(double(ratio) / kHeatMapTopRatio);
        pixels.insert(pixels.end(), rgb.begin(), rgb.end());
    }
    return pixels;
}

std::vector<float> shrinkRatios(std::span<const float> ratios, int width, int height, int maxSide, int& newWidth,
                                int& newHeight) {
    const int factor = std::max(1, (std::max(width, height) + maxSide - 1) / maxSide);
    newWidth = (width + factor - 1) / factor;
    newHeight = (height + factor - 1) / factor;
    std::vector<float> shrunk(std::size_t(newWidth) * std::size_t(newHeight), 0.0f);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            float& cell = shrunk[std::size_t(y / factor) * std::size_t(newWidth) + std::size_t(x / factor)];
            const float ratio = ratios[std::size_t(y) * std::size_t(width) + std::size_t(x)];
            cell = std::isnan(ratio) ? ratio : std::max(cell, ratio);
        }
    return shrunk;
}

void writeHeatMapPng(const std::string& path, std::span<const float> ratios, int width, int height) {
    writePng(path, width, height, 3, heatMapRgb8(ratios));
}

}  // namespace versor
