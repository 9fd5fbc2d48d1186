#include "renderer/integrator/normal_mapping.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace versor {
namespace {

// v scaled to unit length, or false when v is zero or not finite.
bool toUnit(const Vec3f& v, Vec3f& unit) {
    const float squared = dot(v, v);
    if (!(squared > 0.0f) || !(squared < std::numeric_limits<float>::infinity())) return false;
    unit = v * (1.0f / std::sqrt(squared));
    return true;
}

// Unit n, bent towards unit ng in their plane just far enough that wo's mirror reflection about
// it leaves the surface at least `threshold` (in cosine) above it; wo unit, on ng's side. The
// bent normal is (sqrt(1 - z^2), z) in the frame of x (n's part orthogonal to ng) and ng, and
// the reflection's height 2 (x wx + z wz) z - wz = t is a quadratic in z^2 with roots
// (c +- b) / 2a; squaring brought in spurious roots, so each is checked by the reflection it
// gives (the choice Cycles' ensure_valid_reflection makes).
Vec3f clearingNormal(const Vec3f& n, const Vec3f& ng, const Vec3f& wo) {
    const float wz = dot(wo, ng);
    const float t = std::min(0.9f * wz, 0.01f);
    if (dot(n * (2.0f * dot(n, wo)) - wo, ng) >= t) return n;
    Vec3f x;
    if (!toUnit(n - ng * dot(n, ng), x)) return ng;
    const float wx = dot(wo, x);
    const float a = wx * wx + wz * wz;
    const float b = std::sqrt(std::max(0.0f, wx * wx * (a - t * t)));
    const float c = wz * t + a;
    const float z1 = 0.5f * (c + b) / a, z2 = 0.5f * (c - b) / a;  // both squared heights
    const auto usable = [](float z2) { return z2 > 1e-5f && z2 <= 1.0f + 1e-5f; };
    const auto reflectionHeight = [&](float zz) {
        const float nx = std::sqrt(std::max(0.0f, 1.0f - zz)), nz = std::sqrt(zz);
        return 2.0f * (nx * wx + nz * wz) * nz - wz;
    };
    float zz;
    if (usable(z1) && usable(z2)) {
        const float r1 = reflectionHeight(z1), r2 = reflectionHeight(z2);
        // Both real: the shallower reflection that leaves the surface is the smaller bend.
        if (r1 >= 1e-5f && r2 >= 1e-5f)
            zz = r1 < r2 ? z1 : z2;
        else
            zz = r1 > r2 ? z1 : z2;
    } else if (usable(z1) || usable(z2)) {
        zz = usable(z1) ? z1 : z2;
    } else {
        return ng;
    }
    return x * std::sqrt(std::max(0.0f, 1.0f - zz)) + ng * std::sqrt(zz);
}

}  // namespace

Vec3f mappedShadingNormal(const Vec3f& shadingNormal, const Vec3f& geometricNormal, const Vec3f& wo,
                          const VertexTangent& tangent, const Vec3f& mapped) {
    const Vec3f& n = shadingNormal;
    // The tangent kept in n's plane (it is, to rounding, for generated tangents at a smooth
    // normal; a mesh shaded flat has them from its neighbouring faces too), its length kept.
    const Vec3f t = tangent.direction - n * dot(n, tangent.direction);
    const Vec3f b = cross(n, t) * tangent.sign;
    Vec3f perturbed;
    if (!toUnit(t * mapped.x + b * mapped.y + n * mapped.z, perturbed)) return n;
    // Bent on the side wo is on (opaque surfaces are shaded from either side), then returned to
    // the geometric normal's hemisphere.
    const bool back = dot(wo, geometricNormal) < 0.0f;
    const Vec3f side = back ? -geometricNormal : geometricNormal;
    Vec3f bent = clearingNormal(back ? -perturbed : perturbed, side, wo);
    if (!(dot(bent, side) > 0.0f)) bent = side;
    return back ? -bent : bent;
}

}  // namespace versor
