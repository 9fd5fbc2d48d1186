#include "renderer/geometry/prototype.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include "renderer/geometry/keyed_context.h"

namespace versor {
namespace {

static_assert(sizeof(Vec3f) == 3 * sizeof(float), "Embree reads positions as packed RTC_FORMAT_FLOAT3");
static_assert(sizeof(Triangle) == 3 * sizeof(std::uint32_t), "Embree reads triangles as packed RTC_FORMAT_UINT3");

// sin^2 of the angle below which three equal vertex normals count as the face's own direction.
constexpr double kFlatSineSquared = 1e-12;

template <typename T>
T interpolate(const T& a, const T& b, const T& c, double b1, double b2) {
    return a * (1.0 - b1 - b2) + b * b1 + c * b2;
}

// Embree's filter function of a filtered prototype's geometry, for both kinds of query: each
// candidate still valid goes to the prototype's HitFilter, and one it refuses is marked invalid,
// which makes Embree ignore the hit and traverse on. Under an instance, Embree passes the ray
// in the instance's object space and the hit's instance id in instID[0]; the sign of the
// object-space dot product with the face normal is the world one's (the normal turns by the
// inverse transpose, the direction by the matrix).
template <bool kShadowRays>
void filterCandidates(const RTCFilterFunctionNArguments* args) {
    const Prototype& prototype = *static_cast<const Prototype*>(args->geometryUserPtr);
    const HitFilter& filter = *prototype.hitFilter();
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const std::uint32_t primitive = RTCHitN_primID(args->hit, args->N, i);
        const TriangleRecord& record = prototype.triangleRecord(primitive);
        const Vec3f direction{RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                              RTCRayN_dir_z(args->ray, args->N, i)};
        const CandidateHit candidate{InstanceId{RTCHitN_instID(args->hit, args->N, i, 0)},
                                     primitive,
                                     record.materialSlot,
                                     {RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i)},
                                     dot(direction, record.faceNormal) > 0.0f,
                                     kShadowRays,
                                     rayKeyOf(*args, i)};
        if (!filter.keeps(candidate)) args->valid[i] = 0;
    }
}

}  // namespace

Prototype::Prototype(Device& device, TriangleMesh mesh, const HitFilter* filter)
    : m_mesh(std::move(mesh)), m_filter(filter) {
    validate(m_mesh);
    m_bounds = versor::bounds(m_mesh);
    makeRecords();
    // Embree reads every vertex with a 16-byte load, i.e. 4 bytes past the last Vec3f: keep that
    // much spare capacity (reading capacity, not size, so the mesh itself is unchanged).
    m_mesh.positions.reserve(m_mesh.positions.size() + 1);

    const std::string what = fmt::format("building the BVH of mesh \"{}\"", m_mesh.name);
    RTCDevice rtc = device.handle();
    m_scene = rtcNewScene(rtc);
    device.check(what + ": rtcNewScene");
    try {
        build(device, what);
    } catch (...) {
        rtcReleaseScene(m_scene);
        throw;
    }
}

