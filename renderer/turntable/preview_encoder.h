// The turntable's moving preview: its frames through a display view to PNG in a temporary folder and
// encoded by ffmpeg, when ffmpeg is installed, to an H.264 MP4 (yuv420p, the format every
// player takes) or an animated GIF (with a palette made for the frames). ffmpeg is not a
// dependency of Versor: without it there is simply no preview.
#pragma once

#include <string>
#include <vector>

#include "renderer/image/display_transform.h"

namespace versor {

/// The preview's file format.
enum class PreviewFormat { Mp4, Gif };

/// The file extension of `format`, with the dot (".mp4", ".gif").
const char* previewExtension(PreviewFormat format);

/// What to encode.
struct PreviewRequest {
    /// The EXR frames, in order.
    std::vector<std::string> framePaths;
    /// The file to write; it appears complete or not at all.
    std::string outputPath;
    PreviewFormat format = PreviewFormat::Mp4;
    double framesPerSecond = 24;
    /// The view and exposure of the frames.
    DisplayOptions display;
    /// Where to look for ffmpeg: a PATH-style folder list (the caller passes $PATH).
    std::string searchPath;
};

/// What encodePreview did.
enum class PreviewOutcome {
    Written,
    /// No ffmpeg on the search path: nothing was written.
    FfmpegMissing,
};

/// ffmpeg's arguments (after the program name) to encode the numbered PNGs `inputPattern`
/// ("dir/f%05d.png", from 0) at `fps` into `output`. MP4: libx264, yuv420p, each side padded to
/// an even size (yuv420p needs it), CRF 18, the index at the front for streaming. GIF: a palette
/// generated from the frames and applied to them (palettegen/paletteuse), looping forever.
std::vector<std::string> ffmpegArguments(PreviewFormat format, const std::string& inputPattern, double fps,
                                         const std::string& output);

/// Writes the preview: finds ffmpeg (PreviewOutcome::FfmpegMissing, without touching anything, if
/// there is none), writes the frames through request.display as PNGs in a hidden temporary folder
/// beside the output, runs ffmpeg on them into that folder and renames the result over
/// `outputPath`; the temporary folder is removed whatever happens. Throws IoError for a frame that
/// cannot be read or a file that cannot be written, versor::Error when ffmpeg fails (with the end
/// of what it printed).
PreviewOutcome encodePreview(const PreviewRequest& request);

}  // namespace versor
