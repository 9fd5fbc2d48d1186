// Reading a glTF file (renderer/scene/gltf/gltf_file.h): a uri is looked for in the file's own
// folder only, never in the current folder, which tinygltf also searches.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "renderer/scene/gltf/gltf_file.h"
#include "renderer/scene/gltf/gltf_scene.h"
#include "tests/unit/image/temp_dir.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

std::string fixture(const std::string& name) { return std::string(VERSOR_SOURCE_DIR) + "/tests/data/gltf/" + name; }

void writeBytes(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// Runs the test in `folder` and goes back where it was, whatever happens.
class CurrentFolder {
public:
    explicit CurrentFolder(const std::filesystem::path& folder) : m_previous(std::filesystem::current_path()) {
        std::filesystem::current_path(folder);
    }
    ~CurrentFolder() { std::filesystem::current_path(m_previous); }
    CurrentFolder(const CurrentFolder&) = delete;
    CurrentFolder& operator=(const CurrentFolder&) = delete;

private:
    std::filesystem::path m_previous;
};

TEST(GltfFile, ABufferMissingBesideTheFileIsNotReadFromTheCurrentFolder) {
    // bad-missing-bin.gltf is hierarchy.gltf with its buffer in "missing.bin": those bytes are
    // put in the current folder, not in the file's.
    const std::vector<unsigned char> buffer = GltfFile::read(fixture("hierarchy.gltf")).model().buffers.at(0).data;
    const test::TempDir temp;
    std::filesystem::create_directory(temp.path() / "sub");
    std::filesystem::copy_file(fixture("bad-missing-bin.gltf"), temp.path() / "sub/scene.gltf");
    writeBytes(temp.path() / "missing.bin", buffer);
    const CurrentFolder inTemp(temp.path());

    const SceneError error = test::sceneErrorOf([] { loadGltfScene("sub/scene.gltf"); });
    EXPECT_NE(std::string(error.what()).find("missing.bin"), std::string::npos) << error.what();

    // The same bytes beside the file are its buffer.
    writeBytes(temp.path() / "sub/missing.bin", buffer);
    EXPECT_EQ(loadGltfScene("sub/scene.gltf").objects.size(), 2u);
}

}  // namespace
}  // namespace versor
