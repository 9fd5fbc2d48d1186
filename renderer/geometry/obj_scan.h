// The checking pass over an OBJ file that runs before tinyobjloader parses it. It rejects, with
// file, line and column, everything tinyobjloader would read wrongly or silently: malformed or
// non-finite numbers, faces with fewer than 3 or more than 255 corners, indices that are 0 or out
// of range (resolving relative ones), an empty usemtl or mtllib. It also records what
// tinyobjloader does not keep: the line and usemtl name of every face, and where each mtllib is.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace versor {

/// What the scan learned about an OBJ file. Faces are in file order, which is also the order in
/// which tinyobjloader (not triangulating) lists them.
struct ObjScan {
    /// One "f" line.
    struct Face {
        /// The line of the "f".
        int line = 0;
        /// Index into slotNames.
        std::uint32_t slot = 0;
    };
    /// A place in the OBJ file, for later messages.
    struct Place {
        /// 1-based line and column (in characters).
        int line = 0;
        int column = 0;
        /// The whole line, for the excerpt under a message.
        std::string sourceLine;
    };
    /// One file named by an "mtllib" line.
    struct Library {
        /// The file name as written, relative to the OBJ's directory unless absolute.
        std::string name;
        /// Where it is named.
        Place place;
    };

    /// Every face, in file order.
    std::vector<Face> faces;
    /// Material slots in order of first use: usemtl names, and "" for faces before any usemtl.
    std::vector<std::string> slotNames;
    /// Where each slot's usemtl first appears (line 0 for the "" slot).
    std::vector<Place> slotPlaces;
    /// Every mtllib file, in order (repeats included).
    std::vector<Library> libraries;
    /// How many v, vn and vt lines the file has.
    std::size_t positionCount = 0, normalCount = 0, texcoordCount = 0;
    /// The text to give tinyobjloader: the file with inline comments blanked out (tinyobjloader
    /// would read "# ..." after a face as a vertex). Empty when the file has none.
    std::string cleanedText;
};

/// Scans OBJ text; `file` names it in errors (ObjError) and warnings (unsupported statements,
/// reported once each through versor::warn).
ObjScan scanObj(std::string_view text, const std::string& file);

}  // namespace versor
