// Texture level of detail from ray cones (Akenine-Moller et al. 2019, "Texture Level of Detail
// Strategies for Real-Time Ray Tracing", Ray Tracing Gems ch. 20): every camera ray stands for
// a cone whose spread is the angle of one pixel (Camera::pixelSpreadAngle). Its width grows by
// distance * spread along each segment of the path, so at a hit it is the sum over the path so
// far. The spread is kept as it is at bounces (the paper's curvature term is left out): after a
// rough bounce the true footprint is wider, so textures seen that way are filtered less than
// they could be, never more - sharper, not blurred.
//
// At a hit the cone's cross-section of width w covers w / |cos| of a surface met at angle
// acos|cos| to its normal, and the triangle maps world lengths to texture lengths by
// sqrt(uv area / world area) (InstancedScene::uvLengthPerWorldLength): the footprint in uv is
// their product, the paper's eq. 34 before the log2 of the texture's size, which
// Texture::lookup takes.
#pragma once

#include <algorithm>
#include <cmath>

namespace versor {

/// Below this cosine the footprint stops growing: at grazing angles the footprint is long and
/// thin, and an isotropic filter as wide as its length would blur the texture to its average.
inline constexpr float kMinFootprintCosine = 0.1f;

/// The width in texture space of a cone `coneWidth` wide meeting a surface at `cosine` (of the
/// angle between the ray and the surface normal, either sign) whose triangle has
/// `uvLengthPerWorldLength`.
inline float textureFootprint(float coneWidth, float cosine, float uvLengthPerWorldLength) {
    return coneWidth / std::max(std::abs(cosine), kMinFootprintCosine) * uvLengthPerWorldLength;
}

}  // namespace versor
