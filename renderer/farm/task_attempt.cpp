#include "renderer/farm/task_attempt.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace versor {

namespace fs = std::filesystem;

namespace {

bool isCount(const nlohmann::json& value) { return value.is_number_integer() && value.get<std::int64_t>() >= 0; }

// Reads the fields of one report, naming the file and the field in every complaint.
// "scenes[0].path", or "format" at the top level.
std::string field(const std::string& where, const char* key) {
    return where == "top level" ? std::string(key) : where + "." + key;
}

class ReportReader {
public:
    explicit ReportReader(const std::string& origin) : m_origin(origin) {}

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw ReportFormatError(fmt::format("{}: {}: {} (not a versor batch report?)", m_origin, where, what));
    }

    const nlohmann::json& member(const nlohmann::json& object, const std::string& where, const char* key) const {
        if (!object.is_object()) fail(where, fmt::format("expected an object, found {}", object.type_name()));
        const auto it = object.find(key);
        if (it == object.end()) fail(where, fmt::format("expected a field \"{}\", found none", key));
        return *it;
    }
    std::string text(const nlohmann::json& object, const std::string& where, const char* key, bool nullable = false) const {
        const nlohmann::json& value = member(object, where, key);
        if (nullable && value.is_null()) return {};
        if (!value.is_string())
            fail(field(where, key), fmt::format("expected a string, found {}", value.dump()));
        return value.get<std::string>();
    }
    std::size_t count(const nlohmann::json& object, const std::string& where, const char* key) const {
        const nlohmann::json& value = member(object, where, key);
        if (!value.is_number_integer() || value.get<std::int64_t>() < 0)
            fail(field(where, key), fmt::format("expected a whole number, found {}", value.dump()));
        return value.get<std::size_t>();
    }
    double number(const nlohmann::json& object, const std::string& where, const char* key) const {
        const nlohmann::json& value = member(object, where, key);
        if (!value.is_number())
            fail(field(where, key), fmt::format("expected a number, found {}", value.dump()));
        return value.get<double>();
    }
    UnitRange range(const nlohmann::json& object, const std::string& where, const char* key) const {
        const nlohmann::json& value = member(object, where, key);
        if (!value.is_array() || value.size() != 2 || !isCount(value[0]) || !isCount(value[1]) ||
            value[1].get<std::size_t>() < value[0].get<std::size_t>())
            fail(field(where, key), fmt::format("expected [begin, end] units, found {}", value.dump()));
        return {value[0].get<std::size_t>(), value[1].get<std::size_t>()};
    }
    template <typename Status, std::size_t N>
    Status status(const nlohmann::json& object, const std::string& where, const Status (&all)[N],
                  const char* (*name)(Status)) const {
        const std::string found = text(object, where, "status");
        for (Status s : all)
            if (found == name(s)) return s;
        fail(where + ".status", fmt::format("expected a status such as \"{}\", found \"{}\"", name(all[0]), found));
    }

private:
    std::string m_origin;
};

constexpr FrameRecordStatus kFrameStatuses[] = {
    FrameRecordStatus::Pending, FrameRecordStatus::Rendered,       FrameRecordStatus::CompleteSkipped,
    FrameRecordStatus::ClaimedByOther, FrameRecordStatus::Failed, FrameRecordStatus::Interrupted};
constexpr SceneRecordStatus kSceneStatuses[] = {SceneRecordStatus::Pending, SceneRecordStatus::Rendering,
                                                SceneRecordStatus::Done, SceneRecordStatus::Failed,
                                                SceneRecordStatus::Interrupted};

FrameRecord parseFrame(const ReportReader& read, const nlohmann::json& json, const std::string& where) {
    FrameRecord frame;
    frame.unit = read.count(json, where, "unit");
    const nlohmann::json& number = read.member(json, where, "frame");
    if (!number.is_number_integer()) read.fail(where + ".frame", fmt::format("expected an integer, found {}", number.dump()));
    frame.frame = number.get<std::int32_t>();
    frame.status = read.status(json, where, kFrameStatuses, frameRecordStatusName);
    frame.seconds = read.number(json, where, "seconds");
    frame.samplesPerSecond = read.number(json, where, "samples_per_second");
    frame.output = read.text(json, where, "output");
    frame.error = read.text(json, where, "error", true);
    frame.note = read.text(json, where, "note", true);
    return frame;
}

