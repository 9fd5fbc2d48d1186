// What adaptive sampling is asked for: a pixel stops taking samples once its estimated relative
// standard error is below the noise threshold (renderer/film/convergence.h), after at least a
// minimum of samples; the frame's samples per pixel become the most any pixel takes.
#pragma once

#include <algorithm>
#include <optional>

namespace versor {

/// The fewest samples a pixel takes when no minimum is given (or the frame's spp if fewer): fewer
/// than this and the two half-sets the estimate compares have too few samples to have seen the
/// rare bright paths, so a pixel could stop before its noise shows.
inline constexpr int kDefaultMinSamplesPerPixel = 16;

/// The largest noise threshold: a relative standard error of 100%, beyond which nothing is
/// estimated any more.
inline constexpr double kMaxNoiseThreshold = 1.0;

struct AdaptiveSettings {
    /// The relative standard error at which a pixel stops; 0 turns adaptive sampling off.
    double noiseThreshold = 0;
    /// The fewest samples every pixel takes; kDefaultMinSamplesPerPixel when not given.
    std::optional<int> minSamplesPerPixel;

    bool enabled() const { return noiseThreshold > 0; }
    /// The fewest samples for a frame of `samplesPerPixel` at most: a minimum above it (from a
    /// scene whose spp the command line lowered) is the maximum.
    int minSamples(int samplesPerPixel) const {
        return std::min(minSamplesPerPixel.value_or(kDefaultMinSamplesPerPixel), samplesPerPixel);
    }

    bool operator==(const AdaptiveSettings&) const = default;
};

}  // namespace versor
