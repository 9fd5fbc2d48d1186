#include "renderer/compare/comparison.h"

#include <algorithm>
#include <exception>

#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <fmt/format.h>

#include "renderer/compare/heat_map.h"
#include "renderer/compare/thumbnail.h"
#include "renderer/core/input_file.h"
#include "renderer/image/image_reader.h"
#include "renderer/image/noisy_colour.h"
#include "renderer/image/png_encoder.h"

namespace versor {

namespace {

CompareStatus statusOf(Verdict verdict) { return CompareStatus(int(verdict)); }

SetComparison compareSet(const Image& test, const Image& reference, const ChannelSet& set, const ComparePair& pair,
                         const CompareOptions& options, std::vector<float>& ratios) {
    SetComparison result{set, compareImages(test, reference, set.channels), {}, std::nullopt, {}};
    const std::vector<int> testChannels = channelIndices(test, set.channels);
    const std::vector<int> referenceChannels = channelIndices(reference, set.channels);
    result.counts = countOverThresholds(test, reference, testChannels, referenceChannels, options.thresholds);
    if (options.statistical && set.name == "rgb" && (hasNoisyColour(test) || hasNoisyColour(reference)))
        throw ChannelMismatchError(fmt::format(
            "{} is denoised: its R, G, B have no variance of their own (variance.R/G/B is that of the colour it "
            "rendered, noisy.R/G/B); compare that with --statistical --channels noisy, against a reference that has it",
            hasNoisyColour(test) ? pair.testPath : pair.referencePath));
    if (options.statistical && (set.name == "rgb" || set.name == kNoisyColourLayer)) {
        result.statistical = statisticalTest(test, reference, pair.referencePath, set, options.statisticalOptions);
        result.verdict = result.statistical->verdict;
        ratios = std::move(result.statistical->ratios);
        result.statistical->ratios.clear();
    } else {
        result.verdict = judgeThresholds(result.metrics, result.counts, options.thresholds);
        ratios = differenceRatios(test, reference, testChannels, referenceChannels, options.thresholds.fail,
                                  options.thresholds.failRelative);
    }
    return result;
}

void makeThumbnails(const Image& test, const Image& reference, PairComparison& result) {
    try {
        result.testThumbnail = colourThumbnailPng(test);
        result.referenceThumbnail = colourThumbnailPng(reference);
    } catch (const Error&) {
        // An image without colour (only Z, say) has no picture; the report says so.
        result.testThumbnail.clear();
        result.referenceThumbnail.clear();
    }
    int width = 0, height = 0;
    const std::vector<float> shrunk =
        shrinkRatios(result.heatMap, result.width, result.height, kThumbnailSide, width, height);
    result.heatMapThumbnail = encodePng(width, height, 3, heatMapRgb8(shrunk), PngCompression::Small);
}

// `image` with an alpha channel A = 1 added: opaque, what an image without alpha is.
Image withOpaqueAlpha(const Image& image) {
    std::vector<std::string> names = image.channelNames();
    names.push_back("A");
    Image result(image.width(), image.height(), names);
    const int alpha = image.channelCount();
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const std::span<const float> from = image.pixel(x, y);
            std::copy(from.begin(), from.end(), result.pixel(x, y).begin());
            result.at(x, y, alpha) = 1.0f;
        }
    return result;
}

std::vector<std::string> setNamesOf(const Image& image) {
    std::vector<std::string> names;
    for (const ChannelSet& set : channelSets(image))
        if (set.name != kVarianceSet) names.push_back(set.name);
    return names;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

PairComparison unusable(const ComparePair& pair, CompareStatus status, std::string error) {
    PairComparison result;
    result.pair = pair;
    result.status = status;
    result.error = std::move(error);
    return result;
}

}  // namespace

std::string_view statusName(CompareStatus status) {
    switch (status) {
        case CompareStatus::Match: return "match";
        case CompareStatus::Warning: return "warning";
        case CompareStatus::Failure: return "failure";
        case CompareStatus::Mismatch: return "mismatch";
        case CompareStatus::Unreadable: return "unreadable";
    }
    return "unreadable";
}

PairComparison compareImagePair(const Image& testImage, const Image& referenceImage, const ComparePair& pair,
                                const CompareOptions& options) {
    if (testImage.width() != referenceImage.width() || testImage.height() != referenceImage.height())
        throw ChannelMismatchError(fmt::format("different sizes: {} is {}x{}, the reference {} is {}x{}", pair.testPath,
                                               testImage.width(), testImage.height(), pair.referencePath,
                                               referenceImage.width(), referenceImage.height()));
    // The statistical test speaks for colour only (the variance is colour's); by default it is
    // the one set compared, since every other set of a noisy render would fail any threshold:
    // the rendered colour of two denoised frames.
    std::vector<std::string> requested = options.channelSets;
    const bool defaulted = requested.empty();
    if (defaulted && options.statistical)
        requested = {hasNoisyColour(testImage) && hasNoisyColour(referenceImage) ? std::string(kNoisyColourLayer)
                                                                                 : "rgb"};
    PairComparison result;
    result.pair = pair;
    result.width = testImage.width();
    result.height = testImage.height();
    // An alpha one image lacks is opaque there (an image without alpha covers every pixel);
    // left out, a render whose coverage went wrong would match a reference without alpha
    // without a word. idiff compares a missing channel as 0 instead, so it fails even an
    // opaque RGBA image against its RGB copy (measured with OpenImageIO 2.4's idiff).
    const bool testAlpha = testImage.findChannel("A").has_value();
    const bool referenceAlpha = referenceImage.findChannel("A").has_value();
    Image opaque;
    if (testAlpha != referenceAlpha) {
        opaque = withOpaqueAlpha(testAlpha ? referenceImage : testImage);
        result.notes.push_back(
            fmt::format("{} has no alpha channel A: compared against A = 1 (opaque; idiff would use 0)",
                        testAlpha ? pair.referencePath : pair.testPath));
        if (defaulted && options.statistical) requested.push_back("A");
    }
    const Image& test = testAlpha || !referenceAlpha ? testImage : opaque;
    const Image& reference = referenceAlpha || !testAlpha ? referenceImage : opaque;
    const std::vector<ChannelSet> sets =
        selectChannelSets(test, pair.testPath, reference, pair.referencePath, requested);
    if (defaulted) {
        const std::vector<std::string> inTest = setNamesOf(test), inReference = setNamesOf(reference);
        for (const std::string& name : inTest)
            if (!contains(inReference, name)) result.notCompared.push_back(name);
        for (const std::string& name : inReference)
            if (!contains(inTest, name)) result.notCompared.push_back(name);
        for (const std::string& name : setsNotIn(reference, sets))
            if (contains(inTest, name)) result.leftOut.push_back(name);
    }
    for (const ChannelSet& set : sets) {
        std::vector<float> ratios;
        SetComparison compared = compareSet(test, reference, set, pair, options, ratios);
        const CompareStatus status = statusOf(compared.verdict.verdict);
        if (result.heatMapSet.empty() || status > result.status) {
            result.heatMapSet = set.name;
            result.heatMap = std::move(ratios);
        }
        result.status = std::max(result.status, status);
        result.sets.push_back(std::move(compared));
    }
    if (options.thumbnails) makeThumbnails(test, reference, result);
    if (!options.keepHeatMap) result.heatMap = {};
    return result;
}

PairComparison comparePair(const ComparePair& pair, const CompareOptions& options) {
    if (pair.testPath.empty() || pair.referencePath.empty()) {
        const std::string& present = pair.testPath.empty() ? pair.referencePath : pair.testPath;
        return unusable(pair, CompareStatus::Failure,
                        fmt::format("{} has no counterpart: {} is missing", present,
                                    pair.testPath.empty() ? "the test frame" : "the reference frame"));
    }
    Image test, reference;
    try {
        test = readImage(pair.testPath);
        reference = readImage(pair.referencePath);
    } catch (const Error& e) {
        return unusable(pair, CompareStatus::Unreadable, e.what());
    }
    CompareOptions withSamples = options;
    withSamples.statisticalOptions.testSamples = exrSamplesPerPixel(pair.testPath);
    withSamples.statisticalOptions.referenceSamples = exrSamplesPerPixel(pair.referencePath);
    try {
        return compareImagePair(test, reference, pair, withSamples);
    } catch (const ChannelMismatchError& e) {
        return unusable(pair, CompareStatus::Mismatch, e.what());
    } catch (const NoisyReferenceError& e) {
        return unusable(pair, CompareStatus::Failure, e.what());
    }
}

CompareRun compareInputs(const std::string& test, const std::string& reference, const CompareOptions& options) {
    CompareRun run{test, reference, {}, CompareStatus::Match};
    for (const ComparePair& pair : pairInputs(test, reference)) {
        run.pairs.push_back(comparePair(pair, options));
        run.status = std::max(run.status, run.pairs.back().status);
    }
    return run;
}

std::optional<double> exrSamplesPerPixel(const std::string& path) {
    try {
        requireRegularFile(path);
        Imf::InputFile file(path.c_str());
        if (const auto* spp = file.header().findTypedAttribute<Imf::IntAttribute>("samplesPerPixel"))
            return double(spp->value());
    } catch (const std::exception&) {
        // Not an EXR, or unreadable here: readImage() has already said what it could.
    }
    return std::nullopt;
}

}  // namespace versor
