#include "renderer/denoise/window_regression.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

#include "renderer/denoise/vector_clones.h"

namespace versor {

namespace {

// Eight floats that GCC and Clang add and multiply lane by lane (one AVX register, or two SSE
// ones in the baseline clone): written out, because the auto-vectoriser interleaves the loops
// below into shuffles.
typedef float Lanes __attribute__((vector_size(32)));

// (Lanes go by reference: passing them by value would differ between the clones' ABIs.)
inline void loadLanes(Lanes& lanes, const float* from) { std::memcpy(&lanes, from, sizeof lanes); }

inline void storeLanes(float* to, const Lanes& lanes) { std::memcpy(to, &lanes, sizeof lanes); }

// The fixed tree that sums a dot product's eight lanes.
inline float laneSum(const Lanes& lanes) {
    return ((lanes[0] + lanes[4]) + (lanes[2] + lanes[6])) + ((lanes[1] + lanes[5]) + (lanes[3] + lanes[7]));
}

// The sums of (weight[i] * a[i]) * bs[k][i] over `count` (a multiple of 8) values, for k < 4, into out[k]:
// per sum eight running sums, then a fixed tree, so the order of additions does not depend on
// vectorisation or on which sums are computed together. Four at a time, so that the additions
// of one sum wait for each other while the other three's run.
VERSOR_VECTOR_CLONES void laneDotsOfFour(const float* weight, const float* a, const float* const* bs, int count,
                                         float* out) {
    Lanes sum0 = {}, sum1 = {}, sum2 = {}, sum3 = {};
    for (int i = 0; i < count; i += 8) {
        Lanes w, x, b0, b1, b2, b3;
        loadLanes(w, weight + i);
        loadLanes(x, a + i);
        x *= w;
        loadLanes(b0, bs[0] + i);
        loadLanes(b1, bs[1] + i);
        loadLanes(b2, bs[2] + i);
        loadLanes(b3, bs[3] + i);
        sum0 += x * b0;
        sum1 += x * b1;
        sum2 += x * b2;
        sum3 += x * b3;
    }
    out[0] = laneSum(sum0);
    out[1] = laneSum(sum1);
    out[2] = laneSum(sum2);
    out[3] = laneSum(sum3);
}

// The sums of (weight[i] * a[i]) * bs[k][i] for every k < n, four at a time (the last four
// padded with repeats of the last b).
void laneDots(const float* weight, const float* a, const float* const* bs, int n, int count, float* out) {
    for (int k = 0; k < n; k += 4) {
        const float* group[4];
        float sums[4];
        for (int g = 0; g < 4; ++g) group[g] = bs[std::min(k + g, n - 1)];
        laneDotsOfFour(weight, a, group, count, sums);
        for (int g = 0; g < 4 && k + g < n; ++g) out[k + g] = sums[g];
    }
}

// prediction[c][row] = weight[row] * (sum over i of beta[i][c] * x[i][row] - y[c][row]), the
// terms added from i = 0 on, for `count` (a multiple of 8) rows.
VERSOR_VECTOR_CLONES void weightedResiduals(const std::array<std::array<float, 3>, kMaxRegressors>& beta,
                                            const std::array<std::vector<float>, kMaxRegressors>& x,
                                            const std::array<std::vector<float>, 3>& y, const float* weight,
                                            int regressors, int count, std::array<std::vector<float>, 3>& prediction) {
    for (int row = 0; row < count; row += 8) {
        Lanes sum[3] = {};
        for (int i = 0; i < regressors; ++i) {
            Lanes xi;
            loadLanes(xi, x[i].data() + row);
            for (int c = 0; c < 3; ++c) sum[c] += beta[i][c] * xi;
        }
        Lanes w;
        loadLanes(w, weight + row);
        for (int c = 0; c < 3; ++c) {
            Lanes yc;
            loadLanes(yc, y[c].data() + row);
            storeLanes(prediction[c].data() + row, w * (sum[c] - yc));
        }
    }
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
    // The three right-hand sides a step at a time, so that their chains of divisions overlap.
    double z[3][kMaxRegressors];
    for (int j = 0; j < n; ++j) {
        for (int c = 0; c < 3; ++c) {
            double value = scale[j] * b[j][c];
            for (int k = 0; k < j; ++k) value -= l[j][k] * z[c][k];
            z[c][j] = dropped[j] ? 0.0 : value / l[j][j];
        }
    }
    for (int j = n - 1; j >= 0; --j) {
        for (int c = 0; c < 3; ++c) {
            double value = z[c][j];
            for (int k = j + 1; k < n; ++k) value -= l[k][j] * z[c][k];
            z[c][j] = dropped[j] ? 0.0 : value / l[j][j];
            beta[j][c] = static_cast<float>(z[c][j] * scale[j]);
        }
    }
}

}  // namespace

void WindowRegression::gather(const RgbPlanes& colour, const std::vector<Plane>& features, int width, int height, int x,
                              int y, int windowRadius) {
    assert(features.size() <= std::size_t(kMaxDenoiseFeatures));
    m_side = 2 * windowRadius + 1;
    const std::size_t capacity = std::size_t(m_side) * std::size_t(m_side) + kLanes;
    m_regressors = 3 + int(features.size());
    m_weight.resize(capacity);
    for (int i = 0; i < m_regressors; ++i) m_x[i].resize(capacity);
    for (auto& column : m_y) column.resize(capacity);
    for (auto& column : m_prediction) column.resize(capacity);

    m_imageWidth = width;
    m_x0 = std::max(0, x - windowRadius);
    m_y0 = std::max(0, y - windowRadius);
    m_columns = std::min(width - 1, x + windowRadius) + 1 - m_x0;
    m_windowRows = std::min(height - 1, y + windowRadius) + 1 - m_y0;
    m_firstOffset = (m_y0 - y + windowRadius) * m_side + (m_x0 - x + windowRadius);
    m_rows = m_columns * m_windowRows;
    m_paddedRows = (m_rows + kLanes - 1) / kLanes * kLanes;

    // Column by column of the regression, window row by window row: contiguous runs.
    const std::size_t centre = std::size_t(y) * std::size_t(width) + std::size_t(x);
    auto fill = [&](std::vector<float>& out, const Plane& plane) {
        const float centreValue = plane[centre];
        float* __restrict to = out.data();
        for (int r = 0; r < m_windowRows; ++r) {
            const float* __restrict from = plane.data() + std::size_t(m_y0 + r) * std::size_t(width) + m_x0;
            for (int k = 0; k < m_columns; ++k) to[r * m_columns + k] = from[k] - centreValue;
        }
    };
    for (int r = 0, row = 0; r < m_windowRows; ++r) {
        for (int k = 0; k < m_columns; ++k, ++row) {
            m_x[0][row] = 1.0f;
            m_x[1][row] = float(m_x0 + k - x);
            m_x[2][row] = float(m_y0 + r - y);
        }
    }
    for (std::size_t f = 0; f < features.size(); ++f) fill(m_x[3 + f], features[f]);
    for (int c = 0; c < 3; ++c) fill(m_y[c], colour[c]);
    for (int row = m_rows; row < m_paddedRows; ++row) {
        for (int i = 0; i < m_regressors; ++i) m_x[i][row] = 0.0f;
        for (auto& column : m_y) column[row] = 0.0f;
        m_weight[row] = 0.0f;
    }
}

WindowRegression::Coefficients WindowRegression::fit(const std::vector<float>& offsetWeights) {
    for (int r = 0; r < m_windowRows; ++r)
        std::copy_n(offsetWeights.data() + m_firstOffset + r * m_side, m_columns, m_weight.data() + r * m_columns);
    // Row i of the normal equations, a[i][0..i] and b[i][0..2], in one pass over x_i.
    double a[kMaxRegressors][kMaxRegressors];
    double b[kMaxRegressors][3];
    for (int i = 0; i < m_regressors; ++i) {
        const float* others[kMaxRegressors + 3];
        float sums[kMaxRegressors + 3];
        for (int j = 0; j <= i; ++j) others[j] = m_x[j].data();
        for (int c = 0; c < 3; ++c) others[i + 1 + c] = m_y[c].data();
        laneDots(m_weight.data(), m_x[i].data(), others, i + 4, m_paddedRows, sums);
        for (int j = 0; j <= i; ++j) a[i][j] = a[j][i] = sums[j];
        for (int c = 0; c < 3; ++c) b[i][c] = sums[i + 1 + c];
    }
    Coefficients beta{};
    solveScaled(a, b, m_regressors, beta);
    return beta;
}

void WindowRegression::fitAndSpread(const std::vector<float>& offsetWeights, PredictionSums& sums) {
    const Coefficients beta = fit(offsetWeights);
    // The rows' weighted predictions less their colours, then added to their pixels a window
    // row at a time.
    weightedResiduals(beta, m_x, m_y, m_weight.data(), m_regressors, m_paddedRows, m_prediction);
    for (int r = 0; r < m_windowRows; ++r) {
        const std::size_t first = std::size_t(m_y0 + r) * std::size_t(m_imageWidth) + std::size_t(m_x0);
        const int row = r * m_columns;
        for (int c = 0; c < 3; ++c) {
            float* __restrict sum = sums.sum[c].data() + first;
            const float* __restrict prediction = m_prediction[c].data() + row;
            for (int k = 0; k < m_columns; ++k) sum[k] += prediction[k];
        }
        float* __restrict weight = sums.weight.data() + first;
        const float* __restrict own = m_weight.data() + row;
        for (int k = 0; k < m_columns; ++k) weight[k] += own[k];
    }
}

std::array<float, 3> WindowRegression::fitAtCentre(const std::vector<float>& offsetWeights) {
    const Coefficients beta = fit(offsetWeights);
    return {beta[0][0], beta[0][1], beta[0][2]};
}

}  // namespace versor
