// Normal maps: glTF's normalTexture, a tangent-space normal per texel in MikkTSpace's convention
// (the one Blender, Substance and glTF bake with, OpenGL's "Y up"):
//  - a texel (r, g, b) in [0, 1] stands for the tangent-space normal (2r - 1, 2g - 1, 2b - 1),
//    with x and y scaled by the map's `scale` (glTF's normalTexture.scale);
//  - +x is the direction of increasing u (the tangent T), +y of increasing v, which in Versor's
//    texture space (v up, texture.h) is up the image: the bitangent B = sign * cross(N, T), the
//    sign the tangent's handedness (tangent_generation.h), and +z the interpolated normal N;
//  - the shading normal is normalize(x T + y B + z N), T and B as interpolated, not normalized
//    (MikkTSpace's rule, so that a map matches the baker's interpolation).
// Where the mapped normal turns so far from the view that the mirror reflection of the view
// direction would go below the geometric surface, a path would find a black fringe (the BSDF's
// lobes point into the surface). As Cycles does ("ensure_valid_reflection"), the normal is then
// bent towards the geometric normal, in the plane of the two, just far enough that the
// reflection clears the surface; everywhere else it is left as the map gives it.
#pragma once

#include "renderer/geometry/triangle_mesh.h"
#include "renderer/image/texture_map.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec3.h"

namespace versor {

/// A normal map as a material uses it (linear data).
struct NormalMap {
    TextureMap map;
    /// glTF's normalTexture.scale: multiplies the tangent-space normal's x and y.
    float scale = 1.0f;
};

/// The tangent-space normal a texel stands for, x and y scaled by `scale` (not normalized).
inline Vec3f tangentSpaceNormal(const Rgb& texel, float scale) {
    return {(2.0f * texel.x - 1.0f) * scale, (2.0f * texel.y - 1.0f) * scale, 2.0f * texel.z - 1.0f};
}

/// The unit shading normal at a point whose unit interpolated normal is `shadingNormal` (in
/// geometricNormal's hemisphere, as Hit has it), world tangent `tangent` (InstancedScene::
/// worldTangent) and tangent-space normal `mapped`, seen from unit direction `wo` (towards the
/// viewer): in geometricNormal's hemisphere too, and bent as above so that wo's mirror reflection
/// stays on wo's side of the surface. shadingNormal itself where the map gives no direction (a
/// zero or non-finite result).
Vec3f mappedShadingNormal(const Vec3f& shadingNormal, const Vec3f& geometricNormal, const Vec3f& wo,
                          const VertexTangent& tangent, const Vec3f& mapped);

}  // namespace versor
