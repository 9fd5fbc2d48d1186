#include "renderer/scene/gltf/gltf_scene.h"

#include <charconv>
#include <cmath>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/file_extension.h"
#include "renderer/core/run_inputs.h"
#include "renderer/core/usage_error.h"
#include "renderer/geometry/tangent_generation.h"
#include "renderer/integrator/camera.h"
#include "renderer/math/rotation_matrix.h"
#include "renderer/scene/gltf/gltf_animation.h"
#include "renderer/scene/gltf/gltf_file.h"
#include "renderer/scene/gltf/gltf_material.h"
#include "renderer/scene/gltf/gltf_mesh.h"

namespace versor {
namespace {

// KHR_lights_punctual gives photometric units (candela, lux); Versor's lights are radiometric.
// One watt of light at 555 nm is 683 lumens, the factor Blender's importer uses too.
constexpr double kLumensPerWatt = 683.0;

// The extensions a file may require that Versor reads; any other required one is an error.
constexpr std::string_view kReadableExtensions[] = {
    "KHR_materials_emissive_strength", "KHR_materials_ior",   "KHR_materials_specular", "KHR_materials_transmission",
    "KHR_materials_clearcoat",         "KHR_materials_unlit", "KHR_texture_transform",  "KHR_lights_punctual"};

bool readable(std::string_view extension) {
    return std::find(std::begin(kReadableExtensions), std::end(kReadableExtensions), extension) !=
           std::end(kReadableExtensions);
}

// Scales within this relative distance of each other count as uniform (float rounding of a
// uniform scale written by an exporter), where a child's rotation below is allowed.
constexpr double kUniformScaleTolerance = 1e-6;

bool isUniform(const Vec3& s) {
    const double largest = std::max({std::abs(s.x), std::abs(s.y), std::abs(s.z)});
    return std::abs(s.x - s.y) <= kUniformScaleTolerance * largest &&
           std::abs(s.x - s.z) <= kUniformScaleTolerance * largest;
}

bool isIdentity(const Quaternion& q) { return q.x == 0 && q.y == 0 && q.z == 0; }

// An index or a name among `count` things named by `nameOf`, chosen on the command line by
// `option`; a GltfChoiceError listing them (exit 2) when there is none such.
template <typename NameOf>
std::size_t choose(const GltfFile& file, std::string_view what, std::string_view option, const std::string& choice,
                   std::size_t count, NameOf nameOf) {
    for (std::size_t i = 0; i < count; ++i)
        if (nameOf(i) == choice) return i;
    std::size_t index = 0;
    const auto [end, problem] = std::from_chars(choice.data(), choice.data() + choice.size(), index);
    if (problem == std::errc() && end == choice.data() + choice.size() && index < count) return index;
    std::string names;
    for (std::size_t i = 0; i < count; ++i) names += fmt::format("{}{} \"{}\"", i ? ", " : "", i, nameOf(i));
    throw GltfChoiceError(std::string(option), choice,
                          fmt::format("{} has no {} of that name or index; it has {}", file.path(), what,
                                      count == 0 ? std::string("none") : names));
}

struct Assembly {
    const GltfFile& file;
    const GltfChoices& choices;
    Scene& scene;
    GltfAnimationTracks animation;
    std::vector<int> parentOf;                                        // -1 for a root (or a node no scene reaches)
    std::vector<std::size_t> walk;                                    // the chosen scene's nodes, parents first
    std::vector<std::shared_ptr<const AnimatedTransform>> placement;  // by node
    GltfTextureCache textures;
    std::map<int, std::size_t> materials;  // glTF material (-1: the default) to scene material
    std::map<std::pair<std::size_t, std::size_t>, std::optional<std::size_t>> meshes;  // primitive to asset
    bool warnedSkins = false;

    const tinygltf::Model& model() const { return file.model(); }
    static std::string nodePath(std::size_t node) { return fmt::format("/nodes/{}", node); }

