#include "renderer/compare/statistical_test.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "renderer/compare/image_metrics.h"

namespace versor {

namespace {

double logBinomialPmf(std::uint64_t n, double p, std::uint64_t k) {
    const double nd = double(n), kd = double(k);
    return std::lgamma(nd + 1) - std::lgamma(kd + 1) - std::lgamma(nd - kd + 1) + kd * std::log(p) +
           (nd - kd) * std::log1p(-p);
}

// Two-sided p of a standard normal |z|.
double twoSidedP(double z) { return std::erfc(std::abs(z) / std::sqrt(2.0)); }

// The continued fraction of the regularised incomplete beta function (modified Lentz), for
// x < (a + 1) / (a + b + 2), where it converges fast.
double betaFraction(double a, double b, double x) {
    constexpr double tiny = 1e-300;
    double c = 1, d = 1 - (a + b) * x / (a + 1);
    d = 1 / (std::abs(d) < tiny ? tiny : d);
    double h = d;
    for (int m = 1; m <= 1000; ++m) {
        for (const double numerator : {m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
                                       -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))}) {
            d = 1 + numerator * d;
            d = 1 / (std::abs(d) < tiny ? tiny : d);
            c = 1 + numerator / c;
            c = std::abs(c) < tiny ? tiny : c;
            h *= c * d;
        }
        if (std::abs(c * d - 1) < 1e-15) break;
    }
    return h;
}

// I_x(a, b), the regularised incomplete beta function.
double incompleteBeta(double a, double b, double x) {
    if (x <= 0) return 0;
    if (x >= 1) return 1;
    const double front =
        std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
    return x < (a + 1) / (a + b + 2) ? front * betaFraction(a, b, x) / a : 1 - front * betaFraction(b, a, 1 - x) / b;
}

// Per pixel and channel: the noise of the difference and its degrees of freedom.
struct PixelNoise {
    double variance;
    double dof;
};

// The Welch-Satterthwaite degrees of freedom of a variance made of two estimates (each with
// its own sample count; 0 = unknown, taken as exact) and an exact floor.
double welchDof(double total, double first, double firstDof, double second, double secondDof) {
    double denominator = 0;
    if (firstDof > 0) denominator += first * first / firstDof;
    if (secondDof > 0) denominator += second * second / secondDof;
    return denominator > 0 ? total * total / denominator : INFINITY;
}

// The per-channel sums rules 3 and 4 need: per channel over the image, and per channel per
// tile, of the weighted differences x and of x^2 and their count; plus the plain sums for the
// relative bias. Tiles are kBiasTile square, the last row and column of tiles taking the
// remainder, so no tile has fewer than kBiasTile^2 pixels unless the image does.
struct Sums {
    std::size_t channels, tilesX, tilesY;
    std::vector<double> x, x2, test, reference, tileX, tileX2;
    std::vector<std::uint32_t> tileCount;
    Sums(std::size_t channelCount, int width, int height)
        : channels(channelCount), tilesX(std::size_t(std::max(1, width / kBiasTile))),
          tilesY(std::size_t(std::max(1, height / kBiasTile))), x(channelCount), x2(channelCount), test(channelCount),
          reference(channelCount), tileX(tilesX * tilesY * channelCount), tileX2(tileX.size()),
          tileCount(tilesX * tilesY) {}
    std::size_t tileOf(int px, int py) const {
        return std::min(std::size_t(py / kBiasTile), tilesY - 1) * tilesX +
               std::min(std::size_t(px / kBiasTile), tilesX - 1);
    }
    void add(std::size_t tile, std::size_t c, double weighted, double t, double r) {
        x[c] += weighted;
        x2[c] += weighted * weighted;
        test[c] += t;
        reference[c] += r;
        tileX[tile * channels + c] += weighted;
        tileX2[tile * channels + c] += weighted * weighted;
    }
};

// The one-sample t statistic of n values from their sum and sum of squares: the mean over its
// standard error estimated from the values' own scatter. 0 for fewer than two values or no
// scatter and no mean; infinite for a mean without scatter (the same change in every pixel).
double tStatistic(double sum, double sumOfSquares, double n) {
    if (n < 2) return 0;
    const double mean = sum / n;
    const double scatter = std::max(0.0, sumOfSquares - sum * mean) / (n - 1);
    if (scatter <= 0) return mean == 0 ? 0.0 : std::copysign(INFINITY, mean);
    return mean / std::sqrt(scatter / n);
}

