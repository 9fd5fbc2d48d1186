// An image in memory: width x height pixels of named float channels, stored interleaved with
// row 0 at the TOP, as OpenEXR and OpenImageIO store it. It is the currency between the film,
// the EXR/PNG writers, the image reader and textures.
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace versor {

class Image {
public:
    /// An empty 0 x 0 image without channels.
    Image() = default;

    /// A zero-filled image. Channel names follow the OpenEXR convention: "R", "G", "B", "A",
    /// "Z", and "<layer>.<channel>" for layers (e.g. "albedo.R"). Throws versor::Error if a
    /// size is negative, a name is empty or repeated, or the image would not fit in memory
    /// indexing (more than 2^40 values).
    Image(int width, int height, std::vector<std::string> channelNames);

    /// Pixels per row.
    int width() const { return m_width; }
    /// Rows.
    int height() const { return m_height; }
    /// Channels per pixel.
    int channelCount() const { return static_cast<int>(m_channelNames.size()); }
    /// True if there is no pixel value at all (no pixels or no channels).
    bool empty() const { return m_width == 0 || m_height == 0 || m_channelNames.empty(); }

    /// The channel names, in storage order.
    const std::vector<std::string>& channelNames() const { return m_channelNames; }

    /// Index of the channel called `name` (exact, case-sensitive), if there is one.
    std::optional<int> findChannel(std::string_view name) const;

    /// Index of the channel called `name`; throws versor::Error listing the channels if absent.
    int channelIndex(std::string_view name) const;

    /// The channels to read as colour: "R", "G", "B" if all three exist; otherwise, for a grey
    /// image (first channel "Y", or a single channel), that channel three times. Throws
    /// versor::Error naming the channels found if neither applies.
    std::array<int, 3> rgbChannels() const;

    /// The value of channel c at pixel (x, y), x to the right, y DOWN from the top row.
    /// Bounds are the caller's invariant (checked by assert only).
    float at(int x, int y, int c) const { return m_data[offset(x, y, c)]; }
    float& at(int x, int y, int c) { return m_data[offset(x, y, c)]; }

    /// All channels of pixel (x, y), in channel order.
    std::span<const float> pixel(int x, int y) const { return {&m_data[offset(x, y, 0)], m_channelNames.size()}; }
    std::span<float> pixel(int x, int y) { return {&m_data[offset(x, y, 0)], m_channelNames.size()}; }

    /// Every value, interleaved: ((y * width + x) * channelCount + c).
    std::span<const float> data() const { return m_data; }
    std::span<float> data() { return m_data; }

    /// Same size, channel names and values (NaN never equals itself).
    friend bool operator==(const Image&, const Image&) = default;

private:
    // Inline: it is on every pixel access of the film, the writers and textures.
    std::size_t offset(int x, int y, int c) const {
        assert(x >= 0 && x < m_width && y >= 0 && y < m_height && c >= 0 && c < channelCount());
        return (std::size_t(y) * std::size_t(m_width) + std::size_t(x)) * m_channelNames.size() + std::size_t(c);
    }

    int m_width = 0;
    int m_height = 0;
    std::vector<std::string> m_channelNames;
    std::vector<float> m_data;
};

}  // namespace versor
