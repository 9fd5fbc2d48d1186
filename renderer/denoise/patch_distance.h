// How alike two pixels' neighbourhoods are in the guide image: the non-local-means distance of
// Rousselle, Knaus and Zwicker ("Robust denoising using feature and color information", 2013),
// which NFOR weights its regressions with. Per channel, for pixels p and q with guide colours
// g and variances v (of the guide's own estimate),
//     d = ((g_p - g_q)^2 - (v_p + min(v_p, v_q))) / (v_p + v_q),
// the squared difference less what noise alone gives it, in units of that noise, capped at
// kMaxPixelDistance; averaged over the three channels and then over the patch of
// (2 patchRadius + 1)^2 pairs around p and q. Where both variances are 0 (noise-free pixels)
// d is 0 for equal colours and the cap otherwise, so no constant sets a brightness scale: a
// frame rendered 1000 times brighter gets the same distances.
#pragma once

#include <array>
#include <vector>

#include "renderer/denoise/padded_planes.h"
#include "renderer/denoise/pixel_distance.h"

namespace versor {

/// The guide's planes in a PaddedPlanes: colour R, G, B, then their variances.
inline constexpr int kGuidePlanes = 6;

/// A block of regression centres: the pixels (xs[i], ys[j]) of a tile.
struct CentreBlock {
    std::vector<int> xs;
    std::vector<int> ys;
    std::size_t size() const { return xs.size() * ys.size(); }
};

/// The patch distance from each centre of `block` to each pixel of its window, every offset
/// (dx, dy) with |dx|, |dy| <= windowRadius (including those past the image's edge, whose
/// pixels the caller skips): distances[(j * xs.size() + i) * offsets + (dy + R) * (2R + 1) +
/// (dx + R)] for centre (xs[i], ys[j]), offsets = (2R + 1)^2. The guide's border must be at
/// least windowRadius + patchRadius.
void blockPatchDistances(const PaddedPlanes& guide, const CentreBlock& block, int windowRadius, int patchRadius,
                         std::vector<float>& distances);

/// The same distances for centres anywhere in a region (pixel coordinates, in any order), into
/// distances[i * offsets + offset] for centres[i]: bit-identical to what blockPatchDistances
/// gives a centre at the same pixel. The work is that of every pixel the centres' patches
/// cover, so centres close together (along an edge) share it.
void scatteredPatchDistances(const PaddedPlanes& guide, const std::vector<std::array<int, 2>>& centres,
                             int windowRadius, int patchRadius, std::vector<float>& distances);

}  // namespace versor
