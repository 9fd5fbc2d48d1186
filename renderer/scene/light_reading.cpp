// The "lights" array of a scene file: point, spot, sphere, disk and directional lights
// (scenes/README.md, "lights").
#include <numbers>

#include <fmt/format.h>

#include "renderer/scene/scene_reading.h"

namespace versor {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// An isotropic light of power P has intensity P / (4 pi); a spot light too, as in Blender,
// whose spot lamp is a point lamp masked by its cone (the cone does not concentrate the power).
const double kWattsToIntensity = 1.0 / (4.0 * std::numbers::pi);

// "power": watts, a number or [r, g, b].
Vec3 readWatts(const JsonNode& power) {
    if (!power.isNumber()) return Vec3(readColor(power, false));
    const double w = power.nonNegativeNumber();
    return {w, w, w};
}

// A light's `key` ("intensity", W/sr, or "radiance", W/(m^2 sr)) from exactly one of it and
// "power" (watts, times wattsToKey: see kWattsToIntensity and readShapeRadiance).
Rgb readValueOrPower(const JsonNode& light, std::string_view key, std::string_view unit, std::string_view what,
                     double wattsToKey) {
    const std::optional<JsonNode> value = light.optional(key);
    const std::optional<JsonNode> power = light.optional("power");
    if (value && power) throw power->keyError(fmt::format("give either \"{}\" or \"power\", not both", key));
    if (value) return readColor(*value, false);
    if (!power) throw light.error(fmt::format("a {} needs \"{}\" ({}) or \"power\" (W)", what, key, unit));
    return Rgb(readWatts(*power) * wattsToKey);
}

// A point or spot light's intensity (W/sr) from "intensity" or "power" (I = P / (4 pi)).
Rgb readIntensityOrPower(const JsonNode& light, std::string_view what) {
    return readValueOrPower(light, "intensity", "W/sr", what, kWattsToIntensity);
}

// A sphere or disk light's radiance from "radiance" or "power": a Lambertian emitter of
// radiance L sends pi L per unit area to each side it emits from, so L = P / (pi A sides), A
// the area (4 pi r^2 for a sphere, whose power is so Blender's point light's with that
// radius: L = P / (4 pi^2 r^2); pi r^2 for a disc, Blender's disk area light).
Rgb readShapeRadiance(const JsonNode& light, std::string_view what, double area, double sides) {
    return readValueOrPower(light, "radiance", "W/(m^2 sr)", what, 1.0 / (std::numbers::pi * area * sides));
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

// A sphere or disk light's radius in metres: from a micrometre to a thousand kilometres, so that
// its square stays a normal float.
double readRadius(const JsonNode& light) { return light.required("radius").number(1e-6, 1e6); }

void readSphereLight(Scene& scene, const JsonNode& light) {
    light.allowKeys({"type", "position", "radius", "radiance", "power", "camera_visible"});
    SphereLightSettings sphere;
    sphere.position = light.required("position").vec3();
    sphere.radius = readRadius(light);
    sphere.radiance =
        readShapeRadiance(light, "sphere light", 4.0 * std::numbers::pi * sphere.radius * sphere.radius, 1.0);
    if (const auto visible = light.optional("camera_visible")) sphere.cameraVisible = visible->boolean();
    scene.sphereLights.push_back(sphere);
}

void readDiskLight(Scene& scene, const JsonNode& light) {
    light.allowKeys({"type", "position", "direction", "radius", "radiance", "power", "two_sided", "camera_visible"});
    DiskLightSettings disk;
    disk.position = light.required("position").vec3();
    disk.direction = readDirection(light, "a direction [x, y, z] the light faces (its emitting side)");
    disk.radius = readRadius(light);
    if (const auto twoSided = light.optional("two_sided")) disk.twoSided = twoSided->boolean();
    disk.radiance =
        readShapeRadiance(light, "disk light", std::numbers::pi * disk.radius * disk.radius, disk.twoSided ? 2.0 : 1.0);
    if (const auto visible = light.optional("camera_visible")) disk.cameraVisible = visible->boolean();
    scene.diskLights.push_back(disk);
}

}  // namespace

void readLights(Scene& scene, const JsonNode& lights) {
    for (const JsonNode light : lights.elements()) {
        enum class Type { Point, Spot, Sphere, Disk, Directional };
        const Type type = light.required("type").enumeration<Type>({{"point", Type::Point},
                                                                    {"spot", Type::Spot},
                                                                    {"sphere", Type::Sphere},
                                                                    {"disk", Type::Disk},
                                                                    {"directional", Type::Directional}});
        if (type == Type::Point) {
            light.allowKeys({"type", "position", "intensity", "power"});
            scene.pointLights.push_back(
                {light.required("position").vec3(), readIntensityOrPower(light, "point light")});
        } else if (type == Type::Spot) {
            readSpotLight(scene, light);
        } else if (type == Type::Sphere) {
            readSphereLight(scene, light);
        } else if (type == Type::Disk) {
            readDiskLight(scene, light);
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
