#include "tools/inspect_command.h"

#include <cstdio>
#include <initializer_list>
#include <string_view>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "renderer/core/json_output.h"
#include "renderer/math/euler_angles.h"
#include "renderer/render/frame_poses.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/scene/scene_loader.h"
#include "tools/inspect_great_arcs.h"
#include "tools/name_choice.h"
#include "tools/readable_number.h"

namespace versor::tools {

namespace {

// The options' names are checked by nameChoice before this runs.
EulerSequence eulerSequenceNamed(std::string_view order, std::string_view convention) {
    EulerSequence sequence;
    for (const EulerOrder o : kEulerOrders)
        if (toString(o) == order) sequence.order = o;
    sequence.convention =
        convention == toString(EulerConvention::Intrinsic) ? EulerConvention::Intrinsic : EulerConvention::Extrinsic;
    return sequence;
}

// Everything printed besides the poses themselves, fixed for the whole run.
struct Inspection {
    const Scene& scene;
    EulerSequence euler;
    InspectedGreatArcs greatArcs;
};

// A JSON array of numbers, none of them -0.
nlohmann::json numbersJson(std::initializer_list<double> values) {
    nlohmann::json array = nlohmann::json::array();
    for (const double v : values) array.push_back(withoutNegativeZero(v));
    return array;
}

// Row-major, as the matrix is written on paper (column vectors: the translation is the last
// column); nlohmann/json prints doubles with the 17 digits that read back exactly.
nlohmann::json matrixJson(const Mat4& m) {
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) rows.push_back(numbersJson({m.m[r][0], m.m[r][1], m.m[r][2], m.m[r][3]}));
    return rows;
}

// The rotation as a scene file writes it in Euler angles, ready to paste as a "rotation".
nlohmann::json eulerRotationJson(const Quaternion& q, const EulerSequence& euler) {
    const EulerAngles a = toEulerDegrees(q, euler.order, euler.convention);
    return {{"euler", numbersJson({a.x, a.y, a.z})},
            {"order", toString(euler.order)},
            {"convention", toString(euler.convention)}};
}

// Transform `index` of Inspection::greatArcs: the camera is 0, object i is i + 1.
nlohmann::json poseJson(const Inspection& inspection, const Pose& pose, std::size_t index, double frame) {
    const Quaternion& q = pose.parts.rotation;
    const Vec3& t = pose.parts.translation;
    const Vec3& s = pose.parts.scale;
    const Vec3& p = pose.parts.pivot;
    return {{"quaternion", numbersJson({q.x, q.y, q.z, q.w})},
            {"euler_rotation", eulerRotationJson(q, inspection.euler)},
            {"great_arc", inspection.greatArcs.json(index, frame)},
            {"translation", numbersJson({t.x, t.y, t.z})},
            {"scale", numbersJson({s.x, s.y, s.z})},
            {"pivot", numbersJson({p.x, p.y, p.z})},
            {"matrix", matrixJson(pose.matrix)}};
}

nlohmann::json frameJson(const Inspection& inspection, std::int32_t frame) {
    const Scene& scene = inspection.scene;
    const FramePoses poses = posesAt(scene, frame);
    nlohmann::json objects = nlohmann::json::array();
    for (std::size_t i = 0; i < poses.objects.size(); ++i) {
        nlohmann::json object = poseJson(inspection, poses.objects[i], i + 1, frame);
        object["name"] = scene.objects[i].name;
        objects.push_back(std::move(object));
    }
    return {{"frame", frame},
            {"t", withoutNegativeZero(poses.time)},
            {"camera", poseJson(inspection, poses.camera, 0, frame)},
            {"objects", std::move(objects)}};
}

// The document {"scene", "animated", ..., "frames": [...], ...} indented by 2, printed one frame
// at a time: the text dumpJson() gives for the whole document, without holding every frame's
// poses at once (a million frames took gigabytes as one nlohmann::json: benchmarks/README.md).
void printFramesJson(const Inspection& inspection, const std::vector<std::int32_t>& frames) {
    const Scene& scene = inspection.scene;
    const nlohmann::json head = {{"scene", scene.sourcePath},
                                 {"animated", scene.animation.animated},
                                 {"first_frame", scene.animation.firstFrame},
                                 {"last_frame", scene.animation.lastFrame},
                                 {"fps", scene.animation.framesPerSecond},
                                 {"largest_off_great_arc", inspection.greatArcs.largestOff(frames)},
                                 {"frames", nlohmann::json::array()}};
    const std::string text = dumpJson(head, 2);
    // The first match is the key: the members before it (sorted by name) are numbers and booleans.
    constexpr std::string_view kEmptyFrames = "\"frames\": []";
    const std::size_t at = text.find(kEmptyFrames);
    fmt::print("{}", std::string_view(text).substr(0, at + kEmptyFrames.size() - 1));
    for (std::size_t i = 0; i < frames.size(); ++i) {
        std::string frame = dumpJson(frameJson(inspection, frames[i]), 2);
        std::string nested;
        for (const char c : frame) nested += c == '\n' ? std::string("\n    ") : std::string(1, c);
        fmt::print("{}\n    {}", i == 0 ? "" : ",", nested);
    }
    fmt::print("{}{}\n", frames.empty() ? "]" : "\n  ]", std::string_view(text).substr(at + kEmptyFrames.size()));
}

// "0, 0.382683, 0, 0.92388": six decimals, as a person would write them.
std::string numbersText(std::initializer_list<double> values) {
    std::string text;
    for (const double v : values) text += (text.empty() ? "" : ", ") + readableNumber(v, 6);
    return text;
}

// Euler angles in degrees as numbersText writes them, but a half turn is always 180: -180 and
// 180 are one angle, and rounding noise would make the table flicker between them.
std::string anglesText(std::initializer_list<double> degrees) {
    std::string text;
    for (const double d : degrees) {
        const std::string angle = readableNumber(d, 6);
        text += (text.empty() ? "" : ", ") + (angle == "-180" ? std::string("180") : angle);
    }
    return text;
}

void printPose(const Inspection& inspection, const std::string& name, const Pose& pose, std::size_t index,
               double frame) {
    const Quaternion& q = pose.parts.rotation;
    const Vec3& t = pose.parts.translation;
    fmt::print("  {:<20} q [{}]  t [{}]", name, numbersText({q.x, q.y, q.z, q.w}), numbersText({t.x, t.y, t.z}));
    const Vec3& p = pose.parts.pivot;
    if (!(p == Vec3{0, 0, 0})) fmt::print("  pivot [{}]", numbersText({p.x, p.y, p.z}));
    fmt::print("\n");
    const EulerSequence& euler = inspection.euler;
    const EulerAngles a = toEulerDegrees(q, euler.order, euler.convention);
    fmt::print("  {:<20}   euler [{}] {} {}\n", "", anglesText({a.x, a.y, a.z}), toString(euler.order),
               toString(euler.convention));
    if (const auto arc = inspection.greatArcs.text(index, frame)) fmt::print("  {:<20}   {}\n", "", *arc);
    for (int r = 0; r < 4; ++r) {
        std::string row;
        for (int c = 0; c < 4; ++c) row += " " + alignedNumber(pose.matrix.m[r][c], 6, 3);
        fmt::print("  {:<20}   |{} |\n", "", row);
    }
}

void printLargestOff(const nlohmann::json& largest) {
    if (largest.empty()) return;
    fmt::print("largest angle off the great arc over these frames, in degrees (an Euler blend of the same keys):\n");
    for (const nlohmann::json& track : largest)
        fmt::print("  {:<20} {} ({})\n", track["name"].get<std::string>(),
                   readableNumber(track["off_degrees"].get<double>(), 6),
                   readableNumber(track["euler_blend_off_degrees"].get<double>(), 6));
}

}  // namespace

