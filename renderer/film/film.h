// The film: per-pixel accumulation of camera-ray samples into the mean radiance, optional
// auxiliary outputs (AOVs) for denoisers and compositing, and the variance of the mean for
// statistical image comparison. The result is turned into an Image with named channels.
//
// Determinism: a pixel's state depends only on the samples added to it and their order. The
// renderer gives each pixel exactly one writer (a tile is rendered whole by one task) that adds
// the pixel's samples in sample-index order; different pixels may be written concurrently from
// different threads, without atomics or locks. The image is then bit-identical whatever the
// tiling or the thread count.
//
// Image channels (names as they appear in the EXR; "layer.channel" forms a layer):
//   R, G, B                          mean radiance, linear Rec.709 (always)
//   A                                coverage: the mean of the samples' alpha (1 where the
//                                    camera ray hit geometry, 0 where it saw the environment),
//                                    so a compositor can put the render over a plate (always)
//   albedo.R, albedo.G, albedo.B     mean albedo of the first hit (FilmOptions::albedo)
//   normal.X, normal.Y, normal.Z     mean world-space shading normal of the first hit, not
//                                    renormalised (shorter than 1 at silhouettes, as denoisers
//                                    expect) (FilmOptions::normal)
//   Z                                mean camera distance over the samples that hit something;
//                                    0 where every sample missed (0 never occurs for a hit,
//                                    stays exact in half, and +inf is not representable in
//                                    half) (FilmOptions::depth)
//   motion.X, motion.Y               mean screen-space motion of the first hit, in pixels (x
//                                    right, y down): where its surface point was in the
//                                    previous frame minus where it is now, over the samples
//                                    that hit something; 0 where every sample missed
//                                    (FilmOptions::motion; renderer/render/motion_vectors.h)
//   motionNext.X, motionNext.Y       the same towards the next frame: where the point will be
//                                    in it minus where it is now, over the same samples
//                                    (FilmOptions::motion)
//   variance.R, variance.G, variance.B
//                                    estimated variance of the mean radiance, s^2 / n with the
//                                    unbiased sample variance s^2; its square root is the
//                                    standard error of R, G, B. 0 where fewer than 2 samples
//                                    were kept (unknown) (FilmOptions::variance)
//   spp                              the samples kept in the pixel, which adaptive sampling
//                                    makes differ from pixel to pixel (FilmOptions::sampleCount)
//   halfA.R/G/B, halfB.R/G/B         the means of the pixel's two half-sets of samples
//                                    (isFirstHalfSample), for the denoiser; a shadow catcher's
//                                    share is the whole pixel's in both (FilmOptions::halfChannels)
// A pixel without any kept sample is 0 in every channel.
//
// Shadow catchers (FilmOptions::shadowCatcher): of a pixel's samples that hit one, the film
// keeps the sum of the background seen behind the catcher and the sums of the light arriving
// at their hits with occluders (L) and without (U). Their shadow's opacity is 1 - L / U (0
// where U is 0), a ratio of the pixel's sums, so it converges to the opacity of the shadow
// (Cycles' definition) rather than to the mean of single samples' ratios, which with one
// light sample each would be the mere fraction of light samples blocked. The catcher's
// samples then add opacity to A and background * L / U to R, G, B (the shadow darkening the
// background; black over a transparent one, which is premultiplied alpha). The ratio's bias
// falls as 1 / samples. The variance channel counts these samples' R, G, B as black.
//
// Non-finite samples: a sample with a NaN or infinite radiance, or a non-finite value in an
// enabled AOV (NaN depth, since +inf depth means a miss), is dropped whole and counted, so one
// bad path cannot poison a pixel; nonFiniteSampleCount() lets the renderer warn about it.
#pragma once

#include <cassert>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer/film/screen_motion.h"
#include "renderer/geometry/miss_depth.h"
#include "renderer/geometry/shadow_catch.h"
#include "renderer/image/image.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

