#include "renderer/compare/channel_set.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace versor {

namespace {

std::string setNameOf(const std::string& channel) {
    if (channel == "R" || channel == "G" || channel == "B") return "rgb";
    const std::size_t dot = channel.rfind('.');
    return dot == std::string::npos ? channel : channel.substr(0, dot);
}

const ChannelSet* findSet(std::span<const ChannelSet> sets, std::string_view name) {
    const auto found = std::find_if(sets.begin(), sets.end(), [&](const ChannelSet& s) { return s.name == name; });
    return found == sets.end() ? nullptr : &*found;
}

std::string setNames(std::span<const ChannelSet> sets) {
    std::vector<std::string> names;
    for (const ChannelSet& set : sets) names.push_back(set.name);
    return names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "));
}

void checkSameChannels(const ChannelSet& test, const std::string& testPath, const ChannelSet& reference,
                       const std::string& referencePath) {
    if (test.channels == reference.channels) return;
    throw ChannelMismatchError(fmt::format("channel set \"{}\" differs: {} has {}, the reference {} has {}", test.name,
                                           testPath, fmt::join(test.channels, ", "), referencePath,
                                           fmt::join(reference.channels, ", ")));
}

}  // namespace

std::vector<ChannelSet> channelSets(const Image& image) {
    std::vector<ChannelSet> sets;
    for (const std::string& channel : image.channelNames()) {
        const std::string name = setNameOf(channel);
        auto found = std::find_if(sets.begin(), sets.end(), [&](const ChannelSet& s) { return s.name == name; });
        if (found == sets.end()) {
            sets.push_back({name, {}});
            found = sets.end() - 1;
        }
        found->channels.push_back(channel);
    }
    // Colour in R, G, B order whatever the file's order (OpenEXR stores channels sorted: B, G, R).
    if (auto rgb = std::find_if(sets.begin(), sets.end(), [](const ChannelSet& s) { return s.name == "rgb"; });
        rgb != sets.end()) {
        std::sort(rgb->channels.begin(), rgb->channels.end(), [](const std::string& a, const std::string& b) {
            return std::string_view("RGB").find(a[0]) < std::string_view("RGB").find(b[0]);
        });
        std::rotate(sets.begin(), rgb, rgb + 1);
    }
    return sets;
}

std::vector<ChannelSet> selectChannelSets(const Image& test, const std::string& testPath, const Image& reference,
                                          const std::string& referencePath, std::span<const std::string> requested) {
    const std::vector<ChannelSet> testSets = channelSets(test);
    const std::vector<ChannelSet> referenceSets = channelSets(reference);
    std::vector<ChannelSet> chosen;
    if (requested.empty()) {
        for (const ChannelSet& set : referenceSets) {
            if (set.name == kVarianceSet) continue;
            if (const ChannelSet* other = findSet(testSets, set.name)) {
                checkSameChannels(*other, testPath, set, referencePath);
                chosen.push_back(set);
            }
        }
        if (chosen.empty())
            throw ChannelMismatchError(fmt::format("no channel set to compare: {} has {}, the reference {} has {}",
                                                   testPath, setNames(testSets), referencePath,
                                                   setNames(referenceSets)));
        return chosen;
    }
    for (const std::string& name : requested) {
        const ChannelSet* inTest = findSet(testSets, name);
        const ChannelSet* inReference = findSet(referenceSets, name);
        if (!inTest || !inReference)
            throw ChannelMismatchError(fmt::format("{}{} has no channel set \"{}\" (it has: {})",
                                                   inTest ? "the reference " : "", inTest ? referencePath : testPath,
                                                   name, setNames(inTest ? referenceSets : testSets)));
        checkSameChannels(*inTest, testPath, *inReference, referencePath);
        chosen.push_back(*inReference);
    }
    return chosen;
}

std::vector<std::string> setsNotIn(const Image& image, std::span<const ChannelSet> compared) {
    std::vector<std::string> names;
    for (const ChannelSet& set : channelSets(image))
        if (set.name != kVarianceSet && !findSet(compared, set.name)) names.push_back(set.name);
    return names;
}

}  // namespace versor
