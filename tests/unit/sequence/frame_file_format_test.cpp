#include "renderer/sequence/frame_file_format.h"

#include <gtest/gtest.h>

namespace versor {
namespace {

TEST(FrameFileFormat, AnExrNameInAnyCaseAndAnyPatternIsAFrameFile) {
    for (const char* path : {"out.exr", "OUT.EXR", "renders/shot.####.exr", "shot.%04d.Exr", "/tmp/a.b/c.exr"})
        EXPECT_EQ(frameExtensionProblem(path), std::nullopt) << path;
}

TEST(FrameFileFormat, AnyOtherNameSaysWhatIsExpectedAndWhatWasFound) {
    EXPECT_EQ(frameExtensionProblem("out.png"),
              "expected a file name ending in .exr (frames are written as OpenEXR only; for a tone-mapped PNG beside "
              "each frame, set \"preview\": true in the scene's \"output\"), found \".png\"");
    EXPECT_NE(frameExtensionProblem("renders/shot.####.jpg")->find("found \".jpg\""), std::string::npos);
    EXPECT_NE(frameExtensionProblem("shot.exr.tmp")->find("found \".tmp\""), std::string::npos);
    for (const char* path : {"out", "/dev/null", "renders.exr/out", ".exr"})
        EXPECT_NE(frameExtensionProblem(path).value_or("").find("found no extension"), std::string::npos) << path;
    EXPECT_NE(frameExtensionProblem("shot.####")->find("found \".####\""), std::string::npos);
}

}  // namespace
}  // namespace versor
