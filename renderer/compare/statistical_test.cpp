#include "renderer/compare/statistical_test.h"

#include <algorithm>
#include <cmath>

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

// The sums rules 3 and 4 need: per channel over the image, and per channel per tile, of the
// weighted differences u = (t - r) / s_ref and of u^2; plus the plain sums for the relative bias.
struct Sums {
    std::size_t channels, tilesX;
    std::vector<double> u, u2, test, reference, tileU, tileU2;
    Sums(std::size_t channelCount, int width, int height)
        : channels(channelCount), tilesX(std::size_t((width + kBiasTile - 1) / kBiasTile)), u(channelCount),
          u2(channelCount), test(channelCount), reference(channelCount),
          tileU(tilesX * std::size_t((height + kBiasTile - 1) / kBiasTile) * channelCount),
          tileU2(tileU.size()) {}
    void add(int x, int y, std::size_t c, double weighted, double t, double r) {
        u[c] += weighted;
        u2[c] += weighted * weighted;
        test[c] += t;
        reference[c] += r;
        const std::size_t tile = (std::size_t(y / kBiasTile) * tilesX + std::size_t(x / kBiasTile)) * channels + c;
        tileU[tile] += weighted;
        tileU2[tile] += weighted * weighted;
    }
};

// sum(u) / sqrt(sum(u^2)): a self-normalised sum, N(0, 1) for independent zero-mean terms
// whatever each one's scale.
double selfNormalised(double sum, double sumOfSquares) { return sumOfSquares > 0 ? sum / std::sqrt(sumOfSquares) : 0.0; }

double nonNegative(float v) { return std::isfinite(v) && v > 0 ? double(v) : 0.0; }

struct Channels {
    std::vector<int> test, reference, testVariance, referenceVariance;
};

// n_r / n_t: from the sample counts when both are known, else from the variances themselves.
void chooseSampleRatio(const Image& test, const Image& reference, const Channels& ch, const StatisticalOptions& options,
                       StatisticalResult& result) {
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

// The largest |z| of one pixel, and its rule-3 contributions.
double pixelLargestZ(const Image& test, const Image& reference, const Channels& ch, const StatisticalOptions& options,
                     double sampleRatio, int x, int y, Sums& sums) {
    double largest = 0;
    for (std::size_t c = 0; c < ch.test.size(); ++c) {
        const float tf = test.at(x, y, ch.test[c]);
        const float rf = reference.at(x, y, ch.reference[c]);
        if (isSameNonFinite(tf, rf)) continue;
        if (isNonFiniteMismatch(tf, rf)) return INFINITY;
        const double t = tf, r = rf;
        const double varianceR = nonNegative(reference.at(x, y, ch.referenceVariance[c]));
        const double own = ch.testVariance.empty() ? 0.0 : nonNegative(test.at(x, y, ch.testVariance[c]));
        const double varianceT = std::max(own, varianceR * sampleRatio);
        const double floor = options.relativeFloor * std::max(std::abs(t), std::abs(r));
        const double floors = floor * floor + options.absoluteFloor * options.absoluteFloor;
        if (t != r) largest = std::max(largest, std::abs(t - r) / std::sqrt(varianceT + varianceR + floors));
        // Rules 3 and 4 weigh by the reference's noise only: a weight from the test's own
        // variance would correlate with its difference (a firefly raises both) and bias the sum.
        sums.add(x, y, c, (t - r) / std::sqrt(varianceR * (1 + sampleRatio) + floors), t, r);
    }
    return largest;
}

void judge(const Sums& sums, const std::vector<std::string>& names, const StatisticalOptions& options,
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
    for (std::size_t c = 0; c < names.size(); ++c) {
        result.biasZ.push_back(selfNormalised(sums.u[c], sums.u2[c]));
        result.relativeBias.push_back(sums.reference[c] != 0 ? sums.test[c] / sums.reference[c] - 1.0 : 0.0);
        if (std::abs(result.biasZ[c]) > result.biasLimit)
            fail("statistical-bias",
                 fmt::format("channel {} is {:+.3g}% against the reference over the image: z = {:.3g}, beyond the "
                             "{:.3g} noise explains",
                             names[c], 100.0 * result.relativeBias[c], result.biasZ[c], result.biasLimit));
    }
    for (std::size_t i = 0; i < sums.tileU.size(); ++i) {
        const double z = selfNormalised(sums.tileU[i], sums.tileU2[i]);
        if (std::abs(z) > std::abs(result.largestTileZ)) {
            result.largestTileZ = z;
            result.largestTileX = int(i / sums.channels % sums.tilesX) * kBiasTile;
            result.largestTileY = int(i / sums.channels / sums.tilesX) * kBiasTile;
        }
    }
    if (std::abs(result.largestTileZ) > result.tileLimit)
        fail("statistical-region",
             fmt::format("the {}x{} pixels at ({}, {}) differ together: z = {:.3g}, beyond the {:.3g} noise explains",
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
        throw ChannelMismatchError(fmt::format("the reference {} has no variance channels for \"{}\" (variance.R, "
                                               "variance.G, variance.B: render it with \"aovs\": [\"variance\"])",
                                               referencePath, set.name));
    Channels ch{channelIndices(test, set.channels), channelIndices(reference, set.channels), {},
                channelIndices(reference, *referenceVariance)};
    StatisticalResult result;
    if (const auto testVariance = varianceChannels(test, set)) {
        ch.testVariance = channelIndices(test, *testVariance);
        result.testVariance = true;
    }
    chooseSampleRatio(test, reference, ch, options, result);

    const std::size_t channels = set.channels.size();
    result.pixels = std::uint64_t(test.width()) * std::uint64_t(test.height());
    // A pixel is an outlier when its largest |z| is beyond the per-channel Sidak level.
    const double perChannelAlpha = -std::expm1(std::log1p(-options.alpha) / double(channels));
    const double outlierZ = twoSidedNormalQuantile(perChannelAlpha);
    const double ruleLevel = options.familyLevel / 4;
    result.allowedOutliers = binomialUpperQuantile(result.pixels, options.alpha, ruleLevel);
    result.extremeLimit = ruleLevel / double(std::max<std::uint64_t>(result.pixels, 1));
    result.biasLimit = twoSidedNormalQuantile(ruleLevel / double(channels));
    result.ratios.assign(result.pixels, 0.0f);
    Sums sums(channels, test.width(), test.height());
    result.tileLimit = twoSidedNormalQuantile(ruleLevel / double(sums.tileU.size()));
    for (int y = 0; y < test.height(); ++y) {
        for (int x = 0; x < test.width(); ++x) {
            const double z = pixelLargestZ(test, reference, ch, options, result.sampleRatio, x, y, sums);
            const double p = -std::expm1(double(channels) * std::log1p(-twoSidedP(z)));
            result.ratios[std::size_t(y) * std::size_t(test.width()) + std::size_t(x)] = float(z / outlierZ);
            result.outliers += p < options.alpha;
            if (p < result.smallestP) {
                result.smallestP = p;
                result.smallestX = x;
                result.smallestY = y;
            }
        }
    }
    judge(sums, set.channels, options, result);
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

double twoSidedNormalQuantile(double p) {
    if (p >= 1) return 0;
    if (p <= 0) return INFINITY;
    // Bisection on erfc, which is monotonic: 200 halvings of [0, 40] reach double precision.
    double low = 0, high = 40;
    for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
        const double mid = 0.5 * (low + high);
        (twoSidedP(mid) > p ? low : high) = mid;
    }
    return 0.5 * (low + high);
}

}  // namespace versor
