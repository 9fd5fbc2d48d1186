// exp(-x) for x >= 0, written so that a loop over floats vectorises (no call, no branch), for
// the denoiser's tens of millions of weights: std::exp is a call per value. Relative error below
// 2e-7 on [0, 87], 0 beyond (where exp(-x) is below the smallest normal float). The same
// arithmetic in every lane and build, so weights are bit-identical whether the compiler
// vectorised the loop or not (-ffp-contract=off: no fused multiply-adds either way).
#pragma once

#include <bit>
#include <cstdint>

namespace versor {

inline float negativeExp(float x) {
    constexpr float kLog2e = 1.44269504088896341f;
    // ln 2 in two parts, so that x - n ln 2 is exact for the n that occur.
    constexpr float kLn2High = 0.693359375f;
    constexpr float kLn2Low = -2.12194440e-4f;
    const float clamped = x < 87.0f ? x : 87.0f;
    // exp(-x) = 2^-n * exp(r), n = round(x log2 e), |r| <= ln 2 / 2.
    const float n = static_cast<float>(static_cast<std::int32_t>(clamped * kLog2e + 0.5f));
    const float r = (n * kLn2High - clamped) + n * kLn2Low;
    // Cephes' minimax polynomial of exp on [-ln 2 / 2, ln 2 / 2].
    float p = 1.9875691500e-4f;
    p = p * r + 1.3981999507e-3f;
    p = p * r + 8.3334519073e-3f;
    p = p * r + 4.1665795894e-2f;
    p = p * r + 1.6666665459e-1f;
    p = p * r + 5.0000001201e-1f;
    const float expR = (p * r) * r + r + 1.0f;
    const float scale = std::bit_cast<float>(static_cast<std::int32_t>((127 - static_cast<std::int32_t>(n)) << 23));
    return x < 87.0f ? expR * scale : 0.0f;
}

}  // namespace versor
