#include "renderer/image/texture_map.h"

#include <cmath>

#include "renderer/math/degrees.h"

namespace versor {

TextureTransform::TextureTransform(const Vec2& offset, double rotationDegrees, const Vec2& scale)
    : m_identity(offset == Vec2{0, 0} && rotationDegrees == 0.0 && scale == Vec2{1, 1}) {
    const SinCos r = sinCosDegrees(rotationDegrees);
    // R * S: the columns of R scaled.
    m_00 = r.cos * scale.x;
    m_01 = r.sin * scale.y;
    m_10 = -r.sin * scale.x;
    m_11 = r.cos * scale.y;
    m_tu = offset.x;
    m_tv = offset.y;
    m_lengthScale = float(std::sqrt(std::abs(scale.x * scale.y)));
}

Vec2f TextureTransform::apply(const Vec2f& uv) const {
    if (m_identity) return uv;
    const double u = uv.x, v = 1.0 - double(uv.y);  // into glTF's space, v down
    const double tu = m_00 * u + m_01 * v + m_tu;
    const double tv = m_10 * u + m_11 * v + m_tv;
    return {float(tu), float(1.0 - tv)};
}

}  // namespace versor
