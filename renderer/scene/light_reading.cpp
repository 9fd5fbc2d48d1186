// The "lights" array of a scene file: point, spot and directional lights (scenes/README.md,
// "lights").
#include <numbers>

#include <fmt/format.h>

#include "renderer/scene/scene_reading.h"

namespace versor {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// An isotropic light of power P has intensity P / (4 pi); a spot light too, as in Blender,
// whose spot lamp is a point lamp masked by its cone (the cone does not concentrate the power).
const double kWattsToIntensity = 1.0 / (4.0 * std::numbers::pi);

// A point or spot light's intensity (W/sr) from exactly one of "intensity" and "power" (watts,
// a number or [r, g, b]; I = P / (4 pi), see kWattsToIntensity).
Rgb readIntensityOrPower(const JsonNode& light, std::string_view what) {
    const std::optional<JsonNode> intensity = light.optional("intensity");
    const std::optional<JsonNode> power = light.optional("power");
    if (intensity && power) throw power->keyError("give either \"intensity\" or \"power\", not both");
    if (intensity) return readColor(*intensity, false);
    if (!power) throw light.error(fmt::format("a {} needs \"intensity\" (W/sr) or \"power\" (W)", what));
    Vec3 watts;
    if (power->isNumber()) {
        const double w = power->nonNegativeNumber();
        watts = {w, w, w};
    } else {
        watts = Vec3(readColor(*power, false));
    }
    return Rgb(watts * kWattsToIntensity);
}

// A unit direction from a non-zero [x, y, z].
Vec3 readDirection(const JsonNode& light, std::string_view expected) {
    const JsonNode direction = light.required("direction");
    const Vec3 d = direction.vec3(expected);
    if (length(d) == 0.0) throw direction.error("a light direction must not be the zero vector");
    return normalize(d);
}

void readSpotLight(Scene& scene, const JsonNode& light) {
    light.allowKeys({"type", "position", "direction", "intensity", "power", "cone_angle", "blend", "inner_cone_angle"});
    SpotLightSettings spot;
    spot.position = light.required("position").vec3();
    spot.direction = readDirection(light, "a direction [x, y, z] the light points in");
    spot.intensity = readIntensityOrPower(light, "spot light");
    const double outer = light.required("cone_angle").number(1e-3, 90.0);
    const std::optional<JsonNode> blend = light.optional("blend");
    const std::optional<JsonNode> inner = light.optional("inner_cone_angle");
    if (blend && inner) throw inner->keyError("give either \"blend\" or \"inner_cone_angle\", not both");
    // Blender's default blend.
    double innerDegrees = outer * (1.0 - 0.15);
    if (blend) innerDegrees = outer * (1.0 - blend->number(0.0, 1.0));
    if (inner) innerDegrees = inner->number(0.0, outer);
    spot.outerAngle = radians(outer);
    spot.innerAngle = radians(innerDegrees);
    scene.spotLights.push_back(spot);
}

}  // namespace

void readLights(Scene& scene, const JsonNode& lights) {
    for (const JsonNode light : lights.elements()) {
        enum class Type { Point, Spot, Directional };
        const Type type = light.required("type").enumeration<Type>(
            {{"point", Type::Point}, {"spot", Type::Spot}, {"directional", Type::Directional}});
        if (type == Type::Point) {
            light.allowKeys({"type", "position", "intensity", "power"});
            scene.pointLights.push_back(
                {light.required("position").vec3(), readIntensityOrPower(light, "point light")});
        } else if (type == Type::Spot) {
            readSpotLight(scene, light);
        } else {
            light.allowKeys({"type", "direction", "irradiance", "angular_diameter"});
            DirectionalLightSettings sun;
            sun.direction = readDirection(light, "a direction [x, y, z] the light travels in");
            sun.irradiance = readColor(light.required("irradiance"), false);
            if (const auto diameter = light.optional("angular_diameter"))
                sun.angularDiameter = radians(diameter->number(0.0, 180.0));
            scene.directionalLights.push_back(sun);
        }
    }
}

}  // namespace versor
