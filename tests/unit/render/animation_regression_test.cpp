// Regression images: a short animated sequence must keep matching the reference frames
// committed in tests/data/regression/reference/. The same build on the same kind of CPU renders
// them bit for bit; the tolerance, for another CPU whose Embree code path may send a ray or two
// another way, comes from noise measured in the same run: the same frames rendered with another
// seed differ from the reference by a relative MSE N (independent Monte Carlo noise in every
// pixel). A frame may differ by at most kDivergedShare * N, as if 0.1% of its pixels (1 or 2 of
// 1536) had taken independent paths. Measured here (relative MSE against N ~ 0.03): a spin 1%
// too fast gives 1.5e-4 to 7.8e-4 (fails), a lamp 1% brighter 0.4e-4 to 1.9e-4 (fails), a 2%
// albedo change on one small box 3e-6 (passes: below what this test resolves).
//
// To regenerate the references on purpose (after a change that is meant to alter images):
//     VERSOR_UPDATE_REFERENCES=1 build/bin/unit_tests --gtest_filter='AnimationRegression.*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <fmt/format.h>

#include "renderer/compare/image_metrics.h"
#include "renderer/image/image_reader.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/scene/scene_loader.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

const std::string kRegressionDir = std::string(VERSOR_SOURCE_DIR) + "/tests/data/regression";
constexpr double kDivergedShare = 1e-3;

TEST(AnimationRegression, FramesMatchTheCommittedReferences) {
    Scene scene = loadScene(kRegressionDir + "/keyed-sequence.json");
    const std::string referencePattern = kRegressionDir + "/reference/keyed.####.exr";
    if (std::getenv("VERSOR_UPDATE_REFERENCES")) {
        scene.output.path = referencePattern;
        renderSequence(scene, {});
        GTEST_SKIP() << "references rewritten in " << kRegressionDir << "/reference";
    }
    test::TempDir dir;
    scene.output.path = dir.file("keyed.####.exr");
    const SequenceResult result = renderSequence(scene, {});
    Scene noise = scene;
    noise.render.seed += 1;
    noise.output.path = dir.file("noise.####.exr");
    const SequenceResult noiseResult = renderSequence(noise, {});

    const std::vector<std::string> rgb{"R", "G", "B"};
    ASSERT_EQ(result.frames.size(), 4u);
    for (std::size_t i = 0; i < result.frames.size(); ++i) {
        const std::int32_t frame = result.frames[i].frame;
        const Image reference = readImage(fmt::format("{}/reference/keyed.{:04d}.exr", kRegressionDir, frame));
        const ImageMetrics metrics = compareImages(readImage(result.frames[i].exrPath), reference, rgb);
        const ImageMetrics noiseLevel = compareImages(readImage(noiseResult.frames[i].exrPath), reference, rgb);
        ASSERT_GT(noiseLevel.relativeMse, 0.0) << "another seed gave the same image: the noise cannot be measured";
        EXPECT_LE(metrics.relativeMse, kDivergedShare * noiseLevel.relativeMse)
            << "frame " << frame << ": relative MSE " << metrics.relativeMse << " against the reference, noise "
            << noiseLevel.relativeMse << "; RMSE " << metrics.rootMeanSquareError << ", max " << metrics.maxAbsoluteError
            << ". If the change is meant to alter images, regenerate the references: "
               "VERSOR_UPDATE_REFERENCES=1 build/bin/unit_tests --gtest_filter='AnimationRegression.*'";
    }
}

}  // namespace
}  // namespace versor
