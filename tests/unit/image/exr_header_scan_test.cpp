// The header-size walk that keeps OpenEXR from allocating what a damaged header declares, with
// the fuzzers' reproducers (tests/data/fuzz-regressions/exr/): files of a few hundred bytes to
// 20 kB whose attribute claims 1.6-1.8 GB. Every reader of them must fail cleanly, at once.
#include "renderer/image/exr_header_scan.h"

#include <chrono>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/image/exr_file_check.h"
#include "renderer/image/image_reader.h"
#include "renderer/sequence/frame_resume.h"

namespace versor {
namespace {

const std::string kRegressions = std::string(VERSOR_SOURCE_DIR) + "/tests/data/fuzz-regressions/exr/";

TEST(ExrHeaderScan, AttributeLargerThanTheFileIsNamedWithItsSize) {
    EXPECT_EQ(exrHeaderSizeProblem(kRegressions + "attribute-size-1769108595.exr"),
              "header attribute \"Exif:ImageHistory\" declares 1769108595 bytes, but only 484 follow in the file");
    const std::string problem = exrHeaderSizeProblem(kRegressions + "attribute-size-1634231040.exr");
    EXPECT_NE(problem.find("declares 1634231040 bytes"), std::string::npos) << problem;
}

TEST(ExrHeaderScan, WellFormedFilesAndOtherFilesPassUnjudged) {
    EXPECT_EQ(exrHeaderSizeProblem(std::string(VERSOR_SOURCE_DIR) + "/scenes/environments/sky.exr"), "");
    EXPECT_EQ(exrHeaderSizeProblem(std::string(VERSOR_SOURCE_DIR) + "/tests/regression/reference/keyed/keyed.0001.exr"),
              "");
    EXPECT_EQ(exrHeaderSizeProblem(std::string(VERSOR_SOURCE_DIR) + "/tests/data/geometry/cube.obj"), "");
    EXPECT_EQ(exrHeaderSizeProblem(kRegressions + "no-such-file.exr"), "");
}

TEST(ExrHeaderScan, EveryReaderFailsTheFuzzersFilesCleanlyAndAtOnce) {
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kRegressions)) {
        ++files;
        const std::string path = entry.path().string();
        SCOPED_TRACE(path);
        const auto start = std::chrono::steady_clock::now();
        const ExrFileCheck check = checkExrFile(path, kRenderKeyAttribute);
        EXPECT_TRUE(check.isExr);
        EXPECT_FALSE(check.headersRead);
        EXPECT_NE(check.problem.find("declares"), std::string::npos) << check.problem;
        EXPECT_EQ(inspectExistingFrame(path, "key").state, FrameState::Partial);
        EXPECT_THROW(readImage(path), IoError);
        // Before the walk, each read allocated (and under ASan cleared) the declared gigabytes.
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
    }
    EXPECT_EQ(files, 2);
}

}  // namespace
}  // namespace versor
