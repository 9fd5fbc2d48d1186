// One weighted first-order regression of NFOR (Bitterli et al., "Nonlinearly Weighted
// First-order Regression for Denoising Monte Carlo Renderings", 2016, section 4): within a
// window around a centre pixel c, the colour is fitted as an affine function of the regressors
//     1, x - x_c, y - y_c, and each feature f(p) - f(c),
// by least squares with a weight for each pixel of the window, and the fit then predicts every
// pixel of the window (collaborative filtering: each pixel gets the predictions of all the
// windows that hold it, averaged with their weights).
//
// Everything is relative to the centre: the regressors are 0 there and the colours fitted are
// each pixel's colour less the centre's, and what a prediction adds to a pixel's sum is the
// prediction less the pixel's own colour. A window of one constant colour then fits exactly 0
// and its predictions add exactly 0, so the denoiser gives a constant image back unchanged, to
// the bit.
//
// The normal equations are summed in float, eight lanes at a time in a fixed order (bit-
// identical whether or not the compiler vectorises), and solved in double by Cholesky after
// scaling every regressor to a unit diagonal, with a ridge of kRidge on the scaled diagonal of
// all but the constant, so that nearly collinear features (an albedo whose channels move
// together) cannot blow the fit up; a regressor without variation in the window is dropped.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "renderer/denoise/denoise_input.h"

namespace versor {

/// The most features a regression takes (albedo, normal, depth).
inline constexpr int kMaxDenoiseFeatures = 7;
/// The constant, x, y and the features.
inline constexpr int kMaxRegressors = 3 + kMaxDenoiseFeatures;
/// The ridge added to the scaled normal equations' diagonal.
inline constexpr double kRidge = 1e-4;

/// Where predictions are summed: per pixel, the weighted sum of predictions less the pixel's
/// colour, and the sum of the weights (frame-sized planes, zeroed by their user).
struct PredictionSums {
    RgbPlanes sum;
    Plane weight;
};

class WindowRegression {
public:
    /// The colours `colour` and features `features` (width x height planes) of the window of
    /// radius `windowRadius` around (x, y), clipped to the image, as the regression's rows.
    void gather(const RgbPlanes& colour, const std::vector<Plane>& features, int width, int height, int x, int y,
                int windowRadius);

    /// Fits with the weights offsetWeights[(dy + R) * (2R + 1) + (dx + R)] of the window's pixels
    /// and adds each pixel's weighted prediction less its colour to `sums`.
    void fitAndSpread(const std::vector<float>& offsetWeights, PredictionSums& sums);

    /// Fits likewise and returns the prediction at the centre less its colour.
    std::array<float, 3> fitAtCentre(const std::vector<float>& offsetWeights);

private:
    // Rows are padded with zeros to a multiple of eight, the lanes the sums run over.
    static constexpr int kLanes = 8;
    using Coefficients = std::array<std::array<float, 3>, kMaxRegressors>;

    Coefficients fit(const std::vector<float>& offsetWeights);

    // The window clipped to the image, a rectangle of m_columns x m_windowRows pixels from
    // (m_x0, m_y0), whose pixels are the regression's rows in reading order; m_firstOffset is
    // the index of (m_x0, m_y0) in offsetWeights, a window row m_side further on.
    int m_x0 = 0;
    int m_y0 = 0;
    int m_columns = 0;
    int m_windowRows = 0;
    int m_side = 0;
    int m_firstOffset = 0;
    int m_imageWidth = 0;
    int m_rows = 0;
    int m_paddedRows = 0;
    int m_regressors = 0;
    std::array<std::vector<float>, kMaxRegressors> m_x;
    std::array<std::vector<float>, 3> m_y;
    std::vector<float> m_weight;
    std::array<std::vector<float>, 3> m_prediction;
};

}  // namespace versor
