#include "renderer/render/motion_vectors.h"

#include <cassert>

#include <fmt/format.h>

#include "renderer/core/error.h"

#include "renderer/render/frame_poses.h"
#include "renderer/render/scene_renderer.h"

namespace versor {

namespace {

// The scene's camera at frame + step, the frame before `frame` (step -1) or after it (+1), its
// error saying which frame and why.
Camera neighbouringCamera(const Scene& scene, double frame, double step) {
    try {
        return makeCamera(scene, frame + step);
    } catch (const Error& e) {
        throw Error(fmt::format("{}: the camera at frame {}, the one {} frame {} that the motion AOV needs: {}",
                                scene.sourcePath, frame + step, step < 0.0 ? "before" : "after", frame, e.what()));
    }
}

std::vector<Mat4> worldFromObjectAt(const Scene& scene, double frame) {
    std::vector<Mat4> matrices;
    for (const Pose& pose : posesAt(scene, frame).objects) matrices.push_back(pose.matrix);
    return matrices;
}

}  // namespace

MotionVectors::MotionVectors(const Scene& scene, double frame)
    : m_scene(scene), m_camera(makeCamera(scene, frame)), m_worldFromObject(worldFromObjectAt(scene, frame)),
      m_previous(neighbourOf(scene, frame, -1.0, m_camera, m_worldFromObject)),
      m_next(neighbourOf(scene, frame, 1.0, m_camera, m_worldFromObject)) {}

MotionVectors::Neighbour MotionVectors::neighbourOf(const Scene& scene, double frame, double step, const Camera& camera,
                                                    const std::vector<Mat4>& worldFromObject) {
    Neighbour there{neighbouringCamera(scene, frame, step), worldFromObjectAt(scene, frame + step), {}};
    const bool cameraStill = camera.worldFromCamera() == there.camera.worldFromCamera();
    there.still.reserve(worldFromObject.size());
    for (std::size_t i = 0; i < worldFromObject.size(); ++i)
        there.still.push_back(cameraStill && worldFromObject[i] == there.worldFromObject[i]);
    return there;
}

Vec2f MotionVectors::offsetTo(const Neighbour& there, std::size_t object, const Vec3& p,
                              const std::optional<Vec2>& now) {
    if (there.still[object]) return {};
    const std::optional<Vec2> then = there.camera.rasterPosition(transformPoint(there.worldFromObject[object], p));
    if (!now || !then) return {};
    return {static_cast<float>(then->x - now->x), static_cast<float>(then->y - now->y)};
}

ScreenMotion MotionVectors::at(const Hit& hit) const {
    const std::size_t object = static_cast<std::size_t>(hit.instance);
    assert(object < m_worldFromObject.size());
    if (m_previous.still[object] && m_next.still[object]) return {};
    // The object-space point, as hit reconstruction interpolates it (InstancedScene::placeHit).
    const TriangleMesh& mesh = m_scene.meshes[m_scene.objects[object].mesh].mesh;
    const Triangle& triangle = mesh.triangles[hit.primitive];
    const double b1 = hit.barycentrics.x, b2 = hit.barycentrics.y, b0 = 1.0 - b1 - b2;
    const Vec3 p = Vec3(mesh.positions[triangle[0]]) * b0 + Vec3(mesh.positions[triangle[1]]) * b1 +
                   Vec3(mesh.positions[triangle[2]]) * b2;
    const std::optional<Vec2> now = m_camera.rasterPosition(transformPoint(m_worldFromObject[object], p));
    return {offsetTo(m_previous, object, p, now), offsetTo(m_next, object, p, now)};
}

}  // namespace versor
