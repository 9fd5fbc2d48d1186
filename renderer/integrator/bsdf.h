// The BSDF the integrator sees: a closed set of BSDF types held by value in a std::variant, so
// shading allocates nothing and dispatch is a jump table rather than a virtual call through a
// heap pointer. Adding a type means adding it to Bsdf::Variant; every call site stays the same.
#pragma once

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
        return std::visit([&](const auto& b) { return b.eval(wo, wi); }, m_bsdf);
    }
    /// Solid-angle density of sample() returning wi.
    float pdf(const Vec3f& wo, const Vec3f& wi) const {
        return std::visit([&](const auto& b) { return b.pdf(wo, wi); }, m_bsdf);
    }
    /// u1 picks among lobes (glass: reflect or refract), u2 the direction within a lobe.
    std::optional<BsdfSample> sample(const Vec3f& wo, float u1, const Vec2f& u2) const {
        return std::visit([&](const auto& b) { return b.sample(wo, u1, u2); }, m_bsdf);
    }
    /// Which kinds of lobes the wrapped BSDF has.
    BsdfFlags flags() const {
        return std::visit([](const auto& b) { return b.flags(); }, m_bsdf);
    }
    /// The colour for the albedo AOV (diffuse albedo, conductor F0, white for glass).
    Rgb albedo() const {
        return std::visit([](const auto& b) { return b.albedo(); }, m_bsdf);
    }

    /// The concrete BSDF, for code that needs its parameters.
    const Variant& variant() const { return m_bsdf; }

private:
    Variant m_bsdf;
};

}  // namespace versor
