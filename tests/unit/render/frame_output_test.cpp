// A written frame explains itself: its header names the renderer, the scene and its settings,
// and carries OpenEXR's standard camera matrices in their own (RenderMan) conventions.
#include "renderer/render/frame_output.h"

#include <fstream>
#include <set>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfStringVectorAttribute.h>

#include "renderer/core/command_line.h"
#include "renderer/math/rotation_matrix.h"
#include "renderer/render/render_key.h"
#include "renderer/render/sequence_renderer.h"
#include "tests/unit/image/temp_dir.h"
#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

const char* kScene = R"({
  "camera": {"position": [1, 2, 5], "look_at": [0, 1, 0], "fov": 30},
  "film": {"resolution": [16, 8], "spp": 2},
  "output": {"aovs": ["depth", "variance"], "preview": true},
  "render": {"seed": 99},
  "materials": {"white": {"type": "diffuse"}},
  "objects": [{"shape": "sphere", "material": "white", "translation": [0, 1, 0]}],
  "environment": {"color": [1, 1, 1]}
})";

TEST(FrameOutput, ASeedBeyondThirtyTwoBitsIsWrittenAsTextAndTheCommandLineAsRecorded) {
    test::TempDir dir;
    Scene scene = test::sceneFromJson(kScene);
    scene.output.path = dir.file("frame.exr");
    scene.render.seed = std::uint64_t(1) << 40;
    const char* argv[] = {"versor", "render", "my scene.json", "--seed", "1099511627776"};
    recordCommandLine(5, argv);
    const SequenceResult result = renderSequence(scene, {});
    recordCommandLine(0, argv);
    Imf::InputFile file(result.frames.at(0).exrPath.c_str());
    const Imf::Header& header = file.header();
    EXPECT_EQ(header.typedAttribute<Imf::StringAttribute>("versor:seed").value(), "1099511627776");
    EXPECT_EQ(header.typedAttribute<Imf::StringAttribute>("versor:commandLine").value(),
              "versor render 'my scene.json' --seed 1099511627776");
}

TEST(FrameOutput, WorldToNdcMapsTheLookAtPointToTheImageCentre) {
    const Scene scene = test::sceneFromJson(kScene);
    const Camera camera = makeCamera(scene);
    const Mat4 ndc = openExrWorldToNdc(camera);
    const Vec3 p{0, 1, 0};
    const double w = ndc.m[3][0] * p.x + ndc.m[3][1] * p.y + ndc.m[3][2] * p.z + ndc.m[3][3];
    const double x = (ndc.m[0][0] * p.x + ndc.m[0][1] * p.y + ndc.m[0][2] * p.z + ndc.m[0][3]) / w;
    const double y = (ndc.m[1][0] * p.x + ndc.m[1][1] * p.y + ndc.m[1][2] * p.z + ndc.m[1][3]) / w;
    EXPECT_NEAR(x, 0.5, 1e-12);
    EXPECT_NEAR(y, 0.5, 1e-12);
    // Camera-space depth is positive in front (OpenEXR's camera looks down +z).
    EXPECT_NEAR(transformPoint(openExrWorldToCamera(camera), p).z, std::sqrt(1 + 1 + 25), 1e-12);
    // A point above the look-at point is in the upper half: NDC y runs down.
    const Vec3 above{0, 1.5, 0};
    const double wa = ndc.m[3][1] * above.y + ndc.m[3][2] * above.z + ndc.m[3][3];
    EXPECT_LT((ndc.m[1][1] * above.y + ndc.m[1][2] * above.z + ndc.m[1][3]) / wa, 0.5);
}

TEST(FrameOutput, AnOrthographicWorldToNdcMapsTheImagesCornersToZeroAndOne) {
    const Camera camera(Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}), 40.0, 40, 20, {}, 2.0);
    const Mat4 ndc = openExrWorldToNdc(camera);
    // The image is 4 wide and 2 tall at any depth: (-2, 1) is its top-left corner, (2, -1) the
    // bottom-right; w is 1.
    for (const auto& [p, x, y] : {std::tuple{Vec3{-2, 1, -3}, 0.0, 0.0}, std::tuple{Vec3{2, -1, 1}, 1.0, 1.0}}) {
        const Vec3 projected = transformPoint(ndc, p);
        EXPECT_NEAR(projected.x, x, 1e-12);
        EXPECT_NEAR(projected.y, y, 1e-12);
        EXPECT_EQ(ndc.m[3][0] * p.x + ndc.m[3][1] * p.y + ndc.m[3][2] * p.z + ndc.m[3][3], 1.0);
    }
}

