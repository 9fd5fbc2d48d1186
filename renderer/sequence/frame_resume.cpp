#include "renderer/sequence/frame_resume.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <exception>
#include <memory>
#include <system_error>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/sequence/sequence_error.h"

namespace versor {

namespace {

// Pixels are checked in strips of about this many bytes: small beside a frame, large enough
// that the per-call overhead does not show.
constexpr std::size_t kStripBytes = std::size_t{8} << 20;

// OpenImageIO's messages can span lines and repeat the plugin's reason; one line reads better.
std::string oneLine(std::string message) {
    std::replace(message.begin(), message.end(), '\n', ' ');
    while (!message.empty() && message.back() == ' ') message.pop_back();
    return message.empty() ? "unknown OpenImageIO error" : message;
}

FrameStatus partial(std::string reason) { return {FrameState::Partial, std::move(reason)}; }

// Why the file cannot be opened for reading, or empty if it can (permissions, for instance,
// which OpenImageIO would report as "not an OpenEXR file").
std::string unreadableReason(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return std::system_category().message(errno);
    ::close(fd);
    return {};
}

// Reads every pixel of the current subimage and level, a strip of scan lines or a row of tiles
// at a time. Returns false (the error stays in `in`) at the first chunk that fails.
bool readAllPixels(OIIO::ImageInput& in, int subimage, int miplevel, const OIIO::ImageSpec& spec) {
    const int zEnd = spec.z + std::max(1, spec.depth);
    std::vector<unsigned char> buffer;
    if (spec.tile_width > 0) {
        // One row of tiles, all of them across and (for a volume) all of them deep.
        const auto tilesAlong = [](int size, int tile) { return std::size_t((size + tile - 1) / std::max(1, tile)); };
        buffer.resize(spec.tile_bytes(true) * tilesAlong(spec.width, spec.tile_width) *
                      tilesAlong(std::max(1, spec.depth), std::max(1, spec.tile_depth)));
        for (int y = spec.y; y < spec.y + spec.height; y += spec.tile_height) {
            const int yEnd = std::min(y + spec.tile_height, spec.y + spec.height);
            if (!in.read_tiles(subimage, miplevel, spec.x, spec.x + spec.width, y, yEnd, spec.z, zEnd, 0, spec.nchannels,
                               OIIO::TypeUnknown, buffer.data()))
                return false;
        }
        return true;
    }
    const std::size_t lineBytes = std::max<std::size_t>(1, spec.scanline_bytes(true));
    const int rows = int(std::clamp<std::size_t>(kStripBytes / lineBytes, 1, std::size_t(std::max(1, spec.height))));
    buffer.resize(lineBytes * std::size_t(rows));
    for (int z = spec.z; z < zEnd; ++z)
        for (int y = spec.y; y < spec.y + spec.height; y += rows) {
            const int yEnd = std::min(y + rows, spec.y + spec.height);
            if (!in.read_scanlines(subimage, miplevel, y, yEnd, z, 0, spec.nchannels, OIIO::TypeUnknown, buffer.data()))
                return false;
        }
    return true;
}

// The render-key verdict for an opened file: nullopt when the key matches.
std::optional<FrameStatus> checkRenderKey(const OIIO::ImageSpec& spec, std::string_view expected) {
    const OIIO::ParamValue* key = spec.find_attribute(kRenderKeyAttribute);
    if (key == nullptr)
        return FrameStatus{FrameState::Stale,
                           fmt::format("has no {} (written by another program or an older Versor)", kRenderKeyAttribute)};
    if (key->type() != OIIO::TypeString)
        return FrameStatus{FrameState::Stale,
                           fmt::format("{} is of type {}, not a string", kRenderKeyAttribute, key->type().c_str())};
    const std::string_view found = key->get_ustring().string();
    if (expected.empty() || found != expected)
        return FrameStatus{FrameState::Stale, fmt::format("rendered with other settings: its {} is {}, this render's is {}",
                                                          kRenderKeyAttribute, quoted(found), quoted(expected))};
    return std::nullopt;
}

FrameStatus inspectOpenExr(const std::string& path, std::string_view expectedRenderKey) {
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create("openexr");
    if (!in) return partial("cannot be checked: " + oneLine(OIIO::geterror()));
    if (!in->valid_file(path)) {
        in->geterror();  // valid_file may leave a message; a reason of ours says it better
        return partial("not an OpenEXR file");
    }
    OIIO::ImageSpec spec;
    if (!in->open(path, spec)) return partial("cut short or damaged: " + oneLine(in->geterror()));
    if (std::optional<FrameStatus> stale = checkRenderKey(spec, expectedRenderKey)) return *stale;

    for (int subimage = 0; in->seek_subimage(subimage, 0); ++subimage) {
        for (int miplevel = 0; in->seek_subimage(subimage, miplevel); ++miplevel) {
            const OIIO::ImageSpec level = in->spec(subimage, miplevel);
            if (level.deep) return partial("a deep image, which Versor never writes");
            if (!readAllPixels(*in, subimage, miplevel, level))
                return partial("cut short or damaged: " + oneLine(in->geterror()));
        }
    }
    in->geterror();  // seeking past the last part or level is how the loops end, not an error
    return {FrameState::Complete, fmt::format("complete, with the expected {}", kRenderKeyAttribute)};
}

}  // namespace

const char* frameStateName(FrameState state) {
    switch (state) {
        case FrameState::Missing: return "missing";
        case FrameState::Complete: return "complete";
        case FrameState::Partial: return "partial";
        case FrameState::Stale: return "stale";
    }
    return "unknown";
}

FrameStatus inspectExistingFrame(const std::string& exrPath, std::string_view expectedRenderKey) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(exrPath, ec);
    if (status.type() == std::filesystem::file_type::not_found) return {FrameState::Missing, "no file"};
    if (ec) return partial("cannot be examined: " + ec.message());
    if (status.type() == std::filesystem::file_type::directory) return partial("a folder, not a file");
    if (status.type() != std::filesystem::file_type::regular) return partial("not a regular file");
    if (const std::string reason = unreadableReason(exrPath); !reason.empty()) return partial("cannot be read: " + reason);
    if (std::filesystem::file_size(exrPath, ec) == 0 && !ec) return partial("an empty file");
    try {
        return inspectOpenExr(exrPath, expectedRenderKey);
    } catch (const std::exception& e) {
        // Allocation failures for absurd headers, or exceptions escaping the plugin.
        return partial(std::string("cut short or damaged: ") + e.what());
    }
}

