// A surface point's screen-space motion to the frames on either side, in pixels (x right, y
// down): where it is in each of them minus where it is in this one, as Cycles' vector pass gives
// it (toPrevious its first two components, toNext its last two). The film averages it into the
// motion AOV (renderer/film/film.h); renderer/render/motion_vectors.h computes it.
#pragma once

#include "renderer/math/vec2.h"

namespace versor {

struct ScreenMotion {
    Vec2f toPrevious;  ///< the point at frame - 1 minus the point now
    Vec2f toNext;      ///< the point at frame + 1 minus the point now
};

}  // namespace versor
