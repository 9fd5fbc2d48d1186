#include "renderer/compare/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

bool isSameNonFinite(float test, float reference) {
    if (std::isnan(test) && std::isnan(reference)) return true;
    return std::isinf(test) && test == reference;
}

bool isNonFiniteMismatch(float test, float reference) {
    return !(std::isfinite(test) && std::isfinite(reference)) && !isSameNonFinite(test, reference);
}

std::vector<int> channelIndices(const Image& image, std::span<const std::string> channels) {
    std::vector<int> indices;
    for (const std::string& name : channels) indices.push_back(image.channelIndex(name));
    return indices;
}

ImageMetrics compareImages(const Image& test, const Image& reference, std::span<const std::string> channels) {
    if (test.width() != reference.width() || test.height() != reference.height())
        throw Error(fmt::format("the images differ in size: {}x{} against the reference's {}x{}", test.width(),
                                test.height(), reference.width(), reference.height()));
    const std::vector<int> testChannels = channelIndices(test, channels);
    const std::vector<int> referenceChannels = channelIndices(reference, channels);
    ImageMetrics metrics;
    // Sums in double, in a fixed order: the metrics are as deterministic as the images.
    double sumAbs = 0, sumSquare = 0, sumRelative = 0, sumTest = 0, sumReference = 0, peak = 1;
    for (int y = 0; y < test.height(); ++y) {
        for (int x = 0; x < test.width(); ++x) {
            for (std::size_t c = 0; c < channels.size(); ++c) {
                const float tf = test.at(x, y, testChannels[c]);
                const float rf = reference.at(x, y, referenceChannels[c]);
                double error;
                if (isNonFiniteMismatch(tf, rf)) {
                    ++metrics.nonFiniteMismatches;
                    error = std::numeric_limits<double>::infinity();
                } else if (isSameNonFinite(tf, rf)) {
                    continue;
                } else {
                    const double t = tf, r = rf;
                    const double d = t - r;
                    error = std::abs(d);
                    sumAbs += error;
                    sumSquare += d * d;
                    sumRelative += d * d / (r * r + kRelativeMseEpsilon);
                    sumTest += t;
                    sumReference += r;
                    peak = std::max({peak, std::abs(t), std::abs(r)});
                }
                if (error > metrics.maxAbsoluteError) {
                    metrics.maxAbsoluteError = error;
                    metrics.maxX = x;
                    metrics.maxY = y;
                    metrics.maxChannel = channels[c];
                }
            }
        }
    }
    const double count = double(test.width()) * double(test.height()) * double(channels.size());
    if (count == 0) return metrics;
    const double mse = sumSquare / count;
    metrics.meanAbsoluteError = sumAbs / count;
    metrics.rootMeanSquareError = std::sqrt(mse);
    metrics.psnr =
        mse > 0 ? 20.0 * std::log10(peak / metrics.rootMeanSquareError) : std::numeric_limits<double>::infinity();
    metrics.relativeMse = sumRelative / count;
    metrics.meanRelativeBias = sumReference != 0 ? sumTest / sumReference - 1.0 : (sumTest == 0 ? 0.0 : 1.0);
    return metrics;
}

}  // namespace versor
