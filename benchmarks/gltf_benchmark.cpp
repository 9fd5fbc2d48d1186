// The glTF benchmark (issue 19): what reading a large glTF costs against the same geometry as an
// OBJ placed by a scene file, and what a glTF animation of many nodes costs per frame next to
// rendering the frame.
//   1. Loading: one mesh of --triangles triangles (a grid) placed by --instances nodes, written
//      as a .glb (binary chunk) and as an .obj with a .json scene of as many objects. A child
//      process per file (this program re-executed with --load-only) loads the scene and prints
//      the seconds loadScene took and its peak resident size (VmHWM), so one load's memory does
//      not blur into the next.
//   2. Per-frame update: --animated nodes, each a box turning through 4 LINEAR rotation keys and
//      moving through 2 translation keys, in one .glb; renderSequence renders --frames frames at
//      256x256, 16 spp (as `versor render` does) and the program prints per frame the update
//      (interpolation of the tracks, instance transforms, top-level commit) against the render,
//      and their ratio (the target: under 1%).
// Not a test: ctest never runs it. See README.md, "gltf_benchmark".
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <unistd.h>

#include <fmt/core.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "benchmarks/animation_child_process.h"
#include "renderer/core/error.h"
#include "renderer/core/seconds_since.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/scene/scene_loader.h"

namespace {

using namespace versor;
using namespace versor::bench;
namespace fs = std::filesystem;

struct Options {
    int triangles = 1'000'000;
    int instances = 1000;
    int animated = 1000;
    int frames = 6;
    std::string loadOnly;
};

// A GLB of `document` with `binary` as its buffer 0.
void writeGlb(const fs::path& path, nlohmann::json document, std::vector<unsigned char> binary) {
    document["buffers"] = nlohmann::json::array({{{"byteLength", binary.size()}}});
    std::string text = document.dump();
    while (text.size() % 4) text += ' ';
    while (binary.size() % 4) binary.push_back(0);
    std::ofstream out(path, std::ios::binary);
    const auto word = [&](std::uint32_t value) { out.write(reinterpret_cast<const char*>(&value), 4); };
    out.write("glTF", 4);
    word(2);
    word(std::uint32_t(12 + 8 + text.size() + 8 + binary.size()));
    word(std::uint32_t(text.size()));
    word(0x4E4F534A);  // JSON
    out.write(text.data(), std::streamsize(text.size()));
    word(std::uint32_t(binary.size()));
    word(0x004E4942);  // BIN
    out.write(reinterpret_cast<const char*>(binary.data()), std::streamsize(binary.size()));
}

// Appends `values` to the buffer as a view and an accessor of `type` floats or uint32 indices.
template <typename T>
int addAccessor(nlohmann::json& document, std::vector<unsigned char>& binary, const std::vector<T>& values,
                std::size_t count, const char* type, int componentType) {
    const std::size_t offset = binary.size();
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    binary.insert(binary.end(), bytes, bytes + values.size() * sizeof(T));
    document["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
    document["accessors"].push_back({{"bufferView", document["bufferViews"].size() - 1},
                                     {"componentType", componentType},
                                     {"count", count},
                                     {"type", type}});
    return int(document["accessors"].size() - 1);
}

struct Grid {
    std::vector<float> positions;
    std::vector<std::uint32_t> indices;
};

// An n x n grid of quads in the xz plane, 2 n^2 triangles facing +y.
Grid grid(int triangles) {
    const int n = std::max(1, int(std::sqrt(triangles / 2.0)));
    Grid g;
    for (int z = 0; z <= n; ++z)
        for (int x = 0; x <= n; ++x)
            g.positions.insert(g.positions.end(), {float(x) / n - 0.5f, 0.0f, float(z) / n - 0.5f});
    for (int z = 0; z < n; ++z)
        for (int x = 0; x < n; ++x) {
            const std::uint32_t a = std::uint32_t(z * (n + 1) + x), b = a + 1, c = a + std::uint32_t(n + 1), d = c + 1;
            g.indices.insert(g.indices.end(), {a, c, b, b, c, d});
        }
    return g;
}

nlohmann::json emptyDocument() {
    return {{"asset", {{"version", "2.0"}}},
            {"bufferViews", nlohmann::json::array()},
            {"accessors", nlohmann::json::array()},
            {"nodes", nlohmann::json::array()}};
}

// The grid as a .glb of `instances` nodes, and as an .obj with a .json scene placing it as often.
void writeLoadScenes(const fs::path& folder, const Options& options) {
    const Grid g = grid(options.triangles);
    nlohmann::json document = emptyDocument();
    std::vector<unsigned char> binary;
    const int positions = addAccessor(document, binary, g.positions, g.positions.size() / 3, "VEC3", 5126);
    document["accessors"][positions]["min"] = {-0.5, 0, -0.5};
    document["accessors"][positions]["max"] = {0.5, 0, 0.5};
    const int indices = addAccessor(document, binary, g.indices, g.indices.size(), "SCALAR", 5125);
    document["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", positions}}}, {"indices", indices}}}}}};
    nlohmann::json objects = nlohmann::json::array();
    for (int i = 0; i < options.instances; ++i) {
        const std::vector<double> t{double(i % 10) * 1.1, double(i / 10 % 10) * 1.1, double(i / 100) * 1.1};
        document["nodes"].push_back({{"mesh", 0}, {"translation", t}});
        objects.push_back({{"mesh", "grid.obj"}, {"material", "grey"}, {"translation", t}});
    }
    document["scenes"] = {{{"nodes", nlohmann::json::array()}}};
    for (int i = 0; i < options.instances; ++i) document["scenes"][0]["nodes"].push_back(i);
    writeGlb(folder / "grid.glb", document, binary);

    std::ofstream obj(folder / "grid.obj");
    for (std::size_t i = 0; i < g.positions.size(); i += 3)
        obj << fmt::format("v {} {} {}\n", g.positions[i], g.positions[i + 1], g.positions[i + 2]);
    for (std::size_t i = 0; i < g.indices.size(); i += 3)
        obj << fmt::format("f {} {} {}\n", g.indices[i] + 1, g.indices[i + 1] + 1, g.indices[i + 2] + 1);
    const nlohmann::json scene = {
        {"camera", {{"position", {5, 5, 20}}}}, {"materials", {{"grey", {{"type", "diffuse"}}}}}, {"objects", objects}};
    std::ofstream(folder / "grid.json") << scene.dump();
}

