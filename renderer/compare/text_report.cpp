#include "renderer/compare/text_report.h"

#include <algorithm>
#include <array>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "renderer/core/plural.h"

namespace versor {

namespace {

std::string figure(double value) { return fmt::format("{:.4g}", value); }

std::string shareColumn(const SetComparison& set) {
    if (set.statistical)
        return fmt::format("{}/{} outliers", set.statistical->outliers, set.statistical->allowedOutliers);
    return fmt::format("{:.3g}%",
                       set.counts.pixels ? 100.0 * double(set.counts.failPixels) / double(set.counts.pixels) : 0.0);
}

}  // namespace

std::string pairName(const ComparePair& pair) {
    return pair.frame ? fmt::format("frame {} ({})", *pair.frame, pair.label) : pair.label;
}

std::string textTable(const CompareRun& run) {
    std::vector<std::array<std::string, 9>> rows;
    rows.push_back({"pair", "set", "verdict", "MAE", "RMSE", "PSNR", "relMSE", "max", "over fail"});
    for (const PairComparison& p : run.pairs) {
        if (!p.error.empty()) {
            rows.push_back({p.pair.label, "-", std::string(statusName(p.status)), "-", "-", "-", "-", "-", "-"});
            continue;
        }
        for (const SetComparison& s : p.sets) {
            const ImageMetrics& m = s.metrics;
            rows.push_back({p.pair.label, s.set.name, std::string(verdictName(s.verdict.verdict)),
                            figure(m.meanAbsoluteError), figure(m.rootMeanSquareError), figure(m.psnr),
                            figure(m.relativeMse), figure(m.maxAbsoluteError), shareColumn(s)});
        }
    }
    std::array<std::size_t, 9> widths{};
    for (const auto& row : rows)
        for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
    std::string text;
    for (const auto& row : rows) {
        std::string line;
        for (std::size_t c = 0; c < row.size(); ++c)
            line += c < 3 ? fmt::format("{:<{}}  ", row[c], widths[c]) : fmt::format("{:>{}}  ", row[c], widths[c]);
        line.erase(line.find_last_not_of(' ') + 1);
        text += line + "\n";
    }
    std::map<CompareStatus, int> counts;
    for (const PairComparison& p : run.pairs) ++counts[p.status];
    std::vector<std::string> parts;
    for (const auto& [status, count] : counts) parts.push_back(fmt::format("{} {}", count, statusName(status)));
    text += fmt::format("{}: {}; overall: {}\n", plural(run.pairs.size(), "pair"), fmt::join(parts, ", "),
                        statusName(run.status));
    return text;
}

std::vector<std::string> verdictLines(const CompareRun& run) {
    std::vector<std::string> lines;
    for (const PairComparison& p : run.pairs) {
        std::string line = fmt::format("{}: {}", pairName(p.pair), statusName(p.status));
        if (!p.error.empty()) line += ": " + p.error;
        for (const SetComparison& s : p.sets)
            for (const Finding& f : s.verdict.findings)
                if (int(f.verdict) == int(p.status))  // the reasons for this verdict, not the lesser ones
                    line += fmt::format("; {}: {}: {}", s.set.name, f.metric, f.text);
        if (line.find("; ") != std::string::npos) line.replace(line.find("; "), 2, ": ");
        for (const std::string& note : p.notes) line += " (note: " + note + ")";
        lines.push_back(std::move(line));
    }
    return lines;
}

}  // namespace versor
