#include "renderer/geometry/obj_scan.h"

#include <map>
#include <set>

#include <fmt/format.h>

#include "renderer/core/plural.h"
#include "renderer/core/warnings.h"
#include "renderer/geometry/obj_error.h"
#include "renderer/geometry/obj_text.h"

namespace versor {
namespace {

// tinyobjloader stores a face's corner count in an unsigned char.
constexpr std::size_t kMaxFaceCorners = 255;

// Statements that carry nothing a triangle mesh needs, skipped without a word.
const std::set<std::string_view> kIgnored = {"o", "g", "s", "l", "p", "mg"};

enum class Stream { Position, Texcoord, Normal };

const char* streamName(Stream s) {
    return s == Stream::Position ? "position" : s == Stream::Texcoord ? "texture coordinate" : "normal";
}

// A positive index beyond what the file had defined when it was used: legal only if the file
// defines enough later, so it is checked at the end.
struct ForwardReference {
    Stream stream;
    std::int32_t index;
    ObjScan::Place place;
};

class Scanner {
public:
    Scanner(std::string_view text, const std::string& file) : m_text(text), m_file(file) {}

    ObjScan run() {
        forEachObjLine(m_text, [this](const ObjLine& line) { scanLine(line); });
        for (const ForwardReference& ref : m_forward) checkForward(ref);
        if (!m_comments.empty()) {
            m_scan.cleanedText = std::string(m_text);
            for (const auto& [begin, end] : m_comments)
                m_scan.cleanedText.replace(begin, end - begin, end - begin, ' ');
        }
        return std::move(m_scan);
    }

private:
    [[noreturn]] void fail(const ObjLine& line, int column, std::string message) const {
        throw ObjError(objDiagnostic(m_file, line, column, std::move(message)));
    }

    void scanLine(const ObjLine& line) {
        if (line.commentStart != std::string_view::npos && !line.tokens.empty()) {
            const auto offset = static_cast<std::size_t>(line.text.data() - m_text.data());
            m_comments.push_back({offset + line.commentStart, offset + line.text.size()});
        }
        if (line.tokens.empty()) return;
        if (line.tokens.back().text == "\\")
            fail(line, line.tokens.back().column, "line continuation with \"\\\" is not supported");
        const std::string_view keyword = line.tokens[0].text;
        if (keyword == "v") {
            numbers(line, 3, 7, "x y z", m_scan.positionCount);
            // "v x y z r g b" (MeshLab's, ZBrush's): colours Versor does not shade with.
            if (line.tokens.size() >= 7 && m_warned.insert("vertex colours").second)
                warn(objDiagnostic(m_file, line, line.tokens[4].column,
                                   "vertex colours (\"v x y z r g b\") are not used: the mesh is shaded with its "
                                   "materials' colours (reported once)"));
            return;
        }
        if (keyword == "vn") return numbers(line, 3, 3, "x y z", m_scan.normalCount);
        if (keyword == "vt") return numbers(line, 1, 3, "u [v [w]]", m_scan.texcoordCount);
        if (keyword == "f") return face(line);
        if (keyword == "usemtl") return useMaterial(line);
        if (keyword == "mtllib") return library(line);
        if (kIgnored.count(keyword)) return;
        if (m_warned.insert(std::string(keyword)).second)
            warn(objDiagnostic(
                m_file, line, line.tokens[0].column,
                fmt::format("statement \"{}\" is not supported and was ignored (reported once)", keyword)));
    }

    void numbers(const ObjLine& line, std::size_t min, std::size_t max, const char* form, std::size_t& count) {
        const std::size_t n = line.tokens.size() - 1;
        for (std::size_t i = 1; i < line.tokens.size(); ++i)
            if (!parseObjNumber(line.tokens[i].text))
                fail(line, line.tokens[i].column,
                     fmt::format("expected a finite number, found \"{}\"", line.tokens[i].text));
        if (n < min || n > max)
            fail(line, n < min ? 0 : line.tokens[max + 1].column,
                 fmt::format("\"{}\" takes {} ({}{} numbers), found {}", line.tokens[0].text, form,
                             min == max ? "" : fmt::format("{} to ", min), max, n));
        ++count;
    }

