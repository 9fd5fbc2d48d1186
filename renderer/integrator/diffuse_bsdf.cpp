#include "renderer/integrator/diffuse_bsdf.h"

#include "renderer/integrator/bsdf_checks.h"

namespace versor {

DiffuseBsdf::DiffuseBsdf(const Rgb& albedo) : m_albedo(clampUnitColour(albedo)) {}

void DiffuseBsdf::checkAlbedo(const Rgb& albedo) { requireUnitColour("diffuse", "albedo", albedo); }

}  // namespace versor
