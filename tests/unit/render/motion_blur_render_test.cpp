// Motion blur renders the time integral over the shutter: a frame rendered with motion blur must
// match the average of K sharp frames at uniform times over the shutter, block of pixels by
// block, within the noise both report in their variance AOVs. The K sharp frames are a
// midpoint-rule quadrature of the same integral; with K = 16 its error is a small fraction of
// the noise, so the comparison tests the sampling, not the quadrature. Blocks of 4 x 4 pixels
// (2048 samples and more each) make the means close to normal even where light arrives in rare
// large samples, which single pixels at these sample counts are not.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "renderer/math/quaternion_interpolation.h"
#include "renderer/math/rotation_matrix.h"
#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

constexpr int kSharpFrames = 16;
constexpr int kBlurredSpp = 128;
constexpr int kSharpSpp = 32;
constexpr int kBlock = 4;

// Per-channel mean and variance of the mean of an estimate of each pixel's R, G, B.
struct Estimate {
    int width = 0, height = 0;
    std::vector<double> mean, variance;  // [(y * width + x) * 3 + c]
};

// The image's blocks of kBlock x kBlock pixels: the mean of their pixels, and its variance (the
// sum of the pixels' variances of the mean over the block's pixel count squared; pixels are
// independent).
Estimate blocksOf(const Image& image) {
    Estimate e{image.width() / kBlock, image.height() / kBlock, {}, {}};
    const char* values[3] = {"R", "G", "B"};
    const char* variances[3] = {"variance.R", "variance.G", "variance.B"};
    const double n = kBlock * kBlock;
    for (int by = 0; by < e.height; ++by)
        for (int bx = 0; bx < e.width; ++bx)
            for (int c = 0; c < 3; ++c) {
                double mean = 0, variance = 0;
                for (int y = by * kBlock; y < (by + 1) * kBlock; ++y)
                    for (int x = bx * kBlock; x < (bx + 1) * kBlock; ++x) {
                        mean += image.at(x, y, image.channelIndex(values[c]));
                        variance += image.at(x, y, image.channelIndex(variances[c]));
                    }
                e.mean.push_back(mean / n);
                e.variance.push_back(variance / (n * n));
            }
    return e;
}

// The average of independent estimates: mean of the means, variance sum / K^2.
Estimate average(const std::vector<Estimate>& estimates) {
    Estimate avg = estimates.front();
    const double k = double(estimates.size());
    for (std::size_t i = 0; i < avg.mean.size(); ++i) {
        double mean = 0, variance = 0;
        for (const Estimate& e : estimates) {
            mean += e.mean[i];
            variance += e.variance[i];
        }
        avg.mean[i] = mean / k;
        avg.variance[i] = variance / (k * k);
    }
    return avg;
}

// How two estimates of the same image disagree: the mean of z^2 over every block channel
// (about 1 when they agree within their noise) and the largest |z|.
struct Disagreement {
    double meanZ2 = 0, maxZ = 0;
};

Disagreement compare(const Estimate& a, const Estimate& b) {
    Disagreement d;
    for (std::size_t i = 0; i < a.mean.size(); ++i) {
        const double difference = a.mean[i] - b.mean[i];
        const double variance = a.variance[i] + b.variance[i];
        // Exactly equal pixels (the constant environment) agree whatever their variance.
        const double z = difference == 0 ? 0 : variance > 0 ? difference / std::sqrt(variance) : 1e9;
        d.meanZ2 += z * z;
        d.maxZ = std::max(d.maxZ, std::abs(z));
    }
    d.meanZ2 /= double(a.mean.size());
    return d;
}

// Uniform steps interpolated as Embree and the camera do: the segment's slerp and lerp.
TrsTransform interpolate(const std::vector<TrsTransform>& steps, double time) {
    const double segments = double(steps.size() - 1);
    const double segment = std::min(std::floor(time * segments), segments - 1);
    const double f = time * segments - segment;
    const TrsTransform& a = steps[std::size_t(segment)];
    const TrsTransform& b = steps[std::size_t(segment) + 1];
    return {(1 - f) * a.translation + f * b.translation, slerp(a.rotation, b.rotation, f),
            (1 - f) * a.scale + f * b.scale};
}

// The parts of a placement without shear (rotation and positive scale), as the scene placed it.
TrsTransform partsOf(const Mat4& m) {
    const Mat3 linear = m.linear();
    const Vec3 scale{length(linear.column(0)), length(linear.column(1)), length(linear.column(2))};
    const Mat3 rotation =
        Mat3::fromColumns(linear.column(0) / scale.x, linear.column(1) / scale.y, linear.column(2) / scale.z);
    return {m.translation(), quaternionFromMatrix(rotation), scale};
}

