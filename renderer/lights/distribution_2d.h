// A piecewise-constant distribution over the unit square split into width x height cells, for
// importance sampling images. Sampled as a marginal distribution over rows (the second
// coordinate) followed by the conditional distribution over the columns of the chosen row.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "renderer/lights/distribution_1d.h"
#include "renderer/math/vec2.h"

namespace versor {

class Distribution2D {
public:
    /// A sample: a point of [0, 1)^2, its density, and its cell (column x, row y).
    struct Sample {
        Vec2f point;
        float pdf = 0.0f;
        std::size_t x = 0, y = 0;
    };

    /// Cell (x, y) covers [x/width, (x+1)/width) x [y/height, (y+1)/height) and gets probability
    /// weights[y * width + x] / sum(weights). Throws versor::Error if width or height is 0, if
    /// weights.size() != width * height, or for a negative or non-finite weight. All-zero
    /// weights give the uniform distribution; an all-zero row is never chosen otherwise.
    Distribution2D(std::span<const float> weights, std::size_t width, std::size_t height);

    /// Number of columns (cells along the first coordinate).
    std::size_t width() const { return m_width; }
    /// Number of rows (cells along the second coordinate).
    std::size_t height() const { return m_marginal.size(); }
    /// Sum of all weights (0 for the uniform fallback).
    double weightSum() const { return m_marginal.weightSum(); }

    /// Density over the unit square on cell (x, y): width * height * its probability.
    float cellPdf(std::size_t x, std::size_t y) const;
    /// Density over the unit square at p; 0 outside [0, 1)^2.
    float pdf(const Vec2f& p) const;

    /// Sample from u in [0, 1)^2: u.y chooses the row, u.x the column within it. The reported
    /// density is cellPdf of the returned cell, exactly.
    Sample sample(const Vec2f& u) const;

private:
    std::span<const double> rowCdf(std::size_t y) const;

    // Declaration order matters: the constructor fills m_conditionalCdfs while it computes the
    // row sums that initialize m_marginal.
    std::size_t m_width = 0;
    std::vector<double> m_conditionalCdfs;  // height rows of width + 1 entries
    Distribution1D m_marginal;              // over rows, weighted by row sums
};

}  // namespace versor
