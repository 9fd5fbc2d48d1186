// The two-level scene the renderer traces: prototypes (one BVH per mesh, built once) placed by
// instances (a transform each) in a top-level Embree scene that is cheap to rebuild every frame.
// Animating an object means setInstanceTransform + commit, which rebuilds only the top level
// (benchmarks/README.md); tests and the animation code read prototypeBuildCount()
// to prove meshes are built once per sequence. The frame loop is Embree's instanced_geometry
// tutorial: set transforms, rtcCommitGeometry per moved instance, rtcCommitScene on the top level.
//
// Motion blur: an instance may instead be given uniform time steps over the shutter
// (setInstanceMotion), which Embree interpolates at each ray's time (Ray::time in [0, 1]).
// They are handed over as RTCQuaternionDecompositions, so Embree slerps the rotation (see
// setInstanceMotion for exactly how); hit reconstruction reads back Embree's own interpolated
// transform at the ray's time, so shading sees the geometry Embree hit. Objects that vanish for
// a frame (a zero scale) are switched off with setInstanceVisible rather than given a singular
// transform.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "renderer/geometry/bounds3f.h"
#include "renderer/geometry/device.h"
#include "renderer/geometry/hit.h"
#include "renderer/geometry/hit_filter.h"
#include "renderer/geometry/prototype.h"
#include "renderer/geometry/ray.h"
#include "renderer/geometry/triangle_mesh.h"
#include "renderer/math/mat3.h"
#include "renderer/math/mat4.h"
#include "renderer/math/rgb.h"
#include "renderer/math/trs_transform.h"

typedef struct RTCGeometryTy* RTCGeometry;

namespace versor {

/// Prototypes, their instances and the top-level Embree scene over them.
///
/// Threading: intersect() and occluded() are const and may run concurrently from any number of
/// threads once commit() has returned; every other call must not overlap with them or each other.
class InstancedScene {
public:
    /// An empty scene on `device`, which must outlive it. Throws EmbreeError.
    explicit InstancedScene(Device& device);
    ~InstancedScene();
    InstancedScene(const InstancedScene&) = delete;
    InstancedScene& operator=(const InstancedScene&) = delete;

    /// Builds the mesh's BVH now (RTC_BUILD_QUALITY_HIGH, committed once, never rebuilt) and
    /// returns its id. Throws versor::Error for an invalid mesh (see validate()), EmbreeError
    /// if Embree fails. With a `filter` (which must outlive the scene), every instance of the
    /// prototype is hit only where the filter keeps the candidate hit, by every query below
    /// (hit_filter.h); without one, its triangles are opaque and cost nothing more.
    PrototypeId addPrototype(TriangleMesh mesh, const HitFilter* filter = nullptr);

    /// Places a prototype with the transform p_world = worldFromObject * p_object; `name` (the
    /// scene object's) is for error messages. The id is the instance's Embree geometry ID
    /// (rtcAttachGeometryByID), so ids are dense and stable. Takes effect at the next commit().
    /// Throws versor::Error for an unknown prototype or a singular transform.
    InstanceId addInstance(PrototypeId prototype, const Mat4& worldFromObject, std::string name);

    /// Moves an instance. Converts to float here and only here, as
    /// RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR: our Mat4 is stored row-major, m[row][col], for column
    /// vectors, so Embree's element [4 * col + row] is m[row][col] (its bottom row 0 0 0 1 is
    /// ignored). Keeps the double matrix and the inverse transpose of its linear part for
    /// normals. A moving instance becomes static again (one time step). Throws versor::Error
    /// naming the instance if the matrix is singular (e.g. a zero scale), not finite, or leaves
    /// float range; the instance is then unchanged. A static instance given the matrix it has (to
    /// the bit) is left as it is: it needs no commit.
    void setInstanceTransform(InstanceId instance, const Mat4& worldFromObject);

    /// Makes an instance move over the shutter: steps[k] is its transform at ray time
    /// k / (steps.size() - 1), for 2 to 129 uniform steps (Embree's limit). Each step goes to
    /// Embree as an RTCQuaternionDecomposition (scale and the pivot's shift, then the rotation as
    /// a quaternion with its REAL part first, then translation: TrsTransform's matrix), set with
    /// rtcSetGeometryTimeStepCount + rtcSetGeometryTransformQuaternion. Between steps k and
    /// k + 1 Embree then interpolates at f = time * (steps - 1) - k: translation and scale
    /// linearly, the rotation by slerp on the shorter arc (it negates the second quaternion when
    /// their dot product is negative; nlerp when it exceeds 0.9995, i.e. steps under 3.6
    /// degrees apart; a polynomial acos, within 1.4e-6 radians, otherwise). That is our
    /// slerp(RotationPath::Shortest) of TrsTransform's parts, so a step list from motionSteps
    /// moves exactly as the animation does. Rotations are normalized and their signs chained
    /// (each on the hemisphere of the one before) here, in double. Prototypes are untouched.
    /// Throws versor::Error naming the instance and the step if a step is singular (a zero
    /// scale), not finite, leaves float range, or has a zero rotation; if a scale component
    /// changes sign between two steps (the object would pass through flat in between); if two
    /// steps are a half turn apart (no shorter arc); if the pivot differs between steps; or for
    /// a step count outside 2..129. The instance is then unchanged.
    void setInstanceMotion(InstanceId instance, std::span<const TrsTransform> steps);

