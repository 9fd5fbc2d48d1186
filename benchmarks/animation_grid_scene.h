// The animation benchmark's scene: one generated 1M-triangle mesh (render_dense_mesh.h) shared by
// a square grid of instances above a ground plane, every instance turning on its own, so that
// each frame moves every instance and the top level must be rebuilt over all of them.
#pragma once

#include <string>

#include "renderer/scene/scene.h"

namespace versor::bench {

struct GridSceneOptions {
    /// Instances of the one mesh, laid out row by row on a ceil(sqrt(n))-wide square grid.
    int instances = 100;
    /// Frames 1..frames (at least 2).
    int frames = 48;
    /// Square image side, pixels.
    int resolution = 256;
    int samplesPerPixel = 16;
    int threads = 2;
    /// The torus knot's rings and ring vertices: 2 * segments * sides triangles (1M by default).
    int knotSegments = 4000;
    int knotSides = 125;
    /// Where "frame.####.exr" is written (the scene's folder).
    std::string outputFolder = ".";
};

/// Builds the scene. Every instance's rotation is animated (from a fixed seed): even instances
/// spin one turn about their own tilted axis over the animation (a turntable loop, slerp keys
/// from spinKeys), odd ones slerp through 4 random rotations keyed at the first frame, the last,
/// and two in between. Translation and scale stay fixed. The camera looks down at the whole
/// grid; a sun, a sky colour and the ground light it.
Scene makeInstanceGridScene(const GridSceneOptions& options);

/// Triangles traced per frame: every object's mesh, counted once per object.
std::size_t instancedTriangleCount(const Scene& scene);

}  // namespace versor::bench
