#include "renderer/geometry/instanced_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <tbb/task_group.h>

#include "renderer/animation/animated_transform.h"
#include "renderer/geometry/keyed_context.h"
#include "renderer/math/quaternion.h"

namespace versor {
namespace {

// Below this |det| / (|c0| |c1| |c2|) the columns of the linear part are so nearly dependent
// that the inverse Embree computes in float would be wrong in its first digit or worse.
constexpr double kMinRelativeDeterminant = 1e-6;

// Embree (Debian builds it with assertions on) aborts on a ray whose origin or direction has a
// NaN or a component beyond 1.844e18, or whose interval is NaN or starts below 0. A NaN time
// would index a time segment with a garbage integer; times outside [0, 1] extrapolate.
bool isTraceable(const Vec3f& origin, const Vec3f& direction, float tMin, float tMax, float time) {
    constexpr float kLarge = 1.844e18f;
    const auto ok = [](const Vec3f& v) {
        return std::abs(v.x) <= kLarge && std::abs(v.y) <= kLarge && std::abs(v.z) <= kLarge;
    };
    return ok(origin) && ok(direction) && tMin >= 0.0f && !std::isnan(tMax) && time >= 0.0f && time <= 1.0f;
}

// The segment [tMin, tMax] of origin + t * direction at `time`, as Embree takes it; `sample`
// is the RayKey's part that is the ray's own (keyed_context.h).
RTCRay toEmbreeRay(const Vec3f& origin, const Vec3f& direction, float tMin, float tMax, float time,
                   std::uint32_t sample) {
    RTCRay ray;
    ray.org_x = origin.x;
    ray.org_y = origin.y;
    ray.org_z = origin.z;
    ray.tnear = tMin;
    ray.dir_x = direction.x;
    ray.dir_y = direction.y;
    ray.dir_z = direction.z;
    ray.time = time;
    ray.tfar = tMax;
    ray.mask = ~0u;
    ray.id = sample;
    ray.flags = 0;
    return ray;
}

// A closest-hit query for `ray`, no hit found yet.
RTCRayHit unanswered(const RTCRay& ray) {
    RTCRayHit rayHit;
    rayHit.ray = ray;
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayHit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rayHit;
}

// Embree's element [4 * col + row] is our m[row][col] (column-major 4x4, bottom row 0 0 0 1).
std::array<float, 16> toEmbreeColumnMajor(const Mat4& m) {
    std::array<float, 16> xfm{};
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) xfm[4 * col + row] = static_cast<float>(m.m[row][col]);
    return xfm;
}

// The transform Embree will see, rounded to float and back, so every test below is about what
// Embree gets.
Mat4 roundedToFloat(const Mat4& m) {
    Mat4 r = m;
    for (auto& row : r.m)
        for (double& x : row) x = static_cast<float>(x);
    return r;
}

// Embree ignores or asserts on geometry beyond this magnitude.
constexpr double kMaxWorldCoordinate = 1e18;

// who() names the transform in messages: instance "name", or instance "name", motion step k.
// It is called only for a transform that fails, so moving thousands of instances a frame
// formats no names.
template <typename Who>
void checkTransform(const Mat4& m, const Who& who, const Bounds3f& objectBounds) {
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 4; ++col) {
            const double x = m.m[row][col];
            if (!std::isfinite(x) || std::abs(x) > std::numeric_limits<float>::max())
                throw Error(
                    fmt::format("{}: transform entry [{}][{}] is {}; expected a finite "
                                "number within single precision",
                                who(), row, col, x));
        }
    const Mat3 linear = roundedToFloat(m).linear();
    const double columns = length(linear.column(0)) * length(linear.column(1)) * length(linear.column(2));
    const double det = determinant(linear);
    if (!(columns > 0) || std::abs(det) < kMinRelativeDeterminant * columns)
        throw Error(
            fmt::format("{}: transform is singular (determinant {} of its 3x3 part); it "
                        "flattens the object, e.g. a zero scale",
                        who(), det));
    const Mat3 inv = inverse(linear);
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            if (!(std::abs(inv.m[row][col]) <= std::numeric_limits<float>::max()))
                throw Error(
                    fmt::format("{}: transform scales by so little that its inverse "
                                "overflows single precision",
                                who()));
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p{(corner & 1) ? objectBounds.upper.x : objectBounds.lower.x,
                     (corner & 2) ? objectBounds.upper.y : objectBounds.lower.y,
                     (corner & 4) ? objectBounds.upper.z : objectBounds.lower.z};
        const Vec3 q = transformPoint(m, p);
        if (std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z)}) > kMaxWorldCoordinate)
            throw Error(
                fmt::format("{}: transform places the object at coordinates beyond "
                            "1e18 (({:g}, {:g}, {:g})), which Embree cannot trace",
                            who(), q.x, q.y, q.z));
    }
}

