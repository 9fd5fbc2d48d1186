// Writing a scene document as text a person can read and edit: what fits on a line stays on
// one line (vectors, small objects), the rest is indented, and numbers are printed to 12
// significant digits so that 0.1 + 0.2 reads 0.3 and a camera position is not 17 digits of
// noise. The turntable's scene file is meant to be tweaked by hand.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace versor {

/// `document` as JSON text ending in a newline: a value whose one-line form fits in
/// `lineWidth` columns (counting its indentation) is written on one line, others are broken
/// into one member or element per line, indented by 2. Floating-point numbers are written with
/// "%.12g" (-0 as 0); the caller guarantees they are finite. Key order is kept.
std::string formatSceneJson(const nlohmann::ordered_json& document, int lineWidth = 100);

}  // namespace versor