double nonNegative(float v) { return std::isfinite(v) && v > 0 ? double(v) : 0.0; }

struct Channels {
    std::vector<int> test, reference, testVariance, referenceVariance;
    // The images' spp channels (kSampleCountChannel), -1 where absent.
    int testCount = -1, referenceCount = -1;
};

// An image's samples in pixel (x, y): its spp channel's, else its header's (0 = unknown).
double samplesAt(const Image& image, int channel, const std::optional<double>& header, int x, int y) {
    if (channel >= 0) return nonNegative(image.at(x, y, channel));
    return header.value_or(0);
}

// n_r / n_t: from the sample counts when both are known (per pixel where an image has an spp
// channel; the mean of the pixels' ratios is then reported), else from the variances themselves.
void chooseSampleRatio(const Image& test, const Image& reference, const Channels& ch, const StatisticalOptions& options,
                       StatisticalResult& result) {
    const bool testKnown = ch.testCount >= 0 || options.testSamples;
    const bool referenceKnown = ch.referenceCount >= 0 || options.referenceSamples;
    if ((ch.testCount >= 0 || ch.referenceCount >= 0) && testKnown && referenceKnown) {
        double sum = 0;
        std::uint64_t counted = 0;
        for (int y = 0; y < test.height(); ++y)
            for (int x = 0; x < test.width(); ++x) {
                const double nt = samplesAt(test, ch.testCount, options.testSamples, x, y);
                if (nt <= 0) continue;
                sum += samplesAt(reference, ch.referenceCount, options.referenceSamples, x, y) / nt;
                ++counted;
            }
        if (counted > 0) {
            result.sampleRatio = sum / double(counted);
            result.sampleRatioSource = "spp";
            return;
        }
    }
    if (options.testSamples && options.referenceSamples && *options.testSamples > 0) {
        result.sampleRatio = *options.referenceSamples / *options.testSamples;
        result.sampleRatioSource = "samplesPerPixel";
        return;
    }
    if (ch.testVariance.empty()) return;
    double sumTest = 0, sumReference = 0;
    for (int y = 0; y < test.height(); ++y)
        for (int x = 0; x < test.width(); ++x)
            for (std::size_t c = 0; c < ch.test.size(); ++c) {
                sumTest += nonNegative(test.at(x, y, ch.testVariance[c]));
                sumReference += nonNegative(reference.at(x, y, ch.referenceVariance[c]));
            }
    if (sumTest > 0 && sumReference > 0) {
        result.sampleRatio = sumTest / sumReference;
        result.sampleRatioSource = "variance";
    }
}

// What one test computes over the whole image.
class Evaluation {
public:
    Evaluation(const Image& test, const Image& reference, const Channels& ch, const StatisticalOptions& options,
               double sampleRatio)
        : m_test(test), m_reference(reference), m_ch(ch), m_options(options), m_ratio(sampleRatio),
          m_perPixelCounts(ch.testCount >= 0 || ch.referenceCount >= 0),
          m_testDof(options.testSamples && *options.testSamples >= 2 ? *options.testSamples - 1 : 0),
          m_referenceDof(options.referenceSamples && *options.referenceSamples >= 2 ? *options.referenceSamples - 1
                                                                                    : 0),
          m_outlierZ(twoSidedNormalQuantile(options.alpha)),
          m_weightVariances(std::size_t(test.width()) * std::size_t(test.height()) * ch.test.size()) {
        // The reference's noise scaled to the test's samples, plus the floors, per pixel: the
        // rules-3-and-4 weights are made from the neighbours' values of it.
        for (int y = 0; y < test.height(); ++y)
            for (int x = 0; x < test.width(); ++x)
                for (std::size_t c = 0; c < ch.test.size(); ++c)
                    m_weightVariances[index(x, y, c)] = weightVariance(x, y, c);
    }

