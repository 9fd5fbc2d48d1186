#include "renderer/integrator/rough_dielectric_lobe.h"

#include <cmath>

#include "renderer/integrator/dielectric_albedo.h"
#include "renderer/integrator/fresnel.h"

namespace versor {

Vec3f RoughDielectricLobe::refractionHalfVector(const Vec3f& o, const Vec3f& i) const {
    // Summed in double, as reflectionHalfVector: o and eta i nearly cancel at grazing angles.
    const Vec3 sum = Vec3(o) + Vec3(i) * double(m_eta);
    if (!(dot(sum, sum) > 0.0)) return {};
    Vec3f h(normalize(sum));
    if (h.z < 0.0f) h = -h;
    // A refraction crosses the micro-surface: o in front of it, i behind.
    if (!(dot(o, h) > 0.0f && dot(i, h) < 0.0f)) return {};
    return h;
}

std::optional<RoughDielectricLobe::Refraction> RoughDielectricLobe::refraction(const Vec3f& o, const Vec3f& i) const {
    if (!(i.z < 0.0f)) return std::nullopt;
    const Vec3f h = refractionHalfVector(o, i);
    if (h.z == 0.0f) return std::nullopt;
    const float oDotH = dot(o, h), iDotH = dot(i, h);
    return Refraction{h, oDotH, iDotH, 1.0f - dielectricFresnel(oDotH, m_eta).reflectance, iDotH + oDotH / m_eta};
}

float RoughDielectricLobe::eval(const Vec3f& o, const Vec3f& i) const {
    return singleScattering(o, i) / roughDielectricAlbedo(o.z, m_ggx.alpha(), m_eta);
}

float RoughDielectricLobe::singleScattering(const Vec3f& o, const Vec3f& i) const {
    if (i.z > 0.0f) {
        const Vec3f h = reflectionHalfVector(o, i);
        const float f = dielectricFresnel(dot(o, h), m_eta).reflectance;
        // F D G2 / (4 cos_o), as the conductor's.
        return f * m_ggx.density(h) * m_ggx.maskingShadowingG2(o, i) / (4.0f * o.z);
    }
    const std::optional<Refraction> r = refraction(o, i);
    if (!r) return 0.0f;
    // (1 - F) D G2 |i.h| |o.h| / (|cos_i| cos_o denominator^2) / eta^2, times |cos_i|.
    return r->transmitted * m_ggx.density(r->h) * m_ggx.maskingShadowingG2(o, i) * (-r->iDotH) * r->oDotH /
           (o.z * r->denominator * r->denominator * m_eta * m_eta);
}

float RoughDielectricLobe::pdf(const Vec3f& o, const Vec3f& i) const {
    if (i.z > 0.0f) {
        const Vec3f h = reflectionHalfVector(o, i);
        const float f = dielectricFresnel(dot(o, h), m_eta).reflectance;
        // The visible normals' density times the reflection's Jacobian 1 / (4 o.h), times F.
        return f * m_ggx.maskingG1(o) * m_ggx.density(h) / (4.0f * o.z);
    }
    const std::optional<Refraction> r = refraction(o, i);
    if (!r) return 0.0f;
    return r->transmitted * m_ggx.visibleNormalDensity(o, r->h) * (-r->iDotH) / (r->denominator * r->denominator);
}

std::optional<Vec3f> RoughDielectricLobe::sample(const Vec3f& o, float uLobe, const Vec2f& u2) const {
    const Vec3f h = m_ggx.sampleVisibleNormal(o, u2);
    const float oDotH = dot(o, h);
    if (!(oDotH > 0.0f)) return std::nullopt;
    const DielectricFresnel fresnel = dielectricFresnel(oDotH, m_eta);
    if (uLobe < fresnel.reflectance) {
        const Vec3f i = h * (2.0f * oDotH) - o;
        if (!(i.z > 0.0f)) return std::nullopt;
        return i;
    }
    // Snell about h: the part of o along the micro-surface shrinks by 1 / eta and flips.
    const Vec3f i = o * (-1.0f / m_eta) + h * (oDotH / m_eta - fresnel.cosThetaT);
    if (!(i.z < 0.0f)) return std::nullopt;
    return i;
}

}  // namespace versor