void Prototype::build(Device& device, const std::string& what) {
    rtcSetSceneFlags(m_scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(m_scene, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geometry = rtcNewGeometry(device.handle(), RTC_GEOMETRY_TYPE_TRIANGLE);
    device.check(what + ": rtcNewGeometry");
    rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, m_mesh.positions.data(), 0,
                               sizeof(Vec3f), m_mesh.positions.size());
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m_mesh.triangles.data(), 0,
                               sizeof(Triangle), m_mesh.triangles.size());
    if (m_filter) {
        rtcSetGeometryUserData(geometry, this);
        rtcSetGeometryIntersectFilterFunction(geometry, filterCandidates<false>);
        rtcSetGeometryOccludedFilterFunction(geometry, filterCandidates<true>);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(m_scene, geometry, 0);
    // The scene holds the geometry from here on.
    rtcReleaseGeometry(geometry);
    device.check(what + ": setting up the triangle geometry");
    rtcCommitScene(m_scene);
    device.check(what + ": rtcCommitScene");
}

void Prototype::makeRecords() {
    m_records.resize(m_mesh.triangles.size());
    for (std::size_t i = 0; i < m_records.size(); ++i) {
        const Triangle& tri = m_mesh.triangles[i];
        const Vec3 p0(m_mesh.positions[tri[0]]), p1(m_mesh.positions[tri[1]]), p2(m_mesh.positions[tri[2]]);
        const Vec3 face = cross(p1 - p0, p2 - p0);
        TriangleRecord& r = m_records[i];
        r.faceNormal = Vec3f(face);
        r.materialSlot = m_mesh.materialSlot(i);
        if (m_mesh.normals.empty()) {
            r.shadesFlat = true;
            continue;
        }
        const Vec3f &n0 = m_mesh.normals[tri[0]], &n1 = m_mesh.normals[tri[1]], &n2 = m_mesh.normals[tri[2]];
        if (!(n0 == n1 && n1 == n2)) continue;
        const Vec3 n(n0);
        const double nn = dot(n, n), ff = dot(face, face);
        // Zero normals interpolate to zero, which a hit replaces by the geometric normal too.
        r.shadesFlat = nn == 0.0 || (ff > 0.0 && lengthSquared(cross(n, face)) < kFlatSineSquared * nn * ff);
    }
}

Prototype::~Prototype() {
    if (m_scene) rtcReleaseScene(m_scene);
}

SurfacePoint Prototype::surfaceAt(std::uint32_t primitive, float b1, float b2) const {
    const Triangle& tri = m_mesh.triangles[primitive];
    const Vec3 p0(m_mesh.positions[tri[0]]), p1(m_mesh.positions[tri[1]]), p2(m_mesh.positions[tri[2]]);
    SurfacePoint s;
    s.position = interpolate(p0, p1, p2, b1, b2);
    s.geometricNormal = cross(p1 - p0, p2 - p0);
    if (!m_mesh.normals.empty())
        s.shadingNormal = interpolate(Vec3(m_mesh.normals[tri[0]]), Vec3(m_mesh.normals[tri[1]]),
                                      Vec3(m_mesh.normals[tri[2]]), b1, b2);
    s.uv = textureCoordinatesAt(primitive, b1, b2);
    s.materialSlot = m_mesh.materialSlot(primitive);
    return s;
}

Vec2f Prototype::textureCoordinatesAt(std::uint32_t primitive, float b1, float b2) const {
    if (m_mesh.uvs.empty()) return {0.0f, 0.0f};
    const Triangle& tri = m_mesh.triangles[primitive];
    const Vec2f &t0 = m_mesh.uvs[tri[0]], &t1 = m_mesh.uvs[tri[1]], &t2 = m_mesh.uvs[tri[2]];
    const double w0 = 1.0 - b1 - b2;
    return {float(w0 * t0.x + b1 * t1.x + b2 * t2.x), float(w0 * t0.y + b1 * t1.y + b2 * t2.y)};
}

VertexTangent Prototype::tangentAt(std::uint32_t primitive, float b1, float b2) const {
    const Triangle& tri = m_mesh.triangles[primitive];
    const VertexTangent &t0 = m_mesh.tangents[tri[0]], &t1 = m_mesh.tangents[tri[1]], &t2 = m_mesh.tangents[tri[2]];
    return {Vec3f(interpolate(Vec3(t0.direction), Vec3(t1.direction), Vec3(t2.direction), b1, b2)), t0.sign};
}

Rgb Prototype::vertexColorAt(std::uint32_t primitive, float b1, float b2) const {
    if (m_mesh.colors.empty()) return {1.0f, 1.0f, 1.0f};
    const Triangle& tri = m_mesh.triangles[primitive];
    return Rgb(
        interpolate(Vec3(m_mesh.colors[tri[0]]), Vec3(m_mesh.colors[tri[1]]), Vec3(m_mesh.colors[tri[2]]), b1, b2));
}

}  // namespace versor
