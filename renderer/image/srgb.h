// The sRGB transfer functions (IEC 61966-2-1), exactly as specified, piecewise: a linear
// segment near black and a 2.4 power above it. Used to decode 8/16-bit colour textures to
// linear; the encoding direction serves the tests (sRGB textures, and the codes the standard
// display view must give), as pictures are encoded by OpenColorIO (display_transform.h).
// Evaluated in double so that each float result is the correctly rounded value of the double
// computation, the same on every run.
#pragma once

#include <cmath>
#include <cstdint>

namespace versor {

/// sRGB-encoded value in [0, 1] -> linear (the EOTF). Inputs outside [0, 1] are clamped.
inline double srgbToLinear(double encoded) {
    if (!(encoded > 0.0)) return 0.0;  // also maps NaN to 0
    if (encoded >= 1.0) return 1.0;
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

/// Linear value in [0, 1] -> sRGB-encoded (the inverse EOTF). Inputs outside [0, 1] are
/// clamped, NaN gives 0.
inline double linearToSrgb(double linear) {
    if (!(linear > 0.0)) return 0.0;
    if (linear >= 1.0) return 1.0;
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

/// Linear value -> 8-bit sRGB code, rounding half up: floor(encoded * 255 + 0.5).
inline std::uint8_t linearToSrgb8(double linear) {
    return static_cast<std::uint8_t>(std::floor(linearToSrgb(linear) * 255.0 + 0.5));
}

}  // namespace versor
