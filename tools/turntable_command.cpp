#include "tools/turntable_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <regex>
#include <vector>

#include <fmt/core.h>

#include "renderer/animation/spin.h"
#include "renderer/core/available_memory.h"
#include "renderer/core/error.h"
#include "renderer/core/input_file.h"
#include "renderer/core/json_output.h"
#include "renderer/core/number_list.h"
#include "renderer/core/output_target.h"
#include "renderer/core/plural.h"
#include "renderer/core/usage_error.h"
#include "renderer/core/warnings.h"
#include "renderer/denoise/temporal_filter.h"
#include "renderer/geometry/obj_loader.h"
#include "renderer/image/atomic_file.h"
#include "renderer/render/frame_memory.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/scene/gltf/gltf_scene.h"
#include "renderer/scene/rotation_text.h"
#include "renderer/scene/scene_error.h"
#include "renderer/scene/scene_loader.h"
#include "renderer/scene/scene_overrides.h"
#include "renderer/sequence/frame_list.h"
#include "renderer/turntable/contact_sheet.h"
#include "renderer/turntable/made_folders.h"
#include "renderer/turntable/preview_encoder.h"
#include "renderer/turntable/scene_json_format.h"
#include "renderer/turntable/scene_relative_path.h"
#include "renderer/turntable/turntable_background.h"
#include "renderer/turntable/turntable_framing.h"
#include "renderer/turntable/turntable_scene.h"
#include "tools/interrupt.h"
#include "tools/name_choice.h"
#include "tools/number_range.h"
#include "tools/override_options.h"
#include "tools/render_command.h"