    void checkExtensions() const {
        for (std::size_t i = 0; i < model().extensionsRequired.size(); ++i)
            if (!readable(model().extensionsRequired[i]))
                throw file.error(
                    fmt::format("/extensionsRequired/{}", i),
                    fmt::format("the file requires {}, which Versor does not read", model().extensionsRequired[i]));
        for (std::size_t i = 0; i < model().extensionsUsed.size(); ++i)
            if (!readable(model().extensionsUsed[i]))
                file.warn(fmt::format("/extensionsUsed/{}", i),
                          fmt::format("{} is not supported; what it adds is left out", model().extensionsUsed[i]));
    }

    // Each node's parent, checked: children in range, no node with two parents, no cycle.
    void linkNodes() {
        const std::size_t count = model().nodes.size();
        parentOf.assign(count, -1);
        for (std::size_t n = 0; n < count; ++n) {
            const std::vector<int>& children = model().nodes[n].children;
            for (std::size_t c = 0; c < children.size(); ++c) {
                const int child = children[c];
                const std::string at = fmt::format("{}/children/{}", nodePath(n), c);
                if (child < 0 || std::size_t(child) >= count)
                    throw file.error(
                        at, fmt::format("expected the index of one of the file's {} nodes, found {}", count, child));
                if (std::size_t(child) == n) throw file.error(at, fmt::format("node {} is its own child", n));
                if (parentOf[std::size_t(child)] >= 0)
                    throw file.error(at, fmt::format("node {} already has parent {}; a node has at most one parent",
                                                     child, parentOf[std::size_t(child)]));
                parentOf[std::size_t(child)] = int(n);
            }
        }
        // With one parent each, a cycle is a chain of parents that comes back: walk up from
        // every node, at most `count` steps.
        for (std::size_t n = 0; n < count; ++n) {
            int up = parentOf[n];
            for (std::size_t steps = 0; up >= 0; ++steps, up = parentOf[std::size_t(up)])
                if (std::size_t(up) == n || steps > count)
                    throw file.error(nodePath(n),
                                     fmt::format("node {} is its own ancestor: the hierarchy has a cycle", n));
        }
    }

    // The chosen scene's root nodes.
    std::vector<int> sceneRoots() const {
        if (model().scenes.empty()) {
            if (choices.scene)
                throw GltfChoiceError("--gltf-scene", *choices.scene, file.path() + " has no scenes to choose from");
            std::vector<int> roots;  // no scene: every node without a parent, in order
            for (std::size_t n = 0; n < parentOf.size(); ++n)
                if (parentOf[n] < 0) roots.push_back(int(n));
            return roots;
        }
        std::size_t chosen = model().defaultScene >= 0 ? std::size_t(model().defaultScene) : 0;
        if (chosen >= model().scenes.size())
            throw file.error("/scene", fmt::format("expected the index of one of the file's {} scenes, found {}",
                                                   model().scenes.size(), chosen));
        if (choices.scene)
            chosen = choose(file, "scene", "--gltf-scene", *choices.scene, model().scenes.size(),
                            [&](std::size_t i) { return model().scenes[i].name; });
        const std::vector<int>& roots = model().scenes[chosen].nodes;
        for (std::size_t r = 0; r < roots.size(); ++r) {
            const std::string at = fmt::format("/scenes/{}/nodes/{}", chosen, r);
            if (roots[r] < 0 || std::size_t(roots[r]) >= parentOf.size())
                throw file.error(at, fmt::format("expected the index of one of the file's {} nodes, found {}",
                                                 parentOf.size(), roots[r]));
            if (parentOf[std::size_t(roots[r])] >= 0)
                throw file.error(at, fmt::format("node {} is a child of node {}; a scene lists root nodes", roots[r],
                                                 parentOf[std::size_t(roots[r])]));
        }
        return roots;
    }

    void walkFrom(const std::vector<int>& roots) {
        std::vector<std::size_t> stack(roots.rbegin(), roots.rend());
        std::vector<bool> seen(parentOf.size(), false);
        while (!stack.empty()) {
            const std::size_t n = stack.back();
            stack.pop_back();
            if (seen[n]) continue;  // a root listed twice
            seen[n] = true;
            walk.push_back(n);
            const std::vector<int>& children = model().nodes[n].children;
            for (auto child = children.rbegin(); child != children.rend(); ++child)
                stack.push_back(std::size_t(*child));
        }
    }

