#include "renderer/image/image.h"

#include <cstdint>
#include <unordered_set>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

namespace {

// 2^40 floats (4 TiB) is far beyond any frame, and keeps every index product inside 64 bits.
constexpr std::uint64_t kMaxValues = std::uint64_t{1} << 40;

std::string joinNames(const std::vector<std::string>& names) {
    std::string joined;
    for (const std::string& n : names) joined += (joined.empty() ? "\"" : ", \"") + n + "\"";
    return joined.empty() ? "none" : joined;
}

}  // namespace

Image::Image(int width, int height, std::vector<std::string> channelNames)
    : m_width(width), m_height(height), m_channelNames(std::move(channelNames)) {
    if (width < 0 || height < 0)
        throw Error(fmt::format("image size must not be negative, got {} x {}", width, height));
    std::unordered_set<std::string_view> seen;
    for (const std::string& name : m_channelNames) {
        if (name.empty()) throw Error("image channel names must not be empty");
        if (!seen.insert(name).second) throw Error(fmt::format("image channel \"{}\" appears twice", name));
    }
    const std::uint64_t values = std::uint64_t(width) * std::uint64_t(height) * m_channelNames.size();
    if (values > kMaxValues)
        throw Error(fmt::format("image of {} x {} x {} channels is too large", width, height, m_channelNames.size()));
    m_data.assign(static_cast<std::size_t>(values), 0.0f);
}

std::optional<int> Image::findChannel(std::string_view name) const {
    for (std::size_t i = 0; i < m_channelNames.size(); ++i)
        if (m_channelNames[i] == name) return static_cast<int>(i);
    return std::nullopt;
}

int Image::channelIndex(std::string_view name) const {
    if (const std::optional<int> i = findChannel(name)) return *i;
    throw Error(fmt::format("image has no channel \"{}\" (channels: {})", name, joinNames(m_channelNames)));
}

std::array<int, 3> Image::rgbChannels() const {
    const std::optional<int> r = findChannel("R"), g = findChannel("G"), b = findChannel("B");
    if (r && g && b) return {*r, *g, *b};
    if (!m_channelNames.empty() && (m_channelNames[0] == "Y" || m_channelNames.size() == 1)) return {0, 0, 0};
    throw Error(
        fmt::format("image has no colour channels: expected \"R\", \"G\", \"B\" or a grey \"Y\", "
                    "found {}",
                    joinNames(m_channelNames)));
}

}  // namespace versor
