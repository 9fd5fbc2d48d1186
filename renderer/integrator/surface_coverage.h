// How much of what lies behind a surface it hides: glTF's alphaMode, alpha (baseColorFactor's
// fourth component, times the base colour texture's alpha) and alphaCutoff, and doubleSided.
// The path tracer never shades a surface a ray passes: MaterialHitFilter decides inside
// Embree's traversal whether each ray meets it at all (scenes/README.md says what each mode
// means).
#pragma once

#include <optional>

#include "renderer/image/texture_map.h"

namespace versor {

enum class AlphaMode {
    /// Every hit counts; alpha is ignored (glTF's OPAQUE, the default).
    Opaque,
    /// A hit counts where alpha >= alphaCutoff (glTF's MASK): cut-outs such as leaves or fences.
    Mask,
    /// A hit counts with probability alpha (glTF's BLEND, as stochastic transparency): a
    /// pixel's samples average the surface and what lies behind it in proportion alpha.
    Blend,
};

struct SurfaceCoverage {
    AlphaMode alphaMode = AlphaMode::Opaque;
    /// In [0, 1]; multiplied by alphaTexture's first channel where there is one, else by the
    /// base colour texture's alpha where there is one.
    float alpha = 1.0f;
    /// An alpha map of its own (linear data; MTL's map_d).
    std::optional<TextureMap> alphaTexture;
    /// In [0, 1]; only Mask reads it.
    float alphaCutoff = 0.5f;
    /// False: rays pass through the back face (the side its winding does not call front),
    /// every ray alike, camera, bounce and shadow rays.
    bool doubleSided = true;

    /// True when some ray may pass through the surface (it needs a hit filter).
    bool letsRaysThrough() const { return alphaMode != AlphaMode::Opaque || !doubleSided; }
};

}  // namespace versor