    std::vector<double> numbers(const std::vector<double>& values, std::size_t size, const std::string& at,
                                std::vector<double> fallback) const {
        if (values.empty()) return fallback;
        if (values.size() != size)
            throw file.error(at, fmt::format("expected {} numbers, found {}", size, values.size()));
        for (const double v : values)
            if (!std::isfinite(v)) throw file.error(at, fmt::format("expected finite numbers, found {}", v));
        return values;
    }

    // The node's own transform when no channel drives it: its TRS, or its matrix taken apart.
    TrsTransform staticTransform(std::size_t n) const {
        const tinygltf::Node& node = model().nodes[n];
        const std::string at = nodePath(n);
        TrsTransform trs;
        if (!node.matrix.empty()) {
            if (!node.translation.empty() || !node.rotation.empty() || !node.scale.empty())
                throw file.error(at + "/matrix", "give a \"matrix\" or translation, rotation and scale, not both");
            const std::vector<double> m = numbers(node.matrix, 16, at + "/matrix", {});
            // Column-major, as glTF writes it: m[4 * column + row].
            const Vec3 columns[3] = {{m[0], m[1], m[2]}, {m[4], m[5], m[6]}, {m[8], m[9], m[10]}};
            if (m[3] != 0 || m[7] != 0 || m[11] != 0 || m[15] != 1)
                throw file.error(at + "/matrix", "expected an affine matrix (bottom row 0, 0, 0, 1)");
            Vec3 scale{length(columns[0]), length(columns[1]), length(columns[2])};
            Mat3 rotation;
            const double det = dot(columns[0], cross(columns[1], columns[2]));
            if (det < 0) scale.x = -scale.x;  // a mirror: one negative scale, on x
            const double s[3] = {scale.x, scale.y, scale.z};
            for (int c = 0; c < 3; ++c) {
                if (s[c] == 0) throw file.error(at + "/matrix", "the matrix is singular (it scales an axis to 0)");
                const Vec3 axis = columns[c] / s[c];
                rotation.m[0][c] = axis.x;
                rotation.m[1][c] = axis.y;
                rotation.m[2][c] = axis.z;
            }
            try {
                trs.rotation = quaternionFromMatrix(rotation, 1e-5);
            } catch (const Error&) {
                throw file.error(at + "/matrix",
                                 "the matrix shears, which Versor's translation-rotation-scale "
                                 "transforms cannot hold; give the node translation, rotation and scale");
            }
            trs.translation = {m[12], m[13], m[14]};
            trs.scale = scale;
            return trs;
        }
        const std::vector<double> t = numbers(node.translation, 3, at + "/translation", {0, 0, 0});
        const std::vector<double> r = numbers(node.rotation, 4, at + "/rotation", {0, 0, 0, 1});
        const std::vector<double> s = numbers(node.scale, 3, at + "/scale", {1, 1, 1});
        const Quaternion q{r[0], r[1], r[2], r[3]};
        if (length(q) == 0.0) throw file.error(at + "/rotation", "a quaternion of length 0 is not a rotation");
        trs.translation = {t[0], t[1], t[2]};
        trs.rotation = normalize(q);
        trs.scale = {s[0], s[1], s[2]};
        return trs;
    }

