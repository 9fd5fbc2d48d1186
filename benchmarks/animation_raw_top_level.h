// The reference for the renderer's per-frame commit: the same top level in raw Embree, with no
// Versor code in between. One prototype scene per mesh, one instance per scene object, in a
// top-level scene with the renderer's flags (dynamic, robust, medium build quality); each frame
// sets every instance's transform, commits each instance and then the top level, as Embree's
// instanced_geometry tutorial does.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <embree3/rtcore.h>

#include "renderer/math/mat4.h"
#include "renderer/scene/scene.h"

namespace versor::bench {

/// How long one placement took, in seconds.
struct RawPlacementTiming {
    /// rtcSetGeometryTransform and rtcCommitGeometry for every instance.
    double instanceSeconds = 0;
    /// rtcCommitScene on the top level alone.
    double commitSeconds = 0;
};

class RawTopLevel {
public:
    /// Builds each of `meshes` into a prototype scene on a device of its own and places one
    /// instance of meshes[objectMeshes[i]] per i (identity transforms, committed). Throws
    /// versor::Error if Embree reports an error.
    RawTopLevel(std::span<const MeshAsset> meshes, std::span<const std::size_t> objectMeshes);
    ~RawTopLevel();
    RawTopLevel(const RawTopLevel&) = delete;
    RawTopLevel& operator=(const RawTopLevel&) = delete;

    /// Moves instance i to worldFromObject[i] (one matrix per instance) and commits, timed.
    RawPlacementTiming place(std::span<const Mat4> worldFromObject);

private:
    void check(const char* what) const;
    RTCScene buildPrototype(const TriangleMesh& mesh);

    RTCDevice m_device = nullptr;
    std::vector<RTCScene> m_prototypes;
    RTCScene m_top = nullptr;
    std::vector<RTCGeometry> m_instances;
};

}  // namespace versor::bench
