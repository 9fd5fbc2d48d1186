#include "renderer/compare/json_report.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "renderer/core/json_output.h"

namespace versor {

namespace {

using nlohmann::ordered_json;

ordered_json number(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    return value;
}

ordered_json findingsJson(const SetVerdict& verdict) {
    ordered_json findings = ordered_json::array();
    for (const Finding& f : verdict.findings)
        findings.push_back({{"verdict", verdictName(f.verdict)}, {"metric", f.metric}, {"text", f.text}});
    return findings;
}

ordered_json statisticalJson(const StatisticalResult& s) {
    ordered_json bias = ordered_json::array(), relative = ordered_json::array();
    for (std::size_t c = 0; c < s.biasZ.size(); ++c) {
        bias.push_back(number(s.biasZ[c]));
        relative.push_back(number(s.relativeBias[c]));
    }
    return {{"outliers", s.outliers},
            {"allowed_outliers", s.allowedOutliers},
            {"smallest_p", number(s.smallestP)},
            {"smallest_p_at", {s.smallestX, s.smallestY}},
            {"extreme_limit", number(s.extremeLimit)},
            {"bias_z", bias},
            {"bias_limit", number(s.biasLimit)},
            {"relative_bias", relative},
            {"region_z", number(s.largestTileZ)},
            {"region_at", {s.largestTileX, s.largestTileY}},
            {"region_limit", number(s.tileLimit)},
            {"test_variance", s.testVariance},
            {"sample_ratio", number(s.sampleRatio)},
            {"sample_ratio_source", s.sampleRatioSource}};
}

ordered_json setJson(const SetComparison& set) {
    const ImageMetrics& m = set.metrics;
    ordered_json json{{"name", set.set.name},
                      {"channels", set.set.channels},
                      {"verdict", verdictName(set.verdict.verdict)},
                      {"mean_absolute_error", number(m.meanAbsoluteError)},
                      {"rmse", number(m.rootMeanSquareError)},
                      {"psnr", number(m.psnr)},
                      {"relative_mse", number(m.relativeMse)},
                      {"max_error", number(m.maxAbsoluteError)},
                      {"max_error_at", {{"x", m.maxX}, {"y", m.maxY}, {"channel", m.maxChannel}}},
                      {"mean_relative_bias", number(m.meanRelativeBias)},
                      {"non_finite_mismatches", m.nonFiniteMismatches},
                      {"pixels", set.counts.pixels},
                      {"pixels_over_fail", set.counts.failPixels},
                      {"pixels_over_warn", set.counts.warnPixels},
                      {"fraction_over_fail",
                       number(set.counts.pixels ? double(set.counts.failPixels) / double(set.counts.pixels) : 0.0)},
                      {"findings", findingsJson(set.verdict)}};
    if (set.statistical) json["statistical"] = statisticalJson(*set.statistical);
    return json;
}

ordered_json thresholdsJson(const CompareOptions& options) {
    const Thresholds& t = options.thresholds;
    ordered_json json{{"fail", number(t.fail)},
                      {"fail_relative", number(t.failRelative)},
                      {"fail_percent", number(t.failPercent)},
                      {"hard_fail", number(t.hardFail)},
                      {"allow_failures", t.allowFailures},
                      {"warn", number(t.warn)},
                      {"warn_relative", number(t.warnRelative)},
                      {"warn_percent", number(t.warnPercent)},
                      {"hard_warn", number(t.hardWarn)}};
    if (t.failRelativeMse) json["fail_relative_mse"] = number(*t.failRelativeMse);
    if (t.warnRelativeMse) json["warn_relative_mse"] = number(*t.warnRelativeMse);
    if (options.statistical)
        json["statistical"] = {{"alpha", options.statisticalOptions.alpha},
                               {"family_level", options.statisticalOptions.familyLevel},
                               {"relative_floor", options.statisticalOptions.relativeFloor},
                               {"absolute_floor", options.statisticalOptions.absoluteFloor}};
    return json;
}

}  // namespace

std::string jsonReport(const CompareRun& run, const CompareOptions& options) {
    ordered_json pairs = ordered_json::array();
    for (const PairComparison& p : run.pairs) {
        ordered_json pair{{"label", p.pair.label},
                          {"frame", p.pair.frame ? ordered_json(*p.pair.frame) : ordered_json(nullptr)},
                          {"test", p.pair.testPath},
                          {"reference", p.pair.referencePath},
                          {"status", statusName(p.status)},
                          {"exit_code", int(p.status)}};
        if (!p.error.empty()) pair["error"] = p.error;
        if (p.width > 0) pair["size"] = {p.width, p.height};
        ordered_json sets = ordered_json::array();
        for (const SetComparison& set : p.sets) sets.push_back(setJson(set));
        pair["channel_sets"] = sets;
        pair["not_compared"] = p.notCompared;
        pair["left_out"] = p.leftOut;
        pair["notes"] = p.notes;
        pairs.push_back(pair);
    }
    const ordered_json report{{"test", run.testInput},
                              {"reference", run.referenceInput},
                              {"status", statusName(run.status)},
                              {"exit_code", int(run.status)},
                              {"mode", options.statistical ? "statistical" : "thresholds"},
                              {"thresholds", thresholdsJson(options)},
                              {"pairs", pairs}};
    return dumpJson(report, 2) + "\n";
}

}  // namespace versor