    // Every node's placement, each relative to its parent's, checked to compose into
    // translation-rotation-scale parts (see composeTrs).
    void placeNodes() {
        placement.assign(model().nodes.size(), nullptr);
        std::vector<std::optional<std::size_t>> nonUniformAbove(model().nodes.size());  // the node whose scale
        for (const std::size_t n : walk) {
            const TrsTransform fixed = staticTransform(n);
            AnimatedTransform transform = AnimatedTransform::constant(fixed);
            std::vector<Vec3> scales{fixed.scale};
            std::vector<Quaternion> rotations{fixed.rotation};
            if (const auto driven = animation.nodes.find(n); driven != animation.nodes.end()) {
                if (!model().nodes[n].matrix.empty())
                    throw file.error(nodePath(n) + "/matrix",
                                     "an animated node must not have a matrix (the glTF "
                                     "specification); give translation, rotation and scale");
                const GltfNodeTracks& tracks = driven->second;
                if (tracks.translation) transform.translation = *tracks.translation;
                if (tracks.rotation) {
                    transform.rotation = *tracks.rotation;
                    rotations.clear();
                    for (const RotationKey& key : tracks.rotation->keys()) rotations.push_back(key.rotation);
                }
                if (tracks.scale) {
                    transform.scale = *tracks.scale;
                    scales.clear();
                    for (const VectorKey& key : tracks.scale->keys()) scales.push_back(key.value);
                }
            }
            const int parent = parentOf[n];
            const bool rotates = !std::all_of(rotations.begin(), rotations.end(), isIdentity);
            if (parent >= 0) {
                transform.parent = placement[std::size_t(parent)];
                nonUniformAbove[n] = nonUniformAbove[std::size_t(parent)];
                if (rotates && nonUniformAbove[n])
                    throw file.error(nodePath(n), fmt::format("node {} rotates below node {}'s non-uniform scale: the "
                                                              "product shears, which Versor's translation-rotation-"
                                                              "scale transforms cannot hold",
                                                              n, *nonUniformAbove[n]));
            } else if (choices.placement) {
                transform.parent = choices.placement;
                if (rotates && placementScalesUnevenly())
                    throw file.error(nodePath(n), fmt::format("root node {} rotates inside the scene file's "
                                                              "non-uniform \"scale\": the product shears, which "
                                                              "Versor's translation-rotation-scale transforms cannot "
                                                              "hold; scale it uniformly",
                                                              n));
            }
            if (!std::all_of(scales.begin(), scales.end(), isUniform) && !nonUniformAbove[n]) nonUniformAbove[n] = n;
            placement[n] = std::make_shared<const AnimatedTransform>(std::move(transform));
        }
    }

    // Whether the scene file's placement of the glTF may scale its axes differently at some key.
    bool placementScalesUnevenly() const {
        for (const AnimatedTransform* t = choices.placement.get(); t; t = t->parent.get())
            for (const VectorKey& key : t->scale.keys())
                if (!isUniform(key.value)) return true;
        return false;
    }

    std::string nodeName(std::size_t n) const {
        const tinygltf::Node& node = model().nodes[n];
        if (!node.name.empty()) return node.name;
        if (node.mesh >= 0 && std::size_t(node.mesh) < model().meshes.size() &&
            !model().meshes[std::size_t(node.mesh)].name.empty())
            return model().meshes[std::size_t(node.mesh)].name;
        return fmt::format("nodes/{}", n);
    }

    std::size_t material(int index, const std::string& at) {
        if (const auto found = materials.find(index); found != materials.end()) return found->second;
        if (index >= 0 && std::size_t(index) >= model().materials.size())
            throw file.error(at, fmt::format("expected the index of one of the file's {} materials, found {}",
                                             model().materials.size(), index));
        scene.materials.push_back(index < 0 ? defaultGltfMaterial()
                                            : readGltfMaterial(file, std::size_t(index), textures));
        materials.emplace(index, scene.materials.size() - 1);
        return scene.materials.size() - 1;
    }

    // The asset of primitive p of mesh m, read once however many nodes use it; nothing for a
    // primitive that is not rendered.
    std::optional<std::size_t> primitiveAsset(std::size_t m, std::size_t p, std::size_t materialIndex) {
        const auto key = std::pair{m, p};
        if (const auto found = meshes.find(key); found != meshes.end()) return found->second;
        const int gltfMaterial = model().meshes[m].primitives[p].material;
        const int uvSet = gltfMaterial >= 0 ? gltfMaterialUvSet(file, std::size_t(gltfMaterial)) : 0;
        std::optional<TriangleMesh> mesh = readPrimitive(file, m, p, uvSet);
        std::optional<std::size_t> asset;
        if (mesh) {
            if (scene.materials[materialIndex].normalMap() && mesh->tangents.empty()) {
                if (mesh->uvs.empty())
                    throw file.error(fmt::format("/meshes/{}/primitives/{}/attributes", m, p),
                                     fmt::format("material \"{}\" has a normal map, which needs TEXCOORD_{}, and the "
                                                 "primitive has none",
                                                 scene.materials[materialIndex].name, uvSet));
                generateTangents(*mesh);
            }
            scene.meshes.push_back(
                {fmt::format("{}#mesh{}/primitive{}", file.path(), m, p), std::move(*mesh), {std::nullopt}});
            asset = scene.meshes.size() - 1;
        }
        meshes.emplace(key, asset);
        return asset;
    }

