// How much float precision an object keeps where the scene puts it. Embree traces in single
// precision, so a vertex's world coordinates are rounded to the float spacing at their magnitude:
// an object 1e-3 across at 1e3 from the origin spans only about 16 representable values, its
// facets collapse and its shading turns to speckles. The loader warns about such objects rather
// than rendering them silently.
#pragma once

#include "renderer/geometry/bounds3f.h"
#include "renderer/math/mat4.h"

namespace versor {

/// Below this many bits across an object (its extent over the float spacing at its largest
/// coordinate) the loader warns. At 12 bits the ray offset (256 ulps) is 1/16 of the object
/// and vertex rounding moves its facets by 1/4096 of its size.
inline constexpr double kMinPrecisionBits = 12;

/// log2 of the largest side of `objectBounds` placed by worldFromObject (its world box) over the
/// float spacing at that box's largest coordinate magnitude; +infinity for an object at the
/// origin whose coordinates are all zero.
double precisionBitsAcross(const Bounds3f& objectBounds, const Mat4& worldFromObject);

}  // namespace versor
