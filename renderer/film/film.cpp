#include "renderer/film/film.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

namespace {

Vec3 toDouble(const Vec3f& v) { return Vec3(v); }
Vec2 toDouble(const Vec2f& v) { return {double(v.x), double(v.y)}; }

// 0 for a finite value, NaN for an infinite or NaN one (x - x): the sum of such terms is 0
// exactly when all of them are finite, an add a value where testing each one was a compare
// and a branch (the build does not assume finite maths, so x - x is not folded away).
float finiteTerm(float x) { return x - x; }
float finiteTerms(const Vec3f& v) { return finiteTerm(v.x) + finiteTerm(v.y) + finiteTerm(v.z); }
float finiteTerms(const Vec2f& v) { return finiteTerm(v.x) + finiteTerm(v.y); }

// The mean of n values with sum `sum`, 0 for none.
Vec3 meanOf(const Vec3& sum, std::uint32_t n) { return n == 0 ? Vec3{} : sum / double(n); }

float* putRgb(float* out, const Vec3& v) {
    out[0] = static_cast<float>(v.x);
    out[1] = static_cast<float>(v.y);
    out[2] = static_cast<float>(v.z);
    return out + 3;
}

// The mean of n vectors with sum `sum`, 0 for none.
float* putMean(float* out, const Vec2& sum, std::uint32_t n) {
    out[0] = n == 0 ? 0.0f : static_cast<float>(sum.x / double(n));
    out[1] = n == 0 ? 0.0f : static_cast<float>(sum.y / double(n));
    return out + 2;
}

}  // namespace

Film::Film(int width, int height, FilmOptions options)
    : m_width(width), m_height(height), m_options(options),
      m_keepsMore(options.halves || options.variance || options.albedo || options.normal || options.depth ||
                  options.motion || options.shadowCatcher) {
    if (width <= 0 || height <= 0) throw Error(fmt::format("film size must be positive, got {} x {}", width, height));
    assert(!options.halfChannels || options.halves);
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    m_counts.assign(pixels, 0);
    m_dropped.assign(pixels, 0);
    m_radianceSum.assign(pixels, Vec3{});
    m_alphaSum.assign(pixels, 0.0);
    if (options.variance) m_radianceM2.assign(pixels, Vec3{});
    if (options.albedo) m_albedoSum.assign(pixels, Vec3{});
    if (options.normal) m_normalSum.assign(pixels, Vec3{});
    if (options.depth) {
        m_depthSum.assign(pixels, 0.0);
        m_depthHits.assign(pixels, 0);
    }
    if (options.motion) {
        m_motionSum.assign(pixels, Vec2{});
        m_motionNextSum.assign(pixels, Vec2{});
        m_motionHits.assign(pixels, 0);
    }
    if (options.shadowCatcher) {
        m_catcherCounts.assign(pixels, 0);
        m_catcherBackgroundSum.assign(pixels, Vec3{});
        m_catcherLitSum.assign(pixels, 0.0);
        m_catcherUnshadowedSum.assign(pixels, 0.0);
    }
    if (options.halves) {
        m_firstHalfSum.assign(pixels, Vec3{});
        m_firstHalfCounts.assign(pixels, 0);
        if (options.shadowCatcher) {
            m_firstHalfLitSum.assign(pixels, 0.0);
            m_firstHalfUnshadowedSum.assign(pixels, 0.0);
        }
    }
}

// Inlined into addSample, its one caller: out of line it cost 18 instructions a sample.
__attribute__((always_inline)) inline bool Film::isFinite(const FilmSample& s) const {
    float terms = finiteTerms(s.radiance) + finiteTerm(s.alpha);
    if (m_keepsMore) [[unlikely]] {
        if (m_options.albedo) terms += finiteTerms(s.albedo);
        if (m_options.normal) terms += finiteTerms(s.normal);
        // +inf is a miss; NaN and -inf are bugs upstream.
        if (m_options.depth && s.depth != kFilmMissDepth) terms += finiteTerm(s.depth);
        if (m_options.motion && s.motion) terms += finiteTerms(s.motion->toPrevious) + finiteTerms(s.motion->toNext);
        const ShadowCatch& c = s.catcher;
        if (c.caught) terms += finiteTerms(c.background) + finiteTerm(c.lit) + finiteTerm(c.unshadowed);
    }
    return terms == 0.0f;
}

bool Film::addSample(int x, int y, const FilmSample& sample) {
    const std::size_t i = index(x, y);
    if (!isFinite(sample)) {
        ++m_dropped[i];
        return false;
    }
    const std::uint32_t before = m_counts[i]++;
    const Vec3 radiance = toDouble(sample.radiance);
    // Before the colour's sum grows: the variance reads it.
    if (m_keepsMore) [[unlikely]]
        addToTheOtherSums(i, before, radiance, sample);
    m_radianceSum[i] += radiance;
    m_alphaSum[i] += double(sample.alpha);
    return true;
}

