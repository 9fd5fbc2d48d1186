// Writing a rendered frame: the EXR with the channels the scene asks for and metadata that makes
// the file explain itself, plus the optional PNG preview beside it; or, when the frame's path
// names a picture (.png, .jpg, .tif), that picture through the scene's display view instead.
// Every write is atomic (temporary file, then rename), so a crash never leaves a truncated frame.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "renderer/image/atomic_file.h"
#include "renderer/integrator/camera.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/scene/scene.h"

namespace versor {

/// What a frame's header records besides its pixels.
/// The most object names a frame's header lists: a scene of a million objects would otherwise
/// write megabytes of names into every frame.
inline constexpr std::size_t kMaxObjectNamesInHeader = 4096;

struct FrameMetadata {
    std::string scenePath;
    std::string sceneHash;
    /// renderKey(scene, frame): lets --resume recognise the file as this render's.
    std::string renderKey;
    std::int32_t frame = 0;
    /// The animation time of the frame in [0, 1] (0 for a still).
    double time = 0;
    /// With adaptive sampling, the most a pixel takes.
    int samplesPerPixel = 0;
    /// Written as versor:noiseThreshold, versor:minSpp and versor:meanSpp when enabled.
    AdaptiveSettings adaptive;
    /// Written as versor:timeLimit, with versor:timeLimited (1 when it stopped the frame), when set.
    double timeLimitSeconds = 0;
    int maxDepth = 0;
    int width = 0, height = 0;
    std::uint64_t seed = 0;
    /// How the process was started (recordedCommandLine()); not written when empty.
    std::string commandLine;
    /// Embree's version and instruction set (Device::description()).
    std::string embree;
    /// The scene's objects' names, in order (a glTF's node names), of which the header keeps
    /// the first kMaxObjectNamesInHeader.
    std::vector<std::string> objectNames;
    FrameStatistics statistics;
};

/// OpenEXR's worldToCamera for `camera`, as a column-vector matrix: OpenEXR's camera space is
/// left-handed, looking down +z (RenderMan's), where Versor's looks down -z, so z is negated.
Mat4 openExrWorldToCamera(const Camera& camera);

/// OpenEXR's worldToNDC for `camera`, as a column-vector matrix: homogeneous, so NDC is
/// (x / w, y / w) with (0, 0) the top-left and (1, 1) the bottom-right of the display window.
Mat4 openExrWorldToNdc(const Camera& camera);

/// Writes `frame` to `exrPath` with the scene's output settings, and the preview PNG (same path
/// with .png) when hasPreview(). A picture path gets the picture (RGB(A) only, no metadata). Colour and albedo use the
/// scene's pixel type; depth, normals, motion and variance are always float (half would round depths and flush small
/// variances). Throws IoError; nothing is left under either name on failure.
void writeFrame(const std::string& exrPath, const RenderedFrame& frame, const Camera& camera,
                const OutputSettings& output, const FrameMetadata& metadata);

/// writeFrame up to the EXR's commit: the EXR is encoded and written under its temporary name
/// (nothing is under `exrPath` until the caller commits the file returned, which it may do on
/// another thread), and the preview, when asked for, is written and committed at once. Throws
/// IoError; on failure nothing is left under either name.
std::unique_ptr<AtomicFile> writeFrameUncommitted(const std::string& exrPath, const RenderedFrame& frame,
                                                  const Camera& camera, const OutputSettings& output,
                                                  const FrameMetadata& metadata);

/// The preview's path for an EXR path: the extension replaced by .png.
std::string previewPath(const std::string& exrPath);

/// Whether the frame at `framePath` gets a preview PNG beside it: the scene asks for previews and
/// the frame is an EXR (a picture frame already is one).
bool hasPreview(const std::string& framePath, const OutputSettings& output);

/// Writes `image`'s preview PNG beside the EXR frame at `exrPath` when hasPreview() (atomically;
/// through the output's view and exposure): for a frame written, or written again.
void writePreviewIfAsked(const std::string& exrPath, const Image& image, const OutputSettings& output);

}  // namespace versor
