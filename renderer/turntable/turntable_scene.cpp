#include "renderer/turntable/turntable_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/usage_error.h"
#include "renderer/turntable/studio_setup.h"

namespace versor {

namespace {

using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }
// A float as the double its shortest decimal form reads as: 0.7f is written 0.7, not 0.699999988.
double shortest(float value) { return std::stod(fmt::format("{}", value)); }
Json rgb(const Rgb& c) { return Json::array({shortest(c.x), shortest(c.y), shortest(c.z)}); }

// The material slots the OBJ's MTL libraries do not define: those get clay. A mesh with a
// single unnamed slot has no materialSlotNames at all.
std::vector<std::string> slotsWithoutMtl(const ObjFile& model) {
    const std::vector<std::string>& names = model.mesh.materialSlotNames;
    if (names.empty()) return {""};
    std::vector<std::string> missing;
    for (const std::string& name : names) {
        const bool defined = std::any_of(model.materials.begin(), model.materials.end(),
                                         [&](const ObjMaterial& m) { return m.name == name; });
        if (!defined) missing.push_back(name);
    }
    return missing;
}

Json modelObject(const TurntableSpec& spec, const TurntableScene& scene) {
    Json object = {{"name", spec.modelName}, {"mesh", spec.modelPath}};
    if (scene.claySlots.size() == scene.slotCount) {
        object["material"] = "clay";
    } else if (!scene.claySlots.empty()) {
        Json slots = Json::object();
        for (const std::string& slot : scene.claySlots) slots[slot] = "clay";
        object["materials"] = slots;
    }
    object["translation"] = vec(-scene.framing.modelPivot);
    object["pivot"] = vec(scene.framing.modelPivot);
    object["spin"] = {{"axis", vec(scene.framing.axis)}, {"turns", spec.turns}};
    return object;
}

// Above the ground: sin(e) d > groundHeight, d the camera's distance from the pivot.
double lowestElevationDegrees(const TurntableFraming& framing) {
    const double sine = std::clamp(framing.groundHeight / length(framing.cameraPosition), -1.0, 1.0);
    return std::asin(sine) * 180.0 / std::numbers::pi + 0.1;
}

}  // namespace

TurntableScene buildTurntableScene(const TurntableSpec& spec, const ObjFile& model, const std::string& modelFile) {
    TurntableScene scene;
    scene.bounds = modelBounds(model.mesh, modelFile);
    scene.framing = frameTurntable(
        {scene.bounds, spec.axis, spec.elevationDegrees, spec.verticalFovDegrees, spec.width, spec.height});
    const TurntableFraming& framing = scene.framing;
    // The lowest camera that still sees the model from above the ground plane it stands on.
    if (framing.cameraPosition.y <= framing.groundHeight + 1e-3 * framing.radius)
        throw UsageError(fmt::format(
            "--elevation {:g}: an elevation of {:g} degrees puts the camera under the ground the model stands on; "
            "the lowest for this model is about {:.1f}",
            spec.elevationDegrees, spec.elevationDegrees, lowestElevationDegrees(framing)));
    scene.slotCount = std::max<std::size_t>(1, model.mesh.materialSlotNames.size());
    scene.claySlots = slotsWithoutMtl(model);
    if (spec.clay) {
        scene.claySlots = model.mesh.materialSlotNames;
        if (scene.claySlots.empty()) scene.claySlots = {""};
    }

    Json materials = {
        {"clay", {{"type", "diffuse"}, {"albedo", rgb({kClayAlbedo[0], kClayAlbedo[1], kClayAlbedo[2]})}}},
        {"ground", {{"type", "diffuse"}, {"albedo", {0.42, 0.42, 0.43}}}}};
    const StudioSetup studio = studioSetup(framing);
    Json objects = Json::array();
    objects.push_back({{"name", "ground"},
                       {"shape", "disk"},
                       {"material", "ground"},
                       {"translation", vec(studio.groundCentre)},
                       {"scale", studio.groundRadius}});
    objects.push_back(modelObject(spec, scene));
    if (!spec.environmentMap) {
        for (const StudioLight& light : studio.lights) {
            materials[light.name] = {{"type", "emissive"}, {"radiance", rgb(light.radiance)}};
            const Quaternion& q = light.rotation;
            objects.push_back({{"name", light.name},
                               {"shape", "rectangle"},
                               {"material", light.name},
                               {"translation", vec(light.position)},
                               {"rotation", {q.x, q.y, q.z, q.w}},
                               {"scale", {light.width, 1.0, light.depth}}});
        }
    }

    Json& doc = scene.document;
    doc["animation"] = {{"first_frame", 1}, {"last_frame", spec.frames}, {"fps", 24}};
    doc["camera"] = {{"position", vec(framing.cameraPosition)},
                     {"look_at", vec(framing.lookAt)},
                     {"up", vec(framing.up)},
                     {"fov", spec.verticalFovDegrees}};
    doc["film"] = {{"resolution", {spec.width, spec.height}}, {"spp", spec.samplesPerPixel}};
    doc["output"] = {{"path", spec.outputPattern}};
    doc["render"] = {{"max_depth", spec.maxDepth}, {"seed", spec.seed}};
    doc["materials"] = materials;
    doc["objects"] = objects;
    if (spec.environmentMap)
        doc["environment"] = {{"map", *spec.environmentMap}, {"intensity", 1.0}};
    else
        doc["environment"] = {{"color", {0.035, 0.037, 0.042}}};
    return scene;
}

}  // namespace versor