TEST(FrameOutput, APicturePathGetsThePictureAloneThroughTheView) {
    test::TempDir dir;
    Scene scene = test::sceneFromJson(kScene);
    scene.output.path = dir.file("frame.png");
    scene.output.display.view = DisplayView::Standard;
    const SequenceResult result = renderSequence(scene, {});
    ASSERT_EQ(result.frames.size(), 1u);
    EXPECT_EQ(result.frames[0].previewPath, "");  // a picture frame is its own preview
    EXPECT_EQ(test::TempDir::list(dir.path()), std::set<std::string>{"frame.png"});
    std::ifstream file(scene.output.path, std::ios::binary);
    char signature[8] = {};
    file.read(signature, 8);
    EXPECT_EQ(std::string(signature + 1, 3), "PNG");
}

TEST(FrameOutput, ThePreviewsViewAndExposureArePartOfTheRenderKeyOnlyWithAPreview) {
    Scene scene = test::sceneFromJson(kScene);
    const std::string withPreview = renderKey(scene, 0);
    scene.output.display.exposure = 1;
    EXPECT_NE(renderKey(scene, 0), withPreview);
    scene.output.display.exposure = 0;
    scene.output.display.view = DisplayView::Standard;
    EXPECT_NE(renderKey(scene, 0), withPreview);
    scene.output.preview = false;
    const std::string withoutPreview = renderKey(scene, 0);
    scene.output.display.view = DisplayView::Filmic;
    EXPECT_EQ(renderKey(scene, 0), withoutPreview);
}

TEST(FrameOutput, HeaderRecordsSceneSettingsAndCamera) {
    test::TempDir dir;
    Scene scene = test::sceneFromJson(kScene);
    scene.output.path = dir.file("frame.exr");
    const SequenceResult result = renderSequence(scene, {});
    ASSERT_EQ(result.frames.size(), 1u);
    const FrameOutcome& written = result.frames[0];
    EXPECT_EQ(written.exrPath, scene.output.path);  // a still writes the plain path
    EXPECT_TRUE(std::filesystem::exists(written.previewPath));

    Imf::InputFile file(written.exrPath.c_str());
    const Imf::Header& header = file.header();
    const auto text = [&](const char* name) { return header.typedAttribute<Imf::StringAttribute>(name).value(); };
    EXPECT_EQ(text("versor:scene"), "test.json");
    EXPECT_EQ(text("versor:sceneHash"), scene.sourceHash);
    EXPECT_EQ(header.typedAttribute<Imf::IntAttribute>("versor:seed").value(), 99);
    EXPECT_EQ(header.typedAttribute<Imf::IntAttribute>("versor:maxDepth").value(), scene.render.maxDepth);
    EXPECT_EQ(text("versor:resolution"), "16x8");
    std::vector<std::string> names;
    for (const SceneObject& object : scene.objects) names.push_back(object.name);
    EXPECT_EQ(header.typedAttribute<Imf::StringVectorAttribute>("versor:objects").value(), names);
    EXPECT_EQ(header.typedAttribute<Imf::IntAttribute>("versor:objectCount").value(), int(names.size()));
    EXPECT_EQ(header.find("versor:commandLine"), header.end()) << "no command line was recorded";
    EXPECT_EQ(text("versor:renderKey"), renderKey(scene, 0));
    EXPECT_EQ(text("versor:embree").rfind("Embree 3.", 0), 0u);
    EXPECT_FALSE(text("versor:gitRevision").empty());
    ASSERT_TRUE(Imf::hasWorldToCamera(header));
    // Imath's matrices act on row vectors: the file holds our matrix transposed.
    const Imath::M44f stored = Imf::worldToCamera(header);
    const Mat4 expected = openExrWorldToCamera(makeCamera(scene));
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(stored[c][r], expected.m[r][c], 1e-6) << r << "," << c;
    // Colour in the scene's pixel type (half); depth and variance always float.
    EXPECT_EQ(header.channels().findChannel("R")->type, Imf::HALF);
    EXPECT_EQ(header.channels().findChannel("A")->type, Imf::HALF);
    EXPECT_EQ(header.channels().findChannel("Z")->type, Imf::FLOAT);
    EXPECT_EQ(header.channels().findChannel("variance.G")->type, Imf::FLOAT);
}

}  // namespace
}  // namespace versor
