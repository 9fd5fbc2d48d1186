// Numbers as a person writes them in a table: a fixed number of decimals with the trailing
// zeros dropped (0.5, 1, 0.707107), and never "-0" for a value that is zero or rounds to it.
#pragma once

#include <string>

namespace versor::tools {

/// `value` rounded to `decimals` places, trailing zeros (and a bare point) dropped; a value
/// that rounds to zero is "0", whatever its sign. Non-finite values print as fmt prints them.
std::string readableNumber(double value, int decimals);

/// readableNumber, padded to line up at the decimal point in a column: `integerWidth`
/// characters for the sign and integer digits, then the point and `decimals` places, where the
/// dropped zeros (and a dropped point) are spaces.
std::string alignedNumber(double value, int decimals, int integerWidth);

/// `value` with -0 made 0, for JSON, where nlohmann prints -0.0 as it is.
inline double withoutNegativeZero(double value) { return value == 0 ? 0.0 : value; }

}  // namespace versor::tools
