#include "renderer/render/render_world.h"

#include <algorithm>
#include <array>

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

Bounds3f worldBounds(const InstancedScene& geometry) {
    Bounds3f world;
    for (std::size_t i = 0; i < geometry.instanceCount(); ++i) {
        const InstanceId id{static_cast<std::uint32_t>(i)};
        const Bounds3f local = bounds(geometry.prototypeMesh(geometry.prototypeOf(id)));
        const Mat4& m = geometry.worldFromObject(id);
        for (int corner = 0; corner < 8; ++corner) {
            const Vec3 p{corner & 1 ? local.upper.x : local.lower.x, corner & 2 ? local.upper.y : local.lower.y,
                         corner & 4 ? local.upper.z : local.lower.z};
            world.expand(Vec3f(transformPoint(m, p)));
        }
    }
    return world;
}

}  // namespace

RenderWorld::RenderWorld(const Scene& scene)
    : m_scene(scene), m_geometry(m_device), m_environmentMap(makeEnvironmentMap(scene.environment)) {
    std::vector<PrototypeId> prototypes;
    prototypes.reserve(scene.meshes.size());
    for (const MeshAsset& asset : scene.meshes) prototypes.push_back(m_geometry.addPrototype(asset.mesh));

    std::vector<const Material*> slots;
    for (const SceneObject& object : scene.objects) {
        const InstanceId instance =
            m_geometry.addInstance(prototypes[object.mesh], toMatrix(object.worldFromObject), object.name);
        slots.clear();
        for (std::size_t material : object.slotMaterials) slots.push_back(&scene.materials[material]);
        m_materials.addInstance(slots);

        const TriangleMesh& mesh = scene.meshes[object.mesh].mesh;
        EmissiveObject emissive{instance, {}};
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            if (slots[mesh.materialSlot(t)]->emissive()) emissive.triangles.push_back(static_cast<std::uint32_t>(t));
        if (!emissive.triangles.empty()) m_emissiveObjects.push_back(std::move(emissive));
    }
    m_geometry.commit();
}

void RenderWorld::setObjectTransforms(std::span<const Mat4> worldFromObject) {
    for (std::size_t i = 0; i < worldFromObject.size(); ++i)
        m_geometry.setInstanceTransform(InstanceId{static_cast<std::uint32_t>(i)}, worldFromObject[i]);
    m_geometry.commit();
}

LightSet RenderWorld::gatherLights() const {
    LightSet lights;
    for (const EmissiveObject& object : m_emissiveObjects) {
        const Mat4& m = m_geometry.worldFromObject(object.instance);
        const TriangleMesh& mesh = m_geometry.prototypeMesh(m_geometry.prototypeOf(object.instance));
        for (std::uint32_t t : object.triangles) {
            const Triangle& tri = mesh.triangles[t];
            const EmissiveMaterial& emitter =
                *m_materials.at(object.instance, mesh.materialSlot(t)).emissive();
            // Transformed in double: the light sampler's pdf must match the hit's position,
            // which the geometry module also computes in double.
            EmissiveTriangle e;
            e.p0 = Vec3f(transformPoint(m, Vec3(mesh.positions[tri[0]])));
            e.p1 = Vec3f(transformPoint(m, Vec3(mesh.positions[tri[1]])));
            e.p2 = Vec3f(transformPoint(m, Vec3(mesh.positions[tri[2]])));
            e.radiance = emitter.radiance;
            e.twoSided = emitter.twoSided;
            e.instanceId = static_cast<std::uint32_t>(object.instance);
            e.primitiveId = t;
            lights.triangles.push_back(e);
        }
    }
    for (const PointLightSettings& p : m_scene.pointLights) lights.pointLights.emplace_back(Vec3f(p.position), p.intensity);
    for (const DirectionalLightSettings& d : m_scene.directionalLights)
        lights.directionalLights.emplace_back(Vec3f(d.direction), d.irradiance);
    const EnvironmentSettings& environment = m_scene.environment;
    if (m_environmentMap)
        lights.environment.emplace(m_environmentMap, toMat3(environment.rotation));
    else if (!isBlack(environment.color))
        lights.environment.emplace(environment.color);

    const Bounds3f bounds = worldBounds(m_geometry);
    lights.sceneRadius = bounds.isEmpty() ? 0.0f : 0.5f * length(bounds.upper - bounds.lower);
    return lights;
}

}  // namespace versor