std::string instanceLabel(const std::string& name) { return fmt::format("instance \"{}\"", name); }

// A half turn between two steps has no shorter arc, and near one the float dot product Embree
// tests may pick the other arc than ours: |dot| below this (steps turning by 179.885 degrees or
// more, within 0.115 degrees of a half turn) is refused. motionSteps keeps steps 15 degrees
// apart.
constexpr double kMinStepDot = 1e-3;

// The steps as Embree will get them: rotations normalized, each flipped onto the hemisphere of
// the one before (the same rotations, and a float dot product Embree cannot read as negative),
// each step's matrix checked like a static transform, and no scale component changing sign
// between steps (the lerped scale would cross zero: a flat, singular instant).
std::vector<TrsTransform> checkedMotionSteps(std::span<const TrsTransform> steps, const std::string& name,
                                             const Bounds3f& objectBounds) {
    const std::string who = instanceLabel(name);
    if (steps.size() < 2 || steps.size() > std::size_t(kMaxMotionSteps))
        throw Error(fmt::format("{}: motion needs 2 to {} time steps, found {}", who, kMaxMotionSteps, steps.size()));
    std::vector<TrsTransform> checked(steps.begin(), steps.end());
    for (std::size_t k = 0; k < checked.size(); ++k) {
        const std::string step = fmt::format("{}, motion step {} of {}", who, k, checked.size());
        TrsTransform& t = checked[k];
        if (!isFinite(t.rotation) || lengthSquared(t.rotation) == 0.0)
            throw Error(
                fmt::format("{}: rotation is {}; expected a finite, non-zero quaternion", step, toString(t.rotation)));
        t.rotation = normalize(t.rotation, step);
        checkTransform(
            toMatrix(t), [&] { return step; }, objectBounds);
        if (k == 0) continue;
        const TrsTransform& previous = checked[k - 1];
        // Embree lerps the shift -S p and the translation t + p: right only for a fixed pivot.
        if (!(t.pivot == previous.pivot))
            throw Error(
                fmt::format("{}: pivot [{}, {}, {}] differs from step {}'s; a pivot cannot move during the "
                            "shutter",
                            step, t.pivot.x, t.pivot.y, t.pivot.z, k - 1));
        const double d = dot(previous.rotation, t.rotation);
        if (std::abs(d) < kMinStepDot)
            throw Error(
                fmt::format("{}: turns by a half turn from step {} (quaternion dot product {}); "
                            "there is no shorter arc to interpolate along: use more steps",
                            step, k - 1, d));
        if (d < 0) t.rotation = -t.rotation;
        for (int axis = 0; axis < 3; ++axis) {
            const double a = axis == 0 ? previous.scale.x : axis == 1 ? previous.scale.y : previous.scale.z;
            const double b = axis == 0 ? t.scale.x : axis == 1 ? t.scale.y : t.scale.z;
            if ((a < 0) != (b < 0))
                throw Error(
                    fmt::format("{}: scale {} changes sign from step {} ({}) to this one ({}); the "
                                "object would pass through flat in between, which cannot be traced",
                                step, "xyz"[axis], k - 1, a, b));
        }
    }
    return checked;
}

// Embree's decomposition T_e * R * S_e of our T * P * R * S * P^-1: S_e is upper triangular
// with the scale on its diagonal, no skew, and the shift -S p (so it maps x to S (x - p)); the
// quaternion has its real part first; T_e translates by t + p. Embree interpolates the shift
// and translation linearly, as our tracks do with the scale and translation (the pivot is fixed).
RTCQuaternionDecomposition toEmbreeDecomposition(const TrsTransform& t) {
    RTCQuaternionDecomposition qd;
    rtcInitQuaternionDecomposition(&qd);
    rtcQuaternionDecompositionSetScale(&qd, float(t.scale.x), float(t.scale.y), float(t.scale.z));
    rtcQuaternionDecompositionSetShift(&qd, float(-t.scale.x * t.pivot.x), float(-t.scale.y * t.pivot.y),
                                       float(-t.scale.z * t.pivot.z));
    rtcQuaternionDecompositionSetQuaternion(&qd, float(t.rotation.w), float(t.rotation.x), float(t.rotation.y),
                                            float(t.rotation.z));
    const Vec3 moved = t.translation + t.pivot;
    rtcQuaternionDecompositionSetTranslation(&qd, float(moved.x), float(moved.y), float(moved.z));
    return qd;
}

