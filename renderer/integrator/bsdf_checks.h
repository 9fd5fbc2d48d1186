// Parameter checks and clamps shared by the BSDFs. The scene loader calls the check functions to
// report a bad material value as an error (which BSDF, which parameter, what range, what was
// found); the BSDF constructors clamp instead, because they also run per shading point on
// texture values (an HDR texel above 1 must not stop a render, nor a NaN texel poison it).
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/math/rgb.h"

namespace versor {

/// Throws versor::Error unless every channel of `value` is finite and in [0, 1].
inline void requireUnitColour(std::string_view bsdf, std::string_view parameter, const Rgb& value) {
    for (float c : {value.x, value.y, value.z})
        if (!(c >= 0.0f && c <= 1.0f))
            throw Error(fmt::format("{} BSDF: {} must have every channel in [0, 1], found ({}, {}, {})", bsdf,
                                    parameter, value.x, value.y, value.z));
}

/// x clamped to [lo, hi], with NaN mapped to `nanValue`.
inline float clampOr(float x, float lo, float hi, float nanValue) {
    return std::isnan(x) ? nanValue : std::clamp(x, lo, hi);
}

/// Every channel clamped to [0, 1]; NaN channels become 0 (absorb rather than invent light).
inline Rgb clampUnitColour(const Rgb& c) {
    return {clampOr(c.x, 0.0f, 1.0f, 0.0f), clampOr(c.y, 0.0f, 1.0f, 0.0f), clampOr(c.z, 0.0f, 1.0f, 0.0f)};
}

}  // namespace versor
