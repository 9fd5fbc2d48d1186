// The GGX albedo (ggx_albedo.h) computed by numerical integration, in double: what generates the
// shipped table and what its test checks it against.
#pragma once

#include "renderer/integrator/ggx_albedo.h"

namespace versor {

/// A and B at cos theta_o = cosTheta in [0, 1] and `roughness` in [0, 1], by the midpoint rule on
/// `steps` x `steps` cells of the microfacet normal's distribution (its CDF in theta_h, and
/// azimuth). At 1024 steps it differs from 4096 steps by at most 8.6e-6 (16 nodes from grazing
/// to normal incidence, roughness 1/31 to 1).
GgxAlbedo ggxAlbedoByQuadrature(double cosTheta, double roughness, int steps);

/// The GGX alpha the BSDFs use for `roughness` > 0: roughness^2, at least
/// RoughConductorBsdf::kMinAlpha.
double ggxAlphaOf(double roughness);

}  // namespace versor
