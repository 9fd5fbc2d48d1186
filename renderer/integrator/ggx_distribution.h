// The isotropic GGX (Trowbridge-Reitz) microfacet distribution: normal density, Smith masking
// and shadowing (height-correlated), and sampling of the visible normals (Heitz 2018). Directions
// are in the local frame with the macro-normal +z; callers mirror directions into the upper
// hemisphere first. The BSDFs use it in float; the quadrature that makes the albedo tables
// (ggx_albedo_quadrature.cpp) evaluates the same formulas in double.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <numbers>

#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"
#include "renderer/sampling/warp.h"

namespace versor {

/// GGX with width alpha > 0 (alpha is the RMS slope scale; alpha = roughness^2 in Versor), in
/// float or double arithmetic T.
template <std::floating_point T>
class BasicGgxDistribution {
public:
    explicit BasicGgxDistribution(T alpha) : m_alpha(alpha), m_alpha2(alpha * alpha) {}

    /// The width parameter alpha.
    T alpha() const { return m_alpha; }

    /// D(h), the density of micronormal h per unit solid angle, projected: integral of
    /// D(h) cos theta_h over the hemisphere is 1. Written as
    ///   D = 1 / (pi alpha^2 (h_z^2 + (h_x^2 + h_y^2) / alpha^2)^2),
    /// which is the usual 1 / (pi alpha^2 cos^4 (1 + tan^2 / alpha^2)^2) without tan's blow-up
    /// at the horizon.
    T density(const Vector3<T>& h) const {
        if (h.z <= T(0)) return T(0);
        const T t = (h.x * h.x + h.y * h.y) / m_alpha2 + h.z * h.z;
        return T(1) / (std::numbers::pi_v<T> * m_alpha2 * t * t);
    }

    /// Smith's Lambda(w) = (sqrt(1 + alpha^2 tan^2 theta) - 1) / 2, written with
    /// sqrt(z^2 + alpha^2 (x^2 + y^2)) / |z| so that the horizon (z -> 0) gives +inf, not NaN.
    T lambda(const Vector3<T>& w) const {
        const T r2 = w.x * w.x + w.y * w.y;
        return T(0.5) * (std::sqrt(w.z * w.z + m_alpha2 * r2) / std::abs(w.z) - T(1));
    }

    /// Smith masking G1(w) = 1 / (1 + Lambda(w)).
    T maskingG1(const Vector3<T>& w) const { return maskingG1OfLambda(lambda(w)); }
    /// The same of a Lambda(w) computed once, for callers that need it again.
    static T maskingG1OfLambda(T lambdaW) { return T(1) / (T(1) + lambdaW); }

    /// Height-correlated masking-shadowing G2 = 1 / (1 + Lambda(wo) + Lambda(wi)) (Heitz 2014,
    /// "Understanding the Masking-Shadowing Function"); symmetric in its arguments.
    T maskingShadowingG2(const Vector3<T>& wo, const Vector3<T>& wi) const {
        return maskingShadowingG2(lambda(wo), wi);
    }
    /// The same with Lambda(wo) given, for callers that pair one wo with several wi.
    T maskingShadowingG2(T lambdaWo, const Vector3<T>& wi) const { return T(1) / (T(1) + lambdaWo + lambda(wi)); }

    /// Density of visible normals seen from wo (wo.z > 0): D_wo(h) = G1(wo) max(0, wo.h) D(h) / wo.z.
    T visibleNormalDensity(const Vector3<T>& wo, const Vector3<T>& h) const {
        return maskingG1(wo) * std::max(T(0), dot(wo, h)) * density(h) / wo.z;
    }

    /// A micronormal h distributed as visibleNormalDensity(wo, .) for wo.z > 0, by Heitz,
    /// "Sampling the GGX Distribution of Visible Normals" (JCGT 2018): stretch wo to the
    /// alpha = 1 configuration, sample the projected hemisphere there, unstretch. The disk is
    /// sampled with the concentric map instead of polar coordinates so that stratified u stays
    /// stratified.
    Vec3f sampleVisibleNormal(const Vec3f& wo, const Vec2f& u) const requires std::same_as<T, float> {
        const Vec3f vh = normalize(Vec3f{m_alpha * wo.x, m_alpha * wo.y, wo.z});
        const float lensq = vh.x * vh.x + vh.y * vh.y;
        const Vec3f t1 = lensq > 0.0f ? Vec3f{-vh.y, vh.x, 0.0f} * (1.0f / std::sqrt(lensq)) : Vec3f{1.0f, 0.0f, 0.0f};
        const Vec3f t2 = cross(vh, t1);
        const Vec2f disk = sampleUniformDiskConcentric(u);
        // Squash the disk's far half onto the projection of the visible hemisphere.
        const float s = 0.5f * (1.0f + vh.z);
        const float p1 = disk.x;
        const float p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * disk.y;
        const Vec3f nh = t1 * p1 + t2 * p2 + vh * std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2));
        return normalize(Vec3f{m_alpha * nh.x, m_alpha * nh.y, std::max(0.0f, nh.z)});
    }

private:
    T m_alpha;
    T m_alpha2;
};

using GgxDistribution = BasicGgxDistribution<float>;

/// w mirrored into the upper hemisphere: the opaque microfacet BSDFs are two-sided.
inline Vec3f mirroredToUpperHemisphere(const Vec3f& w) { return {w.x, w.y, std::abs(w.z)}; }

/// h = normalize(o + i), summed in double (exact for float inputs of similar size): at grazing wo
/// the x and y of o and i nearly cancel, and in float the lost digits would change D(h) of a
/// narrow lobe by tens of percent.
inline Vec3f reflectionHalfVector(const Vec3f& o, const Vec3f& i) { return Vec3f(normalize(Vec3(o) + Vec3(i))); }

}  // namespace versor
