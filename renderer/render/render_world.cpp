#include "renderer/render/render_world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "renderer/animation/animated_transform.h"
#include "renderer/core/error.h"
#include "renderer/math/quaternion.h"
#include "renderer/math/rotation_matrix.h"

namespace versor {

namespace {

std::shared_ptr<const EnvironmentMap> makeEnvironmentMap(const EnvironmentSettings& settings) {
    if (!settings.image) return nullptr;
    const Image& image = *settings.image;
    const std::array<int, 3> rgb = image.rgbChannels();
    std::vector<Rgb> pixels;
    pixels.reserve(std::size_t(image.width()) * std::size_t(image.height()));
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            pixels.push_back(Rgb{image.at(x, y, rgb[0]), image.at(x, y, rgb[1]), image.at(x, y, rgb[2])} *
                             settings.intensity);
    return std::make_shared<EnvironmentMap>(image.width(), image.height(), std::move(pixels));
}

// The bounds of the visible instances: the transformed corners of each still one's object box,
// in double; if any moves, also Embree's bounds of the committed scene, which enclose every
// moving instance over the whole shutter (its BVH must).
Bounds3f worldBounds(const InstancedScene& geometry) {
    Bounds3f world;
    bool moving = false;
    for (std::size_t i = 0; i < geometry.instanceCount(); ++i) {
        const InstanceId id{static_cast<std::uint32_t>(i)};
        if (!geometry.isVisible(id)) continue;
        if (geometry.isMoving(id)) {
            moving = true;
            continue;
        }
        const Bounds3f local = bounds(geometry.prototypeMesh(geometry.prototypeOf(id)));
        const Mat4& m = geometry.worldFromObject(id);
        for (int corner = 0; corner < 8; ++corner) {
            const Vec3 p{corner & 1 ? local.upper.x : local.lower.x, corner & 2 ? local.upper.y : local.lower.y,
                         corner & 4 ? local.upper.z : local.lower.z};
            world.expand(Vec3f(transformPoint(m, p)));
        }
    }
    if (moving) {
        const Bounds3f all = geometry.bounds();
        if (!all.isEmpty()) {
            world.expand(all.lower);
            world.expand(all.upper);
        }
    }
    return world;
}

// A stand-in for a scale component that is zero at some motion steps but not all: this
// fraction of the component's largest magnitude over the steps. Small enough to look like
// nothing, large enough that the interpolated transform's float inverse stays accurate.
constexpr double kZeroScaleStandIn = 1e-6;

double& component(Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

// Replaces zero scale components as kZeroScaleStandIn says, with the sign of the nearest step
// where the component is not zero. False if some component is zero at every step (the object is
// flat for the whole shutter: nothing to trace).
bool standInForZeroScales(std::vector<TrsTransform>& steps) {
    for (int axis = 0; axis < 3; ++axis) {
        double largest = 0;
        for (TrsTransform& step : steps) largest = std::max(largest, std::abs(component(step.scale, axis)));
        if (largest == 0) return false;
        for (std::size_t k = 0; k < steps.size(); ++k) {
            if (component(steps[k].scale, axis) != 0) continue;
            double sign = 1;
            for (std::size_t d = 1; d < steps.size(); ++d) {
                const double later = k + d < steps.size() ? component(steps[k + d].scale, axis) : 0;
                const double earlier = k >= d ? component(steps[k - d].scale, axis) : 0;
                if (later != 0 || earlier != 0) {
                    sign = later != 0 ? std::copysign(1.0, later) : std::copysign(1.0, earlier);
                    break;
                }
            }
            component(steps[k].scale, axis) = sign * kZeroScaleStandIn * largest;
        }
    }
    return true;
}

bool hasZeroScale(const TrsTransform& t) { return t.scale.x == 0 || t.scale.y == 0 || t.scale.z == 0; }

// The object's rotation normalized; a MathError naming the object (object "name": rotation ...)
// for one that cannot be. The name is formatted only then: every object is placed every frame,
// and formatting every name was a sizeable part of that (benchmarks/README.md, gltf_benchmark).
Quaternion normalizedRotation(const Quaternion& rotation, const std::string& objectName) {
    try {
        return normalize(rotation, {});
    } catch (const MathError&) {
        return normalize(rotation, fmt::format("object \"{}\": rotation", objectName));  // throws again, named
    }
}

}  // namespace

RenderWorld::RenderWorld(const Scene& scene)
    : m_scene(scene), m_geometry(m_device), m_environmentMap(makeEnvironmentMap(scene.environment)) {
    std::vector<bool> filtered(scene.meshes.size(), false);
    for (const SceneObject& object : scene.objects)
        for (std::size_t material : object.slotMaterials)
            if (MaterialHitFilter::isNeededBy(scene.materials[material])) filtered[object.mesh] = true;
    std::vector<PrototypeId> prototypes;
    prototypes.reserve(scene.meshes.size());
    for (std::size_t i = 0; i < scene.meshes.size(); ++i)
        prototypes.push_back(m_geometry.addPrototype(scene.meshes[i].mesh, filtered[i] ? &m_hitFilter : nullptr));

    std::vector<const Material*> slots;
    for (const SceneObject& object : scene.objects) {
        const InstanceId instance = m_geometry.addInstance(
            prototypes[object.mesh], toMatrix(object.worldFromObject.at(scene.animation.firstFrame)), object.name);
        slots.clear();
        for (std::size_t material : object.slotMaterials) slots.push_back(&scene.materials[material]);
        const TriangleMesh& mesh = scene.meshes[object.mesh].mesh;
        m_materials.addInstance(slots, object.shadowCatcher, !mesh.colors.empty());

        EmissiveObject emissive{instance, {}};
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            if (const Material* m = slots[mesh.materialSlot(t)]; m->emissive() && !m->emissionTexture())
                emissive.triangles.push_back(static_cast<std::uint32_t>(t));
        if (!emissive.triangles.empty()) m_emissiveObjects.push_back(std::move(emissive));
    }
    m_geometry.commit();
}

void RenderWorld::setObjectTransforms(std::span<const Mat4> worldFromObject) {
    for (std::size_t i = 0; i < worldFromObject.size(); ++i) {
        m_geometry.setInstanceTransform(instanceOf(i), worldFromObject[i]);
        m_geometry.setInstanceVisible(instanceOf(i), true);
    }
    m_geometry.commit();
}

void RenderWorld::setObjectTransforms(std::span<const TrsTransform> transforms) {
    if (transforms.size() != m_scene.objects.size())
        throw Error(fmt::format("{}: placing the objects: expected {} transforms, one per object, found {}",
                                m_scene.sourcePath, m_scene.objects.size(), transforms.size()));
    for (std::size_t i = 0; i < transforms.size(); ++i) {
        const InstanceId instance = instanceOf(i);
        if (hasZeroScale(transforms[i])) {
            m_geometry.setInstanceVisible(instance, false);
            continue;
        }
        TrsTransform t = transforms[i];
        t.rotation = normalizedRotation(t.rotation, m_scene.objects[i].name);
        m_geometry.setInstanceTransform(instance, toMatrix(t));
        m_geometry.setInstanceVisible(instance, true);
    }
    m_geometry.commit();
}

void RenderWorld::setObjectMotion(std::size_t object, std::span<const TrsTransform> steps) {
    const InstanceId instance = instanceOf(object);
    if (steps.size() < 2 || steps.size() > std::size_t(kMaxMotionSteps))
        throw Error(fmt::format("object \"{}\": motion needs 2 to {} time steps, found {}",
                                m_scene.objects[object].name, kMaxMotionSteps, steps.size()));
    m_steps.assign(steps.begin(), steps.end());
    if (!standInForZeroScales(m_steps)) {
        m_geometry.setInstanceVisible(instance, false);
        return;
    }
    const bool still =
        std::all_of(m_steps.begin(), m_steps.end(), [&](const TrsTransform& t) { return t == m_steps.front(); });
    if (still) {
        TrsTransform t = m_steps.front();
        t.rotation = normalizedRotation(t.rotation, m_scene.objects[object].name);
        m_geometry.setInstanceTransform(instance, toMatrix(t));
    } else {
        m_geometry.setInstanceMotion(instance, m_steps);
    }
    m_geometry.setInstanceVisible(instance, true);
}

void RenderWorld::commit() { m_geometry.commit(); }

bool RenderWorld::hasMotion() const {
    for (std::size_t i = 0; i < m_geometry.instanceCount(); ++i) {
        const InstanceId id{static_cast<std::uint32_t>(i)};
        if (m_geometry.isVisible(id) && m_geometry.isMoving(id)) return true;
    }
    return false;
}

InstanceId RenderWorld::instanceOf(std::size_t object) const {
    if (object >= m_geometry.instanceCount())
        throw Error(
            fmt::format("{}: no object {} (the scene has {})", m_scene.sourcePath, object, m_geometry.instanceCount()));
    return InstanceId{static_cast<std::uint32_t>(object)};
}

LightSet RenderWorld::gatherLights() const {
    LightSet lights;
    for (const EmissiveObject& object : m_emissiveObjects) {
        // Hidden emitters emit nothing; moving ones are for BSDF sampling alone (see the header).
        if (!m_geometry.isVisible(object.instance) || m_geometry.isMoving(object.instance)) continue;
        const Mat4& m = m_geometry.worldFromObject(object.instance);
        // A mirror turns the winding of the transformed vertices inside out, but not the
        // normals of hits (the inverse transpose keeps them outside): swap two vertices so that
        // the light emits from the side a hit calls front.
        const bool mirrored = determinant(m.linear()) < 0;
        const TriangleMesh& mesh = m_geometry.prototypeMesh(m_geometry.prototypeOf(object.instance));
        for (std::uint32_t t : object.triangles) {
            const Triangle& tri = mesh.triangles[t];
            const EmissiveMaterial& emitter = *m_materials.at(object.instance, mesh.materialSlot(t)).emissive();
            // Transformed in double: the light sampler's pdf must match the hit's position,
            // which the geometry module also computes in double.
            EmissiveTriangle e;
            e.p0 = Vec3f(transformPoint(m, Vec3(mesh.positions[tri[0]])));
            e.p1 = Vec3f(transformPoint(m, Vec3(mesh.positions[tri[1]])));
            e.p2 = Vec3f(transformPoint(m, Vec3(mesh.positions[tri[2]])));
            if (mirrored) std::swap(e.p1, e.p2);
            e.radiance = emitter.radiance;
            e.twoSided = emitter.twoSided;
            e.instanceId = static_cast<std::uint32_t>(object.instance);
            e.primitiveId = t;
            lights.triangles.push_back(e);
        }
    }
    for (const PointLightSettings& p : m_scene.pointLights)
        lights.pointLights.emplace_back(Vec3f(p.position), p.intensity);
    for (const SpotLightSettings& s : m_scene.spotLights)
        lights.spotLights.emplace_back(Vec3f(s.position), Vec3f(s.direction), s.intensity, float(s.innerAngle),
                                       float(s.outerAngle));
    for (const SphereLightSettings& l : m_scene.sphereLights)
        lights.sphereLights.emplace_back(Vec3f(l.position), float(l.radius), l.radiance, l.cameraVisible);
    for (const DiskLightSettings& l : m_scene.diskLights)
        lights.diskLights.emplace_back(Vec3f(l.position), Vec3f(l.direction), float(l.radius), l.radiance, l.twoSided,
                                       l.cameraVisible);
    for (const DirectionalLightSettings& d : m_scene.directionalLights)
        lights.directionalLights.emplace_back(Vec3f(d.direction), d.irradiance, float(d.angularDiameter));
    const EnvironmentSettings& environment = m_scene.environment;
    if (m_environmentMap)
        lights.environment.emplace(m_environmentMap, toMat3(environment.rotation));
    else if (!isBlack(environment.color))
        lights.environment.emplace(environment.color);
    lights.environmentCameraVisible = environment.cameraVisible;
    lights.cameraBackground = environment.background;

    const Bounds3f bounds = worldBounds(m_geometry);
    lights.sceneRadius = bounds.isEmpty() ? 0.0f : 0.5f * length(bounds.upper - bounds.lower);
    return lights;
}

}  // namespace versor
