// Which sampler slot (PixelSampler's dimension) each random number of a path comes from. Part
// of the image (see PixelSampler's determinism contract), and shared by the scalar shading and
// the eight-lane kernel, which must draw the same numbers.
#pragma once

#include <cstdint>

namespace versor {

/// Sampler slots a path uses: the frame renderer owns slots below kFirstPathSlot (pixel jitter,
/// lens, shutter time); shading point d starts at kFirstPathSlot + d * kSlotsPerShadingPoint.
inline constexpr std::uint32_t kFirstPathSlot = 3;
inline constexpr std::uint32_t kSlotsPerShadingPoint = 4;

/// The slots of one shading point, from its first: the light choice and the point on the
/// light (one 2D sample, see LightSampler::sample), the BSDF's lobe choice (1D) and direction
/// (2D), the roulette (1D).
inline constexpr std::uint32_t kLightSlot = 0;
inline constexpr std::uint32_t kLobeSlot = 1;
inline constexpr std::uint32_t kDirectionSlot = 2;
inline constexpr std::uint32_t kRouletteSlot = 3;
static_assert(kRouletteSlot + 1 == kSlotsPerShadingPoint);

/// The first slot of shading point `depth` (0: the camera ray's hit).
constexpr std::uint32_t firstSlotOfShadingPoint(int depth) {
    return kFirstPathSlot + static_cast<std::uint32_t>(depth) * kSlotsPerShadingPoint;
}

}  // namespace versor
