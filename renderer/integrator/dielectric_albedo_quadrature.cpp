#include "renderer/integrator/dielectric_albedo_quadrature.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "renderer/integrator/ggx_albedo_quadrature.h"
#include "renderer/integrator/ggx_distribution.h"

namespace versor {
namespace {

// fresnel.h's dielectricFresnel in double: the reflectance and cos theta_t at o.h = cosI.
struct Fresnel {
    double reflectance, cosT;
};
Fresnel fresnel(double cosI, double eta) {
    const double sin2T = (1.0 - cosI * cosI) / (eta * eta);
    if (sin2T >= 1.0) return {1.0, 0.0};
    const double cosT = std::sqrt(1.0 - sin2T);
    const double rPar = (eta * cosI - cosT) / (eta * cosI + cosT);
    const double rPerp = (cosI - eta * cosT) / (cosI + eta * cosT);
    return {0.5 * (rPar * rPar + rPerp * rPerp), cosT};
}

}  // namespace

double roughDielectricAlbedoByQuadrature(double cosTheta, double roughness, double eta, int steps) {
    // Smooth, the interface reflects F and refracts 1 - F, which counted eta^2 times is 1 - F.
    if (roughness == 0.0) return 1.0;
    const double mu = std::clamp(cosTheta, 0.0, 1.0);
    const Vec3 o{std::sqrt(std::max(0.0, 1.0 - mu * mu)), 0.0, std::max(mu, 1e-6)};
    const double alpha = ggxAlphaOf(roughness);
    const BasicGgxDistribution<double> ggx(alpha);
    // RoughDielectricLobe::sample's weights are G2 / G1(o) for a reflection and G2 / (G1(o) eta^2)
    // for a refraction, from a visible normal D_vis = G1(o) (o.h) D / cos_o: counted as above,
    // E = integral of D (o.h) / cos_o (F G2(o, i_r) + (1 - F) G2(o, i_t)) dw_h, over o.h > 0, with
    // the cells of ggxAlbedoByQuadrature (see there).
    double sum = 0.0;
    forEachHalfVectorCell(alpha, steps, o, [&](const Vec3& h, double oDotH, double dt, double cosH) {
        const Fresnel f = fresnel(oDotH, eta);
        double kept = 0.0;
        const Vec3 reflected = h * (2.0 * oDotH) - o;
        if (reflected.z > 0.0) kept += f.reflectance * ggx.maskingShadowingG2(o, reflected);
        if (f.reflectance < 1.0) {
            const Vec3 refracted = o * (-1.0 / eta) + h * (oDotH / eta - f.cosT);
            if (refracted.z < 0.0) kept += (1.0 - f.reflectance) * ggx.maskingShadowingG2(o, refracted);
        }
        sum += dt * kept * oDotH / (o.z * cosH);
    });
    return std::min(1.0, sum / (double(steps) * double(steps)));
}

}  // namespace versor
