#include "tools/compare_command.h"

#include <cstdio>
#include <filesystem>
#include <regex>

#include <fmt/core.h>

#include "renderer/compare/heat_map.h"
#include "renderer/compare/html_report.h"
#include "renderer/compare/json_report.h"
#include "renderer/compare/text_report.h"
#include "renderer/core/error.h"
#include "renderer/core/run_inputs.h"
#include "renderer/image/atomic_file.h"
#include "tools/number_range.h"

namespace versor::tools {

namespace fs = std::filesystem;

namespace {

constexpr int kFileError = int(CompareStatus::Unreadable);

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        if (comma > start) items.push_back(text.substr(start, comma - start));
        start = comma + 1;
    }
    return items;
}

void writeText(const std::string& path, const std::string& text) {
    AtomicFile file(path);
    file.write(text.data(), text.size());
    file.commit();
}

// Fails before any work if an output cannot be written: a temporary file is made where the
// output will go, then removed.
void probeWritable(const fs::path& path) { AtomicFile probe(path); }

// "shots/a.0007.exr" -> DIR/shots/a.0007.diff.png
std::string heatMapPath(const std::string& folder, const ComparePair& pair) {
    fs::path relative = pair.label;
    relative.replace_extension(".diff.png");
    return (fs::path(folder) / relative).string();
}

bool looksLikeImage(const std::string& path) {
    static const std::regex image(R"(.*\.(exr|hdr|png|tif|tiff|jpg|jpeg))", std::regex::icase);
    return std::regex_match(path, image);
}

}  // namespace

CLI::App* CompareCommand::attach(CLI::App& app) {
    CLI::App* sub =
        app.add_subcommand("compare", "Compare images, frame sequences (a.####.exr) or folders against references");
    sub->footer(
        "Exit codes (idiff's): 0 match, 1 warning, 2 failure (also a bad command line), 3 different sizes or "
        "channels, 4 unreadable or unwritable file.");
    sub->add_option("test", test, "The image, frame pattern or folder to check")->required();
    sub->add_option("reference", reference, "The reference image, frame pattern or folder")->required();
    sub->add_option("--channels", channels, "Channel sets to compare, e.g. rgb,albedo,A (default: all both have)");
    Thresholds& t = options.thresholds;
    sub->add_option("--fail", t.fail, "A value fails above this absolute difference (default 1e-6)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--fail-relative", t.failRelative, "...and above this share of the mean magnitude (default 0)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--fail-percent", t.failPercent, "Percentage of pixels allowed to fail (default 0)")
        ->check(numberRange(0.0, 100.0));
    sub->add_option("--hard-fail", t.hardFail, "Fail if any difference is above this (default inf)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--allow-failures", t.allowFailures, "This many pixels may fail by any amount (default 0)");
    sub->add_option("--warn", t.warn, "Warning threshold (default: the fail threshold)")
        ->check(CLI::NonNegativeNumber)
        ->each([this](const std::string&) { warnGiven = true; });
    sub->add_option("--warn-relative", t.warnRelative, "Relative warning threshold (default: --fail-relative)")
        ->check(CLI::NonNegativeNumber)
        ->each([this](const std::string&) { warnRelativeGiven = true; });
    sub->add_option("--warn-percent", t.warnPercent, "Percentage of pixels allowed to warn (default 0)")
        ->check(numberRange(0.0, 100.0));
    sub->add_option("--hard-warn", t.hardWarn, "Warn if any difference is above this (default inf)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--fail-relmse", t.failRelativeMse, "Fail if a set's relative MSE is above this")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--warn-relmse", t.warnRelativeMse, "Warn if a set's relative MSE is above this")
        ->check(CLI::NonNegativeNumber);
    sub->add_flag(
        "--statistical", options.statistical,
        fmt::format("Judge colour by its noise: the reference must carry variance.R/G/B (scene output.aovs "
                    "\"variance\") and have at least {:g} samples per pixel and no fewer than the test (else: "
                    "failure, exit 2)",
                    kMinimumReferenceSamples));
    sub->add_option("--alpha", options.statisticalOptions.alpha, "Statistical: per-pixel level (default 0.01)")
        ->check(numberRange(1e-12, 0.5));
    sub->add_option("--false-alarm", options.statisticalOptions.familyLevel,
                    "Statistical: chance that two renders of one scene are called different (default 1e-3)")
        ->check(numberRange(1e-15, 0.5));
    sub->add_option("--diff-out", diffOut, "Write a heat-map PNG per pair into this folder");
    sub->add_option("--html", html, "Write a self-contained HTML report to this file");
    sub->add_option("--json", json, "Print a JSON report (or write it to FILE: --json=FILE)")->expected(0, 1);
    sub->add_flag("-q,--quiet", quiet, "No table; verdicts only for pairs that are not a match");
    return sub;
}

int CompareCommand::run() const {
    CompareOptions settings = options;
    settings.channelSets = splitList(channels);
    if (!warnGiven) settings.thresholds.warn = settings.thresholds.fail;
    if (!warnRelativeGiven) settings.thresholds.warnRelative = settings.thresholds.failRelative;
    settings.keepHeatMap = diffOut.has_value();
    settings.thumbnails = html.has_value();
    const bool jsonToStdout = json && (json->empty() || *json == "-");
    CompareRun result;
    try {
        if (json && !jsonToStdout && looksLikeImage(*json))
            throw Error(fmt::format("--json {}: that is an image's name; write --json=FILE after the inputs", *json));
        // Known as inputs before the outputs are probed, so `--html ref.exr` fails before any work;
        // the images found in folders or by patterns become inputs once paired, below.
        registerRunInput(test);
        registerRunInput(reference);
        if (html) probeWritable(*html);
        if (json && !jsonToStdout) probeWritable(*json);
        if (diffOut) probeWritable(fs::path(*diffOut) / ".versor-compare-probe");
        result = compareInputs(test, reference, settings);
        for (const PairComparison& p : result.pairs) {
            registerRunInput(p.pair.testPath);
            registerRunInput(p.pair.referencePath);
        }
    } catch (const Error& e) {
        fmt::print(stderr, "versor compare: error: {}\n", e.what());
        return kFileError;
    }
    if (!quiet && !jsonToStdout) fmt::print("{}", textTable(result));
    const std::vector<std::string> lines = verdictLines(result);
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (!quiet || result.pairs[i].status != CompareStatus::Match) fmt::print(stderr, "{}\n", lines[i]);
    try {
        if (diffOut)
            for (const PairComparison& p : result.pairs)
                if (!p.heatMap.empty()) writeHeatMapPng(heatMapPath(*diffOut, p.pair), p.heatMap, p.width, p.height);
        if (html) writeText(*html, htmlReport(result, settings));
        if (json && !jsonToStdout) writeText(*json, jsonReport(result, settings));
    } catch (const Error& e) {
        fmt::print(stderr, "versor compare: error: {}\n", e.what());
        return kFileError;
    }
    if (jsonToStdout) fmt::print("{}", jsonReport(result, settings));
    return int(result.status);
}

}  // namespace versor::tools