// What Embree reported about a hit, for placeHit.
struct HitPlacement {
    InstanceId instance;
    PrototypeId prototype;
    std::uint32_t primitive;
    float b1, b2, t;
    Vec3f direction;
};

// Row `r` of m applied to (x, y, z, w).
double rowDot(const Mat4& m, int r, double x, double y, double z, double w) {
    return m.m[r][0] * x + m.m[r][1] * y + m.m[r][2] * z + m.m[r][3] * w;
}

// Sets `unit` to v scaled to unit length (one division, not three) and returns true, or returns
// false when v is zero or not finite.
bool toUnit(const Vec3f& v, Vec3f& unit) {
    const float squared = dot(v, v);
    if (!(squared > 0.0f) || !(squared < std::numeric_limits<float>::infinity())) return false;
    unit = v * (1.0f / std::sqrt(squared));
    return true;
}

// m * v, m a normal matrix rounded to float (row-major): normals need no more (they are unit
// directions for shading and offsets), and float spares the latency of double square roots and
// divisions at every hit.
Vec3f transformNormal(const std::array<float, 9>& m, const Vec3f& v) {
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

std::array<float, 9> toFloat(const Mat3& m) {
    std::array<float, 9> f{};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) f[3 * row + col] = float(m.m[row][col]);
    return f;
}

// The unit world normal of a face, or zero when the transformed normal is zero or not finite.
Vec3f worldFaceNormal(const std::array<float, 9>& normalFromObject, const Vec3f& faceNormal) {
    Vec3f unit;
    return toUnit(transformNormal(normalFromObject, faceNormal), unit) ? unit : Vec3f{};
}

// The unit world shading normal at barycentrics (f0, f1, f2) of triangle `tri` of `mesh`: its
// vertex normals interpolated and turned by normalFromObject, flipped into the geometric
// normal's hemisphere; the geometric normal itself for a flat-shaded face or where they
// interpolate to zero.
Vec3f shadingNormalAt(const TriangleMesh& mesh, const Triangle& tri, bool shadesFlat,
                      const std::array<float, 9>& normalFromObject, float f0, float f1, float f2,
                      const Vec3f& geometricNormal) {
    Vec3f shading;
    if (shadesFlat || !toUnit(transformNormal(normalFromObject, mesh.normals[tri[0]] * f0 + mesh.normals[tri[1]] * f1 +
                                                                    mesh.normals[tri[2]] * f2),
                              shading))
        return geometricNormal;
    return dot(shading, geometricNormal) < 0.0f ? -shading : shading;
}

double maxNorm(const Vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// Max norm of m's translation column.
double translationMagnitude(const Mat4& m) {
    return std::max({std::abs(m.m[0][3]), std::abs(m.m[1][3]), std::abs(m.m[2][3])});
}

// The operator norm of m's linear part for the max norm: its largest absolute row sum.
double linearMagnitude(const Mat4& m) {
    double largest = 0;
    for (int r = 0; r < 3; ++r)
        largest = std::max(largest, std::abs(m.m[r][0]) + std::abs(m.m[r][1]) + std::abs(m.m[r][2]));
    return largest;
}

// Hit::coordinateScale of a triangle with object-space vertices p0, p1, p2 under a transform
// with these magnitudes: |T| + |L| max |p_i| bounds every number its world points are made of.
float coordinateScale(double translation, double linear, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    return float(translation + linear * std::max({maxNorm(p0), maxNorm(p1), maxNorm(p2)}));
}

// The distance, barycentrics and ids every hit carries.
void setIds(Hit& hit, const HitPlacement& h, std::uint32_t materialSlot) {
    hit.t = h.t;
    hit.barycentrics = {h.b1, h.b2};
    hit.instance = h.instance;
    hit.prototype = h.prototype;
    hit.primitive = h.primitive;
    hit.materialSlot = materialSlot;
}

// The hit on `prototype` placed in the world by worldFromObject, whose linear part's inverse
// transpose (rounded to float), normalFromObject, turns normals. It reads the mesh directly (the
// same arithmetic as Prototype::surfaceAt, without building its record) and only interpolates
// the attributes the mesh has, texture coordinates not at all (textureCoordinates() does, for
// the materials that read them); the face normal and material slot come precomputed from the
// prototype's TriangleRecord, and a flat-shaded face's shading normal is its geometric one.
// The position is computed in double from the float vertices (the products of floats are exact
// there), so it keeps the few-ulp accuracy offsetRayOrigin relies on even far from the origin.
void placeHit(const Prototype& prototype, const Mat4& worldFromObject, const std::array<float, 9>& normalFromObject,
              double translationMagnitude, double linearMagnitude, const HitPlacement& h, Hit& hit) {
    const TriangleMesh& mesh = prototype.mesh();
    const Triangle& tri = mesh.triangles[h.primitive];
    const TriangleRecord& record = prototype.triangleRecord(h.primitive);
    const Vec3 p0(mesh.positions[tri[0]]), p1(mesh.positions[tri[1]]), p2(mesh.positions[tri[2]]);
    const double b1 = h.b1, b2 = h.b2, b0 = 1.0 - b1 - b2;
    const Vec3 p = p0 * b0 + p1 * b1 + p2 * b2;

    setIds(hit, h, record.materialSlot);
    hit.position = {float(rowDot(worldFromObject, 0, p.x, p.y, p.z, 1.0)),
                    float(rowDot(worldFromObject, 1, p.x, p.y, p.z, 1.0)),
                    float(rowDot(worldFromObject, 2, p.x, p.y, p.z, 1.0))};
    hit.coordinateScale = coordinateScale(translationMagnitude, linearMagnitude, p0, p1, p2);
    // Embree never reports a hit on a zero-area triangle; guard against NaN all the same.
    hit.geometricNormal = worldFaceNormal(normalFromObject, record.faceNormal);
    if (hit.geometricNormal == Vec3f{}) hit.geometricNormal = -normalize(h.direction);
    hit.shadingNormal =
        shadingNormalAt(mesh, tri, record.shadesFlat, normalFromObject, float(b0), h.b1, h.b2, hit.geometricNormal);
}

}  // namespace

