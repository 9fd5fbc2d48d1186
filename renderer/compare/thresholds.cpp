#include "renderer/compare/thresholds.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "renderer/core/plural.h"

namespace versor {

namespace {

// idiff's relative difference is against the mean magnitude; 0 where both values are 0.
bool isOver(float test, float reference, double absolute, double relative) {
    if (isNonFiniteMismatch(test, reference)) return true;
    if (isSameNonFinite(test, reference)) return false;
    return std::abs(double(test) - double(reference)) > allowedDifference(test, reference, absolute, relative);
}

std::string percent(std::uint64_t count, std::uint64_t pixels) {
    return fmt::format("{:.3g}%", pixels ? 100.0 * double(count) / double(pixels) : 0.0);
}

std::string where(const ImageMetrics& m) { return fmt::format("({}, {}, {})", m.maxX, m.maxY, m.maxChannel); }

void add(SetVerdict& verdict, Verdict level, std::string metric, std::string text) {
    verdict.verdict = std::max(verdict.verdict, level);
    verdict.findings.push_back({level, std::move(metric), std::move(text)});
}

std::string overText(std::uint64_t count, std::uint64_t pixels, const char* kind, double absolute, double relative,
                     double allowedPercent) {
    return fmt::format("{} ({}) over the {} threshold {:g}{}, {:g}% allowed", plural(count, "pixel"),
                       percent(count, pixels), kind, absolute,
                       relative > 0 ? fmt::format(" and {:g} relative", relative) : "", allowedPercent);
}

}  // namespace

std::string_view verdictName(Verdict verdict) {
    switch (verdict) {
        case Verdict::Match: return "match";
        case Verdict::Warning: return "warning";
        case Verdict::Failure: return "failure";
    }
    return "failure";
}

double allowedDifference(float test, float reference, double absolute, double relative) {
    const double meanMagnitude = 0.5 * (std::abs(double(test)) + std::abs(double(reference)));
    return std::max(absolute, relative * meanMagnitude);
}

ThresholdCounts countOverThresholds(const Image& test, const Image& reference, std::span<const int> testChannels,
                                    std::span<const int> referenceChannels, const Thresholds& thresholds) {
    ThresholdCounts counts;
    counts.pixels = std::uint64_t(test.width()) * std::uint64_t(test.height());
    for (int y = 0; y < test.height(); ++y) {
        for (int x = 0; x < test.width(); ++x) {
            bool failed = false, warned = false;
            for (std::size_t c = 0; c < testChannels.size(); ++c) {
                const float t = test.at(x, y, testChannels[c]);
                const float r = reference.at(x, y, referenceChannels[c]);
                failed = failed || isOver(t, r, thresholds.fail, thresholds.failRelative);
                warned = warned || isOver(t, r, thresholds.warn, thresholds.warnRelative);
            }
            counts.failPixels += failed;
            counts.warnPixels += warned;
        }
    }
    return counts;
}

std::vector<float> differenceRatios(const Image& test, const Image& reference, std::span<const int> testChannels,
                                    std::span<const int> referenceChannels, double absolute, double relative) {
    std::vector<float> ratios(std::size_t(test.width()) * std::size_t(test.height()), 0.0f);
    for (int y = 0; y < test.height(); ++y) {
        for (int x = 0; x < test.width(); ++x) {
            double largest = 0;
            for (std::size_t c = 0; c < testChannels.size(); ++c) {
                const float t = test.at(x, y, testChannels[c]);
                const float r = reference.at(x, y, referenceChannels[c]);
                if (isSameNonFinite(t, r)) continue;
                const double difference = isNonFiniteMismatch(t, r) ? INFINITY : std::abs(double(t) - double(r));
                if (difference == 0) continue;
                const double allowed = allowedDifference(t, r, absolute, relative);
                largest = std::max(largest, allowed > 0 ? difference / allowed : INFINITY);
            }
            ratios[std::size_t(y) * std::size_t(test.width()) + std::size_t(x)] = float(largest);
        }
    }
    return ratios;
}

SetVerdict judgeThresholds(const ImageMetrics& metrics, const ThresholdCounts& counts, const Thresholds& thresholds) {
    SetVerdict verdict;
    const double pixels = double(counts.pixels);
    // Failures: nothing fails while the failing pixels are within allowFailures (idiff's rule).
    if (counts.failPixels > thresholds.allowFailures) {
        if (double(counts.failPixels) > thresholds.failPercent / 100.0 * pixels)
            add(verdict, Verdict::Failure, "fail",
                overText(counts.failPixels, counts.pixels, "fail", thresholds.fail, thresholds.failRelative,
                         thresholds.failPercent));
        if (metrics.maxAbsoluteError > thresholds.hardFail)
            add(verdict, Verdict::Failure, "hard-fail",
                fmt::format("max error {:g} at {} is over the hard-fail limit {:g}", metrics.maxAbsoluteError,
                            where(metrics), thresholds.hardFail));
    }
    if (thresholds.failRelativeMse && metrics.relativeMse > *thresholds.failRelativeMse)
        add(verdict, Verdict::Failure, "fail-relmse",
            fmt::format("relative MSE {:.4g} is over the fail limit {:g}", metrics.relativeMse,
                        *thresholds.failRelativeMse));
    if (verdict.verdict == Verdict::Failure) return verdict;
    // Warnings are always judged (unlike idiff, see the file comment).
    if (double(counts.warnPixels) > thresholds.warnPercent / 100.0 * pixels)
        add(verdict, Verdict::Warning, "warn",
            overText(counts.warnPixels, counts.pixels, "warn", thresholds.warn, thresholds.warnRelative,
                     thresholds.warnPercent));
    if (metrics.maxAbsoluteError > thresholds.hardWarn)
        add(verdict, Verdict::Warning, "hard-warn",
            fmt::format("max error {:g} at {} is over the hard-warn limit {:g}", metrics.maxAbsoluteError,
                        where(metrics), thresholds.hardWarn));
    if (thresholds.warnRelativeMse && metrics.relativeMse > *thresholds.warnRelativeMse)
        add(verdict, Verdict::Warning, "warn-relmse",
            fmt::format("relative MSE {:.4g} is over the warn limit {:g}", metrics.relativeMse,
                        *thresholds.warnRelativeMse));
    return verdict;
}

}  // namespace versor
