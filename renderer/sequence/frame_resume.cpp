#include "renderer/sequence/frame_resume.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstddef>
#include <exception>
#include <system_error>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/input_file.h"
#include "renderer/image/exr_file_check.h"
#include "renderer/sequence/frame_file_format.h"
#include "renderer/sequence/sequence_error.h"

namespace versor {

namespace {

FrameStatus partial(std::string reason) { return {FrameState::Partial, std::move(reason)}; }

// Why the file cannot be opened for reading, or empty if it can (permissions, for instance,
// which the EXR check would report as "not an OpenEXR file").
std::string unreadableReason(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return std::system_category().message(errno);
    ::close(fd);
    return {};
}

// The render-key verdict of a file whose headers read: nullopt when the key matches.
std::optional<FrameStatus> checkRenderKey(const ExrFileCheck& check, std::string_view expected) {
    if (!check.hasAttribute)
        return FrameStatus{FrameState::Stale, fmt::format("has no {} (written by another program or an older Versor)",
                                                          kRenderKeyAttribute)};
    if (check.attributeType != "string")
        return FrameStatus{FrameState::Stale,
                           fmt::format("{} is of type {}, not a string", kRenderKeyAttribute, check.attributeType)};
    if (expected.empty() || check.attributeValue != expected)
        return FrameStatus{
            FrameState::Stale,
            fmt::format("rendered with other settings: its {} is {}, this render's is {}", kRenderKeyAttribute,
                        quoted(std::string_view(check.attributeValue)), quoted(expected))};
    return std::nullopt;
}

// OpenEXR alone (renderer/image/exr_file_check.h), not OpenImageIO: a resumed render of a long
// sequence checks every frame, and a process that only checks should not pay for loading
// OpenImageIO's libraries.
FrameStatus inspectOpenExr(const std::string& path, std::string_view expectedRenderKey) {
    const ExrFileCheck check = checkExrFile(path, kRenderKeyAttribute);
    if (!check.isExr) return partial("not an OpenEXR file");
    if (!check.headersRead) return partial("cut short or damaged: " + check.problem);
    if (std::optional<FrameStatus> stale = checkRenderKey(check, expectedRenderKey)) return *stale;
    if (check.deep) return partial("a deep image, which Versor never writes");
    if (!check.pixelsRead) return partial("cut short or damaged: " + check.problem);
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
    try {
        requireRegularFile(exrPath);
    } catch (const InputFileError& e) {
        return partial(e.reason());
    }
    if (const std::string reason = unreadableReason(exrPath); !reason.empty())
        return partial("cannot be read: " + reason);
    if (std::filesystem::file_size(exrPath, ec) == 0 && !ec) return partial("an empty file");
    if (isPictureFramePath(exrPath))
        return {FrameState::Complete, "a picture, written atomically (pictures record no render key)"};
    try {
        return inspectOpenExr(exrPath, expectedRenderKey);
    } catch (const std::exception& e) {
        // Allocation failures for absurd headers.
        return partial(std::string("cut short or damaged: ") + e.what());
    }
}

std::optional<AtomicTemporaryName> parseAtomicTemporaryName(std::string_view fileName) {
    // ".<target>.<machine>-<pid>-<n>.tmp" or ".<target>.<pid>-<n>.tmp", as AtomicFile names its
    // temporaries (now and before it recorded the machine).
    constexpr std::string_view kSuffix = ".tmp";
    if (fileName.size() < 1 + kSuffix.size() || fileName.front() != '.' || !fileName.ends_with(kSuffix))
        return std::nullopt;
    const std::string_view inner = fileName.substr(1, fileName.size() - 1 - kSuffix.size());
    const std::size_t dot = inner.rfind('.');
    if (dot == std::string_view::npos || dot == 0) return std::nullopt;
    std::string_view counters = inner.substr(dot + 1);
    const auto isNumber = [](std::string_view s) {
        return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    const auto isMachine = [](std::string_view s) {
        return s.size() == 8 &&
               std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
    };
    AtomicTemporaryName name{std::string(inner.substr(0, dot)), "", 0};
    if (std::count(counters.begin(), counters.end(), '-') == 2) {
        const std::size_t dash = counters.find('-');
        if (!isMachine(counters.substr(0, dash))) return std::nullopt;
        name.machine = std::string(counters.substr(0, dash));
        counters.remove_prefix(dash + 1);
    }
    const std::size_t dash = counters.find('-');
    if (dash == std::string_view::npos || !isNumber(counters.substr(0, dash)) || !isNumber(counters.substr(dash + 1)))
        return std::nullopt;
    const std::string_view pid = counters.substr(0, dash);
    if (std::from_chars(pid.data(), pid.data() + pid.size(), name.pid).ec != std::errc()) return std::nullopt;
    return name;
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
        const std::optional<AtomicTemporaryName> temporary = parseAtomicTemporaryName(name);
        std::error_code typeError;
        if (temporary && pattern.matchesFileName(temporary->target) && it->is_regular_file(typeError))
            leftovers.push_back(folder / name);
    }
    if (ec) throw IoError(listed.string(), "cannot list the folder: " + ec.message());
    std::sort(leftovers.begin(), leftovers.end());
    return leftovers;
}

}  // namespace versor
