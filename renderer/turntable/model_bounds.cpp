#include "renderer/turntable/model_bounds.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

ModelBounds modelBounds(const TriangleMesh& mesh, const std::string& file) {
    const Bounds3f box = bounds(mesh);
    if (box.isEmpty())
        throw Error(fmt::format("{}: the model has no faces, so there is nothing to put on a turntable", file));
    const ModelBounds model{Vec3(box.lower), Vec3(box.upper)};
    const Vec3 extent = model.extent();
    const double size = std::max({extent.x, extent.y, extent.z});
    if (size == 0.0)
        throw Error(fmt::format("{}: every vertex is at the same point ({}, {}, {}): the model has no size to frame",
                                file, model.lower.x, model.lower.y, model.lower.z));
    const Vec3 centre = model.centre();
    const double distance = std::max({std::abs(centre.x), std::abs(centre.y), std::abs(centre.z)});
    // Float vertices are only ~6e-8 apart relative to their magnitude; an extent near that is noise.
    if (size < 1e-6 * distance)
        throw Error(
            fmt::format("{}: the model is {:g} across but {:g} from its origin: too small for single precision "
                        "to place its vertices; move it nearer its origin",
                        file, size, distance));
    return model;
}

}  // namespace versor
