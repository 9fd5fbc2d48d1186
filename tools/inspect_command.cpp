#include "tools/inspect_command.h"

#include <cstdio>
#include <string_view>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "renderer/core/json_output.h"
#include "renderer/render/frame_poses.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/scene/scene_loader.h"

namespace versor::tools {

namespace {

// Row-major, as the matrix is written on paper (column vectors: the translation is the last
// column); nlohmann/json prints doubles with the 17 digits that read back exactly.
nlohmann::json matrixJson(const Mat4& m) {
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) rows.push_back({m.m[r][0], m.m[r][1], m.m[r][2], m.m[r][3]});
    return rows;
}

nlohmann::json poseJson(const Pose& pose) {
    const Quaternion& q = pose.parts.rotation;
    const Vec3& t = pose.parts.translation;
    const Vec3& s = pose.parts.scale;
    const Vec3& p = pose.parts.pivot;
    return {{"quaternion", {q.x, q.y, q.z, q.w}},
            {"translation", {t.x, t.y, t.z}},
            {"scale", {s.x, s.y, s.z}},
            {"pivot", {p.x, p.y, p.z}},
            {"matrix", matrixJson(pose.matrix)}};
}

nlohmann::json frameJson(const Scene& scene, std::int32_t frame) {
    const FramePoses poses = posesAt(scene, frame);
    nlohmann::json objects = nlohmann::json::array();
    for (std::size_t i = 0; i < poses.objects.size(); ++i) {
        nlohmann::json object = poseJson(poses.objects[i]);
        object["name"] = scene.objects[i].name;
        objects.push_back(std::move(object));
    }
    return {{"frame", frame}, {"t", poses.time}, {"camera", poseJson(poses.camera)}, {"objects", std::move(objects)}};
}

// The document {"scene", "animated", ..., "frames": [...]} indented by 2, printed one frame at a
// time: the text dumpJson() gives for the whole document, without holding every frame's poses
// at once (a million frames took gigabytes as one nlohmann::json: benchmarks/README.md).
void printFramesJson(const Scene& scene, const std::vector<std::int32_t>& frames) {
    const nlohmann::json head = {{"scene", scene.sourcePath},
                                 {"animated", scene.animation.animated},
                                 {"first_frame", scene.animation.firstFrame},
                                 {"last_frame", scene.animation.lastFrame},
                                 {"fps", scene.animation.framesPerSecond},
                                 {"frames", nlohmann::json::array()}};
    const std::string text = dumpJson(head, 2);
    // The first match is the key: the members before it (sorted by name) are numbers and booleans.
    constexpr std::string_view kEmptyFrames = "\"frames\": []";
    const std::size_t at = text.find(kEmptyFrames);
    fmt::print("{}", std::string_view(text).substr(0, at + kEmptyFrames.size() - 1));
    for (std::size_t i = 0; i < frames.size(); ++i) {
        std::string frame = dumpJson(frameJson(scene, frames[i]), 2);
        std::string nested;
        for (const char c : frame) nested += c == '\n' ? std::string("\n    ") : std::string(1, c);
        fmt::print("{}\n    {}", i == 0 ? "" : ",", nested);
    }
    fmt::print("{}{}\n", frames.empty() ? "]" : "\n  ]", std::string_view(text).substr(at + kEmptyFrames.size()));
}

void printPose(const std::string& name, const Pose& pose) {
    const Quaternion& q = pose.parts.rotation;
    const Vec3& t = pose.parts.translation;
    fmt::print("  {:<20} q [{:+.6f}, {:+.6f}, {:+.6f}, {:+.6f}]  t [{:.4g}, {:.4g}, {:.4g}]", name, q.x, q.y, q.z, q.w,
               t.x, t.y, t.z);
    const Vec3& p = pose.parts.pivot;
    if (!(p == Vec3{0, 0, 0})) fmt::print("  pivot [{:.4g}, {:.4g}, {:.4g}]", p.x, p.y, p.z);
    fmt::print("\n");
    for (int r = 0; r < 4; ++r)
        fmt::print("  {:<20}   | {:+.6f} {:+.6f} {:+.6f} {:+.6f} |\n", "", pose.matrix.m[r][0], pose.matrix.m[r][1],
                   pose.matrix.m[r][2], pose.matrix.m[r][3]);
}

}  // namespace

CLI::App* InspectCommand::attach(CLI::App& app) {
    CLI::App* sub =
        app.add_subcommand("inspect", "Print every frame's interpolated rotations and object-to-world matrices");
    sub->footer("Exit codes: 0 done, 1 error, 2 bad command line.");
    sub->add_option("scene", scenePath, "The scene file (JSON; see scenes/README.md)")->required();
    selection.attach(*sub, "inspect");
    sub->add_flag("--json", json, "Machine-readable JSON on stdout (full precision)");
    return sub;
}

int InspectCommand::run() const {
    const Scene scene = loadScene(scenePath);
    SequenceOptions options;
    options.frames = selection.resolve(scene);
    const std::vector<std::int32_t> frames = selectedFrames(scene, options);
    if (json) {
        printFramesJson(scene, frames);
        return 0;
    }
    for (const std::int32_t frame : frames) {
        const FramePoses poses = posesAt(scene, frame);
        fmt::print("frame {}  t = {:.6f}\n", frame, poses.time);
        printPose("camera", poses.camera);
        for (std::size_t i = 0; i < poses.objects.size(); ++i) printPose(scene.objects[i].name, poses.objects[i]);
    }
    return 0;
}

}  // namespace versor::tools
