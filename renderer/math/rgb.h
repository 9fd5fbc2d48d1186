// Colours: linear Rec.709 RGB in single precision. A colour is a Vec3f, so the vector
// operations apply; hadamard() multiplies colours component-wise.
#pragma once

#include "renderer/math/vec3.h"

namespace versor {

using Rgb = Vec3f;

/// Relative luminance of a linear Rec.709 colour (the Y of CIE XYZ).
constexpr float luminance(const Rgb& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

constexpr bool isBlack(const Rgb& c) { return c.x == 0.0f && c.y == 0.0f && c.z == 0.0f; }

}  // namespace versor
