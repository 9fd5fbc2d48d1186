// What a camera ray that hit a shadow catcher reports (scenes/README.md, "shadow_catcher"). Here,
// below both the integrator that traces the ray and the film that turns it into alpha, so that
// neither includes the other.
#pragma once

#include "renderer/math/rgb.h"

namespace versor {

/// A camera sample's shadow catcher hit: what the camera sees behind the catcher, and one
/// estimate of the light arriving at the hit (luminance of irradiance) with occluders and
/// without them. The film takes the ratio of the pixel's sums, not of each sample's.
struct ShadowCatch {
    bool caught = false;
    Rgb background;
    float lit = 0.0f;
    float unshadowed = 0.0f;
};

}  // namespace versor
