#include "renderer/compare/input_pairing.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <system_error>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/sequence/output_pattern.h"

namespace versor {

namespace fs = std::filesystem;

namespace {

enum class InputKind { File, Pattern, Folder };

// A file's identity across the two sides: the sequence (or the file) and the frame.
struct Key {
    std::string name;  // "shots/a.#.exr" for a sequence, the relative name otherwise
    std::optional<std::int32_t> frame;
    auto operator<=>(const Key&) const = default;
};

// For each key, the path and the label (relative name) of the file on one side.
using Side = std::map<Key, std::pair<std::string, std::string>>;

InputKind kindOf(const std::string& path) {
    std::error_code error;
    if (fs::is_directory(path, error)) return InputKind::Folder;
    if (isFramePattern(path)) return InputKind::Pattern;
    if (!fs::exists(path, error)) throw IoError(path, "no such file or folder");
    return InputKind::File;
}

const char* kindName(InputKind kind) {
    return kind == InputKind::File ? "a file" : kind == InputKind::Pattern ? "a frame pattern" : "a folder";
}

bool isImageName(const std::string& name) {
    static const std::regex image(R"(.*\.(exr|hdr|png|tif|tiff|jpg|jpeg))", std::regex::icase);
    return !name.empty() && name[0] != '.' && std::regex_match(name, image);
}

std::vector<fs::directory_entry> listFolder(const fs::path& folder, bool recursive) {
    std::vector<fs::directory_entry> entries;
    std::error_code error;
    if (recursive) {
        for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
            if (it->is_regular_file(error)) entries.push_back(*it);
    } else {
        for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
            if (it->is_regular_file(error)) entries.push_back(*it);
    }
    if (error) throw IoError(folder.string(), "cannot list the folder: " + error.message());
    return entries;
}

// The frames a pattern's folder holds. The frame number is found where the pattern puts it:
// the path of the widest 32-bit frame shows the prefix and suffix around the placeholder.
Side patternSide(const std::string& text) {
    const OutputPattern pattern = OutputPattern::parse(text, "frame pattern");
    const std::string probe = fs::path(pattern.framePath(2147483647)).filename().string();
    const std::size_t digits = probe.find("2147483647");
    const std::size_t padding = pattern.frameWidth() > 10 ? std::size_t(pattern.frameWidth() - 10) : 0;
    const std::size_t prefix = digits - padding, suffix = probe.size() - digits - 10;
    const fs::path folder = pattern.folder().empty() ? fs::path(".") : pattern.folder();
    std::error_code error;
    if (!fs::is_directory(folder, error))
        throw IoError(folder.string(), "no such folder (from the pattern " + text + ")");
    Side side;
    for (const fs::directory_entry& entry : listFolder(folder, false)) {
        const std::string name = entry.path().filename().string();
        if (name.empty() || name[0] == '.' || !pattern.matchesFileName(name)) continue;
        const std::int32_t frame = std::stoi(name.substr(prefix, name.size() - prefix - suffix));
        side[{"", frame}] = {entry.path().string(), name};
    }
    return side;
}

Side folderSide(const std::string& folder) {
    // A frame number is set off by '.' or '_' ("shot.0007.exr", "shot_0007.exr", "0007.exr"), as
    // output patterns write it: a name that merely ends in a digit ("light5.exr") is one file.
    static const std::regex numbered(R"((|.*[._])([0-9]{1,9})(\.[^.]+))");
    Side side;
    for (const fs::directory_entry& entry : listFolder(folder, true)) {
        const std::string name = entry.path().filename().string();
        if (!isImageName(name)) continue;
        const fs::path relative = entry.path().lexically_relative(folder);
        if (std::any_of(relative.begin(), relative.end(), [](const fs::path& p) { return p.string()[0] == '.'; }))
            continue;
        std::smatch match;
        Key key{relative.generic_string(), std::nullopt};
        if (std::regex_match(name, match, numbered)) {
            key.name = (relative.parent_path() / (match[1].str() + "#" + match[3].str())).generic_string();
            key.frame = std::stoi(match[2].str());
        }
        side[key] = {entry.path().string(), relative.generic_string()};
    }
    return side;
}

}  // namespace

bool isFramePattern(const std::string& path) {
    static const std::regex placeholder(R"(#|%0?[0-9]*d)");
    return std::regex_search(fs::path(path).filename().string(), placeholder);
}

std::vector<ComparePair> pairInputs(const std::string& test, const std::string& reference) {
    const InputKind testKind = kindOf(test), referenceKind = kindOf(reference);
    if (testKind != referenceKind)
        throw Error(fmt::format("cannot compare {} with {}: {} is {}, the reference {} is {}", kindName(testKind),
                                kindName(referenceKind), test, kindName(testKind), reference, kindName(referenceKind)));
    if (testKind == InputKind::File) return {{fs::path(test).filename().string(), std::nullopt, test, reference}};
    const Side testSide = testKind == InputKind::Pattern ? patternSide(test) : folderSide(test);
    const Side referenceSide = testKind == InputKind::Pattern ? patternSide(reference) : folderSide(reference);
    if (testSide.empty() && referenceSide.empty())
        throw Error(fmt::format("no image to compare: neither {} nor {} holds any", test, reference));
    std::map<Key, ComparePair> pairs;
    for (const auto& [key, file] : testSide) pairs[key] = {file.second, key.frame, file.first, ""};
    for (const auto& [key, file] : referenceSide) {
        ComparePair& pair = pairs[key];
        if (pair.label.empty()) pair = {file.second, key.frame, "", ""};
        pair.referencePath = file.first;
    }
    std::vector<ComparePair> result;
    for (auto& [key, pair] : pairs) result.push_back(std::move(pair));
    return result;
}

}  // namespace versor
