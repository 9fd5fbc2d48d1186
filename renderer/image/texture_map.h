// A texture as a material uses it: the shared texture, how to sample it (wrap mode, filter) and
// a transform of the texture coordinates, KHR_texture_transform's offset, rotation and scale.
// Many maps may share one Texture (one file, loaded once) with different settings.
#pragma once

#include <memory>

#include "renderer/image/texture.h"
#include "renderer/math/vec2.h"

namespace versor {

/// Where a material reads its textures: the surface's texture coordinates and the width, in
/// those coordinates, of the patch of surface the lookup stands for (0: a point, the full-size
/// image; see Texture::lookup).
struct TexturePoint {
    Vec2f uv;
    float footprint = 0.0f;
};

/// KHR_texture_transform: uv' = T * R * S * uv, scale first, then a rotation, then the offset.
/// The numbers mean what they mean in glTF, whose texture space has its origin at the image's
/// TOP-left with v down (Versor's has v up, texture.h): the transform is applied to (u, 1 - v)
/// and the result turned back, so a glTF's extension copies over unchanged. The rotation turns
/// the coordinates counter-clockwise in glTF's space (the image clockwise), as the extension's
/// example reads: u' = cos r u + sin r v, v' = -sin r u + cos r v.
class TextureTransform {
public:
    /// The identity.
    TextureTransform() = default;
    /// offset in texture widths, rotation in degrees, scale per axis (any finite numbers).
    TextureTransform(const Vec2& offset, double rotationDegrees, const Vec2& scale);

    /// True for the identity (the default): apply() then returns its argument to the bit.
    bool isIdentity() const { return m_identity; }
    /// The transformed coordinates of `uv`, in Versor's convention.
    Vec2f apply(const Vec2f& uv) const;
    /// How much the transform scales lengths in texture space on average: sqrt(|det|), the
    /// factor a footprint is multiplied by.
    float lengthScale() const { return m_lengthScale; }

private:
    bool m_identity = true;
    // The affine map in glTF's space: u' = m00 u + m01 v + tu, v' = m10 u + m11 v + tv.
    double m_00 = 1, m_01 = 0, m_10 = 0, m_11 = 1, m_tu = 0, m_tv = 0;
    float m_lengthScale = 1.0f;
};

/// A texture with its sampling and transform; the texture is never null.
struct TextureMap {
    std::shared_ptr<const Texture> texture;
    TextureSampling sampling;
    TextureTransform transform;

    /// The four channels at `point`.
    Rgba lookup(const TexturePoint& point) const {
        if (transform.isIdentity()) return texture->lookup(point.uv, sampling, point.footprint);
        return texture->lookup(transform.apply(point.uv), sampling, point.footprint * transform.lengthScale());
    }
};

}  // namespace versor