namespace versor::tools {

namespace {

namespace fs = std::filesystem;

// "x", "y", "z" (optionally signed) or three numbers "X,Y,Z", not all zero.
Vec3 parseAxis(const std::string& text) {
    static const std::regex named(R"(([+-]?)([xyzXYZ]))");
    std::smatch match;
    if (std::regex_match(text, match, named)) {
        const double sign = match[1] == "-" ? -1.0 : 1.0;
        const char c = char(std::tolower(match[2].str()[0]));
        return sign * Vec3{c == 'x' ? 1.0 : 0.0, c == 'y' ? 1.0 : 0.0, c == 'z' ? 1.0 : 0.0};
    }
    const std::optional<std::vector<double>> parts = parseNumberList(text);
    if (!parts || parts->size() != 3)
        throw UsageError(fmt::format("--axis: expected x, y, z or a vector X,Y,Z such as 0,1,0.2, found \"{}\"", text));
    const Vec3 axis{(*parts)[0], (*parts)[1], (*parts)[2]};
    if (!(length(axis) > 0) || !std::isfinite(length(axis)))
        throw UsageError(fmt::format("--axis: the axis \"{}\" has no direction (or is not finite)", text));
    return axis;
}

// The rotation that turns the model axis `text` names (x, y, z, signed) onto the studio's +y.
// z up becomes y up as Blender's and glTF's exporters turn it: (x, y, z) -> (x, z, -y), so a
// Z-up model's -y (its front in Blender) faces the camera's +z side.
Quaternion upRotation(const std::string& text) {
    static const std::regex named(R"(([+-]?)([xyz]))");
    std::smatch match;
    if (!std::regex_match(text, match, named))
        throw UsageError(
            fmt::format("--up: expected x, y, z, -x, -y or -z (the model's axis that points up), found \"{}\"", text));
    const bool negative = match[1] == "-";
    switch (match[2].str()[0]) {
        case 'x': return quaternionFromAxisAngleDegrees({0, 0, 1}, negative ? -90.0 : 90.0);
        case 'z': return quaternionFromAxisAngleDegrees({1, 0, 0}, negative ? 90.0 : -90.0);
        default: return negative ? quaternionFromAxisAngleDegrees({1, 0, 0}, 180.0) : Quaternion::identity();
    }
}

// The model's rotation before it spins: --up's, then --rotate's (in the studio's axes).
Quaternion restRotationOf(const TurntableCommand& command) {
    const Quaternion up = upRotation(command.up);
    if (!command.rotate) return up;
    try {
        return parseRotationText(*command.rotate, "--rotate") * up;
    } catch (const SceneError& e) {
        throw UsageError(fmt::format("--rotate {}: {}{}", *command.rotate,
                                     e.pointer().empty() ? "" : "at " + e.pointer() + ": ", e.message()));
    }
}

std::string describeAxis(const Vec3& a) {
    for (int i = 0; i < 3; ++i)
        if (a[std::size_t(i)] != 0 && a[std::size_t((i + 1) % 3)] == 0 && a[std::size_t((i + 2) % 3)] == 0)
            return fmt::format("{}{}", a[std::size_t(i)] > 0 ? "+" : "-", "xyz"[i]);
    return fmt::format("({:.4g}, {:.4g}, {:.4g})", a.x, a.y, a.z);
}

}  // namespace

CLI::App* TurntableCommand::attach(CLI::App& app) {
    CLI::App* sub = app.add_subcommand("turntable", "Write a turntable scene for an OBJ or glTF model and render it");
    sub->footer(
        "Exit codes: 0 done (also when --preview found no ffmpeg, a warning), 1 error, 2 bad command line, 130 "
        "interrupted.");
    sub->add_option("model", modelPath,
                    "The model: a Wavefront OBJ (its MTL materials are used) or a glTF 2.0 .gltf/.glb (its materials, "
                    "at rest)")
        ->required();
    sub->add_flag("--play-animation", playAnimation,
                  "A glTF model's own animations play (all together, from frame 1) while it turns");
    sub->add_option("--frames", frames, "Frames in the turntable, numbered from 1")
        ->check(numberRange(1, 100000))
        ->capture_default_str();
    sub->add_option("--turns", turns, "Turns over the frames (negative: the other way)")->capture_default_str();
    sub->add_option("--axis", axis, "Spin axis: x, y, z (signed: -z) or a vector X,Y,Z")->capture_default_str();
    sub->add_option("--up", up, "The model's axis that points up in the studio: x, y, z, -x, -y or -z")
        ->capture_default_str();
    sub->add_option("--rotate", rotate,
                    "A rotation of the model after --up, before it spins, in any form a scene file takes: "
                    "'[x, y, z, w]', '{\"axis\": [0, 1, 0], \"angle\": 45}', '{\"euler\": [0, 45, 0]}'");
    sub->add_option("--elevation", elevation, "Camera height as an angle above the model's centre, degrees")
        ->check(numberRange(-89.0, 89.0))
        ->capture_default_str();
    sub->add_option("--margin", margin,
                    "Room left on the model's tightest side, as a fraction of the way from the image centre to its "
                    "edge")
        ->check(numberRange(0.0, 0.9))
        ->capture_default_str();
    CLI::Option* fovOption =
        sub->add_option("--fov", fov, "Vertical field of view, degrees (default 30)")->check(numberRange(1.0, 179.0));
    sub->add_option("--focal-length", focalLength,
                    "Instead of --fov: a lens in mm on a 36 mm film across the image's longer side, as Blender's")
        ->check(numberRange(1.0, 100000.0))
        ->excludes(fovOption);
    sub->add_option("--seed", seed, "Seed of the random numbers")->capture_default_str();
    sub->add_option("--max-depth", maxDepth, "Bounces a path may make")
        ->check(numberRange(0, 1024))
        ->capture_default_str();
    sub->add_option("--resolution", resolution, "Image size as WIDTHxHEIGHT")->capture_default_str();
    sub->add_option("--spp", samplesPerPixel, "Samples per pixel; with --noise-threshold, the most a pixel takes")
        ->check(numberRange(1, 1 << 24))
        ->capture_default_str();
    sub->add_option("--noise-threshold", noiseThreshold,
                    "Adaptive sampling: each pixel stops once its estimated relative standard error is below E "
                    "(e.g. 0.02), after at least --min-spp samples; written into the scene file")
        ->type_name("E")
        ->check(noiseThresholdValidator());
    sub->add_flag("--denoise", denoise,
                  "Denoise every frame (written into the scene file): R, G, B are the denoised colour, the "
                  "rendered one is kept as noisy.R/G/B beside what the denoiser reads");
    sub->add_flag("--denoise-temporal", denoiseTemporal,
                  fmt::format("Denoise as --denoise does, then each frame again averaged with up to {} frames "
                              "either side where they agree within the noise left (written into the scene file as "
                              "\"denoise\": \"temporal\")",
                              kTemporalRadius))
        ->excludes("--denoise");
    sub->add_option("--min-spp", minSamplesPerPixel,
                    fmt::format("The fewest samples a pixel takes with --noise-threshold (default {}, or --spp if "
                                "fewer)",
                                kDefaultMinSamplesPerPixel))
        ->check(numberRange(1, 1 << 24));
    sub->add_option(
           "-o,--output", output,
           "Frame path pattern ending in .exr (relative to the current folder), e.g. renders/knot.####.exr; default: "
           "<model>.####.exr beside the scene file; EXR only, the sheet and preview are made from its values")
        ->check(frameFileValidator(FrameFormats::ExrOnly));
    sub->add_option("--scene-out", sceneOut,
                    "Where to write the scene file; default renders/<model>-turntable/<model>.json");
    sub->add_option("--env", environmentMap,
                    "An equirectangular HDR environment (e.g. sky.exr) instead of the studio lights");
    sub->add_flag("--clay", clay, "Neutral clay on every part, even where the OBJ's MTL defines a material");
    sub->add_option("--ground", ground,
                    "What the model stands on: disk (a dark ground), shadow-catcher (only the model's shadow shows, "
                    "as alpha, for compositing a product shot) or none")
        ->check(nameChoice({"none", "disk", "shadow-catcher"}))
        ->capture_default_str();
    sub->add_option("--background", background,
                    "What the camera sees behind the model and ground, the lighting unchanged: transparent (alpha 0, "
                    "black: premultiplied), a linear colour R,G,B such as 0.2,0.2,0.25 or an sRGB hex colour such "
                    "as #334455 (default: the studio's near-black, or the --env map)");
    sub->add_option("--preview", preview, "Also encode a preview with ffmpeg, when it is installed")
        ->check(nameChoice({"mp4", "gif"}));
    sub->add_flag("--no-render", noRender, "Write the scene file only");
    sub->add_flag("--force", force, "Overwrite an existing scene file");
    sub->add_option("--sheet-frames", sheetFrames, "Thumbnails on the contact sheet, evenly spaced (0 = every frame)")
        ->check(numberRange(0, 100000))
        ->capture_default_str();
    sub->add_option("--sheet-width", sheetWidth, "The contact sheet's width at most, pixels")
        ->check(numberRange(16, 65536))
        ->capture_default_str();
    sub->add_option("--view", view, "Display view of the contact sheet and preview: filmic or standard")
        ->check(displayViewValidator())
        ->capture_default_str();
    sub->add_option("--exposure", exposure, "Exposure in stops of the contact sheet and preview")
        ->check(numberRange(-kMaxExposureStops, kMaxExposureStops))
        ->capture_default_str();
    sub->add_option("--threads", threads, "Worker threads (0 = all); the image does not depend on it")
        ->check(numberRange(0, 4096));
    sub->add_option("--time-limit", timeLimit,
                    "Seconds each frame may take, as versor render's (not written into the scene file: a "
                    "machine's pace); each frame's header records the spp it reached")
        ->type_name("SECONDS")
        ->check(timeLimitValidator());
    sub->add_flag("-q,--quiet", quiet, "Nothing on stderr but warnings and errors");
    return sub;
}

namespace {

// The scene written (and loaded back), and where its files go.
struct WrittenScene {
    Scene scene;
    fs::path scenePath;
    fs::path frameFolder;
    std::string stem;
};

TurntableSpec specOf(const TurntableCommand& command) {
    if (!std::isfinite(command.turns) || command.turns == 0.0)
        throw UsageError(
            fmt::format("--turns: expected a finite number of turns other than 0, found {}", command.turns));
    // Checked here, before any folder is made, rather than when the scene written is loaded.
    if (std::abs(command.turns) * 360.0 > kMaxSpinDegrees)
        throw UsageError(fmt::format("--turns: expected at most {:g} turns ({:.0f} degrees), found {:g}",
                                     kMaxSpinDegrees / 360.0, kMaxSpinDegrees, command.turns));
    TurntableSpec spec;
    Resolution size;
    try {
        size = parseResolution(command.resolution);
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
    spec.width = size.width;
    spec.height = size.height;
    spec.axis = parseAxis(command.axis);
    spec.rest = restRotationOf(command);
    spec.margin = command.margin;
    if (command.fov) spec.verticalFovDegrees = *command.fov;
    if (command.focalLength)
        spec.verticalFovDegrees = verticalFovOfFocalLength(*command.focalLength, spec.width, spec.height);
    spec.seed = command.seed;
    spec.maxDepth = command.maxDepth;
    spec.frames = command.frames;
    spec.turns = command.turns;
    spec.elevationDegrees = command.elevation;
    spec.samplesPerPixel = command.samplesPerPixel;
    if (command.minSamplesPerPixel && !command.noiseThreshold)
        throw UsageError("--min-spp: it is the fewest samples of adaptive sampling; give --noise-threshold too");
    if (command.minSamplesPerPixel > command.samplesPerPixel)
        throw UsageError(fmt::format("--min-spp: expected at most --spp ({}), the most samples a pixel takes, found {}",
                                     command.samplesPerPixel, *command.minSamplesPerPixel));
    if (command.noiseThreshold) spec.noiseThreshold = parseNoiseThreshold(*command.noiseThreshold);
    spec.minSamplesPerPixel = command.minSamplesPerPixel;
    spec.denoise = command.denoise || command.denoiseTemporal;
    spec.denoiseTemporal = command.denoiseTemporal;
    spec.clay = command.clay;
    spec.ground = command.ground == "none"   ? TurntableGround::None
                  : command.ground == "disk" ? TurntableGround::Disk
                                             : TurntableGround::ShadowCatcher;
    if (command.background) spec.background = parseTurntableBackground(*command.background);
    return spec;
}

void reportScene(const TurntableCommand& command, const TurntableSpec& spec, const TurntableScene& turntable,
                 const fs::path& scenePath) {
    if (command.quiet) return;
    const Vec3 size = turntable.bounds.extent();
    const std::size_t clayCount = turntable.claySlots.size();
    fmt::print(
        stderr, "versor: {} is {:.4g} x {:.4g} x {:.4g}; materials: {}\n", command.modelPath, size.x, size.y, size.z,
        clayCount == turntable.slotCount ? std::string(command.clay ? "clay (--clay)" : "clay (no MTL materials)")
        : clayCount == 0                 ? std::string(spec.gltfModel ? "from the glTF" : "from its MTL")
                         : fmt::format("from its MTL, clay on {} of {} parts", clayCount, turntable.slotCount));
    const std::string ground = spec.ground == TurntableGround::None            ? ", no ground"
                               : spec.ground == TurntableGround::ShadowCatcher ? ", a shadow-catcher ground"
                                                                               : "";
    const std::string background = command.background ? ", background " + *command.background : "";
    fmt::print(stderr, "versor: wrote {}: {}, {} about {}, camera {:g} degrees up, {}{}{}\n", scenePath.string(),
               plural(spec.frames, "frame"), plural(spec.turns, "turn"), describeAxis(spec.axis), spec.elevationDegrees,
               command.environmentMap ? "lit by " + *command.environmentMap : "studio lights", ground, background);
}

// Builds the scene, checks it loads, and writes it (refusing to overwrite it without --force).
// On failure nothing is left: no scene file, no folder this run made.
WrittenScene writeScene(const TurntableCommand& command) {
    TurntableSpec spec = specOf(command);
    // The turntable's frames have no AOVs and no preview PNG: checked before anything is made.
    OutputSettings frameSize;
    frameSize.width = spec.width;
    frameSize.height = spec.height;
    frameSize.aovs.shadowCatcher = spec.ground == TurntableGround::ShadowCatcher;
    if (const std::optional<std::uint64_t> available = availableMemoryBytes()) checkFrameMemory(frameSize, *available);
    const fs::path model(command.modelPath);
    WrittenScene written;
    const std::string modelStem = model.stem().empty() ? "model" : model.stem().string();
    written.scenePath = command.sceneOut ? fs::path(*command.sceneOut)
                                         : fs::path("renders") / (modelStem + "-turntable") / (modelStem + ".json");
    const fs::path& scenePath = written.scenePath;
    // Frames, sheet and preview are named after the scene file (the model's name by default).
    written.stem = scenePath.stem().empty() ? modelStem : scenePath.stem().string();
    const std::string& stem = written.stem;
    std::error_code ec;
    if (fs::is_directory(scenePath, ec))
        throw IoError(scenePath.string(), "is a folder; --scene-out names the scene file");
    if (fs::exists(scenePath, ec) && !command.force)
        throw IoError(scenePath.string(),
                      "the scene file already exists and may hold your changes; give --force to "
                      "overwrite it, or --scene-out for another file (render it as it is with "
                      "`versor render " +
                          scenePath.string() + "`)");

    // Checked here, or the loader's message would quote a line of a scene file never written.
    if (command.environmentMap) {
        try {
            requireRegularFile(*command.environmentMap);
        } catch (const InputFileError& e) {
            throw IoError(*command.environmentMap, "--env: " + e.reason());
        }
    }
    // The scene file is JSON, which holds UTF-8 only: a path that is not (a Latin-1 name) could
    // not be written into it and read back the same.
    const auto requireUtf8 = [](const std::string& path, const char* what) {
        if (!isValidUtf8(path))
            throw IoError(path, fmt::format("{} is not valid UTF-8 (a Latin-1 name?), and the scene file can name only "
                                            "UTF-8 paths; rename it",
                                            what));
    };
    requireUtf8(command.modelPath, "the model's name");
    if (command.output) requireUtf8(*command.output, "the --output path");
    if (command.environmentMap) requireUtf8(*command.environmentMap, "the --env path");
    // A glTF is framed by all its meshes at rest; an OBJ by its mesh, with its MTL materials.
    spec.gltfModel = isGltfPath(command.modelPath);
    spec.playAnimation = command.playAnimation;
    if (command.playAnimation && !spec.gltfModel)
        throw UsageError(
            fmt::format("--play-animation plays a glTF model's own animation, and {} is an OBJ", command.modelPath));
    ObjFile obj;
    if (spec.gltfModel)
        obj.mesh = gltfRestPoseMesh(command.modelPath);
    else
        obj = loadObj(model);
    const fs::path sceneFolder = scenePath.parent_path().empty() ? fs::path(".") : scenePath.parent_path();
    MadeFolders folders;
    folders.make(sceneFolder);
    spec.modelName = modelStem;
    spec.modelPath = pathSeenFrom(model, sceneFolder);
    spec.outputPattern = command.output ? pathSeenFrom(*command.output, sceneFolder) : stem + ".####.exr";
    if (command.environmentMap) spec.environmentMap = pathSeenFrom(*command.environmentMap, sceneFolder);
    const TurntableScene turntable = buildTurntableScene(spec, obj, command.modelPath);
    const std::string text = formatSceneJson(turntable.document);
    // Load what is about to be written, as `versor render` will: a scene file that does not
    // load is never left behind.
    written.scene = loadSceneFromString(text, scenePath.string(), sceneFolder.string());
    written.frameFolder = fs::path(frameOutputPath(written.scene, 1, "--output")).parent_path();
    if (written.frameFolder.empty()) written.frameFolder = ".";
    if (!command.noRender) folders.make(written.frameFolder);
    AtomicFile file(scenePath);
    file.write(text.data(), text.size());
    file.commit();
    folders.keep();
    reportScene(command, spec, turntable, scenePath);
    return written;
}

std::string sheetPathOf(const WrittenScene& written) {
    return (written.frameFolder / (written.stem + "-contact-sheet.png")).string();
}

PreviewFormat previewFormatOf(const TurntableCommand& command) {
    return *command.preview == "gif" ? PreviewFormat::Gif : PreviewFormat::Mp4;
}

std::string previewPathOf(const TurntableCommand& command, const WrittenScene& written) {
    return (written.frameFolder / (written.stem + previewExtension(previewFormatOf(command)))).string();
}

DisplayOptions displayOptionsOf(const TurntableCommand& command) {
    return {*parseDisplayView(command.view), command.exposure};  // both checked by the parser
}

void writeSheet(const TurntableCommand& command, const WrittenScene& written,
                const std::vector<std::string>& framePaths) {
    ContactSheetOptions options;
    options.maxThumbnails = command.sheetFrames;
    options.maxWidth = command.sheetWidth;
    options.display = displayOptionsOf(command);
    const std::string sheetPath = sheetPathOf(written);
    const ContactSheetResult sheet = writeContactSheet(framePaths, sheetPath, options);
    if (command.quiet) return;
    std::vector<std::int32_t> shown;
    for (std::size_t index : sheet.shown) shown.push_back(std::int32_t(index) + 1);
    fmt::print(stderr, "versor: contact sheet of frames {} ({} of {}, {}x{}) -> {}\n", formatFrameList(shown, 8),
               shown.size(), framePaths.size(), sheet.layout.columns, sheet.layout.rows, sheetPath);
}

void writePreview(const TurntableCommand& command, const WrittenScene& written,
                  const std::vector<std::string>& framePaths) {
    PreviewRequest request;
    request.framePaths = framePaths;
    request.format = previewFormatOf(command);
    request.outputPath = previewPathOf(command, written);
    request.framesPerSecond = written.scene.animation.framesPerSecond;
    request.display = displayOptionsOf(command);
    const char* searchPath = std::getenv("PATH");
    request.searchPath = searchPath != nullptr ? searchPath : "";
    if (encodePreview(request) == PreviewOutcome::FfmpegMissing)
        warn(
            fmt::format("--preview {}: ffmpeg is not installed (not found on PATH), so there is no preview; the frames "
                        "and the contact sheet are written",
                        *command.preview));
    else if (!command.quiet)
        fmt::print(stderr, "versor: preview -> {}\n", request.outputPath);
}

int runTurntable(const TurntableCommand& command) {
    const WrittenScene written = writeScene(command);
    if (command.noRender) {
        if (!command.quiet)
            fmt::print(stderr, "versor: render it with: versor render {}\n", written.scenePath.string());
        return 0;
    }
    // What is written after the frames is checked before they render (the frames themselves are
    // checked by the render), so no render time is spent for an output that would be refused.
    checkOutputTarget(sheetPathOf(written));
    if (command.preview) checkOutputTarget(previewPathOf(command, written));
    // Rendered as `versor render <scene file>` renders it: loaded from the file just written.
    const auto start = std::chrono::steady_clock::now();
    const std::string scenePath = written.scenePath.string();
    Scene scene = loadScene(scenePath);
    SceneOverrides overrides;
    overrides.threads = command.threads;
    if (command.timeLimit) overrides.timeLimitSeconds = parseTimeLimit(*command.timeLimit);
    overrides.applyTo(scene);
    SequenceOptions options;
    options.outputOrigin = scenePath + ": /output/path";
    if (const int status = renderSceneFrames(scene, scenePath, options, command.quiet, start); status != 0)
        return status;
    if (interrupted()) return 130;

    std::vector<std::string> framePaths;
    for (int frame = 1; frame <= command.frames; ++frame) framePaths.push_back(frameOutputPath(written.scene, frame));
    writeSheet(command, written, framePaths);
    if (interrupted()) return 130;
    if (command.preview) writePreview(command, written, framePaths);
    return interrupted() ? 130 : 0;
}

}  // namespace

int TurntableCommand::run() const {
    try {
        return runTurntable(*this);
    } catch (const fs::filesystem_error& e) {
        // Paths the user gave that the OS refuses (e.g. too long): a user error, not a crash.
        throw IoError(e.path1().string(), e.code().message());
    }
}

}  // namespace versor::tools
