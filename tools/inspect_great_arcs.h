// What `versor inspect` says about every keyed rotation against the great arcs between its keys
// (renderer/animation/great_arc.h): each frame's place on its segment, and over the frames
// inspected the largest angle off the arc, the track's own and an Euler blend's of its keys.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/animation/great_arc.h"
#include "renderer/scene/scene.h"

namespace versor::tools {

/// The camera's and the objects' rotations that move from key to key.
class InspectedGreatArcs {
public:
    explicit InspectedGreatArcs(const Scene& scene);

    /// The table's line for transform `index` (the camera is 0, Scene::objects[i] is i + 1) at
    /// `frame`, without indent or newline: "slerp frames 1-48 at 0.5: turned 45 of 90 deg, off
    /// the great arc 0 (Euler blend 33.67)"; nothing when its rotation never changes.
    std::optional<std::string> text(std::size_t index, double frame) const;

    /// The JSON object of `great_arc` for transform `index` at `frame` (null when its rotation
    /// never changes): interpolation, path, key_frames, fraction, arc_degrees, turned_degrees,
    /// off_degrees and euler_blend_off_degrees.
    nlohmann::json json(std::size_t index, double frame) const;

    /// For every moving rotation over `frames`, its name and the largest off_degrees and
    /// euler_blend_off_degrees: [{"name", "off_degrees", "euler_blend_off_degrees"}, ...].
    nlohmann::json largestOff(const std::vector<std::int32_t>& frames) const;

private:
    // Transform `index` at `frame` against its great arc, or nothing when its rotation never
    // changes.
    std::optional<GreatArcPosition> at(std::size_t index, double frame) const;

    struct Track {
        std::string name;
        const RotationTrack* rotation;
        std::optional<GreatArcMeter> meter;
    };
    std::vector<Track> m_tracks;
};

}  // namespace versor::tools
