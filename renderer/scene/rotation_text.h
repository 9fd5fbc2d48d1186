// A rotation written on the command line as a scene file writes one (scenes/README.md,
// "Rotations"), so that every form a scene takes works there too: `[x, y, z, w]`,
// `{"axis": [1, 0, 0], "angle": 90}`, `{"euler": [90, 0, 0], "order": "XYZ"}`.
#pragma once

#include <string>

#include "renderer/math/quaternion.h"

namespace versor {

/// The unit quaternion `text` writes. Throws SceneError (its message and JSON pointer name what
/// is wrong, the display name `name` stands for the text's origin, e.g. "--rotate").
Quaternion parseRotationText(std::string text, std::string name);

}  // namespace versor
