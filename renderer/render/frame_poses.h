// Where the camera and every object are at one frame of a scene's animation: each animated
// transform evaluated at the frame and multiplied into its matrix. One function computes this for
// the renderer's frame loop and for `versor inspect`, so what users inspect is what renders.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/math/mat4.h"
#include "renderer/math/trs_transform.h"
#include "renderer/scene/scene.h"

namespace versor {

/// One transform at one instant: its parts and the matrix toMatrix() builds from them.
struct Pose {
    TrsTransform parts;
    Mat4 matrix;
};

/// The scene's placement at one frame.
struct FramePoses {
    double frame = 0;
    /// The animation time of the frame (AnimationSettings::timeOf).
    double time = 0;
    Pose camera;
    /// In the order of Scene::objects.
    std::vector<Pose> objects;
};

/// Every transform of `scene` at `frame` (fractional frames are instants inside a shutter).
FramePoses posesAt(const Scene& scene, double frame);

/// posesAt(scene, frame).objects[i].parts for every object i, without the matrices: what the
/// renderer places every frame.
std::vector<TrsTransform> objectPartsAt(const Scene& scene, double frame);

}  // namespace versor
