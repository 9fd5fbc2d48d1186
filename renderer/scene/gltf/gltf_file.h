// A glTF 2.0 file (.gltf with its buffers and images, or a binary .glb) as tinygltf parses it,
// with what an error found later needs to point into it. tinygltf does the parsing (JSON, GLB
// chunks, base64 data URIs, external buffers, image decoding); everything read from the model
// afterwards is checked by Versor's own readers, which name the JSON pointer of the value at
// fault (/meshes/3/primitives/0/indices). For a .gltf, error() also finds that value's line and
// column in the text; the text is parsed for it only when an error is raised.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>

#include "renderer/scene/scene_error.h"

namespace versor {

class JsonDocument;

/// The most bytes a .gltf or .glb file, or one buffer or image it names, may have: 2 GiB, as
/// for an OBJ (glTF's own byte lengths are 32-bit in a GLB).
inline constexpr std::uintmax_t kMaxGltfInputBytes = std::uintmax_t(2) << 30;

class GltfFile {
public:
    /// Reads `path` (a .glb when it starts with GLB's magic "glTF", else JSON), its external
    /// buffers and images (regular files only, resolved against its folder). Throws IoError for
    /// an unreadable file and SceneError for one tinygltf refuses, with tinygltf's reason.
    static GltfFile read(const std::string& path);

    /// The file as the user named it.
    const std::string& path() const { return m_path; }
    const tinygltf::Model& model() const { return m_model; }
    /// Every file read besides this one (external buffers and images), resolved.
    const std::vector<std::string>& externalFiles() const { return m_externalFiles; }
    /// A hash of the file's bytes (core/fingerprint.h).
    const std::string& fingerprint() const { return m_fingerprint; }

    /// An error about the value at JSON pointer `pointer` ("/meshes/0/primitives/1"), located
    /// at its line and column in a .gltf's text when it is written there.
    SceneError error(std::string_view pointer, std::string message) const;
    /// A warning through the current sink (core/warnings.h), located like error().
    void warn(std::string_view pointer, std::string message) const;

private:
    Diagnostic diagnostic(Severity severity, std::string_view pointer, std::string message) const;
    /// The JSON text parsed with positions, or null when our parser refuses it.
    const JsonDocument* positions() const;

    std::string m_path;
    tinygltf::Model m_model;
    // The JSON text (a .gltf whole, a .glb's JSON chunk); only a .gltf's gives line numbers.
    std::string m_jsonText;
    bool m_jsonIsWholeFile = false;
    // Parsed on the first error or warning that needs a line, then kept: parsed per message, a
    // file with a warning on each of 200 primitives took 52 s (an 11 MB .gltf). Not thread-safe,
    // as the loading that uses it is not.
    mutable std::shared_ptr<const JsonDocument> m_positions;
    mutable bool m_positionsParsed = false;
    std::vector<std::string> m_externalFiles;
    std::string m_fingerprint;
};

}  // namespace versor
