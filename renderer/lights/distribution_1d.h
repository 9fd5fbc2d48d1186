// A piecewise-constant distribution over n bins: discrete sampling of a bin index and
// continuous sampling of [0, 1) (bin i covers [i/n, (i+1)/n)), both by inverting the CDF.
// Building is O(n), sampling O(log n), probabilities and densities O(1).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace versor {

class Distribution1D {
public:
    /// A continuous sample: x in [0, 1), its density and the bin it fell in.
    struct ContinuousSample {
        float x = 0.0f;
        float pdf = 0.0f;
        std::size_t index = 0;
    };

    /// A discrete sample: the bin, its probability, and where u fell inside the bin rescaled to
    /// [0, 1), which is again uniform and independent of the choice (so one sample dimension can
    /// serve two decisions).
    struct DiscreteSample {
        std::size_t index = 0;
        float probability = 0.0f;
        float remapped = 0.0f;
    };

    /// Bin i gets probability weights[i] / sum(weights). Weights must be finite and non-negative
    /// and there must be at least one; otherwise throws versor::Error naming the bad weight. If
    /// all weights are zero the distribution is uniform (weightSum() == 0 tells the caller).
    explicit Distribution1D(std::span<const float> weights);
    /// As above, for weights computed in double precision.
    explicit Distribution1D(std::span<const double> weights);

    /// Number of bins.
    std::size_t size() const { return m_cdf.size() - 1; }
    /// Sum of the weights given (0 for the uniform fallback). Times 1/n it is the integral of
    /// the step function over [0, 1).
    double weightSum() const { return m_weightSum; }

    /// Probability of bin i (0 for i >= size()).
    float probability(std::size_t i) const;
    /// Density over [0, 1) at x: n * probability(bin of x); 0 outside [0, 1).
    float pdf(float x) const;

    /// Inverse-CDF sample of [0, 1) from u in [0, 1). Never lands in a zero-weight bin.
    ContinuousSample sampleContinuous(float u) const;
    /// Inverse-CDF sample of a bin from u in [0, 1). Never returns a zero-weight bin.
    DiscreteSample sampleDiscrete(float u) const;

private:
    std::vector<double> m_cdf;  // n + 1 entries, m_cdf[0] = 0, m_cdf[n] = 1
    double m_weightSum = 0.0;
};

}  // namespace versor
