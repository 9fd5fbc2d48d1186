// The rough dielectric's directional albedo (dielectric_albedo.h) computed by numerical
// integration, in double: what generates the shipped table and what its test checks it against.
#pragma once

namespace versor {

/// The single-scattering albedo of RoughDielectricLobe at cos theta_o = cosTheta in [0, 1],
/// `roughness` in [0, 1] and relative index eta (> 1 entering, < 1 leaving), counting refractions
/// eta^2 times (dielectric_albedo.h): the midpoint rule on `steps` x `steps` cells of the
/// microfacet normal's distribution, as ggxAlbedoByQuadrature.
double roughDielectricAlbedoByQuadrature(double cosTheta, double roughness, double eta, int steps);

}  // namespace versor
