// Distribution2D: see the header. The conditional CDFs of all rows share one flat array, so a
// large environment image costs one allocation and 8 bytes per pixel.
#include "renderer/lights/distribution_2d.h"

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/lights/piecewise_constant.h"

namespace versor {
namespace {

constexpr std::string_view kWhat = "Distribution2D";

std::size_t checkedWidth(std::span<const float> weights, std::size_t width, std::size_t height) {
    if (width == 0 || height == 0)
        throw Error(fmt::format("{}: the grid is {} x {}; both sizes must be at least 1", kWhat, width, height));
    if (weights.size() / width != height || weights.size() % width != 0)
        throw Error(fmt::format("{}: a {} x {} grid needs {} weights, got {}", kWhat, width, height, width * height,
                                weights.size()));
    return width;
}

// Builds every row's conditional CDF into `cdfs` and returns the row sums, which weight the
// marginal distribution.
std::vector<double> buildRows(std::span<const float> weights, std::size_t width, std::size_t height,
                              std::vector<double>& cdfs) {
    cdfs.resize(height * (width + 1));
    std::vector<double> rowSums(height);
    for (std::size_t y = 0; y < height; ++y) {
        const std::span<double> cdf(cdfs.data() + y * (width + 1), width + 1);
        try {
            rowSums[y] = piecewise::buildCdf(weights.subspan(y * width, width), cdf, kWhat);
        } catch (const Error&) {
            // Report the cell, not the index within its row.
            for (std::size_t x = 0; x < width; ++x) {
                const float w = weights[y * width + x];
                if (!(w >= 0.0f) || !std::isfinite(w))
                    throw Error(fmt::format(
                        "{}: weight of cell ({}, {}) is {}; weights must be finite and non-negative", kWhat, x, y, w));
            }
            throw;
        }
    }
    return rowSums;
}

}  // namespace

Distribution2D::Distribution2D(std::span<const float> weights, std::size_t width, std::size_t height)
    : m_width(checkedWidth(weights, width, height)),
      m_marginal(std::span<const double>(buildRows(weights, width, height, m_conditionalCdfs))) {}

std::span<const double> Distribution2D::rowCdf(std::size_t y) const {
    return {m_conditionalCdfs.data() + y * (m_width + 1), m_width + 1};
}

float Distribution2D::cellPdf(std::size_t x, std::size_t y) const {
    if (x >= m_width || y >= height()) return 0.0f;
    const std::span<const double> cdf = rowCdf(y);
    const double rowProbability = double(m_marginal.probability(y));
    return float(rowProbability * double(height()) * (cdf[x + 1] - cdf[x]) * double(m_width));
}

float Distribution2D::pdf(const Vec2f& p) const {
    if (!(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f)) return 0.0f;
    return cellPdf(piecewise::binOf(p.x, m_width), piecewise::binOf(p.y, height()));
}

Distribution2D::Sample Distribution2D::sample(const Vec2f& u) const {
    const Distribution1D::ContinuousSample row = m_marginal.sampleContinuous(u.y);
    const std::span<const double> cdf = rowCdf(row.index);
    const float ux = piecewise::clampUniform(u.x);
    const std::size_t x = piecewise::findInterval(cdf, ux);
    const double t = std::min(piecewise::remapInBin(cdf, x, ux), double(piecewise::kOneMinusEpsilon));
    const float px = piecewise::toFloatInBin((double(x) + t) / double(m_width), x, m_width);
    return {{px, row.x}, cellPdf(x, row.index), x, row.index};
}

}  // namespace versor
