#include "renderer/farm/farm_job.h"

#include <fmt/format.h>

#include "renderer/batch/batch_error.h"
#include "renderer/core/input_file.h"
#include "renderer/core/json_field_reader.h"
#include "renderer/core/json_output.h"
#include "renderer/farm/farm_error.h"
#include "renderer/image/atomic_file.h"

namespace versor {

namespace fs = std::filesystem;

namespace {

nlohmann::ordered_json optionalJson(const std::optional<std::string>& value) {
    return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

// Reads the fields of job.json, naming the file and the JSON path of the field in every complaint.
using FieldReader = JsonFieldReader<FarmInputError>;

std::optional<std::string> optionalText(const FieldReader& read, const nlohmann::json& object, const std::string& where,
                                        const char* key) {
    if (read.member(object, where, key).is_null()) return std::nullopt;
    return read.text(object, where, key);
}

FarmBatchArguments batchFromJson(const FieldReader& read, const nlohmann::json& json) {
    FarmBatchArguments batch;
    batch.scenes = read.texts(json, "batch", "scenes");
    batch.jobFile = optionalText(read, json, "batch", "job_file");
    const nlohmann::json& overrides = read.member(json, "batch", "overrides");
    if (!overrides.is_array()) read.fail("batch.overrides", "expected an array of [option, value] pairs");
    for (const nlohmann::json& pair : overrides) {
        if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
            read.fail("batch.overrides",
                      fmt::format("expected an [option, value] pair of strings, found {}", dumpJson(pair)));
        batch.overrides.emplace_back(pair[0].get<std::string>(), pair[1].get<std::string>());
    }
    const nlohmann::json& timeout = read.member(json, "batch", "claim_timeout");
    if (timeout.is_number()) {
        batch.claimTimeoutSeconds = timeout.get<double>();
    } else if (!timeout.is_null()) {
        read.fail("batch.claim_timeout",
                  fmt::format("expected a number of seconds or null, found {}", dumpJson(timeout)));
    }
    return batch;
}

FarmSlurmSettings slurmFromJson(const FieldReader& read, const nlohmann::json& json) {
    FarmSlurmSettings slurm;
    slurm.partition = optionalText(read, json, "slurm", "partition");
    slurm.timeLimit = optionalText(read, json, "slurm", "time");
    if (!read.member(json, "slurm", "max_running").is_null())
        slurm.maxRunning = read.count(json, "slurm", "max_running");
    slurm.extraArguments = read.texts(json, "slurm", "sbatch_args");
    return slurm;
}

}  // namespace

std::vector<std::string> FarmBatchArguments::toArguments() const {
    std::vector<std::string> arguments = scenes;
    if (jobFile) {
        arguments.push_back("--job-file");
        arguments.push_back(*jobFile);
    }
    for (const auto& [option, value] : overrides) {
        arguments.push_back(option);
        // --denoise and --denoise-temporal are flags on versor batch's command line ("on" is
        // their value in a job line's form).
        if (option != "--denoise" && option != "--denoise-temporal") arguments.push_back(value);
    }
    if (claimTimeoutSeconds) {
        arguments.push_back("--claim-timeout");
        arguments.push_back(fmt::format("{}", *claimTimeoutSeconds));
    }
    return arguments;
}

std::vector<BatchJob> FarmBatchArguments::jobs() const {
    std::vector<BatchJob> result;
    for (const std::string& argument : scenes)
        for (std::string& path : expandScenePath(argument)) result.push_back({std::move(path), "command line", {}});
    if (jobFile)
        for (BatchJob& job : readJobFile(*jobFile)) result.push_back(std::move(job));
    if (result.empty()) throw BatchInputError("expected scene files, folders or globs, or --job-file FILE; found none");
    return result;
}

SceneOverrides FarmBatchArguments::sceneOverrides() const {
    SceneOverrides result;
    for (const auto& [option, value] : overrides) {
        bool known = false;
        // The flag --denoise-temporal of versor batch's command line is the override --denoise
        // temporal (setOverride() knows the job line's form only).
        const bool temporal = option == "--denoise-temporal";
        try {
            known = setOverride(result, temporal ? "--denoise" : option, temporal ? "temporal" : value);
        } catch (const Error& e) {
            throw BatchInputError(e.what());
        }
        if (!known) throw BatchInputError(fmt::format("{}: not an override of versor batch", option));
    }
    return result;
}

nlohmann::ordered_json FarmJob::toJson() const {
    nlohmann::ordered_json overrides = nlohmann::ordered_json::array();
    for (const auto& [option, value] : batch.overrides) overrides.push_back({option, value});
    nlohmann::ordered_json submissionList = nlohmann::ordered_json::array();
    for (const FarmSubmission& s : submissions)
        submissionList.push_back(
            {{"job_id", s.jobId}, {"array", s.array}, {"kind", s.kind}, {"submitted", s.submitted}});
    return {{"format", "versor-farm-job"},
            {"version", 1},
            {"name", name},
            {"versor", versor},
            {"workdir", workdir},
            {"batch",
             {{"scenes", batch.scenes},
              {"job_file", optionalJson(batch.jobFile)},
              {"overrides", std::move(overrides)},
              {"claim_timeout", batch.claimTimeoutSeconds ? nlohmann::ordered_json(*batch.claimTimeoutSeconds)
                                                          : nlohmann::ordered_json(nullptr)}}},
            {"shards", shardCount},
            {"units", unitCount},
            {"fingerprint", fingerprint},
            {"slurm",
             {{"partition", optionalJson(slurm.partition)},
              {"time", optionalJson(slurm.timeLimit)},
              {"max_running",
               slurm.maxRunning ? nlohmann::ordered_json(*slurm.maxRunning) : nlohmann::ordered_json(nullptr)},
              {"sbatch_args", slurm.extraArguments}}},
            {"submissions", std::move(submissionList)}};
}

FarmJob FarmJob::fromJson(const nlohmann::json& json, const std::string& origin) {
    const FieldReader read(origin);
    if (!json.is_object() || json.value("format", "") != "versor-farm-job")
        read.fail("format", "expected a versor farm job (\"format\": \"versor-farm-job\")");
    if (read.count(json, "", "version") != 1)
        read.fail("version", fmt::format("expected version 1, found {}", dumpJson(json["version"])));
    FarmJob job;
    job.name = read.text(json, "", "name");
    job.versor = read.text(json, "", "versor");
    job.workdir = read.text(json, "", "workdir");
    job.batch = batchFromJson(read, read.member(json, "", "batch"));
    job.shardCount = read.count(json, "", "shards");
    if (job.shardCount == 0) read.fail("shards", "expected at least 1 shard, found 0");
    job.unitCount = read.count(json, "", "units");
    job.fingerprint = read.text(json, "", "fingerprint");
    job.slurm = slurmFromJson(read, read.member(json, "", "slurm"));
    const nlohmann::json& list = read.member(json, "", "submissions");
    if (!list.is_array()) read.fail("submissions", "expected an array");
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string where = fmt::format("submissions[{}]", i);
        job.submissions.push_back({read.text(list[i], where, "job_id"), read.text(list[i], where, "array"),
                                   read.text(list[i], where, "kind"), read.text(list[i], where, "submitted")});
    }
    return job;
}

FarmJob readFarmJob(const fs::path& dir) {
    std::error_code error;
    if (!fs::is_directory(dir, error))
        throw FarmInputError(fmt::format("{}: not a farm folder: {}", dir.string(),
                                         fs::exists(dir, error) ? "it is not a folder" : "no such folder"));
    const FarmPaths paths{dir};
    if (!fs::exists(paths.jobFile(), error))
        throw FarmInputError(
            fmt::format("{}: not a farm folder: it holds no job.json (made by versor farm submit)", dir.string()));
    const std::string text = readInputFile(paths.jobFile().string(), kMaxJsonInputBytes);
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw FarmInputError(fmt::format("{}: not valid JSON: {}", paths.jobFile().string(), e.what()));
    }
    return FarmJob::fromJson(json, paths.jobFile().string());
}

void writeFarmJob(const fs::path& dir, const FarmJob& job) {
    const std::string text = dumpJson(job.toJson(), 2) + "\n";
    AtomicFile file(FarmPaths{dir}.jobFile().string());
    file.write(text.data(), text.size());
    file.commit();
}

}  // namespace versor
