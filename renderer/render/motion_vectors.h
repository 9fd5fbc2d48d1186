// Screen-space motion vectors for the `motion` AOV, as Cycles' vector pass gives them: for a
// camera ray's first hit, where its surface point was in the previous frame minus where it is in
// this one (the pass's first two components), and where it will be in the next frame minus where
// it is in this one (its last two), in pixels (x right, y down).
//
// The surface point is taken in its object's own space (the hit triangle's vertices
// interpolated with the hit's barycentrics, in double), then placed by the object's transform
// at this frame and at each neighbour (frame - 1 and frame + 1 on the scene's timeline, where the
// tracks extrapolate or hold as they do anywhere; a glTF child's composed with its parents'), and
// projected by the scene's camera at each of those frames. All positions come from the same
// arithmetic, so an object and camera that do not move between this frame and a neighbour give
// exactly 0 towards it; and that case skips the arithmetic altogether. With motion blur, "this
// frame" is the frame's own time, not the sample's shutter time: the vectors are those of the
// frame's instant, as the denoiser pairs frames. A point that is behind a neighbour's camera (or
// this one) has no position there and gets no motion (0) towards it; the other direction keeps
// its own.
#pragma once

#include <optional>
#include <vector>

#include "renderer/film/screen_motion.h"
#include "renderer/geometry/hit.h"
#include "renderer/integrator/camera.h"
#include "renderer/math/mat4.h"
#include "renderer/math/vec2.h"
#include "renderer/scene/scene.h"

namespace versor {

class MotionVectors {
public:
    /// The motion from frame `frame` of `scene` back to frame - 1 and on to frame + 1, at the
    /// scene's output resolution. `scene` must outlive it. Throws versor::Error when the camera at
    /// any of the three frames is not a valid camera (Camera's constructor).
    MotionVectors(const Scene& scene, double frame);

    /// The motion of the point `hit` found, in pixels. The hit must be on a world of `scene`
    /// (RenderWorld: instance i places object i), at any ray time.
    ScreenMotion at(const Hit& hit) const;

private:
    // The scene at a frame beside this one: its camera, every object's worldFromObject there,
    // and which objects do not move between this frame and it under a camera that does not move
    // either (their motion towards it is exactly 0).
    struct Neighbour {
        Camera camera;
        std::vector<Mat4> worldFromObject;
        std::vector<bool> still;
    };
    // The scene at frame + step (-1 or +1), compared with this frame's `camera` and
    // `worldFromObject`.
    static Neighbour neighbourOf(const Scene& scene, double frame, double step, const Camera& camera,
                                 const std::vector<Mat4>& worldFromObject);
    // Where the object-space point `p` of object `object` is at `there`, minus `now`, its raster
    // position at this frame; 0 when it does not move towards there or has no position at either.
    static Vec2f offsetTo(const Neighbour& there, std::size_t object, const Vec3& p, const std::optional<Vec2>& now);

    const Scene& m_scene;
    // This frame's camera and placements, declared before the neighbours, which are made from
    // them.
    Camera m_camera;
    std::vector<Mat4> m_worldFromObject;
    Neighbour m_previous, m_next;
};

}  // namespace versor