CLI::App* InspectCommand::attach(CLI::App& app) {
    CLI::App* sub = app.add_subcommand(
        "inspect",
        "Print every frame's interpolated rotations (quaternion, Euler angles, place on the great arc between the "
        "keys) and object-to-world matrices");
    sub->footer(
        "Each keyed rotation's line: its method, the frames of the two keys it is between and the fraction of the "
        "way, the angle turned from the first key and the great arc's whole turn (slerp's), and the angle off the "
        "great arc: from the slerp of the two keys at the same fraction (0 for slerp; nlerp and squad count their "
        "easing along it too), then, in brackets, the same angle for a linear blend of the keys' Euler angles, which "
        "is what Euler blending loses. Numbers have six decimals in the table, all digits in --json.\n"
        "Exit codes: 0 done, 1 error, 2 bad command line.");
    sub->add_option("scene", scenePath, "The scene file: JSON (see scenes/README.md), or a glTF 2.0 .gltf or .glb")
        ->required();
    selection.attach(*sub, "inspect");
    gltf.attach(*sub);
    sub->add_flag("--json", json, "Machine-readable JSON on stdout (full precision)");
    std::vector<std::string_view> orders;
    for (const EulerOrder order : kEulerOrders) orders.push_back(toString(order));
    sub->add_option("--euler", eulerOrder,
                    "The order of the Euler angles printed, as scene files name it (default XYZ, the scene format's, "
                    "so that {\"euler\": [x, y, z]} pastes back as it is)")
        ->check(nameChoice(orders));
    sub->add_option("--euler-convention", eulerConvention,
                    "extrinsic (fixed axes, the default) or intrinsic (the body's axes), as in scene files")
        ->check(nameChoice({toString(EulerConvention::Extrinsic), toString(EulerConvention::Intrinsic)}));
    return sub;
}

int InspectCommand::run() const {
    const Scene scene = loadScene(scenePath, gltf.choicesFor(scenePath));
    SequenceOptions options;
    options.frames = selection.resolve(scene);
    const std::vector<std::int32_t> frames = selectedFrames(scene, options);
    const Inspection inspection{scene, eulerSequenceNamed(eulerOrder, eulerConvention), InspectedGreatArcs(scene)};
    if (json) {
        printFramesJson(inspection, frames);
        return 0;
    }
    for (const std::int32_t frame : frames) {
        const FramePoses poses = posesAt(scene, frame);
        fmt::print("frame {}  t = {}\n", frame, readableNumber(poses.time, 6));
        printPose(inspection, "camera", poses.camera, 0, frame);
        for (std::size_t i = 0; i < poses.objects.size(); ++i)
            printPose(inspection, scene.objects[i].name, poses.objects[i], i + 1, frame);
    }
    printLargestOff(inspection.greatArcs.largestOff(frames));
    return 0;
}

}  // namespace versor::tools
