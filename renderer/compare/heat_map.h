// The difference heat-map: each pixel's error, as a ratio to what the verdict allows (see
// differenceRatios() and StatisticalResult::ratios), through viridis, the perceptually uniform
// colour map of matplotlib (van der Walt and Smith, CC0). Ratio 0 (no difference) is viridis'
// dark violet, ratio 1 (exactly at the threshold) its middle teal, 2 and above its yellow: so
// the pixels that fail are the bright half of the map, whatever the threshold.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace versor {

/// The ratio shown as the colour map's top (yellow); every larger ratio saturates there.
inline constexpr double kHeatMapTopRatio = 2.0;

/// Viridis at t in [0, 1] (clamped; NaN counts as 1) as 8-bit sRGB.
std::array<std::uint8_t, 3> viridis(double t);

/// Interleaved 8-bit RGB pixels of the heat-map of `ratios` (one per pixel, rows from the top).
std::vector<std::uint8_t> heatMapRgb8(std::span<const float> ratios);

/// `ratios` (width x height) reduced so that its longer side is at most `maxSide`, keeping
/// each block's LARGEST ratio: a single failing pixel stays visible in a thumbnail.
std::vector<float> shrinkRatios(std::span<const float> ratios, int width, int height, int maxSide, int& newWidth,
                                int& newHeight);

/// Writes the heat-map of `ratios` as an 8-bit PNG at `path`, atomically. Throws IoError.
void writeHeatMapPng(const std::string& path, std::span<const float> ratios, int width, int height);

}  // namespace versor