    // The pixel's heat-map ratio and its p-value (its smallest channel p, Sidak-corrected over
    // the channels); adds its rule-3-and-4 terms to `sums`.
    std::pair<double, double> pixel(int x, int y, Sums& sums) const {
        double smallestP = 1;
        const std::size_t tile = sums.tileOf(x, y);
        ++sums.tileCount[tile];
        for (std::size_t c = 0; c < m_ch.test.size(); ++c) {
            const float tf = m_test.at(x, y, m_ch.test[c]);
            const float rf = m_reference.at(x, y, m_ch.reference[c]);
            if (isSameNonFinite(tf, rf)) continue;
            if (isNonFiniteMismatch(tf, rf)) return {INFINITY, 0.0};
            const double t = tf, r = rf;
            if (t != r) {
                const PixelNoise noise = pixelNoise(x, y, c, t, r);
                smallestP =
                    std::min(smallestP, twoSidedStudentP(std::abs(t - r) / std::sqrt(noise.variance), noise.dof));
            }
            sums.add(tile, c, (t - r) / std::sqrt(neighbourhoodVariance(x, y, c)), t, r);
        }
        const double channels = double(m_ch.test.size());
        const double p = -std::expm1(channels * std::log1p(-smallestP));
        // The heat-map: how far past its outlier limit the pixel is, on the normal scale.
        return {twoSidedNormalQuantile(p) / m_outlierZ, p};
    }

private:
    std::size_t index(int x, int y, std::size_t c) const {
        return (std::size_t(y) * std::size_t(m_test.width()) + std::size_t(x)) * m_ch.test.size() + c;
    }

    double floors(double t, double r) const {
        const double relative = m_options.relativeFloor * std::max(std::abs(t), std::abs(r));
        return relative * relative + m_options.absoluteFloor * m_options.absoluteFloor;
    }

    // n_r / n_t at pixel (x, y): its own where an image has an spp channel (an adaptively sampled
    // render's pixels each took their own count), the image's otherwise.
    double ratioAt(int x, int y) const {
        if (!m_perPixelCounts) return m_ratio;
        const double nt = samplesAt(m_test, m_ch.testCount, m_options.testSamples, x, y);
        const double nr = samplesAt(m_reference, m_ch.referenceCount, m_options.referenceSamples, x, y);
        return nt > 0 && nr > 0 ? nr / nt : m_ratio;
    }

    // The degrees of freedom of an image's variance at pixel (x, y): n - 1 of its own samples.
    static double dofAt(const Image& image, int channel, double imageDof, int x, int y) {
        if (channel < 0) return imageDof;
        const double n = nonNegative(image.at(x, y, channel));
        return n >= 2 ? n - 1 : 0;
    }

    double weightVariance(int x, int y, std::size_t c) const {
        const double t = m_test.at(x, y, m_ch.test[c]), r = m_reference.at(x, y, m_ch.reference[c]);
        const double value = nonNegative(m_reference.at(x, y, m_ch.referenceVariance[c])) * (1 + ratioAt(x, y)) +
                             floors(std::isfinite(t) ? t : 0.0, std::isfinite(r) ? r : 0.0);
        return value;
    }

    // Rules 3 and 4 weigh a pixel's difference by the noise of its eight neighbours, never its
    // own (why: the header), so that the weight is independent of the difference it weighs.
    // (Their median instead of their mean was measured too: its weights follow the pixel's
    // noise less well, and the tile rule's false alarms at 0.05 rose from 13 to 36 of 408.)
    double neighbourhoodVariance(int x, int y, std::size_t c) const {
        double sum = 0;
        int count = 0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= m_test.width() || ny >= m_test.height()) continue;
                sum += m_weightVariances[index(nx, ny, c)];
                ++count;
            }
        return count ? sum / count : m_weightVariances[index(x, y, c)];
    }

    // Welch's test of one pixel: the test's variance of the mean is the larger of its own
    // estimate and the reference's per-sample variance scaled to the test's sample count (see
    // the header), each with the degrees of freedom of the samples it came from.
    PixelNoise pixelNoise(int x, int y, std::size_t c, double t, double r) const {
        const double varianceR = nonNegative(m_reference.at(x, y, m_ch.referenceVariance[c]));
        const double own = m_ch.testVariance.empty() ? 0.0 : nonNegative(m_test.at(x, y, m_ch.testVariance[c]));
        const double scaled = varianceR * ratioAt(x, y);
        const bool ownWins = own >= scaled;
        const double varianceT = ownWins ? own : scaled;
        const double total = varianceT + varianceR + floors(t, r);
        const double testDof = dofAt(m_test, m_ch.testCount, m_testDof, x, y);
        const double referenceDof = dofAt(m_reference, m_ch.referenceCount, m_referenceDof, x, y);
        return {total, welchDof(total, varianceT, ownWins ? testDof : referenceDof, varianceR, referenceDof)};
    }

    const Image& m_test;
    const Image& m_reference;
    const Channels& m_ch;
    const StatisticalOptions& m_options;
    double m_ratio;
    bool m_perPixelCounts;
    double m_testDof, m_referenceDof;
    double m_outlierZ;  // the normal |z| of p = alpha, the heat-map's unit
    std::vector<double> m_weightVariances;
};