InstancedScene::InstancedScene(Device& device) : m_device(&device) {
    m_top = rtcNewScene(device.handle());
    device.check("creating the top-level scene: rtcNewScene");
    // Dynamic: rebuilt every frame over the instances' boxes, like Embree's instanced_geometry
    // tutorial. Medium quality (Embree's SAH builder) rather than the tutorial's low (its Morton
    // builder): over instances the SAH build is the faster of the two, less than half the time
    // (benchmarks/README.md). Robust so rays cannot slip between neighbouring boxes.
    rtcSetSceneFlags(m_top, RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(m_top, RTC_BUILD_QUALITY_MEDIUM);
    try {
        device.check("creating the top-level scene");
    } catch (...) {
        rtcReleaseScene(m_top);
        throw;
    }
}

InstancedScene::~InstancedScene() {
    for (Instance& inst : m_instances) rtcReleaseGeometry(inst.geometry);
    if (m_top) rtcReleaseScene(m_top);
}

PrototypeId InstancedScene::addPrototype(TriangleMesh mesh, const HitFilter* filter) {
    m_prototypes.push_back(std::make_unique<Prototype>(*m_device, std::move(mesh), filter));
    ++m_prototypeBuildCount;
    return PrototypeId{static_cast<std::uint32_t>(m_prototypes.size() - 1)};
}

InstanceId InstancedScene::addInstance(PrototypeId prototype, const Mat4& worldFromObject, std::string name) {
    const auto index = static_cast<std::size_t>(prototype);
    if (index >= m_prototypes.size())
        throw Error(
            fmt::format("instance \"{}\": no prototype {} (the scene has {})", name, index, m_prototypes.size()));
    checkTransform(
        worldFromObject, [&] { return instanceLabel(name); }, m_prototypes[index]->bounds());
    const auto id = InstanceId{static_cast<std::uint32_t>(m_instances.size())};

    Instance inst{nullptr, prototype, std::move(name), {}, {}, 0, 0, {}, {}, true, true, false};
    inst.geometry = rtcNewGeometry(m_device->handle(), RTC_GEOMETRY_TYPE_INSTANCE);
    const std::string what = fmt::format("adding instance \"{}\"", inst.name);
    m_device->check(what + ": rtcNewGeometry");
    try {
        rtcSetGeometryInstancedScene(inst.geometry, m_prototypes[index]->scene());
        applyTransform(inst, worldFromObject);
        m_device->check(what);
        rtcAttachGeometryByID(m_top, inst.geometry, static_cast<unsigned>(id));
        m_device->check(what + ": rtcAttachGeometryByID");
    } catch (...) {
        rtcReleaseGeometry(inst.geometry);
        throw;
    }
    m_instances.push_back(std::move(inst));
    m_committed = false;
    return id;
}

void InstancedScene::setInstanceTransform(InstanceId id, const Mat4& worldFromObject) {
    Instance& inst = instance(id);
    // Where it already is, to the bit (a still object of an animated scene, placed every frame):
    // nothing to redo, and nothing for the next commit to rebuild.
    if (inst.motion.empty() && std::memcmp(&worldFromObject, &inst.worldFromObject, sizeof(Mat4)) == 0) return;
    checkTransform(
        worldFromObject, [&] { return instanceLabel(inst.name); },
        m_prototypes[static_cast<std::size_t>(inst.prototype)]->bounds());
    if (!inst.motion.empty()) {
        rtcSetGeometryTimeStepCount(inst.geometry, 1);
        inst.motion.clear();
    }
    applyTransform(inst, worldFromObject);
    m_device->check([&] { return fmt::format("moving instance \"{}\": rtcSetGeometryTransform", inst.name); });
    inst.dirty = true;
    m_committed = false;
}

void InstancedScene::setInstanceMotion(InstanceId id, std::span<const TrsTransform> steps) {
    Instance& inst = instance(id);
    std::vector<TrsTransform> checked =
        checkedMotionSteps(steps, inst.name, m_prototypes[static_cast<std::size_t>(inst.prototype)]->bounds());
    rtcSetGeometryTimeStepCount(inst.geometry, static_cast<unsigned>(checked.size()));
    for (std::size_t k = 0; k < checked.size(); ++k) {
        const RTCQuaternionDecomposition qd = toEmbreeDecomposition(checked[k]);
        rtcSetGeometryTransformQuaternion(inst.geometry, static_cast<unsigned>(k), &qd);
    }
    m_device->check(fmt::format("setting the motion of instance \"{}\": rtcSetGeometryTransformQuaternion", inst.name));
    inst.worldFromObject = toMatrix(checked.front());
    inst.normalFromObject = toFloat(transpose(inverse(inst.worldFromObject.linear())));
    inst.translationMagnitude = translationMagnitude(inst.worldFromObject);
    inst.linearMagnitude = linearMagnitude(inst.worldFromObject);
    inst.placedTriangles.clear();  // a moving instance's hits are placed at each hit's time
    inst.placementPending = false;
    inst.motion = std::move(checked);
    inst.dirty = true;
    m_committed = false;
}

void InstancedScene::setInstanceVisible(InstanceId id, bool visible) {
    Instance& inst = instance(id);
    if (inst.visible == visible) return;
    if (visible)
        rtcEnableGeometry(inst.geometry);
    else
        rtcDisableGeometry(inst.geometry);
    m_device->check(fmt::format("{} instance \"{}\"", visible ? "showing" : "hiding", inst.name));
    inst.visible = visible;
    m_committed = false;
}

void InstancedScene::applyTransform(Instance& inst, const Mat4& worldFromObject) {
    const std::array<float, 16> xfm = toEmbreeColumnMajor(worldFromObject);
    rtcSetGeometryTransform(inst.geometry, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, xfm.data());
    inst.worldFromObject = worldFromObject;
    inst.normalFromObject = toFloat(transpose(inverse(worldFromObject.linear())));
    inst.translationMagnitude = translationMagnitude(worldFromObject);
    inst.linearMagnitude = linearMagnitude(worldFromObject);
    // A small prototype's triangles are placed at the commit (placeTriangles), beside Embree's
    // build.
    inst.placementPending =
        m_prototypes[static_cast<std::size_t>(inst.prototype)]->mesh().triangles.size() <= kMaxPlacedTriangles;
    if (!inst.placementPending) inst.placedTriangles.clear();
}

void InstancedScene::placeTriangles(Instance& inst, std::vector<Vec3f>& vertices) const {
    const Prototype& prototype = *m_prototypes[static_cast<std::size_t>(inst.prototype)];
    const TriangleMesh& mesh = prototype.mesh();
    const Mat4& worldFromObject = inst.worldFromObject;
    const auto transformed = [&](std::uint32_t vertex) {
        return Vec3f(transformPoint(worldFromObject, Vec3(mesh.positions[vertex])));
    };
    // Each vertex transformed once, not once per corner (a box's 8 vertices for its triangles'
    // 36 corners: instances move every frame), unless the mesh has more vertices than its
    // triangles have corners (a slice of a larger vertex array). The same arithmetic either way.
    vertices.clear();
    if (mesh.positions.size() <= 3 * mesh.triangles.size())
        for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) vertices.push_back(transformed(v));
    const auto toWorld = [&](std::uint32_t vertex) {
        return vertices.empty() ? transformed(vertex) : vertices[vertex];
    };
    // Written field by field in place: a triangle built aside and copied in was read back, 16
    // bytes at a time, before its stores had landed (a stall per triangle; benchmarks/README.md,
    // gltf_benchmark).
    inst.placedTriangles.resize(mesh.triangles.size());
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
        const Triangle& tri = mesh.triangles[i];
        const TriangleRecord& record = prototype.triangleRecord(i);
        PlacedTriangle& placed = inst.placedTriangles[i];
        placed.p0 = toWorld(tri[0]);
        placed.p1 = toWorld(tri[1]);
        placed.p2 = toWorld(tri[2]);
        placed.normal = worldFaceNormal(inst.normalFromObject, record.faceNormal);
        placed.materialSlot = record.materialSlot;
        placed.shadesFlat = record.shadesFlat;
        placed.coordinateScale =
            coordinateScale(inst.translationMagnitude, inst.linearMagnitude, Vec3(mesh.positions[tri[0]]),
                            Vec3(mesh.positions[tri[1]]), Vec3(mesh.positions[tri[2]]));
    }
}

