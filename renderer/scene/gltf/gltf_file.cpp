#include "renderer/scene/gltf/gltf_file.h"

#include <charconv>
#include <cstring>
#include <optional>

#include <fmt/format.h>

#include "renderer/core/fingerprint.h"
#include "renderer/core/input_file.h"
#include "renderer/core/warnings.h"
#include "renderer/scene/json_document.h"
#include "renderer/scene/json_node.h"

namespace versor {
namespace {

// tinygltf reads external buffers and images through these, so that they are opened as every
// other input is (regular files only, under a size limit: a FIFO named by a uri must not hang
// the load) and recorded as inputs of the run.
struct FileAccess {
    // What tinygltf's joins of the glTF file's folder and a uri begin with: "" for a file in the
    // current folder, else the folder and a '/' (its JoinPath).
    std::string folderPrefix;
    std::vector<std::string> read;
};

// tinygltf looks for a uri in the glTF file's folder and then in the current folder ("./uri"):
// found there, a buffer missing beside the file would be read from wherever versor happens to
// run. Only the file's folder is looked in (a uri of "../x" still reaches out of it by name).
bool fileExists(const std::string& path, void* user) {
    const std::string& prefix = static_cast<const FileAccess*>(user)->folderPrefix;
    if (path.compare(0, prefix.size(), prefix) != 0) return false;
    std::error_code ignored;
    return std::filesystem::is_regular_file(path, ignored);
}

// No "~" or environment expansion: a uri means the file it names.
std::string expandNothing(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    try {
        const std::string bytes = readInputFile(path, kMaxGltfInputBytes);
        out->assign(bytes.begin(), bytes.end());
        static_cast<FileAccess*>(user)->read.push_back(std::filesystem::path(path).lexically_normal().string());
        return true;
    } catch (const Error& e) {
        if (err) *err += std::string(e.what()) + "\n";
        return false;
    }
}

bool refuseToWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "Versor never writes glTF files\n";
    return false;
}

// tinygltf's messages are lines, each ending in a newline: one line of ours, "; " between them.
std::string joinedLines(const std::string& text) {
    std::string joined;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        if (end > start) joined += (joined.empty() ? "" : "; ") + text.substr(start, end - start);
        start = end + 1;
    }
    return joined;
}

bool isGlb(const std::string& bytes) { return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0; }

// The JSON chunk of a GLB (the first chunk, by the specification), or nothing when the header
// is too short for it; tinygltf then reports the damage itself.
std::optional<std::string> glbJsonChunk(const std::string& bytes) {
    auto word = [&](std::size_t at) {
        std::uint32_t value = 0;
        std::memcpy(&value, bytes.data() + at, 4);
        return value;
    };
    if (bytes.size() < 20) return std::nullopt;
    const std::uint32_t length = word(12);
    if (std::uint64_t(length) > bytes.size() - 20) return std::nullopt;
    return bytes.substr(20, length);
}

// The value a JSON pointer names under `node`, or, for a value left out (a default), the deepest
// one on its way that is written.
JsonNode deepestNodeOn(JsonNode node, std::string_view pointer) {
    std::size_t at = 1;
    while (at <= pointer.size() && !pointer.empty()) {
        std::size_t end = pointer.find('/', at);
        if (end == std::string_view::npos) end = pointer.size();
        const std::string_view segment = pointer.substr(at, end - at);
        std::optional<JsonNode> next;
        if (node.isObject()) {
            next = node.optional(segment);
        } else if (node.isArray()) {
            std::size_t index = 0;
            const auto [last, problem] = std::from_chars(segment.data(), segment.data() + segment.size(), index);
            if (problem == std::errc() && last == segment.data() + segment.size() && index < node.size())
                next = node.element(index);
        }
        if (!next) return node;
        node = *next;
        at = end + 1;
    }
    return node;
}

}  // namespace

GltfFile GltfFile::read(const std::string& path) {
    GltfFile file;
    file.m_path = path;
    const std::string bytes = readInputDocument(path, kMaxGltfInputBytes, "the glTF file");
    file.m_fingerprint = versor::fingerprint(bytes);
    const bool binary = isGlb(bytes);
    if (binary) {
        file.m_jsonText = glbJsonChunk(bytes).value_or("");
    } else {
        file.m_jsonText = bytes;
        file.m_jsonIsWholeFile = true;
    }

    const std::string folder = std::filesystem::path(path).parent_path().string();
    FileAccess access;
    access.folderPrefix = folder.empty() || folder.back() == '/' ? folder : folder + "/";
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&fileExists, &expandNothing, &readWholeFile, &refuseToWrite, &access});
    // tinygltf's own checks of the structure; what it leaves open, the readers check with paths.
    std::string errors, warnings;
    const bool loaded = binary ? loader.LoadBinaryFromMemory(&file.m_model, &errors, &warnings,
                                                             reinterpret_cast<const unsigned char*>(bytes.data()),
                                                             static_cast<unsigned>(bytes.size()), folder)
                               : loader.LoadASCIIFromString(&file.m_model, &errors, &warnings, bytes.data(),
                                                            static_cast<unsigned>(bytes.size()), folder);
    if (!loaded || !errors.empty())
        throw file.error("", fmt::format("not a glTF 2.0 file Versor can read: {}",
                                         errors.empty() ? "tinygltf gave no reason" : joinedLines(errors)));
    if (!warnings.empty()) file.warn("", joinedLines(warnings));
    file.m_externalFiles = std::move(access.read);
    return file;
}

Diagnostic GltfFile::diagnostic(Severity severity, std::string_view pointer, std::string message) const {
    Diagnostic diagnostic;
    diagnostic.severity = severity;
    diagnostic.file = m_path;
    diagnostic.path = std::string(pointer);
    diagnostic.message = std::move(message);
    if (!m_jsonIsWholeFile || pointer.empty()) return diagnostic;
    const JsonDocument* document = positions();
    if (!document) return diagnostic;
    const JsonNode node = deepestNodeOn(document->root(), pointer);
    const SourcePosition position = node.location();
    diagnostic.line = position.line;
    diagnostic.column = position.column;
    diagnostic.sourceLine = std::string(document->lineText(position.line));
    return diagnostic;
}

const JsonDocument* GltfFile::positions() const {
    if (!m_positionsParsed) {
        m_positionsParsed = true;
        try {
            m_positions = std::make_shared<const JsonDocument>(JsonDocument::fromString(m_jsonText, m_path));
        } catch (const SceneError&) {
            // tinygltf accepted text our parser refuses (a repeated key, say): no positions then.
        }
    }
    return m_positions.get();
}

SceneError GltfFile::error(std::string_view pointer, std::string message) const {
    return SceneError(diagnostic(Severity::Error, pointer, std::move(message)));
}

void GltfFile::warn(std::string_view pointer, std::string message) const {
    versor::warn(diagnostic(Severity::Warning, pointer, std::move(message)));
}

}  // namespace versor
