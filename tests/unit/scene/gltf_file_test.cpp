// Reading a glTF file (renderer/scene/gltf/gltf_file.h): a uri is looked for in the file's own
// folder only, never in the current folder, which tinygltf also searches; the text is parsed for
// the lines of its messages once, however many there are.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/core/warnings.h"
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

class CountingSink final : public WarningSink {
public:
    int count = 0;

protected:
    void deliver(const Diagnostic&, const std::string&) override { ++count; }
};

TEST(GltfFile, ManyWarningsInALargeFileAreQuick) {
    // studio.gltf with 3 MB more of text (in the asset's extras) and its square's one primitive
    // repeated 300 times, each with a COLOR_0 that is warned about. Parsed for each warning's
    // line, the text took 18 s in a Release build; parsed once, the whole test takes 0.22 s
    // (1 s with a fuzzer beside it): the bound leaves room for a loaded machine and sanitizers.
    std::ifstream in(fixture("studio.gltf"));
    nlohmann::json document = nlohmann::json::parse(in);
    document["asset"]["extras"] = {{"padding", std::string(std::size_t(3) << 20, 'x')}};
    nlohmann::json primitive = document["meshes"][0]["primitives"][0];
    primitive["attributes"]["COLOR_0"] = 1;
    document["meshes"][0]["primitives"] = nlohmann::json::array();
    for (int i = 0; i < 300; ++i) document["meshes"][0]["primitives"].push_back(primitive);
    const test::TempDir temp;
    std::ofstream(temp.file("many.gltf")) << document.dump(1);

    CountingSink sink;
    const ScopedWarningSink scope(sink);
    const auto start = std::chrono::steady_clock::now();
    loadGltfScene(temp.file("many.gltf"));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
    EXPECT_EQ(sink.count, 300);
}

}  // namespace
}  // namespace versor
