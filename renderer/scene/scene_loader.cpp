#include "renderer/scene/scene_loader.h"

#include <cstdint>

#include <fmt/format.h>

#include "renderer/core/fingerprint.h"
#include "renderer/core/run_inputs.h"
#include "renderer/image/image_reader.h"
#include "renderer/scene/json_document.h"
#include "renderer/scene/scene_reading.h"
#include "renderer/sequence/frame_file_format.h"

namespace versor {

std::filesystem::path SceneReading::resolve(const std::string& relative) const {
    const std::filesystem::path path(relative);
    return (path.is_absolute() ? path : baseDir / path).lexically_normal();
}

namespace {

void readCamera(const SceneReading& reading, const JsonNode& node) {
    node.allowKeys({"position", "look_at", "up", "rotation", "orientation", "keyframes", "interpolation", "path", "fov",
                    "aperture", "focus_distance", "type", "height"});
    CameraSettings& camera = reading.scene.camera;
    std::optional<double> lookDistance;
    camera.worldFromCamera = readCameraTransform(reading, node, lookDistance);
    const bool orthographic = node.has("type") && node.required("type").oneOf({"perspective", "orthographic"}) == 1;
    if (orthographic) {
        // Parallel rays from an image "height" tall: no field of view, no lens.
        for (const char* key : {"fov", "aperture", "focus_distance"})
            if (node.has(key))
                throw node.required(key).keyError(
                    fmt::format("an orthographic camera has no \"{}\"; its \"height\" sets what it sees", key));
        camera.orthographicHeight = node.required("height").positiveNumber();
        return;
    }
    if (node.has("height"))
        throw node.required("height").keyError(
            "\"height\" is an orthographic camera's; add \"type\": \"orthographic\"");
    if (const auto fov = node.optional("fov")) camera.verticalFovDegrees = fov->number(1e-3, 179.0);
    if (const auto aperture = node.optional("aperture")) camera.lens.apertureRadius = aperture->nonNegativeNumber();
    if (const auto focus = node.optional("focus_distance")) {
        camera.lens.focusDistance = focus->positiveNumber();
    } else if (camera.lens.apertureRadius > 0.0) {
        if (!lookDistance) throw node.error("a camera with an \"aperture\" needs \"focus_distance\" (or \"look_at\")");
        camera.lens.focusDistance = *lookDistance;
    }
}

void readFilm(Scene& scene, const JsonNode& node) {
    node.allowKeys({"resolution", "spp", "noise_threshold", "min_spp"});
    if (const auto resolution = node.optional("resolution")) {
        resolution->numbers<2>("a resolution [width, height] of 2 integers");  // shape first, then each side
        scene.output.width = resolution->element(0).integer<int>(1, kMaxImageSide);
        scene.output.height = resolution->element(1).integer<int>(1, kMaxImageSide);
    }
    if (const auto spp = node.optional("spp")) scene.output.samplesPerPixel = spp->integer<int>(1, 1 << 24);
    AdaptiveSettings& adaptive = scene.output.adaptive;
    if (const auto threshold = node.optional("noise_threshold")) {
        const std::string what =
            fmt::format("a relative standard error above 0 and at most {:g}, such as 0.02", kMaxNoiseThreshold);
        const double value = threshold->number();
        if (!(value > 0 && value <= kMaxNoiseThreshold)) throw threshold->expected(what);
        adaptive.noiseThreshold = value;
    }
    if (const auto minimum = node.optional("min_spp")) {
        if (!adaptive.enabled())
            throw minimum->error(
                "\"min_spp\" is the fewest samples of adaptive sampling; give \"noise_threshold\" too");
        adaptive.minSamplesPerPixel = minimum->integer<int>(1, scene.output.samplesPerPixel);
    }
}

void readOutput(Scene& scene, const SceneReading& reading, const JsonNode& node) {
    node.allowKeys({"path", "pixel_type", "compression", "aovs", "preview", "view", "exposure", "denoise"});
    OutputSettings& output = scene.output;
    if (const auto path = node.optional("path")) {
        if (path->string().empty())
            throw path->expected("an output path such as \"renders/shot.exr\" or \"renders/shot.png\"");
        if (const std::optional<std::string> problem = frameExtensionProblem(path->string()))
            throw path->error(*problem);
        output.path = reading.resolve(path->string()).string();
    }
    if (const auto type = node.optional("pixel_type"))
        output.pixelType =
            type->enumeration<ExrPixelType>({{"half", ExrPixelType::Half}, {"float", ExrPixelType::Float}});
    if (const auto compression = node.optional("compression"))
        output.compression = compression->enumeration<ExrCompression>({{"zip", ExrCompression::Zip},
                                                                       {"piz", ExrCompression::Piz},
                                                                       {"dwaa", ExrCompression::Dwaa},
                                                                       {"none", ExrCompression::None}});
    if (const auto aovs = node.optional("aovs")) {
        for (const JsonNode aov : aovs->elements()) {
            bool FilmOptions::*flag = aov.enumeration<bool FilmOptions::*>({{"albedo", &FilmOptions::albedo},
                                                                            {"normal", &FilmOptions::normal},
                                                                            {"depth", &FilmOptions::depth},
                                                                            {"variance", &FilmOptions::variance},
                                                                            {"spp", &FilmOptions::sampleCount},
                                                                            {"motion", &FilmOptions::motion}});
            output.aovs.*flag = true;
        }
    }
    if (const auto preview = node.optional("preview")) output.preview = preview->boolean();
    if (const auto denoise = node.optional("denoise")) {
        if (denoise->isString())
            output.denoise = denoise->enumeration<DenoiseMode>({{"temporal", DenoiseMode::Temporal}});
        else
            output.denoise = denoise->boolean() ? DenoiseMode::EachFrame : DenoiseMode::Off;
    }
    if (const auto view = node.optional("view"))
        output.display.view =
            view->enumeration<DisplayView>({{"standard", DisplayView::Standard}, {"filmic", DisplayView::Filmic}});
    if (const auto exposure = node.optional("exposure"))
        output.display.exposure = exposure->number(-kMaxExposureStops, kMaxExposureStops);
}

void readRender(Scene& scene, const JsonNode& node) {
    node.allowKeys({"max_depth", "seed", "rr_start_depth", "threads", "frozen_noise"});
    RenderSettings& render = scene.render;
    if (const auto depth = node.optional("max_depth")) render.maxDepth = depth->integer<int>(0, 1024);
    if (const auto seed = node.optional("seed")) render.seed = seed->integer<std::uint64_t>();
    if (const auto rr = node.optional("rr_start_depth")) render.russianRouletteStartDepth = rr->integer<int>(0, 1024);
    if (const auto threads = node.optional("threads")) render.threads = threads->integer<int>(0, 4096);
    if (const auto frozen = node.optional("frozen_noise")) render.frozenNoise = frozen->boolean();
}

void readEnvironment(Scene& scene, const SceneReading& reading, const JsonNode& node) {
    node.allowKeys({"color", "map", "intensity", "rotation", "camera_visible", "background"});
    EnvironmentSettings& environment = scene.environment;
    if (const auto visible = node.optional("camera_visible")) environment.cameraVisible = visible->boolean();
    if (const auto background = node.optional("background")) {
        if (!environment.cameraVisible)
            throw background->error(
                "\"camera_visible\": false already makes the background black and transparent; give either it or "
                "\"background\", not both");
        environment.background = readColor(*background, false);
    }
    if (node.has("color") == node.has("map"))
        throw node.error("an environment needs exactly one of \"color\" and \"map\" (an equirectangular image)");
    if (const auto color = node.optional("color")) {
        environment.color = readColor(*color, false);
        if (node.has("intensity") || node.has("rotation"))
            throw node.error("\"intensity\" and \"rotation\" apply to an environment \"map\", not a \"color\"");
        return;
    }
    const JsonNode map = node.required("map");
    environment.imagePath = reading.resolve(map.string()).string();
    try {
        environment.image = readImage(environment.imagePath, {ColorEncoding::Linear});
        environment.image->rgbChannels();
        scene.inputFiles.push_back(environment.imagePath);
    } catch (const Error& e) {
        throw map.error(fmt::format("cannot use environment map: {}", e.what()));
    }
    if (const auto intensity = node.optional("intensity"))
        environment.intensity = static_cast<float>(intensity->nonNegativeNumber());
    if (const auto rotation = node.optional("rotation")) environment.rotation = readRotation(*rotation);
}

Scene readScene(const JsonDocument& document, const std::filesystem::path& baseDir) {
    Scene scene;
    scene.sourcePath = document.fileName();
    scene.sourceHash = fingerprint(document.text());
    SceneReading reading{scene, baseDir, {}, {}, {}, {}};
    const JsonNode root = document.root();
    if (!root.isObject()) throw root.expected("a scene object {\"camera\": ..., \"objects\": [...], ...}");
    root.allowKeys(
        {"animation", "camera", "film", "output", "render", "materials", "objects", "lights", "environment"});

    // First: the start/end forms and spins of the camera and objects span its frame range.
    if (const auto animation = root.optional("animation")) scene.animation = readAnimation(*animation);
    readCamera(reading, root.required("camera"));
    if (const auto film = root.optional("film")) readFilm(scene, *film);
    scene.output.path =
        (std::filesystem::path("renders") / std::filesystem::path(scene.sourcePath).stem()).string() + ".exr";
    if (const auto output = root.optional("output")) readOutput(scene, reading, *output);
    if (const auto render = root.optional("render")) readRender(scene, *render);
    if (const auto materials = root.optional("materials")) readMaterials(reading, *materials);
    readObjects(reading, root.required("objects"));
    resolveEmitterPower(reading);
    if (const auto lights = root.optional("lights")) readLights(scene, *lights);
    if (const auto environment = root.optional("environment")) readEnvironment(scene, reading, *environment);
    for (const std::string& input : scene.inputFiles) registerRunInput(input);
    return scene;
}

}  // namespace

Scene loadScene(const std::string& path, const GltfChoices& gltf) {
    if (isGltfPath(path)) return loadGltfScene(path, gltf);
    const JsonDocument document = JsonDocument::fromFile(path);
    registerRunInput(path);
    return readScene(document, std::filesystem::path(path).parent_path());
}

Scene loadSceneFromString(std::string text, const std::string& displayName, const std::string& baseDir) {
    const JsonDocument document = JsonDocument::fromString(std::move(text), displayName);
    return readScene(document, baseDir);
}

}  // namespace versor
