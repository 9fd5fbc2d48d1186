// Reading MTL material libraries: tinyobjloader's LoadMtl parses them (with every texture
// option), after a pass of our own rejects what it would read wrongly ("Kd 0.5 abc") and notes
// the line of each material.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "renderer/geometry/obj_material.h"

namespace versor {

/// The materials of the MTL file at `path`, in file order; `file` names it in messages (the path
/// as reached from the OBJ). Throws ObjError if the file cannot be read or a colour (Kd, Ks, Ke,
/// Ka, Tf) is not 1 or 3 finite numbers, Ns, Ni, d or Tr is not one, illum is not an integer, or
/// newmtl has no name. Reports tinyobjloader's warnings through versor::warn.
std::vector<ObjMaterial> readMtl(const std::filesystem::path& path, const std::string& file);

}  // namespace versor