void InstancedScene::commit() {
    if (m_committed) return;  // nothing changed since the last commit
    for (Instance& inst : m_instances)
        if (std::exchange(inst.dirty, false)) rtcCommitGeometry(inst.geometry);
    m_device->check("committing the instances: rtcCommitGeometry");
    // The moved small prototypes' triangles are placed on another thread while Embree builds the
    // top level, which does not read them: with a second core free the frame's update then takes
    // the longer of the two instead of their sum (benchmarks/README.md, gltf_benchmark). Each
    // instance's triangles are its own, so the result does not depend on which thread placed them.
    tbb::task_group placing;
    placing.run([this] {
        for (Instance& inst : m_instances)
            if (std::exchange(inst.placementPending, false)) placeTriangles(inst, m_placedVertices);
    });
    rtcCommitScene(m_top);
    placing.wait();
    m_device->check("committing the top-level scene: rtcCommitScene");
    m_committed = true;
}

std::optional<Hit> InstancedScene::intersect(const Ray& ray, float tMin, float tMax, const RayKey& key) const {
    requireCommitted("intersect");
    // One optional, the only thing returned: the hit is written where the caller receives it.
    // A copy there would read back, 16 bytes at a time, what makeHit had just stored field by
    // field, and wait for each of those stores (no store-to-load forwarding) at every hit.
    std::optional<Hit> hit;
    if (!isTraceable(ray.origin, ray.direction, tMin, tMax, ray.time)) {
        m_invalidRays.fetch_add(1, std::memory_order_relaxed);
        return hit;
    }
    KeyedIntersectContext context = keyedContext(key);
    RTCRayHit rayHit = unanswered(toEmbreeRay(ray.origin, ray.direction, tMin, tMax, ray.time, key.sample));
    rtcIntersect1(m_top, &context.embree, &rayHit);
    if (rayHit.hit.geomID != RTC_INVALID_GEOMETRY_ID)
        makeHit(InstanceId{rayHit.hit.instID[0]}, rayHit.hit.primID, rayHit.hit.u, rayHit.hit.v, rayHit.ray.tfar,
                ray.direction, ray.time, hit.emplace());
    return hit;
}