    void placeMeshes() {
        for (const std::size_t n : walk) {
            const tinygltf::Node& node = model().nodes[n];
            if (node.skin >= 0 && !warnedSkins) {
                file.warn(nodePath(n) + "/skin", "skins are not supported; meshes are rendered in their bind pose");
                warnedSkins = true;
            }
            if (node.mesh < 0) continue;
            if (std::size_t(node.mesh) >= model().meshes.size())
                throw file.error(nodePath(n) + "/mesh",
                                 fmt::format("expected the index of one of the file's {} meshes, "
                                             "found {}",
                                             model().meshes.size(), node.mesh));
            const std::size_t m = std::size_t(node.mesh);
            const std::size_t primitives = model().meshes[m].primitives.size();
            for (std::size_t p = 0; p < primitives; ++p) {
                const std::size_t materialIndex = material(model().meshes[m].primitives[p].material,
                                                           fmt::format("/meshes/{}/primitives/{}/material", m, p));
                const std::optional<std::size_t> asset = primitiveAsset(m, p, materialIndex);
                if (!asset) continue;
                SceneObject object;
                object.name = primitives == 1 ? nodeName(n) : fmt::format("{}/{}", nodeName(n), p);
                object.mesh = *asset;
                object.slotMaterials = {materialIndex};
                object.worldFromObject = *placement[n];
                scene.objects.push_back(std::move(object));
            }
        }
    }

    void placeCamera() {
        std::optional<std::size_t> cameraNode;
        std::optional<std::size_t> wanted;
        if (choices.camera)
            wanted = choose(file, "camera", "--camera", *choices.camera, model().cameras.size(),
                            [&](std::size_t i) { return model().cameras[i].name; });
        for (const std::size_t n : walk) {
            const int camera = model().nodes[n].camera;
            if (camera < 0) continue;
            if (std::size_t(camera) >= model().cameras.size())
                throw file.error(nodePath(n) + "/camera", fmt::format("expected the index of one of the file's {} "
                                                                      "cameras, found {}",
                                                                      model().cameras.size(), camera));
            if (!wanted || std::size_t(camera) == *wanted) {
                cameraNode = n;
                break;
            }
        }
        if (!cameraNode) {
            if (wanted)
                throw GltfChoiceError(
                    "--camera", *choices.camera,
                    fmt::format("no node of the scene rendered from {} uses camera {}", file.path(), *wanted));
            frameTheScene();
            return;
        }
        const std::size_t index = std::size_t(model().nodes[*cameraNode].camera);
        const tinygltf::Camera& camera = model().cameras[index];
        const std::string at = fmt::format("/cameras/{}", index);
        AnimatedTransform pose = *placement[*cameraNode];
        pose.dropsScale = true;  // glTF's camera looks down its local -z, as Versor's does
        scene.camera.worldFromCamera = pose;
        if (camera.type == "perspective") {
            const double yfov = camera.perspective.yfov;
            if (!(yfov > 0 && yfov < std::numbers::pi))
                throw file.error(at + "/perspective/yfov", fmt::format("expected an angle in radians between 0 and pi, "
                                                                       "found {}",
                                                                       yfov));
            scene.camera.verticalFovDegrees = yfov * 180.0 / std::numbers::pi;
            const double aspect = camera.perspective.aspectRatio;
            if (aspect > 0 && std::isfinite(aspect))
                scene.output.height = std::clamp(int(std::lround(scene.output.width / aspect)), 1, kMaxImageSide);
        } else if (camera.type == "orthographic") {
            // xmag and ymag are half the view's width and height in scene units.
            const double xmag = camera.orthographic.xmag, ymag = camera.orthographic.ymag;
            if (!(ymag > 0 && std::isfinite(ymag)))
                throw file.error(at + "/orthographic/ymag", fmt::format("expected a number above 0, found {}", ymag));
            if (!(xmag > 0 && std::isfinite(xmag)))
                throw file.error(at + "/orthographic/xmag", fmt::format("expected a number above 0, found {}", xmag));
            scene.camera.orthographicHeight = 2.0 * ymag;
            scene.output.height = std::clamp(int(std::lround(scene.output.width * ymag / xmag)), 1, kMaxImageSide);
        } else {
            throw file.error(at + "/type",
                             fmt::format("expected \"perspective\" or \"orthographic\", found \"{}\"", camera.type));
        }
    }

