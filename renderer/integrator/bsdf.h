// The BSDF the integrator sees: a closed set of BSDF types held by value in a std::variant, so
// shading allocates nothing and dispatch is a jump table rather than a virtual call through a
// heap pointer. Adding a type means adding it to Bsdf::Variant; every call site stays the same.
#pragma once

#include <cstddef>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include "renderer/integrator/bsdf_sample.h"
#include "renderer/integrator/diffuse_bsdf.h"
#include "renderer/integrator/principled_bsdf.h"
#include "renderer/integrator/rough_conductor_bsdf.h"
#include "renderer/integrator/smooth_dielectric_bsdf.h"

namespace versor {

class BsdfFromWo;

/// Any of Versor's BSDFs. All directions are in the local shading frame (normal = +z) and point
/// AWAY from the surface: wo towards the viewer (the previous path vertex), wi towards the light.
///
/// Contract shared by every type:
///  - eval(wo, wi) = f(wo, wi) |cos theta_i|, zero for delta lobes;
///  - pdf(wo, wi) = solid-angle density with which sample(wo, ...) returns wi (zero for delta);
///  - sample(wo, u1, u2) -> BsdfSample with weight = f |cos theta_i| / pdf (for non-delta
///    samples, eval / pdf), or nothing when no direction carries energy (wo in the tangent
///    plane, a reflection below the horizon);
///  - no NaN or infinity for any unit wo, wi, including grazing (z = 0) and normal (z = 1).
class Bsdf {
public:
    using Variant = std::variant<DiffuseBsdf, RoughConductorBsdf, SmoothDielectricBsdf, PrincipledBsdf>;

    /// Wraps one of the BSDF types (implicit, so `Bsdf b = DiffuseBsdf(albedo);` reads naturally).
    template <typename T>
    requires(!std::is_same_v<std::remove_cvref_t<T>, Bsdf> && std::is_constructible_v<Variant, T>) Bsdf(T bsdf)
        : m_bsdf(std::move(bsdf)) {}

    /// f(wo, wi) |cos theta_i| (see the class contract).
    Rgb eval(const Vec3f& wo, const Vec3f& wi) const {
        return visitInline([&](const auto& b) { return b.eval(wo, wi); });
    }
    /// Solid-angle density of sample() returning wi.
    float pdf(const Vec3f& wo, const Vec3f& wi) const {
        return visitInline([&](const auto& b) { return b.pdf(wo, wi); });
    }
    /// u1 picks among lobes (glass: reflect or refract), u2 the direction within a lobe.
    std::optional<BsdfSample> sample(const Vec3f& wo, float u1, const Vec2f& u2) const {
        return visitInline([&](const auto& b) { return b.sample(wo, u1, u2); });
    }
    /// Which kinds of lobes the wrapped BSDF has.
    BsdfFlags flags() const {
        return visitInline([](const auto& b) { return b.flags(); });
    }
    /// The colour for the albedo AOV (diffuse albedo, conductor F0, white for glass).
    Rgb albedo() const {
        return visitInline([](const auto& b) { return b.albedo(); });
    }

    /// The BSDF from one wo, as the shading step (shading_step.h) calls it; `wo` and this Bsdf
    /// must outlive the result.
    BsdfFromWo from(const Vec3f& wo) const;

    /// The concrete BSDF, for code that needs its parameters.
    const Variant& variant() const { return m_bsdf; }

private:
    // std::visit as a chain of index tests, which GCC inlines into the path tracer; its jump
    // table through an out-of-line function cost the turntable 0.3% of its instructions once
    // there were four types.
    template <std::size_t I = 0, typename Fn>
    auto visitInline(const Fn& fn) const
        -> decltype(fn(std::declval<const std::variant_alternative_t<0, Variant>&>())) {
        if constexpr (I + 1 == std::variant_size_v<Variant>) {
            return fn(*std::get_if<I>(&m_bsdf));
        } else {
            if (m_bsdf.index() == I) return fn(*std::get_if<I>(&m_bsdf));
            return visitInline<I + 1>(fn);
        }
    }

    Variant m_bsdf;
};

/// A Bsdf's eval, pdf and sample from one direction wo: a shading point calls them all with the
/// same wo, and the principled BSDF's values of wo alone (its albedo-table lookups, lobe choice
/// and coat share) then are computed once instead of in each call. The other types take wo as
/// they are.
class BsdfFromWo {
public:
    BsdfFromWo(const Bsdf& bsdf, const Vec3f& wo)
        : m_bsdf(bsdf), m_wo(wo), m_principled(std::get_if<PrincipledBsdf>(&bsdf.variant())),
          m_principledFromWo(m_principled ? m_principled->from(wo) : PrincipledBsdf::FromWo{}) {}

    BsdfFlags flags() const { return m_bsdf.flags(); }
    Rgb eval(const Vec3f& wi) const {
        return m_principled ? m_principled->eval(m_principledFromWo, wi) : m_bsdf.eval(m_wo, wi);
    }
    float pdf(const Vec3f& wi) const {
        return m_principled ? m_principled->pdf(m_principledFromWo, wi) : m_bsdf.pdf(m_wo, wi);
    }
    std::optional<BsdfSample> sample(float u1, const Vec2f& u2) const {
        return m_principled ? m_principled->sample(m_principledFromWo, u1, u2) : m_bsdf.sample(m_wo, u1, u2);
    }

private:
    const Bsdf& m_bsdf;
    const Vec3f& m_wo;
    const PrincipledBsdf* m_principled;
    PrincipledBsdf::FromWo m_principledFromWo;  // only where m_principled
};

inline BsdfFromWo Bsdf::from(const Vec3f& wo) const { return {*this, wo}; }

}  // namespace versor
