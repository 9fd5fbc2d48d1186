#include "tools/inspect_great_arcs.h"

#include <algorithm>

#include <fmt/format.h>

#include "renderer/math/degrees.h"
#include "tools/readable_number.h"

namespace versor::tools {

namespace {

// Degrees in the table: six decimals, as the rest of inspect's table.
std::string degreesText(double radians) { return readableNumber(radiansToDegrees(radians), 6); }

// Degrees in JSON: full precision and never -0.
double degreesJson(double radians) { return withoutNegativeZero(radiansToDegrees(radians)); }

}  // namespace

InspectedGreatArcs::InspectedGreatArcs(const Scene& scene) {
    const auto add = [this](std::string name, const RotationTrack& rotation) {
        std::optional<GreatArcMeter> meter;
        if (!rotation.isConstant()) meter.emplace(rotation);
        m_tracks.push_back({std::move(name), &rotation, std::move(meter)});
    };
    add("camera", scene.camera.worldFromCamera.rotation);
    for (const SceneObject& object : scene.objects) add(object.name, object.worldFromObject.rotation);
}

std::optional<GreatArcPosition> InspectedGreatArcs::at(std::size_t index, double frame) const {
    const Track& track = m_tracks[index];
    if (!track.meter) return std::nullopt;
    return track.meter->at(frame);
}

std::optional<std::string> InspectedGreatArcs::text(std::size_t index, double frame) const {
    const std::optional<GreatArcPosition> p = at(index, frame);
    if (!p) return std::nullopt;
    const RotationTrack& rotation = *m_tracks[index].rotation;
    const auto keys = rotation.keys();
    return fmt::format("{}{} frames {}-{} at {}: turned {} of {} deg, off the great arc {} (Euler blend {})",
                       toString(rotation.interpolation()), rotation.path() == RotationPath::Long ? " (long)" : "",
                       readableNumber(keys[p->segment].frame, 6), readableNumber(keys[p->segment + 1].frame, 6),
                       readableNumber(p->fraction, 6), degreesText(p->turnedRadians), degreesText(p->arcRadians),
                       degreesText(p->offRadians), degreesText(p->eulerBlendOffRadians));
}

nlohmann::json InspectedGreatArcs::json(std::size_t index, double frame) const {
    const std::optional<GreatArcPosition> p = at(index, frame);
    if (!p) return nullptr;
    const RotationTrack& rotation = *m_tracks[index].rotation;
    const auto keys = rotation.keys();
    return {
        {"interpolation", toString(rotation.interpolation())},
        {"path", rotation.path() == RotationPath::Long ? "long" : "shortest"},
        {"key_frames", {withoutNegativeZero(keys[p->segment].frame), withoutNegativeZero(keys[p->segment + 1].frame)}},
        {"fraction", withoutNegativeZero(p->fraction)},
        {"arc_degrees", degreesJson(p->arcRadians)},
        {"turned_degrees", degreesJson(p->turnedRadians)},
        {"off_degrees", degreesJson(p->offRadians)},
        {"euler_blend_off_degrees", degreesJson(p->eulerBlendOffRadians)}};
}

nlohmann::json InspectedGreatArcs::largestOff(const std::vector<std::int32_t>& frames) const {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < m_tracks.size(); ++i) {
        if (!m_tracks[i].meter) continue;
        double off = 0, eulerBlendOff = 0;
        for (const std::int32_t frame : frames) {
            const GreatArcPosition p = m_tracks[i].meter->at(frame);
            off = std::max(off, p.offRadians);
            eulerBlendOff = std::max(eulerBlendOff, p.eulerBlendOffRadians);
        }
        list.push_back({{"name", m_tracks[i].name},
                        {"off_degrees", degreesJson(off)},
                        {"euler_blend_off_degrees", degreesJson(eulerBlendOff)}});
    }
    return list;
}

}  // namespace versor::tools
