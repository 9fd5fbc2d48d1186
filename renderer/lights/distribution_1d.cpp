// Distribution1D: see the header. The CDF lives in double precision so that bins many orders of
// magnitude below the total keep a positive, accurate width.
#include "renderer/lights/distribution_1d.h"

#include "renderer/lights/piecewise_constant.h"

namespace versor {

Distribution1D::Distribution1D(std::span<const float> weights) : m_cdf(weights.size() + 1) {
    m_weightSum = piecewise::buildCdf(weights, std::span<double>(m_cdf), "Distribution1D");
}

Distribution1D::Distribution1D(std::span<const double> weights) : m_cdf(weights.size() + 1) {
    m_weightSum = piecewise::buildCdf(weights, std::span<double>(m_cdf), "Distribution1D");
}

float Distribution1D::probability(std::size_t i) const {
    if (i >= size()) return 0.0f;
    return float(m_cdf[i + 1] - m_cdf[i]);
}

float Distribution1D::pdf(float x) const {
    if (!(x >= 0.0f && x < 1.0f)) return 0.0f;
    const std::size_t n = size();
    const std::size_t i = piecewise::binOf(x, n);
    return float((m_cdf[i + 1] - m_cdf[i]) * double(n));
}

Distribution1D::ContinuousSample Distribution1D::sampleContinuous(float u) const {
    u = piecewise::clampUniform(u);
    const std::size_t n = size();
    const std::size_t i = piecewise::findInterval(m_cdf, u);
    const double t = std::min(piecewise::remapInBin(m_cdf, i, u), double(piecewise::kOneMinusEpsilon));
    return {piecewise::toFloatInBin((double(i) + t) / double(n), i, n), float((m_cdf[i + 1] - m_cdf[i]) * double(n)),
            i};
}

Distribution1D::DiscreteSample Distribution1D::sampleDiscrete(float u) const {
    u = piecewise::clampUniform(u);
    const std::size_t i = piecewise::findInterval(m_cdf, u);
    return {i, float(m_cdf[i + 1] - m_cdf[i]), piecewise::toUnitFloat(piecewise::remapInBin(m_cdf, i, u))};
}

}  // namespace versor
