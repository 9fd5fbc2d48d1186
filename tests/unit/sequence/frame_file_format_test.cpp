#include "renderer/sequence/frame_file_format.h"

#include <gtest/gtest.h>

namespace versor {
namespace {

TEST(FrameFileFormat, AnExrNameInAnyCaseAndAnyPatternIsAFrameFile) {
    for (const char* path : {"out.exr", "OUT.EXR", "renders/shot.####.exr", "shot.%04d.Exr", "/tmp/a.b/c.exr"}) {
        EXPECT_EQ(frameExtensionProblem(path), std::nullopt) << path;
        EXPECT_EQ(frameExtensionProblem(path, FrameFormats::ExrOnly), std::nullopt) << path;
        EXPECT_FALSE(isPictureFramePath(path)) << path;
    }
}

TEST(FrameFileFormat, PicturesAreFrameFilesUnlessOnlyExrIsAllowed) {
    for (const char* path : {"out.png", "shot.####.PNG", "a.jpg", "a.JPEG", "a.tif", "renders/a.%04d.tiff"}) {
        EXPECT_EQ(frameExtensionProblem(path), std::nullopt) << path;
        EXPECT_TRUE(isPictureFramePath(path)) << path;
        EXPECT_NE(frameExtensionProblem(path, FrameFormats::ExrOnly).value_or("").find("OpenEXR only"),
                  std::string::npos)
            << path;
    }
}

TEST(FrameFileFormat, AnyOtherNameSaysWhatIsExpectedAndWhatWasFound) {
    EXPECT_EQ(frameExtensionProblem("out.gif"),
              "expected a file name ending in .exr (scene-linear OpenEXR), .png, .jpg, .jpeg, .tif or .tiff (a "
              "picture through the display view), found \".gif\"");
    EXPECT_EQ(frameExtensionProblem("out.png", FrameFormats::ExrOnly),
              "expected a file name ending in .exr (these frames are written as OpenEXR only), found \".png\"");
    EXPECT_NE(frameExtensionProblem("renders/shot.####.bmp")->find("found \".bmp\""), std::string::npos);
    EXPECT_NE(frameExtensionProblem("shot.exr.tmp")->find("found \".tmp\""), std::string::npos);
    for (const char* path : {"out", "/dev/null", "renders.exr/out", ".exr", ".png"})
        EXPECT_NE(frameExtensionProblem(path).value_or("").find("found no extension"), std::string::npos) << path;
    EXPECT_NE(frameExtensionProblem("shot.####")->find("found \".####\""), std::string::npos);
}

}  // namespace
}  // namespace versor
