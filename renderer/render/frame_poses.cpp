#include "renderer/render/frame_poses.h"

namespace versor {

namespace {

Pose poseOf(const AnimatedTransform& transform, double frame) {
    const TrsTransform parts = transform.at(frame);
    return {parts, toMatrix(parts)};
}

}  // namespace

FramePoses posesAt(const Scene& scene, double frame) {
    FramePoses poses;
    poses.frame = frame;
    poses.time = scene.animation.timeOf(frame);
    poses.camera = poseOf(scene.camera.worldFromCamera, frame);
    poses.objects.reserve(scene.objects.size());
    for (const SceneObject& object : scene.objects) poses.objects.push_back(poseOf(object.worldFromObject, frame));
    return poses;
}

}  // namespace versor
