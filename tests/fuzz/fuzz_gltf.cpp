// Fuzz target: the glTF loader (renderer/scene/gltf/gltf_scene.h), a .gltf's JSON text or a
// .glb's bytes to a Scene or a SceneError (or another versor::Error) naming the place. The input
// is written as input.glb when it starts with GLB's magic "glTF", else as input.gltf, and is
// loaded with the default choices; the private folder holds the fixtures' short.bin, so a buffer
// may come from a file too. Inputs whose JSON gives a "uri" a string with '/', '\' or ".." are
// skipped, as it could name a file outside the private folder, unless it is a data URI tinygltf
// decodes in memory (base64 holds '/'); a plain name is a file in the private folder, as
// GltfFile never looks in the current folder for it. Only uris are looked at (the fixtures'
// "generator" names a path), each of a key repeated in one object too, whichever tinygltf
// takes. JSON that does not parse is tried when it holds neither "uri" nor an escape that
// could spell one, so the syntax-error reporting is fuzzed too.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "renderer/core/error.h"
#include "renderer/scene/gltf/gltf_scene.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

bool isGlb(std::string_view bytes) { return bytes.size() >= 4 && bytes.substr(0, 4) == "glTF"; }

// The JSON text tinygltf parses: a .gltf whole, a .glb's first chunk as LoadBinaryFromMemory
// finds it (its length at byte 12, its text from byte 20); empty when the header cannot hold it,
// as tinygltf then refuses the file before it reads any uri.
std::string_view jsonText(std::string_view bytes) {
    if (!isGlb(bytes)) return bytes;
    if (bytes.size() < 20) return {};
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    return length > bytes.size() - 20 ? std::string_view() : bytes.substr(20, length);
}

// The data URIs tinygltf decodes itself (its IsDataURI); any other uri is a file name.
bool isDataUri(std::string_view text) {
    static constexpr std::array<std::string_view, 7> kHeaders = {"data:application/octet-stream;base64,",
                                                                 "data:image/jpeg;base64,",
                                                                 "data:image/png;base64,",
                                                                 "data:image/bmp;base64,",
                                                                 "data:image/gif;base64,",
                                                                 "data:text/plain;base64,",
                                                                 "data:application/gltf-buffer;base64,"};
    for (const std::string_view header : kHeaders)
        if (text.substr(0, header.size()) == header) return true;
    return false;
}

bool couldNameOutsideFolder(std::string_view text) {
    return !isDataUri(text) &&
           (text.find_first_of("/\\") != std::string_view::npos || text.find("..") != std::string_view::npos);
}

bool namesOutsideFolder(std::string_view json) {
    bool outside = false;
    // The parser's callback sees every key and value as it is read, a repeated key's each one
    // too, and keys unescaped ("u\u0072i" is "uri"). A uri's value is the event after its key.
    bool afterUriKey = false;
    const auto look = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        if (afterUriKey && event == nlohmann::json::parse_event_t::value && parsed.is_string() &&
            couldNameOutsideFolder(parsed.get_ref<const std::string&>()))
            outside = true;
        afterUriKey = event == nlohmann::json::parse_event_t::key && parsed == "uri";
        return true;
    };
    const nlohmann::json document = nlohmann::json::parse(json, look, false);
    if (document.is_discarded())
        return json.find("uri") != std::string_view::npos || json.find('\\') != std::string_view::npos;
    return outside;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const std::filesystem::path source = VERSOR_SOURCE_DIR;
    std::filesystem::copy_file(source / "tests/data/gltf/short.bin", versor::fuzz::privateFolder() / "short.bin");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = versor::fuzz::asText(data, size);
    if (namesOutsideFolder(jsonText(bytes))) return 0;
    const auto path = versor::fuzz::writeInput(isGlb(bytes) ? "input.glb" : "input.gltf", bytes);
    versor::fuzz::SilentWarningSink sink;
    const versor::ScopedWarningSink scope(sink);
    try {
        versor::loadGltfScene(path.string());
    } catch (const versor::Error&) {}
    return 0;
}
