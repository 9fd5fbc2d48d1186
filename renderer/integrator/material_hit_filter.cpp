#include "renderer/integrator/material_hit_filter.h"

#include <variant>

#include "renderer/sampling/hash.h"
#include "renderer/sampling/sobol.h"

namespace versor {

bool MaterialHitFilter::isNeededBy(const Material& material) {
    const auto* principled = std::get_if<PrincipledMaterial>(&material.model);
    return principled && principled->coverage.letsRaysThrough();
}

bool MaterialHitFilter::keeps(const CandidateHit& candidate) const noexcept {
    // Every instance of a filtered prototype comes here, opaque slots included.
    const PrincipledMaterial* principled = m_materials.shading(candidate.instance, candidate.materialSlot).passable;
    if (!principled) return true;
    const SurfaceCoverage& coverage = principled->coverage;
    if (candidate.backFace && !coverage.doubleSided) return false;
    if (coverage.alphaMode == AlphaMode::Opaque) return true;
    float alpha = coverage.alpha;
    if (coverage.alphaTexture || principled->baseColorTexture) {
        const Vec2f uv = m_scene.textureCoordinates(candidate.instance, candidate.primitive, candidate.barycentrics);
        alpha *= coverage.alphaTexture ? coverage.alphaTexture->lookup({uv, 0.0f}).r
                                       : principled->baseColorTexture->lookup({uv, 0.0f}).a;
    }
    if (coverage.alphaMode == AlphaMode::Mask) return alpha >= coverage.alphaCutoff;
    return blendDraw(candidate) < alpha;
}

float MaterialHitFilter::blendDraw(const CandidateHit& candidate) {
    const RayKey& key = candidate.key;
    std::uint64_t h = hashCombine(key.pixel, (std::uint64_t(key.sample) << 32) | key.segment);
    h = hashCombine(h, (std::uint64_t(candidate.instance) << 33) | (std::uint64_t(candidate.primitive) << 1) |
                           (candidate.shadowRay ? 1u : 0u));
    return fixedToUnitFloat(std::uint32_t(h >> 32));
}

}  // namespace versor
