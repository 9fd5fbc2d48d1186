// Numbers written on a command line as a comma-separated list ("0,1,0.2", " 0.2 , 0.3,1e-2"):
// one reading for every option that takes a vector or a colour (--axis, --background), so they
// accept and refuse the same texts.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace versor {

/// The decimal numbers of `text`, separated by commas, each optionally signed and with an
/// exponent, spaces around each allowed; nullopt if any part is not such a number (an empty
/// part, "nan", "0x1p3", a word). A number beyond the double range reads as +-infinity, for the
/// caller to refuse as it words it.
std::optional<std::vector<double>> parseNumberList(std::string_view text);

}  // namespace versor
