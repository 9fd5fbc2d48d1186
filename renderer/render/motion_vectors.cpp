#include "renderer/render/motion_vectors.h"

#include <cassert>
#include <optional>

#include <fmt/format.h>

#include "renderer/core/error.h"

#include "renderer/render/frame_poses.h"
#include "renderer/render/scene_renderer.h"

namespace versor {

namespace {

// The scene's camera at the frame before `frame`, its error saying which frame and why.
Camera previousCamera(const Scene& scene, double frame) {
    try {
        return makeCamera(scene, frame - 1.0);
    } catch (const Error& e) {
        throw Error(fmt::format("{}: the camera at frame {}, the one before frame {} that the motion AOV needs: {}",
                                scene.sourcePath, frame - 1.0, frame, e.what()));
    }
}

}  // namespace

MotionVectors::MotionVectors(const Scene& scene, double frame)
    : m_scene(scene), m_current(makeCamera(scene, frame)), m_previous(previousCamera(scene, frame)) {
    const bool cameraStill = m_current.worldFromCamera() == m_previous.worldFromCamera();
    const FramePoses current = posesAt(scene, frame), previous = posesAt(scene, frame - 1.0);
    m_objects.reserve(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Mat4& now = current.objects[i].matrix;
        const Mat4& before = previous.objects[i].matrix;
        m_objects.push_back({now, before, cameraStill && now == before});
    }
}

Vec2f MotionVectors::at(const Hit& hit) const {
    const std::size_t object = static_cast<std::size_t>(hit.instance);
    assert(object < m_objects.size());
    const ObjectMotion& motion = m_objects[object];
    if (motion.still) return {};
    // The object-space point, as hit reconstruction interpolates it (InstancedScene::placeHit).
    const TriangleMesh& mesh = m_scene.meshes[m_scene.objects[object].mesh].mesh;
    const Triangle& triangle = mesh.triangles[hit.primitive];
    const double b1 = hit.barycentrics.x, b2 = hit.barycentrics.y, b0 = 1.0 - b1 - b2;
    const Vec3 p = Vec3(mesh.positions[triangle[0]]) * b0 + Vec3(mesh.positions[triangle[1]]) * b1 +
                   Vec3(mesh.positions[triangle[2]]) * b2;
    const std::optional<Vec2> now = m_current.rasterPosition(transformPoint(motion.current, p));
    const std::optional<Vec2> before = m_previous.rasterPosition(transformPoint(motion.previous, p));
    if (!now || !before) return {};
    return {static_cast<float>(before->x - now->x), static_cast<float>(before->y - now->y)};
}

}  // namespace versor
