// Shared by the turntable tests: OBJ boxes of any size and place, the projection of world points
// through a loaded scene's camera, and (from tests/unit/image/temp_dir.h) a temporary folder.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "renderer/math/mat4.h"
#include "renderer/math/vec3.h"
#include "renderer/scene/scene.h"
#include "renderer/turntable/model_bounds.h"
#include "renderer/turntable/turntable_framing.h"
#include "tests/unit/image/temp_dir.h"

namespace versor::test {

/// Writes `text` to `path`.
inline void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
}

/// An OBJ box from `lower` to `upper` (12 triangles, outward-facing).
inline std::string boxObj(const Vec3& lower, const Vec3& upper) {
    std::string text;
    for (int i = 0; i < 8; ++i)
        text += fmt::format("v {:.17g} {:.17g} {:.17g}\n", (i & 1) ? upper.x : lower.x, (i & 2) ? upper.y : lower.y,
                            (i & 4) ? upper.z : lower.z);
    // Corner i has bit 0 = x, bit 1 = y, bit 2 = z; OBJ indices start at 1.
    text += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    return text;
}

/// A framing request for the eight corners of `box` (scenes rendered from a box OBJ frame the
/// same points), spun about `axis`, seen at frame angle 0 only.
inline FramingRequest boxRequest(const ModelBounds& box, const Vec3& axis, double elevation, double fov = 30,
                                 int width = 320, int height = 240) {
    FramingRequest request;
    for (int i = 0; i < 8; ++i) request.points.push_back(box.corner(i));
    request.axis = axis;
    request.elevationDegrees = elevation;
    request.verticalFovDegrees = fov;
    request.width = width;
    request.height = height;
    return request;
}

/// Where a world point lands in the image of `scene`'s camera at `frame`: normalized device
/// coordinates, -1..1 across the width and the height (y up), and whether it is in front.
struct Projected {
    double x = 0, y = 0;
    bool inFront = false;
    bool inside() const { return inFront && std::abs(x) <= 1.0 && std::abs(y) <= 1.0; }
};

inline Projected project(const Scene& scene, double frame, const Vec3& world) {
    const Mat4 cameraFromWorld = inverseAffine(toMatrix(scene.camera.worldFromCamera.at(frame)));
    const Vec3 p = transformPoint(cameraFromWorld, world);
    const double tanHalf = std::tan(0.5 * scene.camera.verticalFovDegrees * std::numbers::pi / 180.0);
    const double aspect = double(scene.output.width) / double(scene.output.height);
    Projected result;
    result.inFront = p.z < 0;
    result.x = p.x / (-p.z) / (tanHalf * aspect);
    result.y = p.y / (-p.z) / tanHalf;
    return result;
}

}  // namespace versor::test
