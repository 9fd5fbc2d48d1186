// glTF animations as Versor's tracks. A channel's keyframe times (seconds) become frames at the
// chosen frame rate, frame = time * fps; a rotation sampler's LINEAR is slerp on the shortest
// arc, the same RotationTrack as a scene file's keys (so `versor inspect` prints the same
// quaternions for both), STEP holds each key, and CUBICSPLINE is the specification's cubic
// Hermite with the file's tangents (per second, divided by fps to be per frame), on the
// quaternion's components and then normalized for rotations.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "renderer/animation/rotation_track.h"
#include "renderer/animation/vector_track.h"
#include "renderer/scene/gltf/gltf_file.h"

namespace versor {

/// The tracks the animations give one node; a part no channel drives is left out.
struct GltfNodeTracks {
    std::optional<VectorTrack> translation;
    std::optional<RotationTrack> rotation;
    std::optional<VectorTrack> scale;
};

/// What the chosen animations drive, and the keyed time range in frames.
struct GltfAnimationTracks {
    std::map<std::size_t, GltfNodeTracks> nodes;
    double firstFrame = 0;
    double lastFrame = 0;
};

/// The tracks of animation `only` (an index), or of every animation played together when
/// nothing is given, at `framesPerSecond`, time 0 at `frameAtTimeZero`. Throws SceneError for a channel that names no
/// node or sampler, times that are not finite or do not strictly increase, an output of the wrong count or type, a key
/// that is not finite, or a zero quaternion; two channels driving one node's part are an error too.
GltfAnimationTracks readGltfAnimations(const GltfFile& file, std::optional<std::size_t> only, double framesPerSecond,
                                       double frameAtTimeZero = 0.0);

}  // namespace versor
