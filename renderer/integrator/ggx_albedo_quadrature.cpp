#include "renderer/integrator/ggx_albedo_quadrature.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "renderer/integrator/ggx_distribution.h"
#include "renderer/integrator/rough_conductor_bsdf.h"

namespace versor {

double ggxAlphaOf(double roughness) { return std::max(roughness * roughness, double(RoughConductorBsdf::kMinAlpha)); }

GgxAlbedo ggxAlbedoByQuadrature(double cosTheta, double roughness, int steps) {
    const double mu = std::clamp(cosTheta, 0.0, 1.0);
    if (roughness == 0.0) {
        // A mirror: h is the normal, o.h = mu.
        const double w = std::pow(1.0 - mu, 5.0);
        return {float(1.0 - w), float(w)};
    }
    // At exactly grazing incidence the albedo is the limit from above.
    const Vec3 o{std::sqrt(std::max(0.0, 1.0 - mu * mu)), 0.0, std::max(mu, 1e-6)};
    const double alpha = ggxAlphaOf(roughness);
    const BasicGgxDistribution<double> ggx(alpha);
    // E = integral of D G2 F (o.h) / cos_o dw_h: with t the CDF of D(h) cos_h in theta_h
    // (tan^2 theta_h = alpha^2 t / (1 - t)) and phi the azimuth, D cos_h dw_h = dt dphi / (2 pi).
    // The integrand is even in phi (o lies at phi = 0): half the circle, doubled. Near grazing
    // incidence it concentrates on the steepest microfacets (t -> 1), so the cells are taken
    // uniform in s with t = 1 - (1 - s)^4, dt = 4 (1 - s)^3 ds.
    double a = 0.0, b = 0.0;
    forEachHalfVectorCell(alpha, steps, o, [&](const Vec3& h, double oDotH, double dt, double cosH) {
        const Vec3 i = h * (2.0 * oDotH) - o;
        if (!(i.z > 0.0)) return;
        const double value = dt * ggx.maskingShadowingG2(o, i) * oDotH / (o.z * cosH);
        const double w = std::pow(1.0 - oDotH, 5.0);
        a += value * (1.0 - w);
        b += value * w;
    });
    // Each cell is (1 / steps) in s and (pi / steps) in phi, doubled, over 2 pi.
    const double cell = 1.0 / (double(steps) * double(steps));
    return {float(std::min(1.0, a * cell)), float(std::min(1.0, b * cell))};
}

}  // namespace versor