void InstancedScene::intersectCoherent(std::span<const Ray> rays, std::span<std::optional<Hit>> hits,
                                       const RayKey& firstKey) const {
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    requireCommitted("intersectCoherent");
    if (rays.size() != hits.size())
        throw Error(fmt::format("intersectCoherent: {} rays but room for {} hits", rays.size(), hits.size()));
    if (rays.size() > kMaxCoherentRays)
        throw Error(
            fmt::format("intersectCoherent: {} rays, more than the {} of one call", rays.size(), kMaxCoherentRays));
    // Embree's stream entry point: with the coherent flag it gathers the rays into packets of
    // the machine's width and traverses each packet together.
    std::array<RTCRayHit, kMaxCoherentRays> rayHits;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const Ray& ray = rays[i];
        if (isTraceable(ray.origin, ray.direction, 0.0f, kInfinity, ray.time)) {
            rayHits[i] = unanswered(toEmbreeRay(ray.origin, ray.direction, 0.0f, kInfinity, ray.time,
                                                firstKey.sample + static_cast<std::uint32_t>(i)));
        } else {
            // An empty segment (tnear > tfar), which Embree skips, along a harmless line, so no
            // NaN reaches the packet arithmetic.
            m_invalidRays.fetch_add(1, std::memory_order_relaxed);
            rayHits[i] = unanswered(toEmbreeRay({0, 0, 0}, {0, 0, 1}, 1.0f, 0.0f, 0.0f, 0));
        }
    }
    KeyedIntersectContext context = keyedContext(firstKey);
    context.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect1M(m_top, &context.embree, rayHits.data(), static_cast<unsigned>(rays.size()), sizeof(RTCRayHit));
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const RTCRayHit& rayHit = rayHits[i];
        if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
            hits[i].reset();
            continue;
        }
        makeHit(InstanceId{rayHit.hit.instID[0]}, rayHit.hit.primID, rayHit.hit.u, rayHit.hit.v, rayHit.ray.tfar,
                rays[i].direction, rays[i].time, hits[i].emplace());
    }
}

