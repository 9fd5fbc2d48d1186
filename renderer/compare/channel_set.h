// Channel sets: an image's channels grouped the way a comparison reports them. "R", "G", "B"
// form the set "rgb"; a layer "albedo.R, albedo.G, albedo.B" forms "albedo"; any other channel
// without a layer ("A", "Z", "Y") is a set of its own under its name. The "variance" layer is
// never compared: the statistical test reads it (see statistical_test.h).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/image/image.h"

namespace versor {

/// The layer the renderer writes the variance of each pixel's mean into (variance.R/G/B).
inline constexpr std::string_view kVarianceSet = "variance";

/// A named group of channels compared and reported together.
struct ChannelSet {
    /// "rgb", a layer name ("albedo", "normal"), or a lone channel's name ("A", "Z").
    std::string name;
    /// The full channel names, in the image's order ("albedo.R", "albedo.G", "albedo.B").
    std::vector<std::string> channels;

    friend bool operator==(const ChannelSet&, const ChannelSet&) = default;
};

/// Two images that cannot be compared as asked: a channel set one of them lacks, or a set whose
/// channels differ, or different sizes. The comparison's exit status 3.
class ChannelMismatchError : public Error {
public:
    using Error::Error;
};

/// The channel sets of `image`, in the order of their first channel; "rgb" first if present.
std::vector<ChannelSet> channelSets(const Image& image);

/// The sets to compare. With `requested` empty: every set both images have (the variance set
/// excluded), in the reference's order. Otherwise exactly the requested names, in that order
/// ("rgb", "albedo", "A", ...). Throws ChannelMismatchError naming the file and the set when a
/// requested set is missing from one image, when no set is shared at all, or when a set's
/// channels differ between the two (e.g. "albedo.R, albedo.G" against three channels).
std::vector<ChannelSet> selectChannelSets(const Image& test, const std::string& testPath, const Image& reference,
                                          const std::string& referencePath, std::span<const std::string> requested);

/// The sets of `image` other than the ones named in `compared` and the variance set, by name:
/// what a default comparison left out because only one image has it.
std::vector<std::string> setsNotIn(const Image& image, std::span<const ChannelSet> compared);

}  // namespace versor
