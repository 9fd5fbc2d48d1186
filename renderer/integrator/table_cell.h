// Where a value falls in a table of evenly spaced nodes: the lookups of the shipped albedo
// tables (ggx_albedo.cpp, dielectric_albedo.cpp) interpolate between the nodes it names.
#pragma once

#include <algorithm>
#include <cmath>

namespace versor {

/// The node below x in [0, 1] on n nodes and the fraction of the way to the next; NaN is 0.
struct TableCell {
    int index;
    float fraction;
};
inline TableCell tableCell(float x, int n) {
    const float scaled = std::clamp(std::isnan(x) ? 0.0f : x, 0.0f, 1.0f) * float(n - 1);
    const int index = std::min(int(scaled), n - 2);
    return {index, scaled - float(index)};
}

}  // namespace versor