bool InstancedScene::occluded(const Vec3f& origin, const Vec3f& direction, float tMax, float time,
                              const RayKey& key) const {
    requireCommitted("occluded");
    if (!isTraceable(origin, direction, 0.0f, tMax, time)) {
        m_invalidRays.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    KeyedIntersectContext context = keyedContext(key);
    RTCRay ray = toEmbreeRay(origin, direction, 0.0f, tMax, time, key.sample);
    rtcOccluded1(m_top, &context.embree, &ray);
    // Embree marks an occluded ray by setting tfar to -infinity.
    return ray.tfar < 0.0f;
}

// Embree's matrix at `time`, from its own interpolation (rtcGetGeometryTransform runs the slerp
// its instance intersector runs), so a reconstructed hit lies on the triangle Embree hit.
Mat4 InstancedScene::embreeTransformAt(const Instance& inst, float time) const {
    // Column-major 3x4: column c is xfm[3c .. 3c + 2], the translation is column 3.
    float xfm[12];
    rtcGetGeometryTransform(inst.geometry, time, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    Mat4 m = Mat4::identity();
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 3; ++row) m.m[row][col] = double(xfm[3 * col + row]);
    return m;
}

void InstancedScene::makeHit(InstanceId id, std::uint32_t primitive, float b1, float b2, float t,
                             const Vec3f& direction, float time, Hit& hit) const {
    const Instance& inst = m_instances[static_cast<std::size_t>(id)];
    const Prototype& prototype = *m_prototypes[static_cast<std::size_t>(inst.prototype)];
    const HitPlacement placement{id, inst.prototype, primitive, b1, b2, t, direction};
    if (!inst.placedTriangles.empty()) {
        // The triangle is in the world already: its position interpolated from the world
        // vertices in float, as Waechter and Binder's offset assumes (a few ulps of the
        // coordinates), and no transform at all.
        const PlacedTriangle& placed = inst.placedTriangles[primitive];
        const float b0 = 1.0f - b1 - b2;
        setIds(hit, placement, placed.materialSlot);
        hit.position = placed.p0 * b0 + placed.p1 * b1 + placed.p2 * b2;
        hit.coordinateScale = placed.coordinateScale;
        hit.geometricNormal = placed.normal == Vec3f{} ? -normalize(direction) : placed.normal;
        // Flat faces tested here, so that they do not read the mesh at all.
        hit.shadingNormal = placed.shadesFlat
                                ? hit.geometricNormal
                                : shadingNormalAt(prototype.mesh(), prototype.mesh().triangles[primitive], false,
                                                  inst.normalFromObject, b0, b1, b2, hit.geometricNormal);
        return;
    }
    if (inst.motion.empty()) {
        placeHit(prototype, inst.worldFromObject, inst.normalFromObject, inst.translationMagnitude,
                 inst.linearMagnitude, placement, hit);
        return;
    }
    const Mat4 worldFromObject = embreeTransformAt(inst, time);
    placeHit(prototype, worldFromObject, toFloat(transpose(inverse(worldFromObject.linear()))),
             translationMagnitude(worldFromObject), linearMagnitude(worldFromObject), placement, hit);
}

Vec2f InstancedScene::textureCoordinates(const Hit& hit) const {
    return m_prototypes[static_cast<std::size_t>(hit.prototype)]->textureCoordinatesAt(
        hit.primitive, hit.barycentrics.x, hit.barycentrics.y);
}

Rgb InstancedScene::vertexColor(const Hit& hit) const {
    return m_prototypes[static_cast<std::size_t>(hit.prototype)]->vertexColorAt(hit.primitive, hit.barycentrics.x,
                                                                                hit.barycentrics.y);
}

VertexTangent InstancedScene::worldTangent(const Hit& hit, float time) const {
    const VertexTangent object = m_prototypes[static_cast<std::size_t>(hit.prototype)]->tangentAt(
        hit.primitive, hit.barycentrics.x, hit.barycentrics.y);
    const Mat3 linear = worldFromObjectAt(hit.instance, time).linear();
    // A mirror turns cross(normal, tangent) around (cross(M a, M b) = det(M) M^-T cross(a, b)).
    const float sign = determinant(linear) < 0 ? -object.sign : object.sign;
    return {Vec3f(linear * Vec3(object.direction)), sign};
}

Vec2f InstancedScene::textureCoordinates(InstanceId id, std::uint32_t primitive, const Vec2f& barycentrics) const {
    return m_prototypes[static_cast<std::size_t>(m_instances[static_cast<std::size_t>(id)].prototype)]
        ->textureCoordinatesAt(primitive, barycentrics.x, barycentrics.y);
}

float InstancedScene::uvLengthPerWorldLength(const Hit& hit) const {
    const TriangleMesh& mesh = m_prototypes[static_cast<std::size_t>(hit.prototype)]->mesh();
    if (mesh.uvs.empty()) return 0.0f;
    const Triangle& tri = mesh.triangles[hit.primitive];
    const Vec2f uv1 = mesh.uvs[tri[1]] - mesh.uvs[tri[0]], uv2 = mesh.uvs[tri[2]] - mesh.uvs[tri[0]];
    const double uvArea = std::abs(double(uv1.x) * double(uv2.y) - double(uv1.y) * double(uv2.x));
    const Mat3 linear = instance(hit.instance).worldFromObject.linear();
    const auto worldEdge = [&](int k) {
        const Vec3f e = mesh.positions[tri[k]] - mesh.positions[tri[0]];
        return linear * Vec3{e.x, e.y, e.z};
    };
    const double worldArea = length(cross(worldEdge(1), worldEdge(2)));  // both areas doubled
    if (!(worldArea > 0.0)) return 0.0f;
    return static_cast<float>(std::sqrt(uvArea / worldArea));
}

const TriangleMesh& InstancedScene::prototypeMesh(PrototypeId prototype) const {
    const auto index = static_cast<std::size_t>(prototype);
    if (index >= m_prototypes.size())
        throw Error(fmt::format("no prototype {} (the scene has {})", index, m_prototypes.size()));
    return m_prototypes[index]->mesh();
}

PrototypeId InstancedScene::prototypeOf(InstanceId id) const { return instance(id).prototype; }

const Mat4& InstancedScene::worldFromObject(InstanceId id) const { return instance(id).worldFromObject; }

Mat4 InstancedScene::worldFromObjectAt(InstanceId id, float time) const {
    const Instance& inst = instance(id);
    if (inst.motion.empty()) return inst.worldFromObject;
    requireCommitted("worldFromObjectAt");
    if (!(time >= 0.0f && time <= 1.0f))
        throw Error(fmt::format("instance \"{}\": time {} is outside the shutter [0, 1]", inst.name, time));
    return embreeTransformAt(inst, time);
}

bool InstancedScene::isMoving(InstanceId id) const { return !instance(id).motion.empty(); }

std::span<const TrsTransform> InstancedScene::motionSteps(InstanceId id) const { return instance(id).motion; }

bool InstancedScene::isVisible(InstanceId id) const { return instance(id).visible; }

const std::string& InstancedScene::instanceName(InstanceId id) const { return instance(id).name; }

Bounds3f InstancedScene::bounds() const {
    requireCommitted("bounds");
    Bounds3f b;
    if (m_instances.empty()) return b;
    RTCBounds rtcBounds;
    rtcGetSceneBounds(m_top, &rtcBounds);
    b.expand({rtcBounds.lower_x, rtcBounds.lower_y, rtcBounds.lower_z});
    b.expand({rtcBounds.upper_x, rtcBounds.upper_y, rtcBounds.upper_z});
    return b;
}

InstancedScene::Instance& InstancedScene::instance(InstanceId id) {
    return const_cast<Instance&>(std::as_const(*this).instance(id));
}

const InstancedScene::Instance& InstancedScene::instance(InstanceId id) const {
    const auto index = static_cast<std::size_t>(id);
    if (index >= m_instances.size())
        throw Error(fmt::format("no instance {} (the scene has {})", index, m_instances.size()));
    return m_instances[index];
}

void InstancedScene::requireCommitted(const char* what) const {
    if (!m_committed) throw Error(fmt::format("InstancedScene::{} called before commit() took the last change", what));
}

}  // namespace versor