    /// Switches an instance on or off (rtcEnableGeometry / rtcDisableGeometry), e.g. for an
    /// object scaled to nothing at a frame. A hidden instance is never hit and keeps its
    /// transform. Instances start visible. Takes effect at the next commit().
    void setInstanceVisible(InstanceId instance, bool visible);

    /// Commits the instances changed since the last commit, then the top-level scene (a fast
    /// RTC_BUILD_QUALITY_MEDIUM rebuild over the instances' boxes; prototype BVHs are untouched);
    /// nothing when nothing changed.
    /// Throws EmbreeError.
    void commit();

    /// The closest hit with t in [tMin, tMax] (tMax may be infinite), or nullopt. Throws
    /// versor::Error unless commit() followed the last change. A ray Embree cannot trace (a NaN
    /// or a component beyond 1.8e18 in origin or direction, tMin < 0 or NaN, tMax NaN) misses and
    /// is counted in invalidRayCount() rather than crashing Embree.
    /// A ray whose time is not in [0, 1] (or NaN) is untraceable too. `key` names the ray to the
    /// prototypes' hit filters (RayKey).
    std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax, const RayKey& key = {}) const;

    /// The closest hits of rays that start close together and point alike, such as one pixel's
    /// camera rays: hits[i] = intersect(rays[i], 0, +infinity), as Embree's packet traversal
    /// answers it (a bundle of coherent rays costs far less that way than one ray at a time).
    /// Untraceable rays miss and are counted, as in intersect(). hits.size() must equal
    /// rays.size(); at most kMaxCoherentRays rays per call. Ray i is keyed as `firstKey` with
    /// sample firstKey.sample + i (a pixel's consecutive samples).
    void intersectCoherent(std::span<const Ray> rays, std::span<std::optional<Hit>> hits,
                           const RayKey& firstKey = {}) const;
    static constexpr std::size_t kMaxCoherentRays = 64;

    /// Static instances of prototypes with at most this many triangles keep them placed in the
    /// world (52 bytes a triangle), so that a hit reads its world vertices and normal instead of
    /// transforming them. Those are the scenes where the hit's reconstruction weighs most
    /// against Embree's work (a room of boxes and rectangles, benchmarks/README.md); a big mesh's
    /// rays cost Embree far more, and 10000 instances of a 128-triangle prop hold 67 MB.
    static constexpr std::size_t kMaxPlacedTriangles = 128;

    /// True if anything lies along origin + t * direction for t in [0, tMax] at ray time `time`
    /// (a shadow ray from an already-offset origin, at the time of the path it serves). Same
    /// rules as intersect(), `key` too.
    bool occluded(const Vec3f& origin, const Vec3f& direction, float tMax, float time = 0.0f,
                  const RayKey& key = {}) const;

    /// How many rays intersect() and occluded() refused as untraceable since construction: a
    /// renderer bug upstream (a NaN direction), which the renderer should report.
    std::size_t invalidRayCount() const { return m_invalidRays.load(std::memory_order_relaxed); }

    /// How many prototype BVHs have been built: one per addPrototype, and never more.
    std::size_t prototypeBuildCount() const { return m_prototypeBuildCount; }

    /// Number of prototypes added.
    std::size_t prototypeCount() const { return m_prototypes.size(); }
    /// Number of instances added.
    std::size_t instanceCount() const { return m_instances.size(); }

    /// The texture coordinates at a hit this scene returned; (0, 0) when its mesh has none.
    Vec2f textureCoordinates(const Hit& hit) const;
    /// The world tangent at a hit this scene returned on a ray at `time`, for normal mapping:
    /// the mesh's interpolated tangent (Prototype::tangentAt) turned like a direction by the
    /// linear part of the instance's transform at that time, not normalized, and its sign
    /// flipped under a mirroring transform, so that sign * cross(shadingNormal, direction)
    /// points along increasing v in the world as it does on the mesh. The mesh must have
    /// tangents.
    VertexTangent worldTangent(const Hit& hit, float time) const;
    /// The vertex colour at a hit this scene returned (Prototype::vertexColorAt); white when its
    /// mesh has none.
    Rgb vertexColor(const Hit& hit) const;
    /// The texture coordinates on triangle `primitive` of an instance's prototype at
    /// barycentrics as Hit::barycentrics (a candidate hit's, hit_filter.h); all in range.
    Vec2f textureCoordinates(InstanceId instance, std::uint32_t primitive, const Vec2f& barycentrics) const;
    /// Texture-space length per world length on the triangle of a hit this scene returned:
    /// sqrt(uv area / world area), what turns a ray cone's width into a texture footprint
    /// (ray_cone.h). 0 when the mesh has no uvs or the triangle no area. A moving instance is
    /// measured at its worldFromObject() (the pose it was added with), not at the ray's time.
    float uvLengthPerWorldLength(const Hit& hit) const;

