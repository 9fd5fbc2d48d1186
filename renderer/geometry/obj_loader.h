// Loading Wavefront OBJ meshes (and their MTL materials) with tinyobjloader, into one
// TriangleMesh per file. A checking pass of our own runs first, so every problem is an ObjError
// naming the file, line and column, where tinyobjloader alone would guess or stay silent.
#pragma once

#include <filesystem>
#include <vector>

#include "renderer/geometry/obj_material.h"
#include "renderer/geometry/triangle_mesh.h"

namespace versor {

/// An OBJ file's geometry and the materials of its MTL libraries.
struct ObjFile {
    /// All faces of the file (every o/g group) as one mesh named after the path.
    TriangleMesh mesh;
    /// Every material of every mtllib, in file order; the mesh's slot names refer to them by name.
    std::vector<ObjMaterial> materials;
};

/// Reads an OBJ file.
///
/// - Polygons are triangulated (see triangulatePolygon), keeping their winding.
/// - OBJ indexes positions, normals and uvs separately; the mesh has one vertex per distinct
///   (v, vt, vn) triple a face corner uses, in order of first use.
/// - Normals: none if the file's faces use none (shade flat). If some faces use them, the faces
///   that do not are flat: their corners get the face's own normal.
/// - uvs: none if no face uses them; if some do, corners without one get (0, 0) and a warning.
/// - Material slots: one per usemtl name, in order of first use, plus a slot named "" for faces
///   before the first usemtl. A usemtl name that no mtllib defines only warns (when there are
///   libraries): the scene may still bind a material to the slot by name.
/// - mtllib files (separated by spaces, '\' read as '/') are resolved against the OBJ's
///   directory; a missing one is an error at its mtllib line (a silent default material would
///   change the picture without a word).
/// - Points, lines, groups and smoothing groups are ignored; free-form statements (curv, surf,
///   ...) warn once and are ignored.
///
/// Throws ObjError (an IoError) for a missing or unreadable file, a malformed line, an index that
/// is 0 or out of range, a file without faces or a missing or malformed MTL file. Warnings go to
/// versor::warn with their place.
ObjFile loadObj(const std::filesystem::path& path);

}  // namespace versor
