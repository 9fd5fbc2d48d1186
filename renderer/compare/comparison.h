// One comparison run: each pair of inputs read, its channel sets chosen, measured and judged
// (by thresholds, or by the statistical test for the colour of a reference with variance), and
// the run's status, the most severe of its pairs'. The statuses are idiff's exit codes:
// 0 match, 1 warning, 2 failure, 3 different sizes or channels, 4 a file that cannot be read.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/compare/channel_set.h"
#include "renderer/compare/image_metrics.h"
#include "renderer/compare/input_pairing.h"
#include "renderer/compare/statistical_test.h"
#include "renderer/compare/thresholds.h"

namespace versor {

/// A pair's or a run's outcome, in increasing severity; the values are the exit codes.
enum class CompareStatus { Match = 0, Warning = 1, Failure = 2, Mismatch = 3, Unreadable = 4 };

/// "match", "warning", "failure", "mismatch", "unreadable".
std::string_view statusName(CompareStatus status);

/// How to compare.
struct CompareOptions {
    /// Channel set names to compare; empty for every set both images have.
    std::vector<std::string> channelSets;
    Thresholds thresholds;
    /// Judge the colour set ("rgb") with the statistical test; the reference must carry
    /// variance.R/G/B. Other sets are judged by the thresholds.
    bool statistical = false;
    StatisticalOptions statisticalOptions;
    /// Keep the heat-map ratios of each pair at full size (for --diff-out).
    bool keepHeatMap = false;
    /// Make PNG thumbnails of test, reference and heat-map (for --html).
    bool thumbnails = false;
};

/// One channel set of one pair.
struct SetComparison {
    ChannelSet set;
    ImageMetrics metrics;
    ThresholdCounts counts;
    /// Present when the set was judged statistically (its `ratios` moved to the pair).
    std::optional<StatisticalResult> statistical;
    SetVerdict verdict;
};

/// One pair, compared.
struct PairComparison {
    ComparePair pair;
    CompareStatus status = CompareStatus::Match;
    /// Why a pair could not be compared (missing, unreadable, mismatched); empty otherwise.
    std::string error;
    int width = 0;
    int height = 0;
    std::vector<SetComparison> sets;
    /// Sets only one image has, left out of a default comparison.
    std::vector<std::string> notCompared;
    /// Sets both images have that a default statistical comparison leaves out (it judges colour).
    std::vector<std::string> leftOut;
    /// What the comparison assumed, said in every report (an alpha channel one image lacks).
    std::vector<std::string> notes;
    /// The heat-map of the set that decided the verdict (the first of the worst), by name.
    std::string heatMapSet;
    std::vector<float> heatMap;
    /// PNG bytes (empty unless CompareOptions::thumbnails, or when an image has no colour).
    std::vector<unsigned char> testThumbnail, referenceThumbnail, heatMapThumbnail;
};

/// A whole run.
struct CompareRun {
    std::string testInput;
    std::string referenceInput;
    std::vector<PairComparison> pairs;
    CompareStatus status = CompareStatus::Match;
};

/// Compares one pair. Never throws for bad input: a missing side is a Failure, a file that
/// cannot be read is Unreadable, different sizes or channels are a Mismatch, each with
/// `error` naming the file.
PairComparison comparePair(const ComparePair& pair, const CompareOptions& options);

/// Pairs the inputs (input_pairing.h) and compares every pair. Throws what pairInputs throws.
CompareRun compareInputs(const std::string& test, const std::string& reference, const CompareOptions& options);

/// Compares two images in memory (the heart of comparePair, for tests and tools that have the
/// images already). `testSamples`/`referenceSamples` feed the statistical test. An alpha
/// channel "A" that only one image has is compared against A = 1 (opaque) in the other (idiff
/// uses 0), and always compared (also in statistical mode), with a note. Throws
/// ChannelMismatchError for different sizes or channels.
PairComparison compareImagePair(const Image& test, const Image& reference, const ComparePair& pair,
                                const CompareOptions& options);

/// The samplesPerPixel attribute of an OpenEXR file, if it is one and has it.
std::optional<double> exrSamplesPerPixel(const std::string& path);

}  // namespace versor
