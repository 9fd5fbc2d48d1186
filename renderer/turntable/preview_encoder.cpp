#include "renderer/turntable/preview_encoder.h"

#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/output_target.h"
#include "renderer/core/process_runner.h"
#include "renderer/image/image_reader.h"
#include "renderer/image/png_writer.h"

namespace versor {

namespace {

namespace fs = std::filesystem;

// A hidden folder beside `target`, removed with its contents on destruction.
class TemporaryFolder {
public:
    explicit TemporaryFolder(const fs::path& target) {
        const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
        std::error_code ec;
        fs::create_directories(parent, ec);
        std::string pattern = (parent / fmt::format(".{}.XXXXXX", target.filename().string())).string();
        if (::mkdtemp(pattern.data()) == nullptr)
            throw IoError(target.string(),
                          fmt::format("cannot make a temporary folder beside it: {}", std::strerror(errno)));
        m_path = pattern;
    }
    ~TemporaryFolder() {
        std::error_code ec;
        fs::remove_all(m_path, ec);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;

    const fs::path& path() const { return m_path; }

private:
    fs::path m_path;
};

// The last `count` lines of the file at `path`, indented, for an error message.
std::string lastLines(const fs::path& path, std::size_t count) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    std::string text;
    for (std::size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i)
        text += fmt::format("\n    {}", lines[i]);
    return text;
}

}  // namespace

const char* previewExtension(PreviewFormat format) { return format == PreviewFormat::Mp4 ? ".mp4" : ".gif"; }

std::vector<std::string> ffmpegArguments(PreviewFormat format, const std::string& inputPattern, double fps,
                                         const std::string& output) {
    std::vector<std::string> arguments{
        "-hide_banner",           "-loglevel",     "error", "-nostdin", "-y",        "-framerate",
        fmt::format("{:g}", fps), "-start_number", "0",     "-i",       inputPattern};
    if (format == PreviewFormat::Mp4) {
        arguments.insert(arguments.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt",
                                           "yuv420p", "-crf", "18", "-movflags", "+faststart", "-f", "mp4"});
    } else {
        arguments.insert(arguments.end(),
                         {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse", "-loop", "0", "-f", "gif"});
    }
    arguments.push_back(output);
    return arguments;
}

PreviewOutcome encodePreview(const PreviewRequest& request) {
    const std::optional<fs::path> ffmpeg = findProgram("ffmpeg", request.searchPath);
    if (!ffmpeg) return PreviewOutcome::FfmpegMissing;
    const fs::path output(request.outputPath);
    // Renamed into place, as the atomic writer does, so checked as it checks (before the work,
    // and again before the rename).
    checkOutputTarget(request.outputPath);
    const TemporaryFolder folder(output);
    for (std::size_t i = 0; i < request.framePaths.size(); ++i) {
        // RGB only: neither an MP4 nor a GIF preview shows the turntable's alpha.
        const Image frame = readImage(request.framePaths[i]);
        writePng((folder.path() / fmt::format("f{:05d}.png", i)).string(), frame.width(), frame.height(), 3,
                 displayCodes8(toDisplay(frame, request.display, DisplayAlpha::Drop).values));
    }
    const fs::path encoded = folder.path() / fmt::format("preview{}", previewExtension(request.format));
    const fs::path log = folder.path() / "ffmpeg.log";
    const std::vector<std::string> arguments = ffmpegArguments(request.format, (folder.path() / "f%05d.png").string(),
                                                               request.framesPerSecond, encoded.string());
    const ProcessExit exit = runProcess(*ffmpeg, arguments, log);
    std::error_code ec;
    if (!exit.succeeded() || !fs::is_regular_file(encoded, ec) || fs::file_size(encoded, ec) == 0) {
        const std::string how = exit.signal != 0   ? fmt::format("was killed by signal {}", exit.signal)
                                : exit.status != 0 ? fmt::format("failed with exit status {}", exit.status)
                                                   : "wrote nothing";
        throw Error(fmt::format("{}: {} {} making the preview{}", request.outputPath, ffmpeg->string(), how,
                                lastLines(log, 8)));
    }
    checkOutputTarget(request.outputPath);
    fs::rename(encoded, output, ec);
    if (ec)
        throw IoError(request.outputPath, fmt::format("cannot move the encoded preview into place: {}", ec.message()));
    return PreviewOutcome::Written;
}

}  // namespace versor
