#include "renderer/denoise/window_regression.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "renderer/denoise/vector_clones.h"

namespace versor {

namespace {

// The sum of a[i] * b[i] over `count` (a multiple of 8) values: eight running sums, then a
// fixed tree, so the order of additions does not depend on vectorisation.
VERSOR_VECTOR_CLONES float laneDot(const float* a, const float* b, int count) {
    float lanes[8] = {};
    for (int i = 0; i < count; i += 8)
        for (int l = 0; l < 8; ++l) lanes[l] += a[i + l] * b[i + l];
    return ((lanes[0] + lanes[4]) + (lanes[2] + lanes[6])) + ((lanes[1] + lanes[5]) + (lanes[3] + lanes[7]));
}

// Solves A beta = b (n x n, symmetric, 3 right-hand sides) as the file comment says; writes 0
// for a dropped regressor.
void solveScaled(double a[kMaxRegressors][kMaxRegressors], double b[kMaxRegressors][3], int n,
                 std::array<std::array<float, 3>, kMaxRegressors>& beta) {
    double scale[kMaxRegressors];
    for (int i = 0; i < n; ++i) scale[i] = a[i][i] > 0.0 ? 1.0 / std::sqrt(a[i][i]) : 0.0;
    double l[kMaxRegressors][kMaxRegressors] = {};
    bool dropped[kMaxRegressors] = {};
    for (int j = 0; j < n; ++j) {
        double diagonal = scale[j] * scale[j] * a[j][j] + (j > 0 ? kRidge : 0.0);
        for (int k = 0; k < j; ++k) diagonal -= l[j][k] * l[j][k];
        // A regressor without variation, or one the others already explain to 1e-9.
        if (scale[j] == 0.0 || !(diagonal > 1e-9)) {
            dropped[j] = true;
            for (int k = 0; k < j; ++k) l[j][k] = 0.0;
            l[j][j] = 1.0;
            continue;
        }
        l[j][j] = std::sqrt(diagonal);
        for (int i = j + 1; i < n; ++i) {
            double value = scale[i] * a[i][j] * scale[j];
            for (int k = 0; k < j; ++k) value -= l[i][k] * l[j][k];
            l[i][j] = value / l[j][j];
        }
    }
    for (int c = 0; c < 3; ++c) {
        double z[kMaxRegressors];
        for (int j = 0; j < n; ++j) {
            double value = scale[j] * b[j][c];
            for (int k = 0; k < j; ++k) value -= l[j][k] * z[k];
            z[j] = dropped[j] ? 0.0 : value / l[j][j];
        }
        for (int j = n - 1; j >= 0; --j) {
            double value = z[j];
            for (int k = j + 1; k < n; ++k) value -= l[k][j] * z[k];
            z[j] = dropped[j] ? 0.0 : value / l[j][j];
            beta[j][c] = static_cast<float>(z[j] * scale[j]);
        }
    }
}

}  // namespace

PredictionSums::PredictionSums(std::size_t pixels) : weight(pixels, 0.0f) {
    for (Plane& plane : sum) plane.assign(pixels, 0.0f);
}

void WindowRegression::gather(const RgbPlanes& colour, const std::vector<Plane>& features, int width, int height, int x,
                              int y, int windowRadius) {
    assert(features.size() <= std::size_t(kMaxDenoiseFeatures));
    const int side = 2 * windowRadius + 1;
    const std::size_t capacity = std::size_t(side) * std::size_t(side) + kLanes;
    m_regressors = 3 + int(features.size());
    m_offset.resize(capacity);
    m_pixel.resize(capacity);
    m_weight.resize(capacity);
    m_prediction.resize(capacity);
    for (int i = 0; i < m_regressors; ++i) {
        m_x[i].resize(capacity);
        m_weightedX[i].resize(capacity);
    }
    for (auto& column : m_y) column.resize(capacity);

    const std::size_t centre = std::size_t(y) * std::size_t(width) + std::size_t(x);
    int row = 0;
    for (int py = std::max(0, y - windowRadius); py <= std::min(height - 1, y + windowRadius); ++py) {
        for (int px = std::max(0, x - windowRadius); px <= std::min(width - 1, x + windowRadius); ++px, ++row) {
            const std::size_t pixel = std::size_t(py) * std::size_t(width) + std::size_t(px);
            m_offset[row] = (py - y + windowRadius) * side + (px - x + windowRadius);
            m_pixel[row] = pixel;
            m_x[0][row] = 1.0f;
            m_x[1][row] = float(px - x);
            m_x[2][row] = float(py - y);
            for (std::size_t f = 0; f < features.size(); ++f)
                m_x[3 + f][row] = features[f][pixel] - features[f][centre];
            for (int c = 0; c < 3; ++c) m_y[c][row] = colour[c][pixel] - colour[c][centre];
        }
    }
    m_rows = row;
    m_paddedRows = (row + kLanes - 1) / kLanes * kLanes;
    for (; row < m_paddedRows; ++row) {
        for (int i = 0; i < m_regressors; ++i) m_x[i][row] = 0.0f;
        for (auto& column : m_y) column[row] = 0.0f;
        m_weight[row] = 0.0f;
    }
}

WindowRegression::Coefficients WindowRegression::fit(const std::vector<float>& offsetWeights) {
    for (int row = 0; row < m_rows; ++row) m_weight[row] = offsetWeights[std::size_t(m_offset[row])];
    for (int i = 0; i < m_regressors; ++i)
        for (int row = 0; row < m_paddedRows; ++row) m_weightedX[i][row] = m_weight[row] * m_x[i][row];
    double a[kMaxRegressors][kMaxRegressors];
    double b[kMaxRegressors][3];
    for (int i = 0; i < m_regressors; ++i) {
        for (int j = 0; j <= i; ++j) a[i][j] = a[j][i] = laneDot(m_weightedX[i].data(), m_x[j].data(), m_paddedRows);
        for (int c = 0; c < 3; ++c) b[i][c] = laneDot(m_weightedX[i].data(), m_y[c].data(), m_paddedRows);
    }
    Coefficients beta{};
    solveScaled(a, b, m_regressors, beta);
    return beta;
}

VERSOR_VECTOR_CLONES void WindowRegression::fitAndSpread(const std::vector<float>& offsetWeights,
                                                         PredictionSums& sums) {
    const Coefficients beta = fit(offsetWeights);
    for (int c = 0; c < 3; ++c) {
        // The rows' weighted predictions less their colours, a regressor at a time (a loop over
        // contiguous rows, which vectorises), then added to their pixels.
        float* __restrict prediction = m_prediction.data();
        for (int row = 0; row < m_paddedRows; ++row) prediction[row] = 0.0f;
        for (int i = 0; i < m_regressors; ++i) {
            const float b = beta[i][c];
            const float* __restrict x = m_x[i].data();
            for (int row = 0; row < m_paddedRows; ++row) prediction[row] += b * x[row];
        }
        const float* __restrict y = m_y[c].data();
        const float* __restrict weight = m_weight.data();
        for (int row = 0; row < m_paddedRows; ++row) prediction[row] = weight[row] * (prediction[row] - y[row]);
        float* __restrict sum = sums.sum[c].data();
        for (int row = 0; row < m_rows; ++row) sum[m_pixel[row]] += prediction[row];
    }
    for (int row = 0; row < m_rows; ++row) sums.weight[m_pixel[row]] += m_weight[row];
}

std::array<float, 3> WindowRegression::fitAtCentre(const std::vector<float>& offsetWeights) {
    const Coefficients beta = fit(offsetWeights);
    return {beta[0][0], beta[0][1], beta[0][2]};
}

}  // namespace versor