// `animated` boxes on a grid, each turning through 4 slerp keys and moving up and down, 2 s.
void writeAnimatedScene(const fs::path& path, int animated) {
    nlohmann::json document = emptyDocument();
    std::vector<unsigned char> binary;
    const std::vector<float> box{-0.4f, -0.4f, -0.4f, 0.4f, -0.4f, -0.4f, 0.4f, 0.4f, -0.4f, -0.4f, 0.4f, -0.4f,
                                 -0.4f, -0.4f, 0.4f,  0.4f, -0.4f, 0.4f,  0.4f, 0.4f, 0.4f,  -0.4f, 0.4f, 0.4f};
    const std::vector<std::uint32_t> faces{0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                           3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
    const int positions = addAccessor(document, binary, box, 8, "VEC3", 5126);
    document["accessors"][positions]["min"] = {-0.4, -0.4, -0.4};
    document["accessors"][positions]["max"] = {0.4, 0.4, 0.4};
    const int indices = addAccessor(document, binary, faces, faces.size(), "SCALAR", 5125);
    document["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", positions}}}, {"indices", indices}}}}}};
    const int times = addAccessor(document, binary, std::vector<float>{0, 0.5f, 1.5f, 2}, 4, "SCALAR", 5126);
    document["accessors"][times]["min"] = {0};
    document["accessors"][times]["max"] = {2};
    const int moveTimes = addAccessor(document, binary, std::vector<float>{0, 2}, 2, "SCALAR", 5126);
    document["accessors"][moveTimes]["min"] = {0};
    document["accessors"][moveTimes]["max"] = {2};
    nlohmann::json samplers = nlohmann::json::array(), channels = nlohmann::json::array();
    const int side = int(std::ceil(std::sqrt(double(animated))));
    for (int i = 0; i < animated; ++i) {
        // Keys about an axis of its own, turning 0, 120, 240 and 350 degrees.
        const double ax = std::sin(i * 1.3), ay = 1.0, az = std::cos(i * 0.7),
                     n = std::sqrt(ax * ax + ay * ay + az * az);
        std::vector<float> keys;
        for (const double degrees : {0.0, 120.0, 240.0, 350.0}) {
            const double h = degrees * std::numbers::pi / 360.0;
            keys.insert(keys.end(), {float(ax / n * std::sin(h)), float(ay / n * std::sin(h)),
                                     float(az / n * std::sin(h)), float(std::cos(h))});
        }
        const std::vector<double> at{double(i % side) - side / 2.0, 0.0, -double(i / side)};
        const std::vector<float> moves{float(at[0]), 0, float(at[2]), float(at[0]), 1, float(at[2])};
        samplers.push_back({{"input", times}, {"output", addAccessor(document, binary, keys, 4, "VEC4", 5126)}});
        samplers.push_back({{"input", moveTimes}, {"output", addAccessor(document, binary, moves, 2, "VEC3", 5126)}});
        channels.push_back({{"sampler", 2 * i}, {"target", {{"node", i}, {"path", "rotation"}}}});
        channels.push_back({{"sampler", 2 * i + 1}, {"target", {{"node", i}, {"path", "translation"}}}});
        document["nodes"].push_back({{"mesh", 0}, {"translation", at}});
    }
    document["animations"] = {{{"samplers", samplers}, {"channels", channels}}};
    writeGlb(path, document, binary);
}

