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
    Json object = {{"name", spec.modelName}, {spec.gltfModel ? "gltf" : "mesh", spec.modelPath}};
    if (spec.gltfModel && !spec.playAnimation) object["animation"] = false;
    if (scene.claySlots.size() == scene.slotCount) {
        object["material"] = "clay";
    } else if (!scene.claySlots.empty()) {
        Json slots = Json::object();
        for (const std::string& slot : scene.claySlots) slots[slot] = "clay";
        object["materials"] = slots;
    }
    object["translation"] = vec(-scene.framing.modelPivot);
    object["pivot"] = vec(scene.framing.modelPivot);
    const Quaternion& q = spec.rest;
    if (q != Quaternion::identity()) object["rotation"] = {q.x, q.y, q.z, q.w};
    object["spin"] = {{"axis", vec(scene.framing.axis)}, {"turns", spec.turns}};
    return object;
}

// The vertices the model's faces use, in double.
std::vector<Vec3> usedVertices(const TriangleMesh& mesh) {
    std::vector<bool> used(mesh.positions.size(), false);
    for (const auto& triangle : mesh.triangles)
        for (const std::uint32_t index : triangle) used[index] = true;
    std::vector<Vec3> points;
    for (std::size_t i = 0; i < used.size(); ++i)
        if (used[i]) points.push_back(Vec3(mesh.positions[i]));
    return points;
}

// The spin angle of each frame, as the scene's looping spin turns it (scenes/README.md, "Spin"):
// frame f at turns * 2 pi (f - 1) / frames. A large model is checked at fewer frames, evenly
// spread, so that framing stays well under a second (points x angles at most about 2e7).
std::vector<double> spinAngles(const TurntableSpec& spec, std::size_t pointCount) {
    const std::size_t budget = std::max<std::size_t>(16, std::size_t(2e7) / std::max<std::size_t>(1, pointCount));
    const std::size_t samples = std::min<std::size_t>(std::size_t(spec.frames), budget);
    std::vector<double> angles;
    for (std::size_t i = 0; i < samples; ++i) {
        const double frameIndex = samples == std::size_t(spec.frames)
                                      ? double(i)
                                      : std::round(double(i) * double(spec.frames - 1) / double(samples - 1));
        angles.push_back(spec.turns * 2.0 * std::numbers::pi * frameIndex / double(spec.frames));
    }
    return angles;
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
    FramingRequest request;
    request.points = usedVertices(model.mesh);
    request.rest = spec.rest;
    request.axis = spec.axis;
    request.spinAngles = spinAngles(spec, request.points.size());
    request.elevationDegrees = spec.elevationDegrees;
    request.verticalFovDegrees = spec.verticalFovDegrees;
    request.width = spec.width;
    request.height = spec.height;
    request.margin = spec.margin;
    scene.framing = frameTurntable(request);
    const TurntableFraming& framing = scene.framing;
    // The lowest camera that still sees the model from above the ground plane it stands on.
    if (spec.ground != TurntableGround::None &&
        framing.cameraPosition.y <= framing.groundHeight + 1e-3 * framing.radius)
        throw UsageError(fmt::format(
            "--elevation {:g}: an elevation of {:g} degrees puts the camera under the ground the model stands on; "
            "the lowest for this model is about {:.1f}",
            spec.elevationDegrees, spec.elevationDegrees, lowestElevationDegrees(framing)));
    scene.slotCount = std::max<std::size_t>(1, model.mesh.materialSlotNames.size());
    scene.claySlots = slotsWithoutMtl(model);
    // A glTF's primitives all have materials (its default one where the file gives none).
    if (spec.gltfModel) scene.claySlots.clear();
    if (spec.clay) {
        scene.claySlots = model.mesh.materialSlotNames;
        if (scene.claySlots.empty()) scene.claySlots = {""};
    }

    Json materials = {
        {"clay", {{"type", "diffuse"}, {"albedo", rgb({kClayAlbedo[0], kClayAlbedo[1], kClayAlbedo[2]})}}}};
    const StudioSetup studio = studioSetup(framing);
    Json objects = Json::array();
    if (spec.ground != TurntableGround::None) {
        materials["ground"] = {{"type", "diffuse"},
                               {"albedo", rgb({kGroundAlbedo[0], kGroundAlbedo[1], kGroundAlbedo[2]})}};
        Json ground = {{"name", "ground"},
                       {"shape", "disk"},
                       {"material", "ground"},
                       {"translation", vec(studio.groundCentre)},
                       {"scale", studio.groundRadius}};
        if (spec.ground == TurntableGround::ShadowCatcher) ground["shadow_catcher"] = true;
        objects.push_back(ground);
    }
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
    if (spec.noiseThreshold > 0) {
        doc["film"]["noise_threshold"] = spec.noiseThreshold;
        if (spec.minSamplesPerPixel) doc["film"]["min_spp"] = *spec.minSamplesPerPixel;
    }
    doc["output"] = {{"path", spec.outputPattern}};
    if (spec.denoise)
        doc["output"]["denoise"] = spec.denoiseTemporal ? nlohmann::json("temporal") : nlohmann::json(true);
    doc["render"] = {{"max_depth", spec.maxDepth}, {"seed", spec.seed}};
    doc["materials"] = materials;
    doc["objects"] = objects;
    Json& environment = doc["environment"];
    if (spec.environmentMap)
        environment = {{"map", *spec.environmentMap}, {"intensity", 1.0}};
    else
        environment = {{"color", rgb({kStudioBackdrop[0], kStudioBackdrop[1], kStudioBackdrop[2]})}};
    // What the camera sees changes; what lights the model does not.
    if (spec.background.kind == TurntableBackground::Kind::Color)
        environment["background"] = rgb(spec.background.color);
    else if (spec.background.kind == TurntableBackground::Kind::Transparent)
        environment["camera_visible"] = false;
    return scene;
}

}  // namespace versor
