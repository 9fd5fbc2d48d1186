// Parameter checks shared by the BSDF constructors, so that every bad material value is reported
// the same way: which BSDF, which parameter, what range, what was found.
#pragma once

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

}  // namespace versor