// The child's job: load one scene, print its load seconds and peak resident size.
int loadOnly(const std::string& path) {
    const auto start = std::chrono::steady_clock::now();
    const Scene scene = loadScene(path);
    const double seconds = secondsSince(start);
    fmt::print("{:.3f} {} {}\n", seconds, peakResidentKilobytes(), scene.objects.size());
    return 0;
}

void measureLoading(const fs::path& folder, const Options& options) {
    writeLoadScenes(folder, options);
    fmt::print("loading {} instances of one {}-triangle mesh (a child process per file; peak = VmHWM):\n",
               options.instances, grid(options.triangles).indices.size() / 3);
    fmt::print("  {:<10} {:>10} {:>12} {:>10}\n", "file", "seconds", "peak MiB", "objects");
    for (const char* file : {"grid.glb", "grid.json"}) {
        const std::string text = runSelf({"--load-only", (folder / file).string()});
        double seconds = 0;
        std::size_t kilobytes = 0, objects = 0;
        if (std::sscanf(text.c_str(), "%lf %zu %zu", &seconds, &kilobytes, &objects) != 3)
            throw Error(fmt::format("gltf_benchmark: the --load-only child printed \"{}\"", text));
        fmt::print("  {:<10} {:>10.3f} {:>12.1f} {:>10}\n", file, seconds, kilobytes / 1024.0, objects);
    }
}

void measureUpdates(const fs::path& folder, const Options& options) {
    const fs::path path = folder / "animated.glb";
    writeAnimatedScene(path, options.animated);
    Scene scene = loadScene(path.string());
    scene.output.width = scene.output.height = 256;
    scene.output.samplesPerPixel = 16;
    scene.output.path = (folder / "frame.####.exr").string();
    SequenceOptions sequence;
    for (int f = 0; f < options.frames; ++f) sequence.frames.push_back(scene.animation.firstFrame + 8 * f);
    fmt::print("\nper-frame update of {} animated nodes (rotation and translation channels), 256x256, 16 spp:\n",
               options.animated);
    fmt::print("  {:>6} {:>12} {:>12} {:>10}\n", "frame", "update ms", "render ms", "update %");
    double update = 0, render = 0;
    SequenceCallbacks callbacks;
    callbacks.frameFinished = [&](const FrameOutcome& outcome, std::size_t, std::size_t) {
        fmt::print("  {:>6} {:>12.3f} {:>12.1f} {:>9.3f}%\n", outcome.frame, 1e3 * outcome.updateSeconds,
                   1e3 * outcome.statistics.renderSeconds,
                   100.0 * outcome.updateSeconds / outcome.statistics.renderSeconds);
        // The first frame builds the world; the later ones are the per-frame cost.
        if (outcome.frame == sequence.frames.front()) return;
        update += outcome.updateSeconds;
        render += outcome.statistics.renderSeconds;
    };
    renderSequence(scene, sequence, callbacks);
    fmt::print("  frames after the first: update {:.3f}% of render\n", 100.0 * update / render);
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    CLI::App app("Versor glTF benchmark: loading a large glTF against the same OBJ, and per-frame animation updates");
    app.add_option("--triangles", options.triangles, "Triangles of the loaded mesh")->check(CLI::Range(2, 1 << 28));
    app.add_option("--instances", options.instances, "Nodes placing it")->check(CLI::Range(1, 1 << 20));
    app.add_option("--animated", options.animated, "Animated nodes")->check(CLI::Range(1, 1 << 20));
    app.add_option("--frames", options.frames, "Frames rendered for the update figure")->check(CLI::Range(2, 1000));
    app.add_option("--load-only", options.loadOnly, "Load this scene, print seconds and peak RSS (the child's job)");
    CLI11_PARSE(app, argc, argv);
    try {
        if (!options.loadOnly.empty()) return loadOnly(options.loadOnly);
        const fs::path folder = fs::temp_directory_path() / fmt::format("versor-gltf-benchmark-{}", ::getpid());
        fs::create_directories(folder);
        measureLoading(folder, options);
        measureUpdates(folder, options);
        fs::remove_all(folder);
        return 0;
    } catch (const std::exception& e) {
        fmt::print(stderr, "gltf_benchmark: {}\n", e.what());
        return 1;
    }
}
