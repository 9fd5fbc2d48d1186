// The GGX albedo (ggx_albedo.h) computed by numerical integration, in double: what generates the
// shipped table and what its test checks it against.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "renderer/integrator/ggx_albedo.h"
#include "renderer/math/vec3.h"

namespace versor {

/// A and B at cos theta_o = cosTheta in [0, 1] and `roughness` in [0, 1], by the midpoint rule on
/// `steps` x `steps` cells of the microfacet normal's distribution (its CDF in theta_h, and
/// azimuth). At 1024 steps it differs from 4096 steps by at most 8.6e-6 (16 nodes from grazing
/// to normal incidence, roughness 1/31 to 1).
GgxAlbedo ggxAlbedoByQuadrature(double cosTheta, double roughness, int steps);

/// The quadrature's cells, shared by ggxAlbedoByQuadrature and the rough dielectric's: for each
/// of `steps` x `steps` cells of the microfacet normal h (uniform in s with the CDF of D(h) cos_h
/// in theta_h t = 1 - (1 - s)^4, and in the azimuth over half the circle, o lying at phi = 0)
/// with o.h > 0, calls cell(h, oDotH, dt, cosH), dt the cell's dt/ds. With that, D cos_h dw_h =
/// dt dphi / (2 pi), so a cell's share of the integral of D (o.h) / cos_o g(h) dw_h is
/// dt g oDotH / (o.z cosH) over steps^2 (the half circle doubled).
template <typename Cell>
void forEachHalfVectorCell(double alpha, int steps, const Vec3& o, Cell&& cell) {
    for (int ti = 0; ti < steps; ++ti) {
        const double s = (ti + 0.5) / steps;
        const double t = 1.0 - std::pow(1.0 - s, 4.0);
        const double dt = 4.0 * std::pow(1.0 - s, 3.0);
        const double cosH = std::sqrt((1.0 - t) / (1.0 - t + alpha * alpha * t));
        const double sinH = std::sqrt(std::max(0.0, 1.0 - cosH * cosH));
        for (int pi = 0; pi < steps; ++pi) {
            const double phi = std::numbers::pi * (pi + 0.5) / steps;
            const Vec3 h{sinH * std::cos(phi), sinH * std::sin(phi), cosH};
            const double oDotH = dot(o, h);
            if (!(oDotH > 0.0)) continue;
            cell(h, oDotH, dt, cosH);
        }
    }
}

/// The GGX alpha the BSDFs use for `roughness` > 0: roughness^2, at least
/// RoughConductorBsdf::kMinAlpha.
double ggxAlphaOf(double roughness);

}  // namespace versor