    // No camera in the file: look at the scene's bounds from its front (+z, glTF's front), a
    // little above, far enough that its bounding sphere fills the frame.
    void frameTheScene() {
        Bounds3f world;
        // Each mesh's bounds once, however many nodes place it.
        std::vector<Bounds3f> meshBounds;
        for (const MeshAsset& mesh : scene.meshes) meshBounds.push_back(bounds(mesh.mesh));
        for (const SceneObject& object : scene.objects) {
            const Mat4 m = toMatrix(object.worldFromObject.at(scene.animation.firstFrame));
            const Bounds3f& local = meshBounds[object.mesh];
            if (local.isEmpty()) continue;
            for (int corner = 0; corner < 8; ++corner) {
                const Vec3 p{corner & 1 ? local.upper.x : local.lower.x, corner & 2 ? local.upper.y : local.lower.y,
                             corner & 4 ? local.upper.z : local.lower.z};
                world.expand(Vec3f(transformPoint(m, p)));
            }
        }
        const Vec3 centre = world.isEmpty() ? Vec3{0, 0, 0} : Vec3((world.lower + world.upper) * 0.5f);
        const double radius = world.isEmpty() ? 1.0 : std::max(0.5 * length(Vec3(world.extent())), 1e-6);
        const double halfFov = scene.camera.verticalFovDegrees * std::numbers::pi / 360.0;
        const double distance = 1.1 * radius / std::sin(halfFov);
        const Vec3 eye = centre + normalize(Vec3{0, 0.3, 1}) * distance;
        scene.camera.worldFromCamera =
            AnimatedTransform::constant({eye, quaternionFromMatrix(Camera::lookAt(eye, centre, {0, 1, 0}).linear())});
    }

    void placeLights() {
        for (const std::size_t n : walk) {
            const auto extension = model().nodes[n].extensions.find("KHR_lights_punctual");
            if (extension == model().nodes[n].extensions.end()) continue;
            const std::string at = nodePath(n) + "/extensions/KHR_lights_punctual/light";
            const tinygltf::Value& ref = extension->second.Get("light");
            const int index = ref.IsNumber() ? int(ref.GetNumberAsDouble()) : -1;
            if (index < 0 || std::size_t(index) >= model().lights.size())
                throw file.error(
                    at, fmt::format("expected the index of one of the file's {} lights", model().lights.size()));
            const tinygltf::Light& light = model().lights[std::size_t(index)];
            const std::string lightAt = fmt::format("/extensions/KHR_lights_punctual/lights/{}", index);
            if (!placement[n]->isConstant())
                file.warn(nodePath(n),
                          "animated lights are not supported; the light stays where it is at the first "
                          "frame");
            const TrsTransform pose = placement[n]->at(scene.animation.firstFrame);
            const Vec3 direction = normalize(rotate(pose.rotation, Vec3{0, 0, -1}));
            std::vector<double> color = light.color.empty() ? std::vector<double>{1, 1, 1} : light.color;
            if (color.size() != 3 ||
                !std::all_of(color.begin(), color.end(), [](double c) { return c >= 0 && c <= 1; }))
                throw file.error(lightAt + "/color", "expected 3 numbers from 0 to 1");
            if (!(light.intensity >= 0 && std::isfinite(light.intensity)))
                throw file.error(lightAt + "/intensity",
                                 fmt::format("expected a number of 0 or more, found {}", light.intensity));
            const Rgb watts =
                Rgb{float(color[0]), float(color[1]), float(color[2])} * float(light.intensity / kLumensPerWatt);
            if (light.type == "point") {
                scene.pointLights.push_back({pose.translation, watts});
            } else if (light.type == "spot") {
                const double inner = light.spot.innerConeAngle, outer = light.spot.outerConeAngle;
                if (!(inner >= 0 && inner < outer && outer <= std::numbers::pi / 2))
                    throw file.error(lightAt + "/spot", fmt::format("expected 0 <= innerConeAngle < outerConeAngle <= "
                                                                    "pi/2, found {} and {}",
                                                                    inner, outer));
                scene.spotLights.push_back({pose.translation, direction, watts, inner, outer});
            } else if (light.type == "directional") {
                scene.directionalLights.push_back({direction, watts, 0.0});
            } else {
                throw file.error(lightAt + "/type", fmt::format("expected \"point\", \"spot\" or \"directional\", "
                                                                "found \"{}\"",
                                                                light.type));
            }
        }
        const bool lit = !scene.pointLights.empty() || !scene.spotLights.empty() || !scene.directionalLights.empty() ||
                         std::any_of(scene.materials.begin(), scene.materials.end(),
                                     [](const Material& m) { return m.emissive() != nullptr; });
        if (!lit) {
            // The default studio: a soft grey sky and a sun from above, front left.
            scene.environment.color = {0.4f, 0.4f, 0.4f};
            scene.directionalLights.push_back({normalize(Vec3{0.4, -1.0, -0.6}), Rgb{3, 3, 3}, 0.1});
        }
    }

