// Where a frame falls among a track's keys: the segment between two keys it is in and how far
// through it, found one way for every track (rotation, vector, and the great-arc meter that must
// agree with the rotation track to the bit).
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>

namespace versor {

/// Keys `first` and `first + 1` of a track, and the fraction of the way from one to the other.
struct KeySegment {
    std::size_t first = 0;
    double fraction = 0;
};

/// The segment of `keys` (at least two, with strictly increasing `frame`s) that holds `frame`:
/// the last key at or before it and (frame - f[i]) / (f[i + 1] - f[i]), which is exactly 0 at
/// f[i] and stays in [0, 1] (rounding is monotonic). Before the first key it is {0, 0}, at or
/// after the last {size - 2, 1}: the track holds its end keys there.
template <typename Key>
KeySegment keySegmentAt(std::span<const Key> keys, double frame) {
    if (frame <= keys.front().frame) return {0, 0.0};
    if (frame >= keys.back().frame) return {keys.size() - 2, 1.0};
    const auto next =
        std::upper_bound(keys.begin(), keys.end(), frame, [](double f, const Key& key) { return f < key.frame; });
    const std::size_t i = static_cast<std::size_t>(next - keys.begin()) - 1;
    return {i, (frame - keys[i].frame) / (keys[i + 1].frame - keys[i].frame)};
}

/// The cubic Hermite basis at u in [0, 1] that the smooth and cubic-spline tracks share:
/// p(u) = (1 - h01) p0 + h10 L m0 + h01 p1 + h11 L m1 for a segment of length L with tangents
/// m0 leaving p0 and m1 arriving at p1 (h00 = 1 - h01 is left to the caller, which may lerp).
struct HermiteBasis {
    double h01, h10, h11;
};

inline HermiteBasis hermiteBasis(double u) {
    const double u2 = u * u, u3 = u2 * u;
    return {3.0 * u2 - 2.0 * u3, u3 - 2.0 * u2 + u, u3 - u2};
}

}  // namespace versor
