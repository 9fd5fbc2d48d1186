// Angles given in degrees, as users write them in scene files. Besides the unit conversions,
// sinCosDegrees reduces its argument in degrees, where multiples of 90 are exact, so that a
// 90 or 180 degree turn yields exact zeros and ones instead of cos(pi/2) = 6.1e-17.
#pragma once

#include <cmath>
#include <numbers>

namespace versor {

/// Degrees to radians. Dividing first keeps 90, 180 and 45 exact (pi/2, pi, pi/4).
constexpr double degreesToRadians(double degrees) { return degrees / 180.0 * std::numbers::pi; }

/// Radians to degrees; pi/2 and pi map to exactly 90 and 180.
constexpr double radiansToDegrees(double radians) { return radians / std::numbers::pi * 180.0; }

/// The sine and cosine of one angle.
struct SinCos {
    double sin = 0;  ///< sine of the angle
    double cos = 1;  ///< cosine of the angle
};

/// sin and cos of an angle in degrees: exact at every multiple of 90 degrees, correctly
/// rounded at the other multiples of 30 and 45 (sin 30 = 0.5, sin 45 = cos 45), and within an
/// ulp or so elsewhere. A non-finite angle gives NaNs; callers that take angles from users
/// check them first.
inline SinCos sinCosDegrees(double degrees) {
    // remainder() is exact, and so is r - 90 n (Sterbenz: r is within a factor 2 of 90 n), so
    // the only rounding is in sin and cos of the reduced angle in [-45, 45].
    const double r = std::remainder(degrees, 360.0);
    const double quadrant = std::nearbyint(r / 90.0);
    const double reduced = r - 90.0 * quadrant;
    double s, c;
    if (std::abs(reduced) == 45.0) {
        // sin(pi/4 rounded) is one ulp below the sine of 45 degrees; both are sqrt(1/2).
        s = std::copysign(std::sqrt(0.5), reduced);
        c = std::sqrt(0.5);
    } else if (std::abs(reduced) == 30.0) {
        s = std::copysign(0.5, reduced);  // exact, so 30, 60, 120, ... degrees are too
        c = std::sqrt(0.75);
    } else {
        const double x = degreesToRadians(reduced);
        s = std::sin(x);
        c = std::cos(x);
    }
    switch ((static_cast<int>(quadrant) % 4 + 4) % 4) {
        case 0: return {s, c};
        case 1: return {c, -s};   // sin(x + 90) = cos x, cos(x + 90) = -sin x
        case 2: return {-s, -c};  // a half turn negates both
        default: return {-c, s};  // x + 270 = x - 90
    }
}

}  // namespace versor