struct MotionCase {
    Scene scene;
    std::size_t movingObject = 0;
    std::vector<TrsTransform> objectSteps;
    std::vector<TrsTransform> cameraSteps;  // empty: a still camera
};

Image render(const RenderWorld& world, const Camera& camera, const Scene& scene, int spp, std::uint64_t seed,
             bool motionBlur) {
    FrameRenderOptions options = frameOptions(scene);
    options.samplesPerPixel = spp;
    options.seed = seed;
    options.motionBlur = motionBlur;
    options.aovs.variance = true;
    return renderFrame(world, camera, options)->film.toImage();
}

// Renders the case blurred and as K sharp frames (each with its own seed); returns the blurred
// estimate, the sharp frames' average, and a sharp frame at shutter open.
struct Renders {
    Estimate blurred, sharpAverage, sharpAtOpen;
};

Renders renderCase(const MotionCase& c) {
    RenderWorld world(c.scene);
    Camera camera = makeCamera(c.scene);
    std::vector<TrsTransform> placement;
    for (std::size_t i = 0; i < world.geometry().instanceCount(); ++i)
        placement.push_back(partsOf(world.geometry().worldFromObject(InstanceId{std::uint32_t(i)})));

    Renders r;
    std::vector<Estimate> sharp;
    for (int k = 0; k < kSharpFrames; ++k) {
        const double time = (k + 0.5) / kSharpFrames;
        placement[c.movingObject] = interpolate(c.objectSteps, time);
        world.setObjectTransforms(placement);
        const Camera still = c.cameraSteps.empty()
                                 ? camera
                                 : Camera(toMatrix(interpolate(c.cameraSteps, time)), camera.verticalFovDegrees(),
                                          camera.width(), camera.height(), camera.lens());
        sharp.push_back(blocksOf(render(world, still, c.scene, kSharpSpp, 100 + std::uint64_t(k), false)));
    }
    r.sharpAverage = average(sharp);

    placement[c.movingObject] = c.objectSteps.front();
    world.setObjectTransforms(placement);
    const Camera atOpen = c.cameraSteps.empty() ? camera
                                                : Camera(toMatrix(c.cameraSteps.front()), camera.verticalFovDegrees(),
                                                         camera.width(), camera.height(), camera.lens());
    r.sharpAtOpen = blocksOf(render(world, atOpen, c.scene, kBlurredSpp, 7, false));

    world.setObjectMotion(c.movingObject, c.objectSteps);
    world.commit();
    if (!c.cameraSteps.empty()) camera.setMotion(c.cameraSteps);
    r.blurred = blocksOf(render(world, camera, c.scene, kBlurredSpp, 1, true));
    return r;
}

void expectBlurMatchesSharpAverage(const Renders& r) {
    const Disagreement d = compare(r.blurred, r.sharpAverage);
    // 64 blocks x 3 channels (strongly correlated within a block): for independent samples mean
    // z^2 would be 1 within about 0.2, and |z| beyond 5 has odds of 6e-7 per block channel. The
    // film's variance is that of independent samples; the sampler's stratified Sobol points
    // err less, so these bounds are conservative (mean z^2 is 0.1 to 0.4 here). Each test still
    // fails, with |z| above 15, if the camera ray, the shadow rays, the BSDF rays or the
    // moving lamp's light sampling ignore the ray's time.
    EXPECT_LT(d.meanZ2, 1.8) << "max |z| " << d.maxZ;
    EXPECT_LT(d.maxZ, 5.0) << "mean z^2 " << d.meanZ2;
    // The test can tell: the blurred frame is far from the sharp frame at shutter open.
    const Disagreement sharp = compare(r.blurred, r.sharpAtOpen);
    EXPECT_GT(sharp.meanZ2, 10.0) << "the motion is too small for this test to see";
    EXPECT_GT(sharp.maxZ, 10.0) << "the motion is too small for this test to see";
}