    void setFrames() {
        if (animation.nodes.empty()) return;
        const double first = std::floor(animation.firstFrame + 1e-6);
        const double last = std::ceil(animation.lastFrame - 1e-6);
        if (!(last - first + 1 <= double(kMaxAnimationFrames)) || first < INT32_MIN || last > INT32_MAX)
            throw file.error("/animations", fmt::format("the animation spans frames {} to {} at {} frames per second, "
                                                        "more than the {} frames an animation may have",
                                                        first, last, choices.framesPerSecond, kMaxAnimationFrames));
        scene.animation.framesPerSecond = choices.framesPerSecond;
        scene.animation.firstFrame = std::int32_t(first);
        scene.animation.lastFrame = std::int32_t(last);
        scene.animation.animated = last > first;
    }
};

}  // namespace

TriangleMesh gltfRestPoseMesh(const std::string& path) {
    GltfChoices still;
    still.playAnimations = false;
    const Scene scene = loadGltfScene(path, still);
    TriangleMesh combined;
    combined.name = path;
    for (const SceneObject& object : scene.objects) {
        const TriangleMesh& mesh = scene.meshes[object.mesh].mesh;
        const Mat4 placed = toMatrix(object.worldFromObject.at(scene.animation.firstFrame));
        const auto first = std::uint32_t(combined.positions.size());
        for (const Vec3f& p : mesh.positions) combined.positions.push_back(Vec3f(transformPoint(placed, Vec3(p))));
        for (const Triangle& t : mesh.triangles)
            combined.triangles.push_back({first + t[0], first + t[1], first + t[2]});
    }
    return combined;
}

bool isGltfPath(const std::string& path) {
    const std::string extension = lowerCaseFileExtension(path);
    return extension == ".gltf" || extension == ".glb";
}

Scene loadGltfScene(const std::string& path, const GltfChoices& choices) {
    const GltfFile file = GltfFile::read(path);
    Scene scene;
    scene.sourcePath = path;
    scene.sourceHash = file.fingerprint();
    scene.output.path = (std::filesystem::path("renders") / std::filesystem::path(path).stem()).string() + ".exr";
    Assembly assembly{file, choices, scene, {}, {}, {}, {}, {}, {}, {}};
    assembly.checkExtensions();
    std::optional<std::size_t> animationIndex;
    if (choices.animation)
        animationIndex = choose(file, "animation", "--animation", *choices.animation, file.model().animations.size(),
                                [&](std::size_t i) { return file.model().animations[i].name; });
    if (choices.playAnimations)
        assembly.animation = readGltfAnimations(file, animationIndex, choices.framesPerSecond, choices.frameAtTimeZero);
    if (!choices.placement) assembly.setFrames();
    assembly.linkNodes();
    assembly.walkFrom(assembly.sceneRoots());
    assembly.placeNodes();
    assembly.placeMeshes();
    if (!choices.placement) {
        assembly.placeCamera();
        assembly.placeLights();
    }
    if (scene.objects.empty()) throw file.error("/nodes", "the scene has no mesh to render");
    registerRunInput(path);
    for (const std::string& input : file.externalFiles()) {
        scene.inputFiles.push_back(input);
        registerRunInput(input);
    }
    return scene;
}

}  // namespace versor