/// Which outputs a Film accumulates beyond the radiance.
struct FilmOptions {
    bool albedo = false;    ///< albedo.R/G/B
    bool normal = false;    ///< normal.X/Y/Z
    bool depth = false;     ///< Z
    bool variance = false;  ///< variance.R/G/B
    /// Keeps what shadow catchers catch (FilmSample::catcher) for R, G, B and A; no channel of
    /// its own. The renderer sets it for a scene with a shadow catcher (and the scene loader,
    /// so that the frame's memory is counted before it renders).
    bool shadowCatcher = false;
    bool sampleCount = false;  ///< spp
    /// Keeps a second radiance sum of one class of the pixel's samples (isFirstHalfSample), so
    /// that adaptive sampling can compare two independent halves (renderer/film/convergence.h).
    bool halves = false;
    /// halfA.R/G/B and halfB.R/G/B; needs `halves`.
    bool halfChannels = false;
    bool motion = false;  ///< motion.X/Y and motionNext.X/Y
};

/// Whether sample `sampleIndex` of a pixel belongs to the first of its two half-sets of samples:
/// the parity of its odd bits, as Cycles splits its Sobol samples (after Christensen et al.,
/// "Progressive Multi-Jittered Sample Sequences", section 10.2.1, with the bit trick of Helmer
/// et al.). Even and odd indices would not do: an index's lowest bit is the highest of the first
/// coordinate of its Sobol point, so every even sample would lie in one half of the pixel and an
/// edge would look like noise. Here each half-set takes, of every aligned block of four indices,
/// two that differ in the lowest bit, and the two halves of 4k samples are equal in size.
constexpr bool isFirstHalfSample(std::uint32_t sampleIndex) {
    std::uint32_t oddBits = sampleIndex & 0xaaaaaaaau;
    oddBits ^= oddBits >> 16;
    oddBits ^= oddBits >> 8;
    oddBits ^= oddBits >> 4;
    oddBits ^= oddBits >> 2;
    oddBits ^= oddBits >> 1;
    return (oddBits & 1u) == 0;
}

/// One camera-ray sample. AOV fields are ignored unless enabled in the film's FilmOptions.
struct FilmSample {
    /// Radiance arriving along the camera ray, linear Rec.709.
    Rgb radiance;
    /// 1 if the camera ray hit geometry, 0 if it escaped (any value in [0, 1] is averaged).
    float alpha = 1.0f;
    /// Albedo at the first hit; the renderer passes 0 (or the background's) for a miss.
    Rgb albedo;
    /// World-space shading normal at the first hit; 0 for a miss.
    Vec3f normal;
    /// Distance from the camera to the first hit along the ray; kFilmMissDepth for a miss.
    float depth = kFilmMissDepth;
    /// A camera ray that hit a shadow catcher (FilmOptions::shadowCatcher); its radiance and
    /// alpha are then what reached the ray before the catcher (0 and 0 for most).
    ShadowCatch catcher;
    /// The first hit's screen-space motion in pixels, to the previous frame and to the next;
    /// nullopt for a miss, which does not count towards the pixel's means.
    std::optional<ScreenMotion> motion;
};

class Film {
public:
    /// A film of width x height pixels, all empty. Throws versor::Error for a size that is not
    /// positive.
    Film(int width, int height, FilmOptions options = {});

    /// Pixels per row.
    int width() const { return m_width; }
    /// Rows.
    int height() const { return m_height; }
    /// The outputs this film accumulates.
    const FilmOptions& options() const { return m_options; }

    /// Adds a sample to pixel (x, y) (x to the right, y DOWN from the top row, both in range).
    /// Single writer per pixel, samples in sample-index order from 0 (see the file comment): the
    /// samples kept and dropped so far are the index of this one. Returns false, counting the
    /// sample, if it was dropped as non-finite.
    bool addSample(int x, int y, const FilmSample& sample);

    /// Samples kept in pixel (x, y).
    std::uint32_t sampleCount(int x, int y) const { return m_counts[index(x, y)]; }
    /// Samples dropped as non-finite in pixel (x, y).
    std::uint32_t nonFiniteSampleCount(int x, int y) const { return m_dropped[index(x, y)]; }
    /// Samples dropped as non-finite in the whole film. Call when no thread is adding samples.
    std::uint64_t nonFiniteSampleCount() const;
    /// Samples added to pixel (x, y), kept or dropped: the index of its next sample.
    std::uint32_t samplesTaken(int x, int y) const { return m_counts[index(x, y)] + m_dropped[index(x, y)]; }

