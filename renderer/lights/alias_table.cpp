// AliasTable: Vose's O(n) construction ("A Linear Algorithm for Generating Random Numbers with
// a Given Distribution", 1991), with the probabilities recomputed from the finished table.
#include "renderer/lights/alias_table.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

double checkedSum(std::span<const double> weights) {
    if (weights.empty()) throw Error("AliasTable: no weights given (at least one is needed)");
    if (weights.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
        throw Error(fmt::format("AliasTable: {} items is more than the 2^31 - 1 supported", weights.size()));
    double sum = 0.0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
        if (!(weights[i] >= 0.0) || !std::isfinite(weights[i]))
            throw Error(
                fmt::format("AliasTable: weight {} is {}; weights must be finite and non-negative", i, weights[i]));
        sum += weights[i];
    }
    if (!std::isfinite(sum)) throw Error("AliasTable: the weights sum to infinity");
    return sum;
}

}  // namespace

AliasTable::AliasTable(std::span<const double> weights) : m_weightSum(checkedSum(weights)) {
    const std::size_t n = weights.size();
    m_bins.resize(n);
    for (std::size_t i = 0; i < n; ++i) m_bins[i].alias = std::uint32_t(i);

    if (m_weightSum > 0.0) {
        // Scaled so the mean is 1: a bin below 1 ("small") is topped up by a bin above ("large").
        std::vector<double> scaled(n);
        std::vector<std::uint32_t> small, large;
        for (std::size_t i = 0; i < n; ++i) {
            scaled[i] = weights[i] / m_weightSum * double(n);
            (scaled[i] < 1.0 ? small : large).push_back(std::uint32_t(i));
        }
        while (!small.empty() && !large.empty()) {
            const std::uint32_t s = small.back(), l = large.back();
            small.pop_back();
            m_bins[s].threshold = float(scaled[s]);
            m_bins[s].alias = l;
            // (a + b) - 1 rather than a - (1 - b): Vose's ordering loses less to cancellation.
            scaled[l] = (scaled[l] + scaled[s]) - 1.0;
            if (scaled[l] < 1.0) {
                large.pop_back();
                small.push_back(l);
            }
        }
        // What remains has scaled weight 1 up to rounding, and keeps its whole bin (threshold 1).
    }

    // The probability each item really has in this table: its own bin's share plus the shares
    // other bins alias to it. Rounding the thresholds to float is thereby accounted for exactly.
    std::vector<double> mass(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = double(m_bins[i].threshold);
        mass[i] += t;
        mass[m_bins[i].alias] += 1.0 - t;
    }
    for (std::size_t i = 0; i < n; ++i) m_bins[i].probability = float(mass[i] / double(n));
    for (Bin& bin : m_bins) {
        const double t = double(bin.threshold);
        bin.keepStretch = t > 0.0 ? 1.0 / t : 0.0;
        bin.aliasStretch = t < 1.0 ? 1.0 / (1.0 - t) : 0.0;
    }
}

}  // namespace versor
