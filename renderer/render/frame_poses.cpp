#include "renderer/render/frame_poses.h"

#include "renderer/animation/animated_transform.h"

namespace versor {

namespace {

Pose poseOf(const AnimatedTransform& transform, TransformsAtFrame& transforms) {
    const TrsTransform parts = transforms.at(transform);
    return {parts, toMatrix(parts)};
}

}  // namespace

FramePoses posesAt(const Scene& scene, double frame) {
    FramePoses poses;
    poses.frame = frame;
    poses.time = scene.animation.timeOf(frame);
    // The objects of a glTF file share their nodes' parents: each parent evaluated once.
    TransformsAtFrame transforms(frame);
    poses.camera = poseOf(scene.camera.worldFromCamera, transforms);
    poses.objects.reserve(scene.objects.size());
    for (const SceneObject& object : scene.objects) poses.objects.push_back(poseOf(object.worldFromObject, transforms));
    return poses;
}

std::vector<TrsTransform> objectPartsAt(const Scene& scene, double frame) {
    TransformsAtFrame transforms(frame);
    std::vector<TrsTransform> parts;
    parts.reserve(scene.objects.size());
    for (const SceneObject& object : scene.objects) parts.push_back(transforms.at(object.worldFromObject));
    return parts;
}

}  // namespace versor