    /// A prototype's mesh (e.g. to map material slots of hits).
    const TriangleMesh& prototypeMesh(PrototypeId prototype) const;

    /// The prototype an instance places.
    PrototypeId prototypeOf(InstanceId instance) const;

    /// An instance's current transform (the double-precision one given, not Embree's float copy);
    /// for a moving instance, its first step's (shutter open).
    const Mat4& worldFromObject(InstanceId instance) const;

    /// The transform a ray at `time` (in [0, 1]) meets: for a moving instance Embree's own
    /// interpolation of its steps (rtcGetGeometryTransform, float, read back into double), the
    /// matrix hits are reconstructed with; for a static one, worldFromObject(). Needs commit().
    Mat4 worldFromObjectAt(InstanceId instance, float time) const;

    /// True while an instance has motion steps (setInstanceMotion, not setInstanceTransform since).
    bool isMoving(InstanceId instance) const;
    /// A moving instance's steps as Embree has them (normalized, sign-chained rotations); empty
    /// for a static instance.
    std::span<const TrsTransform> motionSteps(InstanceId instance) const;
    /// False while an instance is switched off by setInstanceVisible.
    bool isVisible(InstanceId instance) const;
    /// The name an instance was added with.
    const std::string& instanceName(InstanceId instance) const;

    /// World bounds of the committed scene (empty when it has no instances).
    Bounds3f bounds() const;

private:
    // A triangle of a static instance of a small prototype, placed in the world once (see
    // kMaxPlacedTriangles).
    struct PlacedTriangle {
        Vec3f p0, p1, p2;  // world vertices, transformed in double and rounded once
        Vec3f normal;      // unit world face normal; zero where the triangle is degenerate
        std::uint32_t materialSlot = 0;
        bool shadesFlat = false;    // TriangleRecord::shadesFlat
        float coordinateScale = 0;  // Hit::coordinateScale of every point on it
    };

    struct Instance {
        RTCGeometry geometry = nullptr;
        PrototypeId prototype{};
        std::string name;
        Mat4 worldFromObject;
        // Inverse transpose of worldFromObject's linear part, rounded to float, row-major:
        // transforms normals (placeHit uses float for them).
        std::array<float, 9> normalFromObject{};
        // Max norms of worldFromObject's translation and linear part, from which its hits'
        // coordinateScale follows.
        double translationMagnitude = 0, linearMagnitude = 0;
        // A static instance of a small prototype: each of its triangles placed in the world.
        // Empty otherwise.
        std::vector<PlacedTriangle> placedTriangles;
        // The time steps of a moving instance; empty for a static one.
        std::vector<TrsTransform> motion;
        // Moved since the last commit().
        bool dirty = false;
        bool visible = true;
        // Static, of a small prototype, and moved since the last commit(): placedTriangles are
        // stale until commit() places them.
        bool placementPending = false;
    };

    Instance& instance(InstanceId id);
    const Instance& instance(InstanceId id) const;
    void requireCommitted(const char* what) const;
    void applyTransform(Instance& inst, const Mat4& worldFromObject);
    // Fills inst.placedTriangles from its transform; `vertices` is scratch.
    void placeTriangles(Instance& inst, std::vector<Vec3f>& vertices) const;
    Mat4 embreeTransformAt(const Instance& inst, float time) const;
    // Writes every field of `hit` (in place, where the caller keeps it: see intersect()).
    void makeHit(InstanceId id, std::uint32_t primitive, float b1, float b2, float t, const Vec3f& direction,
                 float time, Hit& hit) const;

    Device* m_device;
    RTCScene m_top = nullptr;
    std::vector<std::unique_ptr<Prototype>> m_prototypes;
    std::vector<Instance> m_instances;
    // Scratch for placeTriangles at commit(): a small prototype's vertices in the world, kept to
    // reuse its capacity from instance to instance.
    std::vector<Vec3f> m_placedVertices;
    std::size_t m_prototypeBuildCount = 0;
    bool m_committed = false;
    mutable std::atomic<std::size_t> m_invalidRays{0};
};

}  // namespace versor
