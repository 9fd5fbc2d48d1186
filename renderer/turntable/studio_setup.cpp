#include "renderer/turntable/studio_setup.h"

#include <cmath>
#include <numbers>

#include "renderer/math/mat3.h"
#include "renderer/math/rotation_matrix.h"

namespace versor {

namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

// One light of the three-point set-up, in the camera's frame: azimuth from the camera's side of
// the pivot (+z) towards the image's right (+x), elevation above the pivot's horizontal plane,
// distance and sides in turning-sphere radii, and the irradiance it gives the pivot.
struct LightRecipe {
    const char* name;
    double azimuthDegrees;
    double elevationDegrees;
    double distance;
    double width;
    double depth;
    Rgb irradiance;
};

// Key high on the camera's left, a weaker fill low on its right for the shadow side, and a
// strip rim behind and above that outlines the silhouette against the dark background; slightly
// warm key, cool rim, as photographers set them.
constexpr LightRecipe kRecipes[] = {
    {"key light", -45, 45, 3.0, 1.6, 1.6, {3.0f, 2.85f, 2.6f}},
    {"fill light", 60, 15, 3.5, 2.0, 2.0, {0.85f, 0.9f, 0.95f}},
    {"rim light", 150, 50, 3.0, 2.0, 0.6, {2.2f, 2.4f, 2.8f}},
};

// How far the ground reaches, in turning-sphere radii: well beyond the lights, so its edge is
// dim (they fall off as 1 / D^2). Not much further: a disk hundreds of radii across renders
// with salt-and-pepper noise over the whole floor (measured at 200 radii, 32 spp).
constexpr double kGroundRadius = 25.0;

}  // namespace

Quaternion aimRectangle(const Vec3& direction) {
    const Vec3 y = normalize(direction);
    const Vec3 horizontal = cross(Vec3{0, 1, 0}, y);
    const Vec3 x = length(horizontal) > 1e-9 ? normalize(horizontal) : Vec3{1, 0, 0};
    // Columns x, y, x cross y: a right-handed orthonormal frame, so a proper rotation.
    return quaternionFromMatrix(Mat3::fromColumns(x, y, cross(x, y)));
}

StudioSetup studioSetup(const TurntableFraming& framing) {
    const double r = framing.radius;
    StudioSetup studio;
    studio.groundCentre = Vec3{0, framing.groundHeight, 0};
    studio.groundRadius = kGroundRadius * r;
    for (const LightRecipe& recipe : kRecipes) {
        const double azimuth = recipe.azimuthDegrees * kRadiansPerDegree;
        const double elevation = recipe.elevationDegrees * kRadiansPerDegree;
        StudioLight light;
        light.name = recipe.name;
        light.position =
            recipe.distance * r *
            Vec3{std::cos(elevation) * std::sin(azimuth), std::sin(elevation), std::cos(elevation) * std::cos(azimuth)};
        light.rotation = aimRectangle(-light.position);
        light.width = recipe.width * r;
        light.depth = recipe.depth * r;
        // E = L A / D^2 at the pivot, which the light faces: L = E D^2 / A, free of r.
        const float perIrradiance = float(recipe.distance * recipe.distance / (recipe.width * recipe.depth));
        light.radiance = recipe.irradiance * perIrradiance;
        studio.lights.push_back(light);
    }
    return studio;
}

}  // namespace versor