void Film::addToTheOtherSums(std::size_t i, std::uint32_t before, const Vec3& radiance, const FilmSample& sample) {
    const std::uint32_t sampleIndex = before + m_dropped[i];
    if (m_options.halves && isFirstHalfSample(sampleIndex)) {
        m_firstHalfSum[i] += radiance;
        ++m_firstHalfCounts[i];
        if (sample.catcher.caught) {
            m_firstHalfLitSum[i] += double(sample.catcher.lit);
            m_firstHalfUnshadowedSum[i] += double(sample.catcher.unshadowed);
        }
    }
    if (m_options.variance) {
        // Welford's update with the mean taken from the running sum: the deviation from the old
        // mean times the deviation from the new one adds exactly this sample's share of the
        // squared deviations, without the cancellation of sum(x^2) - sum(x)^2 / n. The mean
        // itself still comes from the sum alone, so enabling variance cannot change R, G, B.
        const Vec3 oldMean = meanOf(m_radianceSum[i], before);
        const Vec3 newMean = (m_radianceSum[i] + radiance) / double(before + 1);
        m_radianceM2[i] += hadamard(radiance - oldMean, radiance - newMean);
    }
    if (m_options.albedo) m_albedoSum[i] += toDouble(sample.albedo);
    if (m_options.normal) m_normalSum[i] += toDouble(sample.normal);
    if (m_options.depth && sample.depth != kFilmMissDepth) {
        m_depthSum[i] += double(sample.depth);
        ++m_depthHits[i];
    }
    if (m_options.motion && sample.motion) {
        m_motionSum[i] = m_motionSum[i] + toDouble(sample.motion->toPrevious);
        m_motionNextSum[i] = m_motionNextSum[i] + toDouble(sample.motion->toNext);
        ++m_motionHits[i];
    }
    if (sample.catcher.caught) {
        assert(m_options.shadowCatcher);
        ++m_catcherCounts[i];
        m_catcherBackgroundSum[i] += toDouble(sample.catcher.background);
        m_catcherLitSum[i] += double(sample.catcher.lit);
        m_catcherUnshadowedSum[i] += double(sample.catcher.unshadowed);
    }
}

std::uint64_t Film::nonFiniteSampleCount() const {
    std::uint64_t total = 0;
    for (const std::uint32_t n : m_dropped) total += n;
    return total;
}

std::vector<std::string> Film::channelNames(const FilmOptions& options) {
    std::vector<std::string> names = {"R", "G", "B", "A"};
    if (options.albedo) names.insert(names.end(), {"albedo.R", "albedo.G", "albedo.B"});
    if (options.normal) names.insert(names.end(), {"normal.X", "normal.Y", "normal.Z"});
    if (options.depth) names.emplace_back("Z");
    if (options.motion) names.insert(names.end(), {"motion.X", "motion.Y", "motionNext.X", "motionNext.Y"});
    if (options.variance) names.insert(names.end(), {"variance.R", "variance.G", "variance.B"});
    if (options.sampleCount) names.emplace_back("spp");
    if (options.halfChannels)
        names.insert(names.end(), {"halfA.R", "halfA.G", "halfA.B", "halfB.R", "halfB.G", "halfB.B"});
    return names;
}

Image Film::toImage() const {
    Image image(m_width, m_height, channelNames(m_options));
    // Channels in the order channelNames() gives them, pixel after pixel.
    float* out = image.data().data();
    for (std::size_t i = 0; i < m_counts.size(); ++i) {
        const std::uint32_t n = m_counts[i];
        Vec3 radianceSum = m_radianceSum[i];
        double alphaSum = m_alphaSum[i];
        Vec3 caughtBackground;
        if (m_options.shadowCatcher && m_catcherCounts[i] > 0) {
            // The light that still arrives; all of it where none arrives at all (no shadow).
            const double unshadowed = m_catcherUnshadowedSum[i];
            const double kept = unshadowed > 0.0 ? std::clamp(m_catcherLitSum[i] / unshadowed, 0.0, 1.0) : 1.0;
            caughtBackground = m_catcherBackgroundSum[i] * kept;
            radianceSum += caughtBackground;
            alphaSum += double(m_catcherCounts[i]) * (1.0 - kept);
        }
        out = putRgb(out, meanOf(radianceSum, n));
        *out++ = n == 0 ? 0.0f : static_cast<float>(alphaSum / double(n));
        if (m_options.albedo) out = putRgb(out, meanOf(m_albedoSum[i], n));
        if (m_options.normal) out = putRgb(out, meanOf(m_normalSum[i], n));
        if (m_options.depth) {
            const std::uint32_t hits = m_depthHits[i];
            *out++ = hits == 0 ? 0.0f : static_cast<float>(m_depthSum[i] / double(hits));
        }
        if (m_options.motion) {
            const std::uint32_t hits = m_motionHits[i];
            out = putMean(out, m_motionSum[i], hits);
            out = putMean(out, m_motionNextSum[i], hits);
        }
        if (m_options.variance) {
            // s^2 = M2 / (n - 1), and the variance of the mean is s^2 / n.
            out = putRgb(out, n < 2 ? Vec3{} : m_radianceM2[i] / (double(n) * double(n - 1)));
        }
        if (m_options.sampleCount) *out++ = static_cast<float>(n);  // exact: at most 2^24 samples
        if (m_options.halfChannels) {
            const std::uint32_t first = m_firstHalfCounts[i];
            const Vec3 caughtShare = meanOf(caughtBackground, n);
            out = putRgb(out, meanOf(m_firstHalfSum[i], first) + caughtShare);
            out = putRgb(out, meanOf(m_radianceSum[i] - m_firstHalfSum[i], n - first) + caughtShare);
        }
    }
    return image;
}

}  // namespace versor
