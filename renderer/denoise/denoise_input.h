// What the denoiser reads of a frame: planes of one float per pixel (rows from the top, as in
// an Image), split from the film's channels so that its loops run over contiguous floats.
#pragma once

#include <array>
#include <vector>

namespace versor {

/// One channel of an image: width * height floats, row after row from the top.
using Plane = std::vector<float>;
/// Three channels (R, G, B) as planes.
using RgbPlanes = std::array<Plane, 3>;

struct DenoiseInput {
    int width = 0;
    int height = 0;
    /// The means of the pixel's two half-sets of samples (isFirstHalfSample in
    /// renderer/film/film.h): two independent estimates of the pixel with half the samples each.
    RgbPlanes halfA;
    RgbPlanes halfB;
    /// The variance of the mean of all the pixel's samples (the variance AOV); a half's mean,
    /// of half the samples, has twice it.
    RgbPlanes variance;
    /// The features the colour is regressed on: albedo R, G, B, normal X, Y, Z and depth,
    /// as the film writes them (means over the pixel's samples).
    std::vector<Plane> features;
};

}  // namespace versor