    /// The sum of the radiance of the samples kept in pixel (x, y).
    const Vec3& radianceSum(int x, int y) const { return m_radianceSum[index(x, y)]; }
    /// The radiance sum and count of the kept samples of pixel (x, y) in the first half-set
    /// (isFirstHalfSample); FilmOptions::halves only.
    const Vec3& firstHalfRadianceSum(int x, int y) const { return m_firstHalfSum[index(x, y)]; }
    std::uint32_t firstHalfSampleCount(int x, int y) const { return m_firstHalfCounts[index(x, y)]; }
    /// The sums of the light arriving at the shadow catcher hits of pixel (x, y) with occluders
    /// and without (ShadowCatch::lit, unshadowed), of the first half-set of its samples;
    /// FilmOptions::shadowCatcher and FilmOptions::halves only. (Those of all its samples are
    /// catcherLitSum() and catcherUnshadowedSum().)
    double firstHalfCatcherLitSum(int x, int y) const { return m_firstHalfLitSum[index(x, y)]; }
    double firstHalfCatcherUnshadowedSum(int x, int y) const { return m_firstHalfUnshadowedSum[index(x, y)]; }
    /// The sums of the light arriving at the shadow catcher hits of pixel (x, y) with occluders
    /// and without; FilmOptions::shadowCatcher only.
    double catcherLitSum(int x, int y) const { return m_catcherLitSum[index(x, y)]; }
    double catcherUnshadowedSum(int x, int y) const { return m_catcherUnshadowedSum[index(x, y)]; }

    /// The channel names toImage() produces for these options, in order.
    static std::vector<std::string> channelNames(const FilmOptions& options);

    /// The film as an Image with the channels channelNames(options()) (see the file comment).
    /// Call when no thread is adding samples.
    Image toImage() const;

private:
    std::size_t index(int x, int y) const {
        assert(x >= 0 && x < m_width && y >= 0 && y < m_height);
        return std::size_t(y) * std::size_t(m_width) + std::size_t(x);
    }
    bool isFinite(const FilmSample& sample) const;
    // addSample's sums beyond colour and alpha (m_keepsMore): sample number `before` of pixel
    // i, its radiance in double. Out of line, as most renders keep none of them.
    __attribute__((noinline)) void addToTheOtherSums(std::size_t i, std::uint32_t before, const Vec3& radiance,
                                                     const FilmSample& sample);

    int m_width;
    int m_height;
    FilmOptions m_options;
    // Something beyond colour and alpha is kept: an AOV, the halves, variance, shadow catchers.
    bool m_keepsMore = false;
    std::vector<std::uint32_t> m_counts;
    std::vector<std::uint32_t> m_dropped;
    // Sums in double: a float sum of thousands of samples would lose low bits of the mean.
    std::vector<Vec3> m_radianceSum;
    std::vector<double> m_alphaSum;
    std::vector<Vec3> m_radianceM2;  // Welford's sum of squared deviations (variance only)
    std::vector<Vec3> m_albedoSum;
    std::vector<Vec3> m_normalSum;
    std::vector<double> m_depthSum;
    std::vector<std::uint32_t> m_depthHits;
    std::vector<Vec2> m_motionSum;            // to the previous frame
    std::vector<Vec2> m_motionNextSum;        // to the next frame
    std::vector<std::uint32_t> m_motionHits;  // both sums' samples
    // Shadow catchers' samples: how many, their background's sum, the sums of the light arriving
    // with occluders and without them.
    std::vector<std::uint32_t> m_catcherCounts;
    std::vector<Vec3> m_catcherBackgroundSum;
    std::vector<double> m_catcherLitSum;
    std::vector<double> m_catcherUnshadowedSum;
    std::vector<Vec3> m_firstHalfSum;
    std::vector<std::uint32_t> m_firstHalfCounts;
    std::vector<double> m_firstHalfLitSum;
    std::vector<double> m_firstHalfUnshadowedSum;
};

}  // namespace versor
