#include "renderer/farm/slurm_client.h"

#include <cctype>
#include <cstdlib>
#include <optional>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/process_runner.h"

namespace versor {

namespace {

std::string_view trim(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    return text;
}

bool allDigits(std::string_view text) {
    if (text.empty()) return false;
    for (char c : text)
        if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
}

std::size_t toIndex(std::string_view digits) {
    std::size_t value = 0;
    for (char c : digits) value = value * 10 + static_cast<std::size_t>(c - '0');
    return value;
}

// "0-3,5" (a "%2" limit already cut off) into its indices; false for anything else.
bool expandIndexList(std::string_view list, std::set<std::size_t>& into) {
    while (!list.empty()) {
        const std::size_t comma = list.find(',');
        const std::string_view item = list.substr(0, comma);
        list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 1);
        const std::size_t dash = item.find('-');
        const std::string_view first = item.substr(0, dash);
        const std::string_view last = dash == std::string_view::npos ? first : item.substr(dash + 1);
        if (!allDigits(first) || !allDigits(last) || toIndex(last) < toIndex(first)) return false;
        // A queued group is never larger than Slurm's MaxArraySize; bound it anyway.
        if (toIndex(last) - toIndex(first) > 10'000'000) return false;
        for (std::size_t i = toIndex(first); i <= toIndex(last); ++i) into.insert(i);
    }
    return true;
}

std::string stderrExcerpt(const CapturedProcess& run) {
    const std::string_view text = trim(run.err);
    return text.empty() ? "it printed nothing on stderr" : std::string(text);
}

}  // namespace

std::filesystem::path requireProgram(const std::string& name) {
    const char* path = std::getenv("PATH");
    const std::string searchPath = path ? path : "";
    if (std::optional<std::filesystem::path> found = findProgram(name, searchPath)) return *found;
    throw Error(
        fmt::format("{} not found on PATH ({}): versor farm needs Slurm's client tools (sbatch, squeue); "
                    "install slurm-client or run it on a submit host of the cluster",
                    name, searchPath.empty() ? "empty" : searchPath));
}

std::string parseSbatchJobId(std::string_view text) {
    const std::string_view line = trim(text.substr(0, text.find('\n')));
    const std::string_view id = line.substr(0, line.find(';'));
    if (!allDigits(id))
        throw Error(fmt::format("sbatch --parsable printed \"{}\", expected a job id such as \"1234\"", trim(text)));
    return std::string(id);
}

std::string submitArrayJob(const std::filesystem::path& script, const std::string& arraySpec) {
    const std::filesystem::path sbatch = requireProgram("sbatch");
    const CapturedProcess run = runCaptured(sbatch, {"--parsable", "--array=" + arraySpec, script.string()});
    if (!run.succeeded())
        throw Error(fmt::format("sbatch --array={} {} failed ({}): {}", arraySpec, script.string(), run.describeExit(),
                                stderrExcerpt(run)));
    return parseSbatchJobId(run.out);
}

std::map<std::string, std::set<std::size_t>> parseSqueueTasks(std::string_view squeueText) {
    std::map<std::string, std::set<std::size_t>> tasks;
    while (!squeueText.empty()) {
        const std::size_t newline = squeueText.find('\n');
        const std::string_view line = trim(squeueText.substr(0, newline));
        squeueText = newline == std::string_view::npos ? std::string_view() : squeueText.substr(newline + 1);
        const std::size_t underscore = line.find('_');
        if (underscore == std::string_view::npos || !allDigits(line.substr(0, underscore))) continue;
        const std::string job(line.substr(0, underscore));
        std::string_view rest = line.substr(underscore + 1);
        if (rest.size() >= 2 && rest.front() == '[' && rest.back() == ']') {
            rest = rest.substr(1, rest.size() - 2);
            rest = rest.substr(0, rest.find('%'));
        }
        std::set<std::size_t> indices;
        if (expandIndexList(rest, indices)) tasks[job].insert(indices.begin(), indices.end());
    }
    return tasks;
}

std::map<std::string, std::set<std::size_t>> queuedArrayTasks(const std::string& jobName) {
    const std::filesystem::path squeue = requireProgram("squeue");
    const CapturedProcess run = runCaptured(squeue, {"-h", "-r", "-o", "%i", "--name=" + jobName});
    if (!run.succeeded())
        throw Error(fmt::format("squeue --name={} failed ({}): {}", jobName, run.describeExit(), stderrExcerpt(run)));
    return parseSqueueTasks(run.out);
}

}  // namespace versor
