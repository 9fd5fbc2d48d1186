// An object of a scene file that places a glTF file: {"gltf": "chair.glb", "translation": ...,
// "animation": "Walk"}. The glTF's nodes come in below the object's transform, as its children;
// its meshes and materials come with them, except that a material the scene file defines under
// the same name replaces the glTF's (so a scene can restyle an asset by name); its cameras and
// lights stay out, since the scene file has its own.
#include <fmt/format.h>

#include "renderer/geometry/tangent_generation.h"
#include "renderer/scene/gltf/gltf_scene.h"
#include "renderer/scene/scene_reading.h"

namespace versor {

void readGltfObject(SceneReading& reading, const JsonNode& object, std::size_t index) {
    object.allowKeys({"gltf", "name", "material", "translation", "rotation", "scale", "pivot", "orientation", "spin",
                      "keyframes", "interpolation", "path", "animation", "scene"});
    Scene& scene = reading.scene;
    const JsonNode file = object.required("gltf");
    if (!isGltfPath(file.string())) throw file.expected("a glTF file, .gltf or .glb");
    GltfChoices choices;
    // "animation": a name or index, or false for none (the rest pose); all of them by default.
    if (const auto animation = object.optional("animation")) {
        if (animation->isBoolean() && !animation->boolean())
            choices.playAnimations = false;
        else if (animation->isString())
            choices.animation = animation->string();
        else
            throw animation->expected("an animation's name or index as a string, or false for none");
    }
    // "material": one of the scene's materials for every primitive (a clay turntable).
    std::optional<std::size_t> everywhere;
    if (const auto material = object.optional("material")) everywhere = findMaterial(reading, *material);
    if (const auto chosen = object.optional("scene")) choices.scene = chosen->string();
    // The glTF's time 0 is the scene's first frame.
    choices.framesPerSecond = scene.animation.framesPerSecond;
    choices.frameAtTimeZero = scene.animation.firstFrame;
    choices.placement = std::make_shared<const AnimatedTransform>(readObjectTransform(reading, object));
    const std::string path = reading.resolve(file.string()).string();
    Scene asset;
    try {
        asset = loadGltfScene(path, choices);
    } catch (const GltfChoiceError& e) {
        // A name the file lacks was written in the scene file, not on the command line.
        throw object.required(e.option() == "--animation" ? "animation" : "scene").error(e.reason());
    } catch (const SceneError&) {
        throw;  // it names the glTF file and the place in it
    } catch (const Error& e) {
        throw file.error(fmt::format("cannot load glTF file: {}", e.what()));
    }

    std::vector<std::size_t> materials;
    for (Material& material : asset.materials) {
        if (everywhere) {
            materials.push_back(*everywhere);
            continue;
        }
        if (const auto own = reading.materialsByName.find(material.name); own != reading.materialsByName.end()) {
            materials.push_back(own->second);
            continue;
        }
        materials.push_back(scene.materials.size());
        scene.materials.push_back(std::move(material));
    }
    const std::size_t firstMesh = scene.meshes.size();
    for (MeshAsset& mesh : asset.meshes) scene.meshes.push_back(std::move(mesh));
    const std::string prefix = object.has("name") ? object.required("name").string() : fmt::format("objects/{}", index);
    for (SceneObject& placed : asset.objects) {
        placed.name = prefix + "/" + placed.name;
        placed.mesh += firstMesh;
        for (std::size_t& slot : placed.slotMaterials) slot = materials[slot];
        // A scene material standing in for the glTF's may bring a normal map the glTF's did not
        // have: its mesh needs tangents then, as every normal-mapped mesh does.
        TriangleMesh& mesh = scene.meshes[placed.mesh].mesh;
        const Material& material = scene.materials[placed.slotMaterials[0]];
        if (material.normalMap() && mesh.tangents.empty()) {
            if (mesh.uvs.empty())
                throw object.error(
                    fmt::format("material \"{}\" has a \"normal_map\", which needs texture "
                                "coordinates, but {} has none",
                                material.name, mesh.name));
            generateTangents(mesh);
        }
        scene.objects.push_back(std::move(placed));
    }
    scene.inputFiles.push_back(path);
    for (std::string& input : asset.inputFiles) scene.inputFiles.push_back(std::move(input));
}

}  // namespace versor
