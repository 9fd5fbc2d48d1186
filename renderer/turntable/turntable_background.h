// What the turntable's camera sees where neither the model nor the ground is (--background):
// the studio's own backdrop, a colour of the user's, or nothing (transparent, for compositing).
#pragma once

#include <string>

#include "renderer/math/rgb.h"

namespace versor {

struct TurntableBackground {
    enum class Kind {
        /// The studio's dark backdrop, or with --env the environment map itself.
        Studio,
        /// `color` (linear radiance), whatever lights the model.
        Color,
        /// Alpha 0 and black (premultiplied): the scene's environment hidden from the camera.
        Transparent,
    };
    Kind kind = Kind::Studio;
    Rgb color;
};

/// Reads --background's value: "transparent", three linear values "R,G,B" (each >= 0, as a
/// scene file's colours), or a hex colour "#RRGGBB" or "#RGB" in sRGB, as colour pickers and
/// Blender's hex field give it, decoded to linear. Throws UsageError naming --background, what
/// it expects and what it found.
TurntableBackground parseTurntableBackground(const std::string& text);

}  // namespace versor