// Rule 3's statistic: the image's weighted sum over the larger of two estimates of its
// standard error, from the scatter of the pixels' x and from the scatter of the tiles' sums
// (each tile's sum against its share of the image's). The tiles' estimate also holds where
// errors are not independent at the scale of a pixel or so heavy-tailed that thousands of
// pixels do not average them out; measured on the calibration renders, taking the larger cut
// the false alarms at 0.05 from 23 to 18 of 408 (the sky scene's from 13 to 10 of 136) and
// left the power table as it was.
double imageT(const Sums& sums, std::size_t c, double n) {
    const double t = tStatistic(sums.x[c], sums.x2[c], n);
    const double tiles = double(sums.tileCount.size());
    if (!std::isfinite(t) || t == 0 || tiles < 2) return t;
    const double mean = sums.x[c] / n;
    double scatter = 0;
    for (std::size_t k = 0; k < sums.tileCount.size(); ++k) {
        const double deviation = sums.tileX[k * sums.channels + c] - double(sums.tileCount[k]) * mean;
        scatter += deviation * deviation;
    }
    const double tileError = std::sqrt(scatter * tiles / (tiles - 1));
    const double pixelError = std::abs(sums.x[c] / t);
    return tileError > pixelError ? sums.x[c] / tileError : t;
}

