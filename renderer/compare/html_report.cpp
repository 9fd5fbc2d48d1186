#include "renderer/compare/html_report.h"

#include <algorithm>

#include <fmt/format.h>

#include "renderer/compare/text_report.h"
#include "renderer/compare/thumbnail.h"
#include "renderer/core/plural.h"

namespace versor {

namespace {

constexpr std::string_view kStyle = R"(
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; }
code { font-size: 13px; }
.match { color: #1a7f37; } .warning { color: #9a6700; }
.failure, .mismatch, .unreadable { color: #cf222e; }
section { border-top: 1px solid #ccc; padding: 0.5em 0 1em; }
h2 { font-size: 16px; margin: 0.4em 0; }
.images { display: flex; gap: 12px; flex-wrap: wrap; }
figure { margin: 0; } figcaption { font-size: 12px; color: #555; max-width: 256px; }
img { width: 256px; image-rendering: pixelated; display: block; background: #888; }
.swap .reference { display: none; }
.swap:hover .test { display: none; } .swap:hover .reference { display: block; }
table { border-collapse: collapse; margin-top: 0.6em; font-size: 13px; }
th, td { padding: 2px 8px; text-align: right; border-bottom: 1px solid #eee; }
th:first-child, td:first-child, td.verdict { text-align: left; }
li { margin: 0.2em 0; }
)";

std::string dataUri(const std::vector<unsigned char>& png) { return "data:image/png;base64," + base64(png); }

std::string figureHtml(const PairComparison& p) {
    if (p.testThumbnail.empty()) return "<p>(no colour channels to show)</p>";
    std::string html = "<div class=\"images\">";
    html += fmt::format(
        "<figure class=\"swap\"><img class=\"test\" alt=\"test\" src=\"{}\"><img class=\"reference\" alt=\"reference\" "
        "src=\"{}\"><figcaption>test (hover: reference)</figcaption></figure>",
        dataUri(p.testThumbnail), dataUri(p.referenceThumbnail));
    html += fmt::format("<figure><img alt=\"reference\" src=\"{}\"><figcaption>reference</figcaption></figure>",
                        dataUri(p.referenceThumbnail));
    html += fmt::format(
        "<figure><img alt=\"difference\" src=\"{}\"><figcaption>difference ({}): dark = none, teal = at the "
        "threshold, yellow = twice it or more</figcaption></figure>",
        dataUri(p.heatMapThumbnail), escapeHtml(p.heatMapSet));
    return html + "</div>";
}

std::string statisticalCell(const SetComparison& s) {
    if (!s.statistical) return "";
    const StatisticalResult& r = *s.statistical;
    std::string bias;
    for (std::size_t c = 0; c < r.biasZ.size(); ++c) bias += fmt::format("{}{:.2f}", c ? ", " : "", r.biasZ[c]);
    return fmt::format("{} / {} outliers; min p {:.3g}; bias z {} (limit {:.2f}); region z {:.2f} (limit {:.2f})",
                       r.outliers, r.allowedOutliers, r.smallestP, bias, r.biasLimit, r.largestTileZ, r.tileLimit);
}

// The share of pixels over a threshold; a set judged statistically was not judged by the
// thresholds, so a percentage there would claim what did not decide anything.
std::string thresholdShare(const SetComparison& s, std::uint64_t count, double pixels) {
    return s.statistical ? "&mdash;" : fmt::format("{:.3g}%", 100.0 * double(count) / pixels);
}

std::string metricsTable(const PairComparison& p) {
    std::string html =
        "<table><tr><th>set</th><th>verdict</th><th>MAE</th><th>RMSE</th><th>PSNR</th><th>relMSE</th><th>max</th>"
        "<th>at</th><th>over fail</th><th>over warn</th><th>statistical</th></tr>";
    for (const SetComparison& s : p.sets) {
        const ImageMetrics& m = s.metrics;
        const double pixels = double(std::max<std::uint64_t>(s.counts.pixels, 1));
        const std::string_view verdict = verdictName(s.verdict.verdict);
        html += fmt::format(
            "<tr><td>{}</td><td class=\"verdict {}\">{}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}"
            "</td><td>{:.4g}</td><td>{}, {}, {}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escapeHtml(s.set.name), verdict, verdict, m.meanAbsoluteError, m.rootMeanSquareError, m.psnr, m.relativeMse,
            m.maxAbsoluteError, m.maxX, m.maxY, escapeHtml(m.maxChannel),
            thresholdShare(s, s.counts.failPixels, pixels), thresholdShare(s, s.counts.warnPixels, pixels),
            escapeHtml(statisticalCell(s)));
    }
    return html + "</table>";
}

std::string nameList(const std::vector<std::string>& names) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + escapeHtml(n);
    return list;
}

// What decided a pair: its error, or the findings of its verdict's severity, else "".
std::string decidingReason(const PairComparison& p) {
    if (!p.error.empty()) return p.error;
    std::string reason;
    for (const SetComparison& s : p.sets)
        for (const Finding& f : s.verdict.findings)
            if (int(f.verdict) == int(p.status))
                reason += fmt::format("{}{}: {}", reason.empty() ? "" : "; ", s.set.name, f.metric);
    return reason;
}

// One row per pair, most severe first, each linking to its section.
std::string summaryTable(const std::vector<const PairComparison*>& order) {
    std::string html =
        "<table class=\"summary\"><tr><th>pair</th><th>verdict</th><th>sets</th><th>decided by</th></tr>";
    for (std::size_t i = 0; i < order.size(); ++i) {
        const PairComparison& p = *order[i];
        const std::string_view status = statusName(p.status);
        std::vector<std::string> sets;
        for (const SetComparison& s : p.sets) sets.push_back(s.set.name);
        html += fmt::format(
            "<tr><td><a href=\"#pair{}\">{}</a></td><td class=\"verdict {}\">{}</td><td>{}</td>"
            "<td class=\"verdict\">{}</td></tr>",
            i, escapeHtml(pairName(p.pair)), status, status, nameList(sets), escapeHtml(decidingReason(p)));
    }
    return html + "</table>\n";
}

std::string pairHtml(const PairComparison& p, std::size_t index) {
    const std::string_view status = statusName(p.status);
    std::string html =
        fmt::format("<section class=\"pair {}\" id=\"pair{}\"><h2>{} &mdash; <span class=\"{}\">{}</span></h2>", status,
                    index, escapeHtml(pairName(p.pair)), status, status);
    html += fmt::format("<p>test <code>{}</code>, reference <code>{}</code></p>", escapeHtml(p.pair.testPath),
                        escapeHtml(p.pair.referencePath));
    if (!p.error.empty()) return html + fmt::format("<p class=\"{}\">{}</p></section>\n", status, escapeHtml(p.error));
    std::string reasons;
    for (const SetComparison& s : p.sets)
        for (const Finding& f : s.verdict.findings)
            reasons += fmt::format("<li class=\"{}\">{}: {}: {}</li>", verdictName(f.verdict), escapeHtml(s.set.name),
                                   escapeHtml(f.metric), escapeHtml(f.text));
    if (!reasons.empty()) html += "<ul>" + reasons + "</ul>";
    for (const std::string& note : p.notes) html += "<p>note: " + escapeHtml(note) + "</p>";
    if (!p.notCompared.empty())
        html += "<p>not compared (only one image has them): " + nameList(p.notCompared) + "</p>";
    if (!p.leftOut.empty())
        html +=
            "<p>not compared (the statistical test judges colour; name them with --channels to compare them by "
            "thresholds): " +
            nameList(p.leftOut) + "</p>";
    return html + figureHtml(p) + metricsTable(p) + "</section>\n";
}

}  // namespace

std::string escapeHtml(std::string_view text) {
    std::string escaped;
    escaped.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': escaped += "&amp;"; break;
            case '<': escaped += "&lt;"; break;
            case '>': escaped += "&gt;"; break;
            case '"': escaped += "&quot;"; break;
            case '\'': escaped += "&#39;"; break;
            default: escaped += c;
        }
    }
    return escaped;
}

std::string htmlReport(const CompareRun& run, const CompareOptions& options) {
    std::vector<const PairComparison*> order;
    for (const PairComparison& p : run.pairs) order.push_back(&p);
    std::stable_sort(order.begin(), order.end(),
                     [](const PairComparison* a, const PairComparison* b) { return a->status > b->status; });
    const std::string_view status = statusName(run.status);
    std::string html = fmt::format(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>versor compare: {} against {}</title>"
        "<style>{}</style></head><body>\n<h1>versor compare</h1>\n<p>test <code>{}</code> against reference <code>{}"
        "</code>: <strong class=\"{}\">{}</strong> (exit {}), {}, judged by {}.</p>\n",
        escapeHtml(run.testInput), escapeHtml(run.referenceInput), kStyle, escapeHtml(run.testInput),
        escapeHtml(run.referenceInput), status, status, int(run.status), plural(run.pairs.size(), "pair"),
        options.statistical ? "the statistical test (colour) and thresholds (other sets)" : "thresholds");
    html += summaryTable(order);
    for (std::size_t i = 0; i < order.size(); ++i) html += pairHtml(*order[i], i);
    return html + "</body></html>\n";
}

}  // namespace versor
