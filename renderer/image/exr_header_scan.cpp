// exrHeaderSizeProblem: see the header. The layout (OpenEXR's "File Layout" document): the
// magic number and a version word; then one header, or for a multi-part file (version bit
// 0x1000) several headers ended by an empty one; each header is a list of attributes ended by a
// NUL byte, and an attribute is a NUL-terminated name, a NUL-terminated type name, a 32-bit
// little-endian size and that many bytes of value.
#include "renderer/image/exr_header_scan.h"

#include <cstdint>
#include <fstream>
#include <optional>

#include <fmt/format.h>

namespace versor {
namespace {

constexpr std::uint32_t kMagic = 20000630;  // 0x762f3101, stored little-endian
constexpr std::uint32_t kMultiPartBit = 0x1000;
constexpr std::size_t kMaxNameLength = 255;  // with the long-names bit; 31 without

std::optional<std::uint32_t> readWord(std::istream& in) {
    unsigned char bytes[4];
    if (!in.read(reinterpret_cast<char*>(bytes), 4)) return std::nullopt;
    return std::uint32_t(bytes[0]) | std::uint32_t(bytes[1]) << 8 | std::uint32_t(bytes[2]) << 16 |
           std::uint32_t(bytes[3]) << 24;
}

// A NUL-terminated name, or nullopt at the end of the file or past the longest name allowed.
std::optional<std::string> readName(std::istream& in) {
    std::string name;
    for (char c; in.get(c);) {
        if (c == '\0') return name;
        if (name.size() == kMaxNameLength) return std::nullopt;
        name += c;
    }
    return std::nullopt;
}

// The name as it can be shown in a message: bytes outside printable ASCII become '?'.
std::string printable(std::string name) {
    for (char& c : name)
        if (c < 0x20 || c > 0x7e) c = '?';
    return name;
}

}  // namespace

std::string exrHeaderSizeProblem(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) return {};
    const std::streamoff fileSize = in.tellg();
    in.seekg(0);
    const std::optional<std::uint32_t> magic = readWord(in), version = readWord(in);
    if (!magic || *magic != kMagic || !version) return {};
    const bool multiPart = (*version & kMultiPartBit) != 0;
    for (;;) {
        // A multi-part file's list of headers ends with an empty one: a lone NUL.
        if (multiPart && in.peek() == '\0') return {};
        for (;;) {
            const std::optional<std::string> name = readName(in);
            if (!name) return {};
            if (name->empty()) break;  // the end of this header
            if (!readName(in)) return {};
            const std::optional<std::uint32_t> size = readWord(in);
            if (!size) return {};
            const std::streamoff left = fileSize - in.tellg();
            if (std::int32_t(*size) < 0 || std::streamoff(*size) > left)
                return fmt::format("header attribute \"{}\" declares {} bytes, but only {} follow in the file",
                                   printable(*name), std::int32_t(*size), left);
            in.seekg(std::streamoff(*size), std::ios::cur);
        }
        if (!multiPart) return {};
    }
}

}  // namespace versor