void judge(const Sums& sums, const std::vector<std::string>& names, const StatisticalOptions& options, double ruleLevel,
           StatisticalResult& result) {
    auto fail = [&](std::string metric, std::string text) {
        result.verdict.verdict = Verdict::Failure;
        result.verdict.findings.push_back({Verdict::Failure, std::move(metric), std::move(text)});
    };
    const double n = double(std::max<std::uint64_t>(result.pixels, 1));
    if (result.outliers > result.allowedOutliers)
        fail("statistical-outliers",
             fmt::format("{} pixels ({:.3g}%) differ beyond noise at the {:g} level; noise explains up to {} ({:.3g}%)",
                         result.outliers, 100.0 * double(result.outliers) / n, options.alpha, result.allowedOutliers,
                         100.0 * double(result.allowedOutliers) / n));
    if (result.smallestP < result.extremeLimit)
        fail("statistical-extreme",
             fmt::format("pixel ({}, {}) differs with p = {:.3g}, below the {:.3g} one pixel of {} may reach by noise",
                         result.smallestX, result.smallestY, result.smallestP, result.extremeLimit, result.pixels));
    const double channels = double(names.size());
    result.biasLimit = twoSidedStudentQuantile(ruleLevel / channels, n - 1);
    for (std::size_t c = 0; c < names.size(); ++c) {
        result.biasZ.push_back(imageT(sums, c, n));
        result.relativeBias.push_back(sums.reference[c] != 0 ? sums.test[c] / sums.reference[c] - 1.0 : 0.0);
        if (std::abs(result.biasZ[c]) > result.biasLimit)
            fail("statistical-bias",
                 fmt::format("channel {} is {:+.3g}% against the reference over the image: t = {:.3g}, beyond the "
                             "{:.3g} noise explains",
                             names[c], 100.0 * result.relativeBias[c], result.biasZ[c], result.biasLimit));
    }
    // Each tile's sum against the scatter of x over the tile and its neighbours (3 x 3 tiles,
    // fewer at the border), not over the tile alone: with heavy-tailed errors a tile's own 64
    // values are too few. A tile that happened to draw none of its rare bright paths has a mean
    // and a scatter that are both low, so its own t has a long negative tail (measured: every
    // false alarm of the tile rule on the calibration renders was at t = -5 to -9), while one
    // bright path in a tile moves its sum by at most 3 pooled standard errors, since the path
    // is in the pool too.
    const double tileLevel = ruleLevel / double(sums.tileX.size());
    std::map<double, double> limits;
    double worst = -1;
    for (std::size_t tile = 0; tile < sums.tileCount.size(); ++tile) {
        const std::size_t tx = tile % sums.tilesX, ty = tile / sums.tilesX;
        for (std::size_t c = 0; c < sums.channels; ++c) {
            double poolSum = 0, poolSquares = 0, poolCount = 0;
            for (std::size_t ny = ty ? ty - 1 : 0; ny <= std::min(ty + 1, sums.tilesY - 1); ++ny)
                for (std::size_t nx = tx ? tx - 1 : 0; nx <= std::min(tx + 1, sums.tilesX - 1); ++nx) {
                    const std::size_t pooled = ny * sums.tilesX + nx;
                    poolSum += sums.tileX[pooled * sums.channels + c];
                    poolSquares += sums.tileX2[pooled * sums.channels + c];
                    poolCount += sums.tileCount[pooled];
                }
            const double count = sums.tileCount[tile];
            if (poolCount < 2 || count < 1) continue;
            const double scatter = std::max(0.0, poolSquares - poolSum * poolSum / poolCount) / (poolCount - 1);
            const double sum = sums.tileX[tile * sums.channels + c];
            const double z = scatter > 0 ? sum / std::sqrt(count * scatter)
                             : sum == 0  ? 0.0
                                         : std::copysign(INFINITY, sum);
            // Pools come in a few sizes (inner, edge, corner): one quantile each.
            auto [known, added] = limits.try_emplace(poolCount, 0.0);
            if (added) known->second = twoSidedStudentQuantile(tileLevel, poolCount - 1);
            const double limit = known->second;
            if (std::abs(z) / limit > worst) {
                worst = std::abs(z) / limit;
                result.largestTileZ = z;
                result.tileLimit = limit;
                result.largestTileX = int(tx) * kBiasTile;
                result.largestTileY = int(ty) * kBiasTile;
            }
        }
    }
    if (worst > 1)
        fail("statistical-region",
             fmt::format("the {}x{} pixels at ({}, {}) differ together: t = {:.3g}, beyond the {:.3g} noise explains",
                         kBiasTile, kBiasTile, result.largestTileX, result.largestTileY, result.largestTileZ,
                         result.tileLimit));
}

}  // namespace

std::optional<std::vector<std::string>> varianceChannels(const Image& image, const ChannelSet& set) {
    std::vector<std::string> names;
    for (const std::string& channel : set.channels) {
        const std::string name = std::string(kVarianceSet) + "." + channel.substr(channel.rfind('.') + 1);
        if (!image.findChannel(name)) return std::nullopt;
        names.push_back(name);
    }
    return names;
}

