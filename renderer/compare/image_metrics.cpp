#include "renderer/compare/image_metrics.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

ImageMetrics compareImages(const Image& test, const Image& reference, std::span<const std::string> channels) {
    if (test.width() != reference.width() || test.height() != reference.height())
        throw Error(fmt::format("the images differ in size: {}x{} against the reference's {}x{}", test.width(), test.height(),
                                reference.width(), reference.height()));
    std::vector<int> testChannels, referenceChannels;
    for (const std::string& name : channels) {
        testChannels.push_back(test.channelIndex(name));
        referenceChannels.push_back(reference.channelIndex(name));
    }
    // Sums in double, in a fixed order: the metrics are as deterministic as the images.
    double sumAbs = 0, sumSquare = 0, sumRelative = 0, maxAbs = 0, sumTest = 0, sumReference = 0;
    for (int y = 0; y < test.height(); ++y) {
        for (int x = 0; x < test.width(); ++x) {
            for (std::size_t c = 0; c < channels.size(); ++c) {
                const double t = test.at(x, y, testChannels[c]);
                const double r = reference.at(x, y, referenceChannels[c]);
                const double d = t - r;
                sumAbs += std::abs(d);
                sumSquare += d * d;
                sumRelative += d * d / (r * r + kRelativeMseEpsilon);
                maxAbs = std::max(maxAbs, std::abs(d));
                sumTest += t;
                sumReference += r;
            }
        }
    }
    const double count = double(test.width()) * double(test.height()) * double(channels.size());
    ImageMetrics metrics;
    if (count == 0) return metrics;
    const double mse = sumSquare / count;
    metrics.meanAbsoluteError = sumAbs / count;
    metrics.rootMeanSquareError = std::sqrt(mse);
    metrics.psnr = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
    metrics.relativeMse = sumRelative / count;
    metrics.maxAbsoluteError = maxAbs;
    metrics.meanRelativeBias = sumReference != 0 ? sumTest / sumReference - 1.0 : (sumTest == 0 ? 0.0 : 1.0);
    return metrics;
}

}  // namespace versor