SceneRecord parseScene(const ReportReader& read, const nlohmann::json& json, const std::string& where) {
    SceneRecord scene;
    scene.job = read.count(json, where, "job");
    scene.path = read.text(json, where, "path");
    scene.origin = read.text(json, where, "origin");
    scene.overrides = read.text(json, where, "overrides");
    scene.units = read.range(json, where, "units");
    scene.status = read.status(json, where, kSceneStatuses, sceneRecordStatusName);
    scene.error = read.text(json, where, "error", true);
    scene.seconds = read.number(json, where, "seconds");
    const nlohmann::json& frames = read.member(json, where, "frames");
    if (!frames.is_array()) read.fail(where + ".frames", "expected an array");
    for (std::size_t i = 0; i < frames.size(); ++i)
        scene.frames.push_back(parseFrame(read, frames[i], fmt::format("{}.frames[{}]", where, i)));
    return scene;
}

}  // namespace

BatchReport parseBatchReport(const nlohmann::json& json, const std::string& origin) {
    const ReportReader read(origin);
    if (read.text(json, "top level", "format") != "versor-batch-report")
        read.fail("format", fmt::format("expected \"versor-batch-report\", found {}", json["format"].dump()));
    if (read.count(json, "top level", "version") != 1)
        read.fail("version", fmt::format("expected 1, found {}", json["version"].dump()));
    BatchReport report;
    report.state = read.text(json, "top level", "state");
    const nlohmann::json& job = read.member(json, "top level", "job");
    report.fingerprint = read.text(job, "job", "fingerprint");
    report.jobCount = read.count(job, "job", "jobs");
    report.unitCount = read.count(job, "job", "units");
    const nlohmann::json& shard = read.member(json, "top level", "shard");
    report.shard = {read.count(shard, "shard", "index"), read.count(shard, "shard", "count")};
    if (report.shard.count == 0 || report.shard.index >= report.shard.count)
        read.fail("shard", fmt::format("expected index < count, found {}", shard.dump()));
    report.units = read.range(shard, "shard", "units");
    const nlohmann::json& worker = read.member(json, "top level", "worker");
    report.host = read.text(worker, "worker", "host");
    const nlohmann::json& pid = read.member(worker, "worker", "pid");
    if (!pid.is_number_integer()) read.fail("worker.pid", fmt::format("expected an integer, found {}", pid.dump()));
    report.pid = pid.get<std::int64_t>();
    report.started = read.text(worker, "worker", "started");
    report.finished = read.text(worker, "worker", "finished", true);
    const nlohmann::json& scenes = read.member(json, "top level", "scenes");
    if (!scenes.is_array()) read.fail("scenes", "expected an array");
    for (std::size_t i = 0; i < scenes.size(); ++i)
        report.scenes.push_back(parseScene(read, scenes[i], fmt::format("scenes[{}]", i)));
    return report;
}

BatchReport readBatchReport(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path.string(), "cannot be opened");
    std::ostringstream text;
    text << in.rdbuf();
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::parse_error& e) {
        throw ReportFormatError(fmt::format("{}: not valid JSON ({}); remove it if a task attempt is not worth keeping",
                                            path.string(), e.what()));
    }
    return parseBatchReport(json, path.string());
}

std::vector<TaskAttempt> readTaskAttempts(const fs::path& reportsDir) {
    std::vector<TaskAttempt> attempts;
    std::error_code error;
    if (!fs::is_directory(reportsDir, error)) return attempts;
    for (const fs::directory_entry& entry : fs::directory_iterator(reportsDir)) {
        const fs::path& path = entry.path();
        // The atomic writer's temporaries are hidden (".name.pid-n.tmp"): skip them.
        if (path.extension() != ".json" || path.filename().string().front() == '.') continue;
        attempts.push_back({path.stem().string(), path, readBatchReport(path)});
    }
    std::sort(attempts.begin(), attempts.end(), [](const TaskAttempt& a, const TaskAttempt& b) {
        return std::tie(a.report.started, a.name) < std::tie(b.report.started, b.name);
    });
    return attempts;
}

}  // namespace versor
