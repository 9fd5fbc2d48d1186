#include "renderer/farm/task_attempt.h"

#include <algorithm>

#include <fmt/format.h>

#include "renderer/core/input_file.h"
#include "renderer/core/json_field_reader.h"
#include "renderer/core/json_output.h"

namespace versor {

namespace fs = std::filesystem;

namespace {

bool isCount(const nlohmann::json& value) { return value.is_number_integer() && value.get<std::int64_t>() >= 0; }

// Reads the fields of one report, naming the file and the JSON path of the field in every complaint.
using ReportReader = JsonFieldReader<ReportFormatError>;

// A [begin, end] pair of unit indices, begin <= end.
UnitRange readRange(const ReportReader& read, const nlohmann::json& object, const std::string& where, const char* key) {
    const nlohmann::json& value = read.member(object, where, key);
    if (!value.is_array() || value.size() != 2 || !isCount(value[0]) || !isCount(value[1]) ||
        value[1].get<std::size_t>() < value[0].get<std::size_t>())
        read.fail(jsonFieldPath(where, key), fmt::format("expected [begin, end] units, found {}", dumpJson(value)));
    return {value[0].get<std::size_t>(), value[1].get<std::size_t>()};
}

// The "status" field as one of `all`, by the names `name` gives them.
template <typename Status, std::size_t N>
Status readStatus(const ReportReader& read, const nlohmann::json& object, const std::string& where,
                  const Status (&all)[N], const char* (*name)(Status)) {
    const std::string found = read.text(object, where, "status");
    for (Status s : all)
        if (found == name(s)) return s;
    read.fail(jsonFieldPath(where, "status"),
              fmt::format("expected a status such as \"{}\", found \"{}\"", name(all[0]), found));
}

constexpr FrameRecordStatus kFrameStatuses[] = {FrameRecordStatus::Pending,         FrameRecordStatus::Rendered,
                                                FrameRecordStatus::CompleteSkipped, FrameRecordStatus::ClaimedByOther,
                                                FrameRecordStatus::Failed,          FrameRecordStatus::Interrupted};
constexpr SceneRecordStatus kSceneStatuses[] = {SceneRecordStatus::Pending, SceneRecordStatus::Rendering,
                                                SceneRecordStatus::Done, SceneRecordStatus::Failed,
                                                SceneRecordStatus::Interrupted};

constexpr TemporalPassStatus kTemporalPassStatuses[] = {TemporalPassStatus::Pending, TemporalPassStatus::Done,
                                                        TemporalPassStatus::LeftToOther,
                                                        TemporalPassStatus::Interrupted, TemporalPassStatus::Failed};

// A scene's "temporal_denoise": null, or absent in a report of a versor before it was recorded.
std::optional<TemporalPassRecord> parseTemporalPass(const ReportReader& read, const nlohmann::json& scene,
                                                    const std::string& where) {
    const auto found = scene.find("temporal_denoise");
    if (found == scene.end() || found->is_null()) return std::nullopt;
    const std::string at = where + ".temporal_denoise";
    if (!found->is_object()) read.fail(at, fmt::format("expected an object or null, found {}", dumpJson(*found)));
    TemporalPassRecord pass;
    pass.status = readStatus(read, *found, at, kTemporalPassStatuses, temporalPassStatusName);
    pass.frames = read.text(*found, at, "frames");
    pass.denoised = read.count(*found, at, "denoised");
    pass.seconds = read.number(*found, at, "seconds");
    return pass;
}

FrameRecord parseFrame(const ReportReader& read, const nlohmann::json& json, const std::string& where) {
    FrameRecord frame;
    frame.unit = read.count(json, where, "unit");
    const nlohmann::json& number = read.member(json, where, "frame");
    if (!number.is_number_integer())
        read.fail(where + ".frame", fmt::format("expected an integer, found {}", dumpJson(number)));
    frame.frame = number.get<std::int32_t>();
    frame.status = readStatus(read, json, where, kFrameStatuses, frameRecordStatusName);
    frame.seconds = read.number(json, where, "seconds");
    frame.samplesPerSecond = read.number(json, where, "samples_per_second");
    frame.output = read.text(json, where, "output");
    frame.error = read.textOrNull(json, where, "error");
    frame.note = read.textOrNull(json, where, "note");
    return frame;
}

SceneRecord parseScene(const ReportReader& read, const nlohmann::json& json, const std::string& where) {
    SceneRecord scene;
    scene.job = read.count(json, where, "job");
    scene.path = read.text(json, where, "path");
    scene.origin = read.text(json, where, "origin");
    scene.overrides = read.text(json, where, "overrides");
    scene.units = readRange(read, json, where, "units");
    scene.status = readStatus(read, json, where, kSceneStatuses, sceneRecordStatusName);
    scene.error = read.textOrNull(json, where, "error");
    scene.seconds = read.number(json, where, "seconds");
    scene.temporalDenoise = parseTemporalPass(read, json, where);
    const nlohmann::json& frames = read.member(json, where, "frames");
    if (!frames.is_array()) read.fail(where + ".frames", "expected an array");
    for (std::size_t i = 0; i < frames.size(); ++i)
        scene.frames.push_back(parseFrame(read, frames[i], fmt::format("{}.frames[{}]", where, i)));
    return scene;
}

}  // namespace

BatchReport parseBatchReport(const nlohmann::json& json, const std::string& origin) {
    const ReportReader read(origin);
    if (read.text(json, "", "format") != "versor-batch-report")
        read.fail("format", fmt::format("expected \"versor-batch-report\", found {}", dumpJson(json["format"])));
    if (read.count(json, "", "version") != 1)
        read.fail("version", fmt::format("expected 1, found {}", dumpJson(json["version"])));
    BatchReport report;
    report.state = read.text(json, "", "state");
    const nlohmann::json& job = read.member(json, "", "job");
    report.fingerprint = read.text(job, "job", "fingerprint");
    report.jobCount = read.count(job, "job", "jobs");
    report.unitCount = read.count(job, "job", "units");
    const nlohmann::json& shard = read.member(json, "", "shard");
    report.shard = {read.count(shard, "shard", "index"), read.count(shard, "shard", "count")};
    if (report.shard.count == 0 || report.shard.index >= report.shard.count)
        read.fail("shard", fmt::format("expected index < count, found {}", dumpJson(shard)));
    report.units = readRange(read, shard, "shard", "units");
    const nlohmann::json& worker = read.member(json, "", "worker");
    report.host = read.text(worker, "worker", "host");
    const nlohmann::json& pid = read.member(worker, "worker", "pid");
    if (!pid.is_number_integer()) read.fail("worker.pid", fmt::format("expected an integer, found {}", dumpJson(pid)));
    report.pid = pid.get<std::int64_t>();
    report.started = read.text(worker, "worker", "started");
    report.finished = read.textOrNull(worker, "worker", "finished");
    const nlohmann::json& scenes = read.member(json, "", "scenes");
    if (!scenes.is_array()) read.fail("scenes", "expected an array");
    for (std::size_t i = 0; i < scenes.size(); ++i)
        report.scenes.push_back(parseScene(read, scenes[i], fmt::format("scenes[{}]", i)));
    return report;
}

BatchReport readBatchReport(const fs::path& path) {
    const std::string text = readInputFile(path.string(), kMaxJsonInputBytes);
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(text);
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
