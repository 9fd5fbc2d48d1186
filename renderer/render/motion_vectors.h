// Screen-space motion vectors for the `motion` AOV, as Cycles' vector pass gives its first two
// components: for a camera ray's first hit, where its surface point was in the previous frame
// minus where it is in this one, in pixels (x right, y down).
//
// The surface point is taken in its object's own space (the hit triangle's vertices
// interpolated with the hit's barycentrics, in double), then placed by the object's transform
// at this frame and at the previous one (frame - 1 on the scene's timeline, where the tracks
// extrapolate or hold as they do anywhere; a glTF child's composed with its parents'), and
// projected by the scene's camera at each of those frames. Both positions come from the same
// arithmetic, so an object and camera that do not move give exactly 0; and that case skips the
// arithmetic altogether. With motion blur, "this frame" is the frame's own time, not the
// sample's shutter time: the vectors are those of the frame's instant, as the denoiser pairs
// frames. A point that is behind the previous camera (or this one) has no position there and
// gets no motion (0).
#pragma once

#include <vector>

#include "renderer/geometry/hit.h"
#include "renderer/integrator/camera.h"
#include "renderer/math/mat4.h"
#include "renderer/math/vec2.h"
#include "renderer/scene/scene.h"

namespace versor {

class MotionVectors {
public:
    /// The motion from frame `frame` of `scene` back to frame - 1, at the scene's output
    /// resolution. `scene` must outlive it. Throws versor::Error when the camera at either frame
    /// is not a valid camera (Camera's constructor).
    MotionVectors(const Scene& scene, double frame);

    /// The motion of the point `hit` found, in pixels. The hit must be on a world of `scene`
    /// (RenderWorld: instance i places object i), at any ray time.
    Vec2f at(const Hit& hit) const;

private:
    struct ObjectMotion {
        Mat4 current, previous;  // worldFromObject at the frame and at the one before
        bool still = false;      // the same matrix at both, and the camera still too
    };

    const Scene& m_scene;
    Camera m_current, m_previous;
    std::vector<ObjectMotion> m_objects;
};

}  // namespace versor