StatisticalResult statisticalTest(const Image& test, const Image& reference, const std::string& referencePath,
                                  const ChannelSet& set, const StatisticalOptions& options) {
    const auto referenceVariance = varianceChannels(reference, set);
    if (!referenceVariance)
        throw ChannelMismatchError(
            fmt::format("the reference {} has no variance channels for \"{}\" (variance.R, "
                        "variance.G, variance.B: render it with \"aovs\": [\"variance\"])",
                        referencePath, set.name));
    checkReferenceSamples(referencePath, options);
    Channels ch{channelIndices(test, set.channels),
                channelIndices(reference, set.channels),
                {},
                channelIndices(reference, *referenceVariance)};
    StatisticalResult result;
    if (const auto testVariance = varianceChannels(test, set)) {
        ch.testVariance = channelIndices(test, *testVariance);
        result.testVariance = true;
    }
    if (const auto count = test.findChannel(kSampleCountChannel)) ch.testCount = *count;
    if (const auto count = reference.findChannel(kSampleCountChannel)) ch.referenceCount = *count;
    chooseSampleRatio(test, reference, ch, options, result);

    const std::size_t channels = set.channels.size();
    result.pixels = std::uint64_t(test.width()) * std::uint64_t(test.height());
    const double ruleLevel = options.familyLevel / 4;
    result.allowedOutliers = binomialUpperQuantile(result.pixels, options.alpha, ruleLevel);
    result.extremeLimit = ruleLevel / double(std::max<std::uint64_t>(result.pixels, 1));
    result.ratios.assign(result.pixels, 0.0f);
    Sums sums(channels, test.width(), test.height());
    const Evaluation evaluation(test, reference, ch, options, result.sampleRatio);
    for (int y = 0; y < test.height(); ++y) {
        for (int x = 0; x < test.width(); ++x) {
            const auto [ratio, p] = evaluation.pixel(x, y, sums);
            result.ratios[std::size_t(y) * std::size_t(test.width()) + std::size_t(x)] = float(ratio);
            result.outliers += p < options.alpha;
            if (p < result.smallestP) {
                result.smallestP = p;
                result.smallestX = x;
                result.smallestY = y;
            }
        }
    }
    judge(sums, set.channels, options, ruleLevel, result);
    return result;
}

std::uint64_t binomialUpperQuantile(std::uint64_t n, double p, double tail) {
    if (n == 0 || p <= 0) return 0;
    if (p >= 1) return n;
    // P(X > k) summed from the top of the distribution's bulk: start at the mean and walk up
    // while the upper tail is still above `tail`. Terms are computed from lgamma, so nothing
    // underflows for millions of pixels.
    std::uint64_t k = std::uint64_t(std::floor(double(n) * p));
    double upper = 0;  // P(X > k)
    for (std::uint64_t j = k + 1; j <= n; ++j) {
        const double term = std::exp(logBinomialPmf(n, p, j));
        upper += term;
        if (term < upper * 1e-17 && double(j) > double(n) * p + 10) break;
    }
    while (upper > tail && k < n) {
        ++k;
        upper = std::max(0.0, upper - std::exp(logBinomialPmf(n, p, k)));
    }
    return k;
}

// The x >= 0 at which a two-sided tail probability tailP(x), decreasing from 1 at 0, falls to
// p: bracketed by doubling (at few degrees of freedom and small p a Student quantile is in the
// thousands), then bisected to double precision.
template <typename TailP>
double tailQuantile(const TailP& tailP, double p) {
    if (p >= 1) return 0;
    if (p <= 0) return INFINITY;
    double low = 0, high = 1;
    while (tailP(high) > p && high < 1e300) high *= 2;
    for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
        const double mid = 0.5 * (low + high);
        (tailP(mid) > p ? low : high) = mid;
    }
    return 0.5 * (low + high);
}

double twoSidedNormalQuantile(double p) { return tailQuantile(twoSidedP, p); }

double twoSidedStudentP(double t, double dof) {
    if (!(dof < 1e7)) return twoSidedP(t);  // the normal limit, also for an unknown (infinite) dof
    if (std::isinf(t)) return 0;
    return incompleteBeta(dof / 2, 0.5, dof / (dof + t * t));
}

double twoSidedStudentQuantile(double p, double dof) {
    if (!(dof < 1e7)) return twoSidedNormalQuantile(p);
    return tailQuantile([dof](double t) { return twoSidedStudentP(t, dof); }, p);
}

void checkReferenceSamples(const std::string& referencePath, const StatisticalOptions& options) {
    if (!options.referenceSamples) return;
    const double needed = std::max(kMinimumReferenceSamples, options.testSamples.value_or(0));
    if (*options.referenceSamples >= needed) return;
    throw NoisyReferenceError(fmt::format(
        "the reference {} has {:g} samples per pixel, too noisy to judge by: the statistical test needs a reference of "
        "at "
        "least {:g} samples per pixel and at least as many as the test ({:g}); render it with more (\"spp\" or --spp)",
        referencePath, *options.referenceSamples, kMinimumReferenceSamples, options.testSamples.value_or(0)));
}

}  // namespace versor