std::optional<std::string> atomicTemporaryTarget(std::string_view fileName) {
    // ".<target>.<pid>-<n>.tmp", as AtomicFile names its temporaries.
    constexpr std::string_view kSuffix = ".tmp";
    if (fileName.size() < 1 + kSuffix.size() || fileName.front() != '.' || !fileName.ends_with(kSuffix)) return std::nullopt;
    const std::string_view inner = fileName.substr(1, fileName.size() - 1 - kSuffix.size());
    const std::size_t dot = inner.rfind('.');
    if (dot == std::string_view::npos || dot == 0) return std::nullopt;
    const std::string_view counters = inner.substr(dot + 1);
    const std::size_t dash = counters.find('-');
    const auto isNumber = [](std::string_view s) {
        return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    if (dash == std::string_view::npos || !isNumber(counters.substr(0, dash)) || !isNumber(counters.substr(dash + 1)))
        return std::nullopt;
    return std::string(inner.substr(0, dot));
}

std::vector<std::filesystem::path> leftoverTemporaries(const OutputPattern& pattern) {
    const std::filesystem::path folder = pattern.folder();
    const std::filesystem::path listed = folder.empty() ? std::filesystem::path(".") : folder;
    std::error_code ec;
    if (!std::filesystem::exists(listed, ec)) return {};
    std::vector<std::filesystem::path> leftovers;
    std::filesystem::directory_iterator it(listed, ec);
    for (; !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const std::optional<std::string> target = atomicTemporaryTarget(name);
        std::error_code typeError;
        if (target && pattern.matchesFileName(*target) && it->is_regular_file(typeError)) leftovers.push_back(folder / name);
    }
    if (ec) throw IoError(listed.string(), "cannot list the folder: " + ec.message());
    std::sort(leftovers.begin(), leftovers.end());
    return leftovers;
}

}  // namespace versor