    void face(const ObjLine& line) {
        const std::size_t corners = line.tokens.size() - 1;
        if (corners < 3) fail(line, 0, fmt::format("a face needs at least 3 corners, found {}", corners));
        if (corners > kMaxFaceCorners)
            fail(line, line.tokens[kMaxFaceCorners + 1].column,
                 fmt::format("a face may have at most {} corners, found {}", kMaxFaceCorners, corners));
        for (std::size_t i = 1; i < line.tokens.size(); ++i) corner(line, line.tokens[i]);
        if (m_currentSlot < 0) m_currentSlot = static_cast<int>(slotFor("", {}));
        m_scan.faces.push_back({line.number, static_cast<std::uint32_t>(m_currentSlot)});
    }

    // One "v", "v/vt", "v//vn" or "v/vt/vn".
    void corner(const ObjLine& line, const ObjToken& token) {
        std::string_view parts[3];
        std::size_t count = 0;
        std::string_view rest = token.text;
        while (count < 3) {
            const std::size_t slash = rest.find('/');
            parts[count++] = rest.substr(0, slash);
            if (slash == std::string_view::npos) break;
            rest.remove_prefix(slash + 1);
            if (count == 3) fail(line, token.column, fmt::format("\"{}\" has more than three indices", token.text));
        }
        const bool valid = !parts[0].empty() && !(count == 2 && parts[1].empty()) && !(count == 3 && parts[2].empty());
        if (!valid)
            fail(line, token.column, fmt::format("expected v, v/vt, v//vn or v/vt/vn, found \"{}\"", token.text));
        index(line, token, parts[0], Stream::Position, m_scan.positionCount);
        if (count >= 2 && !parts[1].empty()) index(line, token, parts[1], Stream::Texcoord, m_scan.texcoordCount);
        if (count == 3) index(line, token, parts[2], Stream::Normal, m_scan.normalCount);
    }

    void index(const ObjLine& line, const ObjToken& token, std::string_view text, Stream stream, std::size_t defined) {
        const auto value = parseObjInteger(text);
        if (!value)
            fail(line, token.column, fmt::format("expected an index, found \"{}\" in \"{}\"", text, token.text));
        if (*value == 0) fail(line, token.column, fmt::format("index 0 in \"{}\": OBJ indices start at 1", token.text));
        if (*value < 0 && std::size_t(-std::int64_t(*value)) > defined)
            fail(line, token.column,
                 fmt::format("relative {} index {} reaches before the first one: only {} defined so far",
                             streamName(stream), *value, defined));
        if (*value > 0 && std::size_t(*value) > defined)
            m_forward.push_back({stream, *value, {line.number, token.column, std::string(line.text)}});
    }

    void checkForward(const ForwardReference& ref) const {
        const std::size_t total = ref.stream == Stream::Position   ? m_scan.positionCount
                                  : ref.stream == Stream::Texcoord ? m_scan.texcoordCount
                                                                   : m_scan.normalCount;
        if (std::size_t(ref.index) <= total) return;
        Diagnostic d;
        d.file = m_file;
        d.line = ref.place.line;
        d.column = ref.place.column;
        d.sourceLine = ref.place.sourceLine;
        d.message = fmt::format("{} index {} is out of range: the file defines {}", streamName(ref.stream), ref.index,
                                plural(total, streamName(ref.stream)));
        throw ObjError(std::move(d));
    }

    void useMaterial(const ObjLine& line) {
        const std::string_view name = line.rest();
        if (name.empty()) fail(line, 0, "usemtl needs a material name");
        m_currentSlot =
            static_cast<int>(slotFor(std::string(name), {line.number, line.tokens[1].column, std::string(line.text)}));
    }

    void library(const ObjLine& line) {
        if (line.tokens.size() < 2) fail(line, 0, "mtllib needs a file name");
        for (std::size_t i = 1; i < line.tokens.size(); ++i)
            m_scan.libraries.push_back(
                {std::string(line.tokens[i].text), {line.number, line.tokens[i].column, std::string(line.text)}});
    }

    std::uint32_t slotFor(const std::string& name, ObjScan::Place place) {
        const auto [it, added] = m_slots.emplace(name, static_cast<std::uint32_t>(m_scan.slotNames.size()));
        if (added) {
            m_scan.slotNames.push_back(name);
            m_scan.slotPlaces.push_back(std::move(place));
        }
        return it->second;
    }

    std::string_view m_text;
    const std::string& m_file;
    ObjScan m_scan;
    int m_currentSlot = -1;
    std::map<std::string, std::uint32_t> m_slots;
    std::vector<ForwardReference> m_forward;
    std::vector<std::pair<std::size_t, std::size_t>> m_comments;
    std::set<std::string> m_warned;
};

}  // namespace

ObjScan scanObj(std::string_view text, const std::string& file) { return Scanner(text, file).run(); }

}  // namespace versor
