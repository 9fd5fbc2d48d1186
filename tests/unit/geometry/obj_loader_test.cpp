#include "renderer/geometry/obj_loader.h"

#include <gtest/gtest.h>

#include <stdlib.h>

#include <fstream>
#include <map>
#include <set>

#include "renderer/core/warnings.h"
#include "renderer/geometry/obj_error.h"

namespace versor {
namespace {

const std::filesystem::path kData = std::filesystem::path(VERSOR_SOURCE_DIR) / "tests/data/geometry";

// A fresh directory for files a test writes, removed afterwards.
class ScratchDir {
public:
    ScratchDir() {
        std::string pattern = (std::filesystem::temp_directory_path() / "versor-geometry-test-XXXXXX").string();
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        m_path = pattern;
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(m_path, ec);
    }
    std::filesystem::path write(const std::string& name, const std::string& text) const {
        std::ofstream(m_path / name, std::ios::binary) << text;
        return m_path / name;
    }

private:
    std::filesystem::path m_path;
};

// The error loading `path` reports, or "" if it loads.
std::string loadError(const std::filesystem::path& path) {
    try {
        loadObj(path);
    } catch (const ObjError& e) {
        return e.what();
    }
    return "";
}

std::string textError(const std::string& objText) {
    ScratchDir dir;
    return loadError(dir.write("t.obj", objText));
}

ObjFile loadText(const std::string& objText) {
    ScratchDir dir;
    return loadObj(dir.write("t.obj", objText));
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Vec3 geometricNormal(const TriangleMesh& mesh, const Triangle& tri) {
    const Vec3 p0(mesh.positions[tri[0]]), p1(mesh.positions[tri[1]]), p2(mesh.positions[tri[2]]);
    return normalize(cross(p1 - p0, p2 - p0));
}

TEST(ObjLoader, CubeWithNormalsAndUvs) {
    const ObjFile obj = loadObj(kData / "cube.obj");
    const TriangleMesh& mesh = obj.mesh;
    EXPECT_EQ(mesh.name, (kData / "cube.obj").string());
    EXPECT_EQ(mesh.triangles.size(), 12u);
    // Each face corner is a distinct (v, vt, vn) triple: 6 faces x 4 corners.
    EXPECT_EQ(mesh.positions.size(), 24u);
    ASSERT_EQ(mesh.normals.size(), 24u);
    ASSERT_EQ(mesh.uvs.size(), 24u);
    EXPECT_DOUBLE_EQ(surfaceArea(mesh), 6.0);
    for (const Triangle& tri : mesh.triangles) {
        const Vec3 ng = geometricNormal(mesh, tri);
        for (std::uint32_t i : tri) EXPECT_EQ(Vec3(mesh.normals[i]), ng);  // file normals agree with the winding
        const Vec3 centre =
            (Vec3(mesh.positions[tri[0]]) + Vec3(mesh.positions[tri[1]]) + Vec3(mesh.positions[tri[2]])) / 3.0;
        EXPECT_GT(dot(ng, centre), 0.0);
    }
    std::set<std::pair<float, float>> uvs;
    for (const Vec2f& uv : mesh.uvs) uvs.insert({uv.x, uv.y});
    EXPECT_EQ(uvs, (std::set<std::pair<float, float>>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
    EXPECT_TRUE(obj.materials.empty());
    EXPECT_EQ(mesh.materialSlotNames, std::vector<std::string>{""});
}

TEST(ObjLoader, SeparateIndexStreamsAreUnifiedByTriple) {
    const TriangleMesh mesh = loadObj(kData / "separate_streams.obj").mesh;
    // The file's distinct (v, vt) pairs: (1,1) (2,3) (3,2) (4,4) and, from the relative face,
    // (2,2) (3,4) (4,3). Each becomes one vertex carrying exactly that position and uv.
    const Vec3f v[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const Vec2f vt[] = {{0.1f, 0.1f}, {0.9f, 0.9f}, {0.9f, 0.1f}, {0.5f, 0.5f}};
    const std::pair<int, int> pairs[] = {{1, 1}, {2, 3}, {3, 2}, {4, 4}, {2, 2}, {3, 4}, {4, 3}};
    std::set<std::pair<int, int>> expected(std::begin(pairs), std::end(pairs)), found;
    ASSERT_EQ(mesh.positions.size(), 7u);
    ASSERT_EQ(mesh.uvs.size(), 7u);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        int vi = 0, ti = 0;
        for (int k = 0; k < 4; ++k) {
            if (mesh.positions[i] == v[k]) vi = k + 1;
            if (mesh.uvs[i] == vt[k]) ti = k + 1;
        }
        found.insert({vi, ti});
        EXPECT_EQ(mesh.normals[i], Vec3f(0, 0, 1));
    }
    EXPECT_EQ(found, expected);
    // Triangles keep the file's corners: the second face is (1,1) (3,2) (4,4).
    ASSERT_EQ(mesh.triangles.size(), 3u);
    const Triangle& second = mesh.triangles[1];
    EXPECT_EQ(mesh.positions[second[0]], v[0]);
    EXPECT_EQ(mesh.uvs[second[1]], vt[1]);
    EXPECT_EQ(mesh.positions[second[2]], v[3]);
    EXPECT_EQ(mesh.uvs[second[2]], vt[3]);
    // The shared corners of faces 1 and 2 are shared vertices.
    EXPECT_EQ(mesh.triangles[0][0], second[0]);
    EXPECT_EQ(mesh.triangles[0][2], second[1]);
}

TEST(ObjLoader, TwoMaterialsFromTheMtl) {
    const ObjFile obj = loadObj(kData / "two_materials.obj");
    EXPECT_EQ(obj.mesh.materialSlotNames, (std::vector<std::string>{"", "red paint", "blue"}));
    EXPECT_EQ(obj.mesh.materialSlots, (std::vector<std::uint32_t>{0, 1, 2, 1}));
    ASSERT_EQ(obj.materials.size(), 2u);
    const ObjMaterial& red = obj.materials[0];
    EXPECT_EQ(red.name, "red paint");
    EXPECT_EQ(red.diffuse, Rgb(0.8f, 0.1f, 0.1f));
    EXPECT_EQ(red.specular, Rgb(0.2f, 0.2f, 0.2f));
    EXPECT_EQ(red.emission, Rgb(0, 0, 0));
    EXPECT_EQ(red.shininess, 50.0f);
    EXPECT_EQ(red.ior, 1.5f);
    EXPECT_EQ(red.dissolve, 1.0f);
    EXPECT_EQ(red.illum, 2);
    ASSERT_TRUE(red.diffuseMap);
    EXPECT_EQ(red.diffuseMap->file, kData / "textures/red.png");
    EXPECT_EQ(red.file, (kData / "two_materials.mtl").string());
    EXPECT_EQ(red.line, 2);
    const ObjMaterial& blue = obj.materials[1];
    EXPECT_EQ(blue.diffuse, Rgb(0.5f, 0.5f, 0.5f));  // one number is grey, not (0.5, 0, 0)
    EXPECT_EQ(blue.emission, Rgb(1, 2, 3));
    EXPECT_EQ(blue.dissolve, 0.25f);
    EXPECT_EQ(blue.illum, 4);
    ASSERT_TRUE(blue.diffuseMap);
    EXPECT_EQ(blue.diffuseMap->file, (kData / "../shared/blue.png").lexically_normal());
    EXPECT_EQ(blue.line, 11);
}

TEST(ObjLoader, MalformedNumberNamesFileLineAndColumn) {
    const std::string error = loadError(kData / "malformed.obj");
    EXPECT_EQ(error, (kData / "malformed.obj").string() +
                         ":3:7: error: expected a finite number, found \"abc\"\n"
                         "    3 | v 1.0 abc 0\n"
                         "      |       ^");
}

TEST(ObjLoader, MissingFileIsAnIoErrorStartingWithThePath) {
    const std::filesystem::path path = kData / "no_such_mesh.obj";
    try {
        loadObj(path);
        FAIL();
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), path.string() + ": error: cannot open: No such file or directory");
    }
}

TEST(ObjLoader, MissingMtlIsAnErrorAtItsMtllibLine) {
    const std::string error = loadError(kData / "missing_mtl.obj");
    EXPECT_TRUE(contains(error, (kData / "missing_mtl.obj").string() + ":1:8: error: material library \"" +
                                    (kData / "nowhere.mtl").string() + "\": cannot open: No such file or directory"))
        << error;
}

TEST(ObjLoader, IndexOutOfRangeNamesTheLine) {
    EXPECT_TRUE(contains(textError("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n"),
                         ":5:7: error: position index 4 is out of range: the file defines 3 positions"));
    EXPECT_TRUE(
        contains(textError("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n"),
                 ":5:7: error: texture coordinate index 2 is out of range: the file defines 1 texture coordinate"));
    EXPECT_TRUE(contains(textError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n"),
                         ":4:3: error: normal index 1 is out of range: the file defines 0 normals"));
    EXPECT_TRUE(
        contains(textError("v 0 0 0\nv 1 0 0\nf -3 1 2\nv 0 1 0\n"),
                 ":3:3: error: relative position index -3 reaches before the first one: only 2 defined so far"));
    EXPECT_TRUE(contains(textError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
                         ":4:3: error: index 0 in \"0\": OBJ indices start at 1"));
}

TEST(ObjLoader, NumbersParseAsWritten) {
    // Every form the scan accepts must mean the same to tinyobjloader.
    const ObjFile obj = loadText("v .5 5. 1e-3\nv +1 -0 1E2\nv -2.5e+1 0.125 7\nf 1 2 3\n");
    EXPECT_EQ(obj.mesh.positions[0], Vec3f(0.5f, 5.0f, 1e-3f));
    EXPECT_EQ(obj.mesh.positions[1], Vec3f(1, 0, 100));
    EXPECT_EQ(obj.mesh.positions[2], Vec3f(-25, 0.125f, 7));
}

TEST(ObjLoader, ForwardReferencesAreAllowed) {
    const ObjFile obj = loadText("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
    EXPECT_EQ(obj.mesh.triangles.size(), 1u);
}

TEST(ObjLoader, MalformedLinesAreErrors) {
    EXPECT_TRUE(contains(textError("v 0 0\n"), ":1: error: \"v\" takes x y z (3 to 7 numbers), found 2"));
    EXPECT_TRUE(contains(textError("vn 0 0 1 1\n"), ":1:10: error: \"vn\" takes x y z (3 numbers), found 4"));
    EXPECT_TRUE(contains(textError("v 0 0 nan\n"), ":1:7: error: expected a finite number, found \"nan\""));
    EXPECT_TRUE(
        contains(textError("v 0 0 0\nv 1 0 0\nf 1 2\n"), ":3: error: a face needs at least 3 corners, found 2"));
    EXPECT_TRUE(contains(textError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2/ 3\n"),
                         ":4:5: error: expected v, v/vt, v//vn or v/vt/vn, found \"2/\""));
    EXPECT_TRUE(
        contains(textError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"), ":4:7: error: expected an index, found \"x\""));
    EXPECT_TRUE(contains(textError("usemtl\n"), ":1: error: usemtl needs a material name"));
    EXPECT_TRUE(contains(textError("# nothing\nv 0 0 0\n"), "error: the file has no faces"));
}

TEST(ObjLoader, WindowsLineEndingsAndCommentsKeepLineNumbers) {
    EXPECT_TRUE(
        contains(textError("v 0 0 0 # first\r\nv 1 0 0\r\nv 0 x 0\r\n"), ":3:5: error: expected a finite number"));
    // A comment after a face would make tinyobjloader read "#" as a vertex.
    const ObjFile obj = loadText("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0 # top\r\nf 1 2 3 # the face\r\n");
    EXPECT_EQ(obj.mesh.triangles.size(), 1u);
    EXPECT_EQ(obj.mesh.positions[2], Vec3f(0, 1, 0));
}

TEST(ObjLoader, PolygonsAreTriangulatedKeepingTheirWinding) {
    // An L-shaped (concave) hexagon in the xy plane, counter-clockwise seen from +z.
    const ObjFile obj = loadText("v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n");
    EXPECT_EQ(obj.mesh.triangles.size(), 4u);
    EXPECT_DOUBLE_EQ(surfaceArea(obj.mesh), 3.0);  // covers the L exactly, no overlap
    for (const Triangle& tri : obj.mesh.triangles) EXPECT_EQ(geometricNormal(obj.mesh, tri), Vec3(0, 0, 1));
    EXPECT_TRUE(obj.mesh.normals.empty());
    EXPECT_TRUE(obj.mesh.uvs.empty());
}

TEST(ObjLoader, FacesWithoutNormalsInASmoothMeshAreFlat) {
    const ObjFile obj = loadText(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nvn 0.6 0 0.8\n"
        "f 1//1 2//1 3//1\n"
        "f 2 4 3\n");
    const TriangleMesh& mesh = obj.mesh;
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    // Face 2 shares positions 2 and 3 with face 1 but not their normals.
    EXPECT_EQ(mesh.positions.size(), 6u);
    const Triangle& flat = mesh.triangles[1];
    const Vec3 ng = geometricNormal(mesh, flat);
    for (std::uint32_t i : flat) EXPECT_LT(length(Vec3(mesh.normals[i]) - ng), 1e-6);
    for (std::uint32_t i : mesh.triangles[0]) EXPECT_EQ(mesh.normals[i], Vec3f(0.6f, 0, 0.8f));
}

TEST(ObjLoader, MissingUvsGetZeroAndAWarning) {
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    const ObjFile obj = loadText("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0.5 0.5\nf 1/1 2/1 3/1\nf 2 4 3\n");
    EXPECT_EQ(obj.mesh.uvs.size(), obj.mesh.positions.size());
    for (std::uint32_t i : obj.mesh.triangles[1]) EXPECT_EQ(obj.mesh.uvs[i], Vec2f(0, 0));
    ASSERT_EQ(sink.texts().size(), 1u);
    EXPECT_TRUE(contains(sink.texts()[0], "t.obj:7: warning: faces without texture coordinates"));
}

TEST(ObjLoader, UnsupportedStatementsWarnOnce) {
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    loadText("v 0 0 0\nv 1 0 0\nv 0 1 0\ncstype bspline\ncstype bezier\ng group\ns 1\nf 1 2 3\n");
    ASSERT_EQ(sink.texts().size(), 1u);
    EXPECT_TRUE(contains(sink.texts()[0], "t.obj:4:1: warning: statement \"cstype\" is not supported and was ignored"));
}

TEST(ObjLoader, UndefinedMaterialKeepsItsSlotAndWarns) {
    ScratchDir dir;
    dir.write("m.mtl", "newmtl known\nKd 1 1 1\n");
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    const ObjFile obj = loadObj(dir.write(
        "t.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl known\nf 1 2 3\nusemtl mystery\nf 1 3 2\n"));
    EXPECT_EQ(obj.mesh.materialSlotNames, (std::vector<std::string>{"known", "mystery"}));
    EXPECT_EQ(obj.mesh.materialSlots, (std::vector<std::uint32_t>{0, 1}));
    ASSERT_EQ(sink.texts().size(), 1u);
    EXPECT_TRUE(contains(sink.texts()[0], "t.obj:7:8: warning: material \"mystery\" is not defined by any mtllib"));
}

TEST(ObjLoader, WindowsSeparatorsInMtllibAreSlashes) {
    ScratchDir dir;
    std::filesystem::create_directory(dir.write("placeholder", "").parent_path() / "mats");
    dir.write("mats/m.mtl", "newmtl wood\nKd 0.5 0.4 0.3\n");
    const ObjFile obj =
        loadObj(dir.write("t.obj", "mtllib mats\\m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl wood\nf 1 2 3\n"));
    ASSERT_EQ(obj.materials.size(), 1u);
    EXPECT_EQ(obj.materials[0].name, "wood");
}

TEST(ObjLoader, MalformedMtlNamesTheMtlLine) {
    ScratchDir dir;
    dir.write("m.mtl", "newmtl a\nKd 1 1\n");
    const std::string error = loadError(dir.write("t.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    EXPECT_TRUE(contains(error, "m.mtl:2: error: \"Kd\" takes r g b (1 or 3 numbers), found 2")) << error;
}

TEST(ObjLoader, PbrKeysAreReadOnlyWhereGivenAndCheckedAsOneNumber) {
    ScratchDir dir;
    dir.write("m.mtl", "newmtl a\nPr 0.25\nnewmtl b\nKd 1 1 1\n");
    const ObjFile obj = loadObj(dir.write("t.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    ASSERT_EQ(obj.materials.size(), 2u);
    EXPECT_EQ(obj.materials[0].roughness, 0.25f);
    EXPECT_FALSE(obj.materials[0].metallic.has_value());
    EXPECT_FALSE(obj.materials[1].roughness.has_value());
    dir.write("bad.mtl", "newmtl a\nPm 1 0\n");
    const std::string error = loadError(dir.write("u.obj", "mtllib bad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    EXPECT_TRUE(contains(error, "bad.mtl:2: error: \"Pm\" takes one number")) << error;
}

TEST(ObjLoader, PbrExtensionMapsAndTextureOptionsAreRead) {
    ScratchDir dir;
    dir.write("m.mtl",
              "newmtl a\nPc 0.75\nPcr 0.125\nPs 0.5\nmap_Pr rough.png\nmap_Pm -clamp on metal.png\n"
              "map_Ke glow.png\nnorm normal.png\nmap_Bump -bm 0.5 bump.png\nmap_d cutout.png\n"
              "map_Kd -s 2 4 1 -o 0.25 0.5 0 wood.png\nnewmtl b\nKd 1 1 1\n");
    const ObjFile obj = loadObj(dir.write("t.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    ASSERT_EQ(obj.materials.size(), 2u);
    const ObjMaterial& a = obj.materials[0];
    EXPECT_EQ(a.clearcoat, 0.75f);
    EXPECT_EQ(a.clearcoatRoughness, 0.125f);
    EXPECT_EQ(a.sheen, 0.5f);
    EXPECT_FALSE(a.anisotropy.has_value());
    const auto file = [&](const std::optional<ObjTexture>& t) { return t ? t->file.filename().string() : ""; };
    EXPECT_EQ(file(a.roughnessMap), "rough.png");
    EXPECT_EQ(file(a.metallicMap), "metal.png");
    EXPECT_EQ(file(a.emissionMap), "glow.png");
    EXPECT_EQ(file(a.normalMap), "normal.png");
    EXPECT_EQ(file(a.bumpMap), "bump.png");
    EXPECT_EQ(file(a.alphaMap), "cutout.png");
    ASSERT_TRUE(a.metallicMap && a.bumpMap && a.diffuseMap && a.roughnessMap);
    EXPECT_TRUE(a.metallicMap->clamp);
    EXPECT_FALSE(a.roughnessMap->clamp);
    EXPECT_EQ(a.bumpMap->bumpMultiplier, 0.5f);
    EXPECT_EQ(a.diffuseMap->scale, Vec2f(2, 4));
    EXPECT_EQ(a.diffuseMap->offset, Vec2f(0.25f, 0.5f));
    const ObjMaterial& b = obj.materials[1];
    EXPECT_FALSE(b.clearcoat || b.clearcoatRoughness || b.sheen || b.roughnessMap || b.normalMap || b.alphaMap);
    dir.write("bad.mtl", "newmtl a\nPcr\n");
    const std::string error = loadError(dir.write("u.obj", "mtllib bad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    EXPECT_TRUE(contains(error, "bad.mtl:2: error: \"Pcr\" takes one number")) << error;
}

TEST(ObjLoader, VertexColoursAreSaidOnceNotDroppedSilently) {
    ScratchDir dir;
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    const ObjFile obj = loadObj(dir.write("t.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n"));
    EXPECT_EQ(obj.mesh.positions.size(), 3u);
    ASSERT_EQ(sink.texts().size(), 1u);
    EXPECT_TRUE(contains(sink.texts()[0], "t.obj:1:9: warning: vertex colours")) << sink.texts()[0];
    EXPECT_TRUE(contains(sink.texts()[0], "(reported once)")) << sink.texts()[0];
}

TEST(ObjLoader, DuplicateMaterialKeepsTheFirstAndWarns) {
    ScratchDir dir;
    dir.write("a.mtl", "newmtl paint\nKd 1 0 0\n");
    dir.write("b.mtl", "newmtl paint\nKd 0 0 1\n");
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    const ObjFile obj =
        loadObj(dir.write("t.obj", "mtllib a.mtl b.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl paint\nf 1 2 3\n"));
    ASSERT_EQ(obj.materials.size(), 1u);
    EXPECT_EQ(obj.materials[0].diffuse, Rgb(1, 0, 0));
    ASSERT_EQ(sink.texts().size(), 1u);
    EXPECT_TRUE(contains(sink.texts()[0], "b.mtl:1: warning: material \"paint\" is defined again")) << sink.texts()[0];
}

}  // namespace
}  // namespace versor
