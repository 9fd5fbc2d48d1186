// The extent of a model about to be put on a turntable: the bounding box of the vertices its
// faces use, in double precision, refused when it is a single point (nothing to frame).
#pragma once

#include <string>

#include "renderer/geometry/triangle_mesh.h"
#include "renderer/math/vec3.h"

namespace versor {

/// An axis-aligned box [lower, upper] in the model's own coordinates.
struct ModelBounds {
    /// The minimum corner.
    Vec3 lower;
    /// The maximum corner.
    Vec3 upper;

    /// The centre of the box.
    Vec3 centre() const { return 0.5 * (lower + upper); }
    /// upper - lower.
    Vec3 extent() const { return upper - lower; }
    /// Corner i (0..7): bit 0 picks x from upper, bit 1 y, bit 2 z.
    Vec3 corner(int i) const {
        return {(i & 1) ? upper.x : lower.x, (i & 2) ? upper.y : lower.y, (i & 4) ? upper.z : lower.z};
    }
};

/// The box of the vertices `mesh`'s triangles use (the ones that render). `file` names the model
/// in messages. Throws versor::Error when the box is a single point (every vertex at one place:
/// nothing to frame, no size to scale the studio by) or when the model is so far from its own
/// origin that single precision cannot tell its vertices apart (extent below 1e-6 of the
/// distance), which would render as a speck of noise.
ModelBounds modelBounds(const TriangleMesh& mesh, const std::string& file);

}  // namespace versor
