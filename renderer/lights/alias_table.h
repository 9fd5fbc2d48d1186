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
#include "renderer/math/lanes.h"

namespace versor {

/// An item chosen from an alias table, with its probability and the rest of the random number.
template <typename F>
struct AliasChoice {
    IntOf<F> index;
    F probability;
    F remainder;
};

/// Walker's choice from u in [0, 1), written once for one lane (F = float) and eight: `table`
/// reads the bins (binCount(), and threshold, alias, keepStretch, aliasStretch of a bin and the
/// probability of an item, each of an IntOf<F> index). The in-bin fraction is uniform; below
/// the threshold it keeps the bin's item, above it the alias, and either part stretched back
/// over [0, 1) is uniform again. The stretch multiplies by reciprocals computed with the table:
/// a division here would be a long wait at every shading point.
template <typename F, typename Table>
VERSOR_LANE_INLINE AliasChoice<F> sampleAliasTable(const Table& table, F u) {
    using D = DoubleOf<F>;
    using I = IntOf<F>;
    const std::int32_t bins = table.binCount();
    const F clamped = minimum(select(u >= 0.0f, u, F{}), splat<F>(piecewise::kOneMinusEpsilon));
    const D x = toDouble(clamped) * double(bins);
    const I bin = minimum(truncateToInt(x), splat<I>(bins - 1));
    const D fraction = x - toDouble(bin);
    const D threshold = toDouble(table.threshold(bin));
    const MaskOf<F> keep = narrowMask(fraction < threshold);
    const I chosen = select(keep, bin, table.alias(bin));
    const D stretched =
        select(keep, fraction * table.keepStretch(bin), (fraction - threshold) * table.aliasStretch(bin));
    return {chosen, table.probability(chosen), minimum(toFloat(stretched), splat<F>(piecewise::kOneMinusEpsilon))};
}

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
    /// in O(n) by Vose's method. Throws versor::Error for an empty list, more than 2^31 - 1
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
        const AliasChoice<float> c = sampleAliasTable(Reader{*this}, u);
        return {std::size_t(c.index), c.probability, c.remainder};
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
    // The table as sampleAliasTable reads it, one lane.
    struct Reader {
        const AliasTable& table;
        std::int32_t binCount() const { return std::int32_t(table.m_bins.size()); }
        float threshold(std::int32_t i) const { return table.m_bins[std::size_t(i)].threshold; }
        std::int32_t alias(std::int32_t i) const { return std::int32_t(table.m_bins[std::size_t(i)].alias); }
        double keepStretch(std::int32_t i) const { return table.m_bins[std::size_t(i)].keepStretch; }
        double aliasStretch(std::int32_t i) const { return table.m_bins[std::size_t(i)].aliasStretch; }
        float probability(std::int32_t i) const { return table.m_bins[std::size_t(i)].probability; }
    };

    std::vector<Bin> m_bins;
    double m_weightSum = 0.0;
};

}  // namespace versor
