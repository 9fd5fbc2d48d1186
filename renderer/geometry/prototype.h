// A prototype: one triangle mesh in its own Embree scene, its BVH built once with the highest
// quality (spatial splits) and then shared by every instance of it, whatever the frame. It keeps
// the mesh, both to feed Embree without a copy and to interpolate normals and uvs at hits.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/geometry/bounds3f.h"
#include "renderer/geometry/device.h"
#include "renderer/geometry/hit_filter.h"
#include "renderer/geometry/triangle_mesh.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

typedef struct RTCSceneTy* RTCScene;

namespace versor {

/// The surface at a point of a prototype, in its object space, in double precision.
struct SurfacePoint {
    /// Interpolated position.
    Vec3 position;
    /// (p1 - p0) x (p2 - p0): not normalized (its length is twice the triangle's area).
    Vec3 geometricNormal;
    /// Interpolated vertex normals, not normalized; zero when the mesh has no normals.
    Vec3 shadingNormal;
    /// Interpolated uvs; (0, 0) when the mesh has none.
    Vec2f uv;
    /// The triangle's material slot.
    std::uint32_t materialSlot = 0;
};

/// What hit reconstruction needs of one triangle besides its vertices, worked out once per
/// prototype so that no hit recomputes it.
struct TriangleRecord {
    /// (p1 - p0) x (p2 - p0) in double (exact products of the float edges, so a thin triangle
    /// keeps its direction), rounded once to float: the object-space face normal, not normalized.
    Vec3f faceNormal;
    /// The triangle's material slot.
    std::uint32_t materialSlot = 0;
    /// True when the shading normal is the geometric one: the mesh has no normals, its three
    /// vertex normals are zero, or they are bitwise equal and parallel (or opposite) to
    /// faceNormal within 1e-6 radians (a flat-shaded face), so that interpolating them would
    /// only reproduce the face's direction, rounded differently.
    bool shadesFlat = false;
};

/// An immutable mesh with its committed Embree scene. Not copyable or movable (Embree holds
/// pointers into its vertex and index arrays).
class Prototype {
public:
    /// Validates the mesh (throws versor::Error naming it, see validate()) and builds its BVH:
    /// RTC_BUILD_QUALITY_HIGH, RTC_SCENE_FLAG_ROBUST (watertight: no rays slip between triangles
    /// that share an edge, at a cost in throughput: benchmarks/README.md). Throws EmbreeError if
    /// Embree fails. With a `filter` (which must outlive the prototype), every candidate hit on
    /// its triangles, of closest-hit and occlusion queries alike, counts only if the filter
    /// keeps it (hit_filter.h); the queries must then come from InstancedScene, whose context
    /// carries the ray keys.
    Prototype(Device& device, TriangleMesh mesh, const HitFilter* filter = nullptr);
    ~Prototype();
    Prototype(const Prototype&) = delete;
    Prototype& operator=(const Prototype&) = delete;

    /// The committed Embree scene, to be instanced.
    RTCScene scene() const { return m_scene; }

    /// The mesh as given.
    const TriangleMesh& mesh() const { return m_mesh; }

    /// The mesh's bounds in object space.
    const Bounds3f& bounds() const { return m_bounds; }

    /// The surface of triangle `primitive` at barycentrics (b1, b2) as Embree reports them
    /// (u, v): position = (1 - b1 - b2) p0 + b1 p1 + b2 p2.
    SurfacePoint surfaceAt(std::uint32_t primitive, float b1, float b2) const;

    /// The interpolated texture coordinates of triangle `primitive` at barycentrics (b1, b2);
    /// (0, 0) when the mesh has none. surfaceAt(...).uv, without the rest.
    Vec2f textureCoordinatesAt(std::uint32_t primitive, float b1, float b2) const;

    /// The interpolated tangent of triangle `primitive` at barycentrics (b1, b2), not
    /// normalized (MikkTSpace interpolates it so), with the triangle's handedness (its vertices
    /// share one: tangent_generation.h). The mesh must have tangents.
    VertexTangent tangentAt(std::uint32_t primitive, float b1, float b2) const;

    /// The interpolated vertex colour of triangle `primitive` at barycentrics (b1, b2); white
    /// when the mesh has no colours.
    Rgb vertexColorAt(std::uint32_t primitive, float b1, float b2) const;

    /// The precomputed facts of triangle `primitive` (in range).
    const TriangleRecord& triangleRecord(std::uint32_t primitive) const { return m_records[primitive]; }

    /// The filter given at construction, or nullptr.
    const HitFilter* hitFilter() const { return m_filter; }

private:
    void build(Device& device, const std::string& what);
    void makeRecords();

    TriangleMesh m_mesh;
    Bounds3f m_bounds;
    std::vector<TriangleRecord> m_records;
    const HitFilter* m_filter = nullptr;
    RTCScene m_scene = nullptr;
};

}  // namespace versor
