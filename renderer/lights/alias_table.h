// Walker's alias method for choosing one of n items with given probabilities in O(1): the light
// sampler uses it to pick a light by power. Inverse-CDF sampling (Distribution1D) needs a binary
// search of ~log2(n) dependent, cache-missing loads per pick, which for 10^5-10^6 emissive
// triangles costs more than the pick is worth; the alias table reads one bin (two for an alias).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "renderer/lights/piecewise_constant.h"

namespace versor {

class AliasTable {
public:
    /// A chosen item, its probability, and what is left of the random number that chose it.
    struct Sample {
        std::size_t index = 0;
        float probability = 0.0f;
        /// Where u fell within the share of [0, 1) that chose this item, rescaled to [0, 1):
        /// uniform on [0, 1) whichever item is chosen, so it can serve as a fresh random number
        /// (stratified as u was) for sampling the item itself.
        float remainder = 0.0f;
    };

    /// Item i gets probability weights[i] / sum(weights), or 1/n if all weights are zero. Built
    /// in O(n) by Vose's method. Throws versor::Error for an empty list, more than 2^32 - 1
    /// items, or a negative or non-finite weight.
    explicit AliasTable(std::span<const double> weights);

    /// Number of items.
    std::size_t size() const { return m_bins.size(); }
    /// Sum of the weights given (0 for the uniform fallback).
    double weightSum() const { return m_weightSum; }
    /// Probability that sample() returns item i (0 for i >= size()). It is computed from the
    /// table as built, so it is the exact probability for a continuous u, not a rounded ratio.
    float probability(std::size_t i) const { return i < m_bins.size() ? m_bins[i].probability : 0.0f; }

    /// Chooses an item from u in [0, 1). Never returns a zero-weight item (unless all are zero).
    Sample sample(float u) const {
        const std::size_t n = m_bins.size();
        const double x = double(piecewise::clampUniform(u)) * double(n);
        const std::size_t i = std::min(std::size_t(x), n - 1);
        const Bin& bin = m_bins[i];
        // The in-bin fraction is uniform; below the threshold it keeps bin i, above it the alias,
        // and either part stretched back over [0, 1) is uniform again.
        // The stretch multiplies by reciprocals the constructor computed: a division here would
        // be a long wait at every shading point.
        const double fraction = x - double(i), threshold = bin.threshold;
        if (fraction < threshold) return {i, bin.probability, piecewise::toUnitFloat(fraction * bin.keepStretch)};
        return {bin.alias, m_bins[bin.alias].probability,
                piecewise::toUnitFloat((fraction - threshold) * bin.aliasStretch)};
    }

    /// One bin of the table: what sample() reads for a u that falls in it.
    struct Bin {
        float threshold = 1.0f;   // keep this bin's item when the in-bin fraction is below it
        std::uint32_t alias = 0;  // otherwise take this item
        float probability = 0.0f;
        double keepStretch = 1.0;   // 1 / threshold (0 if the threshold is 0: never kept)
        double aliasStretch = 0.0;  // 1 / (1 - threshold) (0 if it is 1: never aliased)
    };
    /// Bin i (i < size()), for code that samples several u at once the way sample() does.
    const Bin& bin(std::size_t i) const { return m_bins[i]; }

private:
    std::vector<Bin> m_bins;
    double m_weightSum = 0.0;
};

}  // namespace versor