TEST(MotionBlurRender, MovingBoxAndCameraMatchTheAverageOfSharpFrames) {
    // A box slides and turns over a floor, casting a shadow from a directional light, while the
    // camera dollies and pans past two still posts: the camera ray, the path's rays and the
    // shadow rays must all be traced at the sample's time.
    MotionCase c;
    c.scene = test::sceneFromJson(R"({
      "camera": {"position": [0, 2, 4], "look_at": [0, 0.3, 0], "fov": 40},
      "film": {"resolution": [32, 32], "spp": 16},
      "render": {"max_depth": 2},
      "materials": {"floor": {"type": "diffuse", "albedo": [0.6, 0.6, 0.6]},
                    "box": {"type": "diffuse", "albedo": [0.9, 0.4, 0.2]},
                    "white": {"type": "diffuse", "albedo": [0.95, 0.95, 0.95]},
                    "black": {"type": "diffuse", "albedo": [0.02, 0.02, 0.02]}},
      "objects": [{"name": "floor", "shape": "rectangle", "material": "floor", "scale": 6},
                  {"name": "box", "shape": "box", "material": "box", "translation": [0, 0.6, 0], "scale": 0.5},
                  {"name": "white post", "shape": "sphere", "material": "white", "translation": [-1.1, 0.35, -0.6],
                   "scale": 0.35},
                  {"name": "black post", "shape": "sphere", "material": "black", "translation": [1.1, 0.35, -0.6],
                   "scale": 0.35}],
      "lights": [{"type": "directional", "direction": [-0.3, -1, -0.4], "irradiance": [3, 3, 3]}],
      "environment": {"color": [0.4, 0.45, 0.5]}
    })");
    c.movingObject = 1;
    const Vec3 up{0, 1, 0};
    for (int k = 0; k <= 4; ++k)
        c.objectSteps.push_back(
            {{-0.7 + 0.35 * k, 0.6, 0.1 * k}, quaternionFromAxisAngleDegrees(up, 10.0 * k), {0.5, 0.5, 0.5}});
    const TrsTransform pose = partsOf(makeCamera(c.scene).worldFromCamera());
    const Quaternion pan = quaternionFromAxisAngleDegrees(up, 8);
    c.cameraSteps = {pose, {pose.translation + Vec3{0.4, 0, 0}, normalize(pan * pose.rotation), {1, 1, 1}}};
    expectBlurMatchesSharpAverage(renderCase(c));
}

TEST(MotionBlurRender, MovingEmitterIsUnbiasedWithoutLightSampling) {
    // A lamp slides and turns over a floor; blurred, it is found by BSDF sampling alone, sharp
    // by next-event estimation too: the two must agree. The camera, above, sees the lamp too.
    MotionCase c;
    c.scene = test::sceneFromJson(R"({
      "camera": {"position": [0, 3, 1.5], "look_at": [0, 0, 0], "fov": 50},
      "film": {"resolution": [32, 32], "spp": 16},
      "render": {"max_depth": 1},
      "materials": {"floor": {"type": "diffuse", "albedo": [0.8, 0.8, 0.8]},
                    "lamp": {"type": "emissive", "radiance": [3, 2, 1], "two_sided": true}},
      "objects": [{"name": "floor", "shape": "rectangle", "material": "floor", "scale": 6},
                  {"name": "lamp", "shape": "rectangle", "material": "lamp", "translation": [0, 0.6, 0],
                   "rotation": [1, 0, 0, 0], "scale": 1.2}],
      "environment": {"color": [0.05, 0.05, 0.05]}
    })");
    c.movingObject = 1;
    const Quaternion facingDown(1, 0, 0, 0);
    const Quaternion turn = quaternionFromAxisAngleDegrees({0, 1, 0}, 12);
    c.objectSteps = {{{-0.7, 0.6, 0}, facingDown, {1.2, 1.2, 1.2}},
                     {{0.0, 0.6, 0.1}, turn * facingDown, {1.2, 1.2, 1.2}},
                     {{0.7, 0.6, 0.2}, turn * turn * facingDown, {1.2, 1.2, 1.2}}};
    expectBlurMatchesSharpAverage(renderCase(c));
}

TEST(MotionBlurRender, StillSceneIsBitIdenticalWithMotionBlurOnOrOff) {
    // The time has its own sampler slot, so drawing it shifts no other dimension.
    const Scene scene = test::sceneFromJson(R"({
      "camera": {"position": [0, 1, 3], "look_at": [0, 0.3, 0]},
      "film": {"resolution": [16, 16], "spp": 4},
      "materials": {"m": {"type": "diffuse"}, "glass": {"type": "dielectric", "ior": 1.5}},
      "objects": [{"shape": "rectangle", "material": "m", "scale": 4},
                  {"shape": "sphere", "material": "glass", "translation": [0, 0.5, 0], "scale": 0.4}],
      "lights": [{"type": "point", "position": [1, 2, 1], "intensity": [5, 5, 5]}],
      "environment": {"color": [0.2, 0.2, 0.2]}
    })");
    const RenderWorld world(scene);
    const Camera camera = makeCamera(scene);
    EXPECT_EQ(render(world, camera, scene, 4, 3, false), render(world, camera, scene, 4, 3, true));
}

}  // namespace
}  // namespace versor
