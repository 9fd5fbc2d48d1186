#include "benchmarks/animation_raw_top_level.h"

#include <array>
#include <chrono>

#include <fmt/format.h>

#include "benchmarks/animation_commit_timer.h"
#include "renderer/core/error.h"

namespace versor::bench {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Our Mat4 is m[row][col] for column vectors; Embree's FLOAT3X4_COLUMN_MAJOR element
// [3 * col + row] is the same entry (the bottom row 0 0 0 1 is implied).
std::array<float, 12> columnMajor3x4(const Mat4& m) {
    std::array<float, 12> out{};
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 3; ++row) out[std::size_t(3 * col + row)] = float(m.m[row][col]);
    return out;
}

}  // namespace

RawTopLevel::RawTopLevel(std::span<const MeshAsset> meshes, std::span<const std::size_t> objectMeshes) {
    m_device = rtcNewDevice(nullptr);
    if (!m_device) throw Error("animation_benchmark: rtcNewDevice failed for the raw Embree reference");
    for (const MeshAsset& asset : meshes) m_prototypes.push_back(buildPrototype(asset.mesh));

    // The renderer's top-level settings (renderer/geometry/instanced_scene.cpp).
    m_top = rtcNewScene(m_device);
    rtcSetSceneFlags(m_top, RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(m_top, RTC_BUILD_QUALITY_MEDIUM);
    const std::array<float, 12> identity = columnMajor3x4(Mat4::identity());
    for (const std::size_t mesh : objectMeshes) {
        RTCGeometry instance = rtcNewGeometry(m_device, RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(instance, m_prototypes.at(mesh));
        rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity.data());
        realCommitGeometry(instance);
        rtcAttachGeometry(m_top, instance);
        m_instances.push_back(instance);
    }
    realCommitScene(m_top);
    check("building the top level");
}

// The prototype's BVH quality is Embree's default (medium), not the renderer's high: the top
// level sees each instance as its prototype's bounding box moved by its transform, which is the
// same box whatever the BVH inside, and a medium build is several times quicker.
RTCScene RawTopLevel::buildPrototype(const TriangleMesh& mesh) {
    RTCScene scene = rtcNewScene(m_device);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry triangles = rtcNewGeometry(m_device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* positions = static_cast<float*>(rtcSetNewGeometryBuffer(
        triangles, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        triangles, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
    check("allocating a prototype's buffers");
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        positions[3 * i + 0] = mesh.positions[i].x;
        positions[3 * i + 1] = mesh.positions[i].y;
        positions[3 * i + 2] = mesh.positions[i].z;
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (std::size_t k = 0; k < 3; ++k) indices[3 * t + k] = mesh.triangles[t][k];
    realCommitGeometry(triangles);
    rtcAttachGeometry(scene, triangles);
    rtcReleaseGeometry(triangles);
    realCommitScene(scene);
    check("building a prototype");
    return scene;
}

RawTopLevel::~RawTopLevel() {
    for (RTCGeometry instance : m_instances) rtcReleaseGeometry(instance);
    if (m_top) rtcReleaseScene(m_top);
    for (RTCScene prototype : m_prototypes) rtcReleaseScene(prototype);
    if (m_device) rtcReleaseDevice(m_device);
}

RawPlacementTiming RawTopLevel::place(std::span<const Mat4> worldFromObject) {
    if (worldFromObject.size() != m_instances.size())
        throw Error(fmt::format("animation_benchmark: {} transforms for {} raw instances", worldFromObject.size(),
                                m_instances.size()));
    // Converted before the clock starts: the renderer's float conversion is its own work, and
    // this is the reference for Embree's.
    std::vector<std::array<float, 12>> matrices;
    matrices.reserve(worldFromObject.size());
    for (const Mat4& m : worldFromObject) matrices.push_back(columnMajor3x4(m));

    RawPlacementTiming timing;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < m_instances.size(); ++i) {
        rtcSetGeometryTransform(m_instances[i], 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, matrices[i].data());
        realCommitGeometry(m_instances[i]);
    }
    timing.instanceSeconds = secondsSince(start);
    const auto commitStart = std::chrono::steady_clock::now();
    realCommitScene(m_top);
    timing.commitSeconds = secondsSince(commitStart);
    check("committing the top level");
    return timing;
}

void RawTopLevel::check(const char* what) const {
    const RTCError error = rtcGetDeviceError(m_device);
    if (error != RTC_ERROR_NONE)
        throw Error(fmt::format("animation_benchmark: raw Embree reference: {}: Embree error {}", what, int(error)));
}

}  // namespace versor::bench
