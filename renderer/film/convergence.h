// Which pixels of a film have converged: the estimate adaptive sampling stops pixels by.
//
// A pixel's error comes from its two half-sets of samples (isFirstHalfSample in film.h), as
// Cycles estimates it: the halves' means A and B are independent estimates of the pixel, and with
// nA + nB = n samples the variance of the pixel's mean M is E[(A - B)^2] * nA * nB / n^2 (a
// quarter of it for equal halves), per channel; a firefly in one half shows at once as a
// difference. Measured behind rough glass (tests/unit/render/adaptive_render_test.cpp), pixels
// stop where s^2 / n of their samples is about the threshold (0.028 at 0.03): the estimate does
// not credit the sampler's stratification, and their actual error against a reference was a
// third of it (0.0096).
// The pixel's squared relative error r^2 is the sum of the three channels' variances of the mean
// over the squared length of M: relative, so a dark pixel must be as clean as a bright one, and
// a black pixel (every sample 0) has converged. Where the film keeps shadow catchers, the share
// of the light that still reaches their hits past the occluders (lit / unshadowed, which the
// background is multiplied by) is estimated the same way from the halves' ratios, and the larger
// of the two r^2 counts: the catcher's own samples are black, its shadow is not.
//
// One pixel's difference of halves is a single draw per channel, so it may agree by chance; the
// decision pools r^2 over the pixel's 3 x 3 window (fewer at the image's border), 27 draws, and a
// pixel stops when sqrt(mean r^2) < threshold. Pooling relative errors, not absolute ones,
// keeps a bright neighbour from hiding a dark pixel's noise, and a firefly's large r^2 keeps its
// neighbours sampling too (Cycles dilates its unconverged pixels over a window for that reason).
// A pixel with no sample in one half has an unknown error and has not converged.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/film/film.h"

namespace versor {

/// r^2 of pixel (x, y) of a film with FilmOptions::halves (see the file comment); +inf when a
/// half has no sample.
double relativeErrorSquared(const Film& film, int x, int y);

/// Clears active[y * width + x] for each active pixel whose window's pooled relative error is
/// below `threshold` (see the file comment); returns how many pixels stay active. Converged
/// pixels never become active again. Pure: call when no thread is adding samples.
std::uint64_t stopConvergedPixels(const Film& film, double threshold, std::vector<std::uint8_t>& active);

}  // namespace versor
