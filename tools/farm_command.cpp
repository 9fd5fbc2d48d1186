#include "tools/farm_command.h"

#include <cstdio>
#include <filesystem>

#include <fmt/core.h>

#include "renderer/batch/batch_error.h"
#include "renderer/batch/shard.h"
#include "renderer/core/json_output.h"
#include "renderer/farm/farm_error.h"
#include "renderer/farm/farm_job.h"
#include "renderer/farm/farm_state.h"
#include "renderer/farm/farm_submission.h"
#include "renderer/farm/job_script.h"
#include "renderer/farm/loaded_farm.h"
#include "renderer/farm/merged_report.h"
#include "renderer/image/atomic_file.h"
#include "renderer/turntable/contact_sheet.h"
#include "tools/number_range.h"

namespace versor::tools {

namespace fs = std::filesystem;

namespace {

constexpr int kIncomplete = 3;

void printWarning(const std::string& warning) { fmt::print(stderr, "versor: warning: {}\n", warning); }

FarmSubmitRequest submitRequest(const FarmCommand& c) {
    FarmSubmitRequest request;
    request.batch.scenes = c.scenes;
    request.batch.jobFile = c.jobFile;
    const auto add = [&](const char* option, const auto& value) {
        if (value) request.batch.overrides.emplace_back(option, fmt::format("{}", *value));
    };
    add("--frames", c.frames);
    for (auto& pair : c.overrides.arguments()) request.batch.overrides.push_back(std::move(pair));
    request.batch.claimTimeoutSeconds = c.claimTimeoutSeconds;
    request.shards = c.shards;
    request.name = c.name;
    request.farmDir = c.farmDir;
    request.versor = c.versorPath;
    request.slurm = {c.partition, c.timeLimit, c.maxRunning, c.sbatchArguments};
    request.workdir = fs::current_path();
    return request;
}

void writeText(const fs::path& path, const std::string& text) {
    AtomicFile file(path);
    file.write(text.data(), text.size());
    file.commit();
}

void printStatus(const LoadedFarm& farm) {
    std::size_t complete = 0;
    for (const UnitState& unit : farm.state.units) complete += unit.complete;
    fmt::print("farm job {} ({}): batch {}, {} of {} frames complete, {} shards\n", farm.job.name, farm.dir.string(),
               farm.plan.fingerprint, complete, farm.state.units.size(), farm.job.shardCount);
    for (const ShardState& shard : farm.state.shards) {
        std::string attempts;
        for (const std::string& name : shard.attempts) attempts += (attempts.empty() ? "" : ", ") + name;
        std::vector<std::size_t> units;
        for (std::size_t u = shard.units.begin; u < shard.units.end; ++u) units.push_back(u);
        const std::string missing = shard.missing.empty() ? ""
                                    : shard.missing.size() == units.size()
                                        ? "; missing all"
                                        : "; missing " + describeUnits(farm.plan, shard.missing);
        fmt::print("shard {} ({}): {}{}{}{}\n", shard.index, describeUnits(farm.plan, units),
                   shardStatusName(shard.status), attempts.empty() ? "" : fmt::format("; attempts {}", attempts),
                   shard.lastState.empty() ? "" : fmt::format(" (last {})", shard.lastState), missing);
        for (std::size_t u : shard.missing)
            if (!farm.state.units[u].error.empty())
                fmt::print("    {}: {}\n", describeUnits(farm.plan, {u}), farm.state.units[u].error);
    }
    for (std::size_t u : farm.state.renderedTwice())
        fmt::print("warning: {} was rendered by {} attempts\n", describeUnits(farm.plan, {u}),
                   farm.state.units[u].renderedBy.size());
    for (const std::string& note : farm.state.notes) fmt::print("note: {}\n", note);
    const std::vector<std::size_t> recover = farm.state.shardsToRecover();
    if (!recover.empty())
        fmt::print("to recover: shards {} (versor farm recover {})\n", formatArrayIndices(recover), farm.dir.string());
}

int runSubmit(const FarmCommand& c) {
    PreparedFarmJob prepared;
    try {
        prepared = prepareFarmJob(submitRequest(c));
    } catch (const BatchInputError& e) {
        fmt::print(stderr, "versor: error: {}\n", e.what());
        return 2;
    }
    if (c.dryRun) {
        const std::string script = FarmPaths{prepared.dir}.script().string();
        fmt::print("{}", prepared.script);
        fmt::print("# versor farm submit would write this to {} and run:\n# sbatch --parsable --array={} {}\n", script,
                   prepared.array, script);
        return 0;
    }
    const std::string jobId = submitFarmJob(prepared);
    const FarmJob& job = prepared.job;
    fmt::print("submitted Slurm job {}: array {} ({} shards of {} frames, batch {}); folder {}\n", jobId,
               prepared.array, job.shardCount, job.unitCount, job.fingerprint, prepared.dir.string());
    return 0;
}

int runStatus(const FarmCommand& c) {
    const LoadedFarm farm = loadFarm(c.dir, printWarning);
    printStatus(farm);
    return farm.state.complete() ? 0 : kIncomplete;
}

int runRecover(const FarmCommand& c) {
    LoadedFarm farm = loadFarm(c.dir, printWarning);
    const FarmRecovery recovery = planRecovery(farm);
    if (recovery.shards.empty()) {
        fmt::print("nothing to recover: {}\n", farm.state.complete()
                                                   ? "every shard is complete"
                                                   : "the shards that are not complete are still queued");
        return 0;
    }
    for (std::size_t i : recovery.shards) {
        const ShardState& shard = farm.state.shards[i];
        fmt::print("shard {}: {}; missing {}\n", i, shardStatusName(shard.status),
                   describeUnits(farm.plan, shard.missing));
    }
    if (c.dryRun) {
        fmt::print("would run: sbatch --parsable --array={} {}\n", recovery.array,
                   FarmPaths{farm.dir}.script().string());
        return 0;
    }
    const std::string jobId = resubmitShards(farm, recovery);
    fmt::print("resubmitted shards {} as Slurm job {}\n", recovery.array, jobId);
    return 0;
}

// One contact sheet per scene with complete frames, beside the page: <page stem>.<scene>.png.
std::vector<std::string> writeSheets(const MergedReport& merged, const fs::path& page) {
    std::vector<std::string> sheets;
    for (std::size_t s = 0; s < merged.batch.scenes.size(); ++s) {
        std::vector<std::string> frames;
        for (const FrameRecord& frame : merged.batch.scenes[s].frames)
            if (merged.state.units[frame.unit].complete)
                frames.push_back(resolveIn(merged.job.workdir, frame.output).string());
        if (frames.empty()) {
            sheets.emplace_back();
            continue;
        }
        const std::string name = fmt::format("{}.scene-{}.png", page.stem().string(), s);
        try {
            writeContactSheet(frames, (page.parent_path() / name).string());
            sheets.push_back(name);
        } catch (const Error& e) {
            fmt::print(stderr, "versor: warning: no contact sheet for {}: {}\n", merged.batch.scenes[s].path, e.what());
            sheets.emplace_back();
        }
    }
    return sheets;
}

int runReport(const FarmCommand& c) {
    LoadedFarm farm = loadFarm(c.dir, printWarning);
    const MergedReport merged = mergeFarmReport(farm.job, farm.dir, farm.plan, farm.state, std::move(farm.attempts));
    fmt::print("{}", merged.table());
    if (c.jsonPath) {
        writeText(*c.jsonPath, dumpJson(merged.toJson(), 2) + "\n");
        fmt::print("report: {}\n", *c.jsonPath);
    }
    if (c.htmlPath) {
        const fs::path page = fs::absolute(*c.htmlPath);
        writeText(page, merged.html(writeSheets(merged, page)));
        fmt::print("page: {}\n", *c.htmlPath);
    }
    return farm.state.complete() ? 0 : kIncomplete;
}

}  // namespace

CLI::App* FarmCommand::attach(CLI::App& app) {
    CLI::App* farm = app.add_subcommand("farm", "Render a batch on a Slurm cluster: one array task per shard");
    farm->footer(
        "Exit codes: 0 done, 1 error, 2 bad command line or not a farm folder; status also 3 when some frame is not "
        "complete.");
    farm->require_subcommand(1);

    submitApp = farm->add_subcommand("submit", "Write the array job script of a batch and submit it with sbatch");
    submitApp->add_option("scenes", scenes,
                          "Scene files, folders of them (*.json) or quoted globs, as for versor batch");
    submitApp->add_option("--job-file", jobFile, "A job file, as for versor batch");
    submitApp->add_option("--shards", shards, "Split the batch into this many shards, one array task each")
        ->required()
        ->check(numberRange(std::size_t{1}, kMaxShardCount));
    submitApp->add_option("--farm-dir", farmDir,
                          "The job's folder, on a file system every node sees (default farm/NAME)");
    submitApp->add_option("--name", name, "The job's name (default: the batch's fingerprint); Slurm's is versor-NAME");
    submitApp->add_option("--versor", versorPath, "The versor executable the tasks run (default: this one)");
    submitApp->add_option("--partition", partition, "sbatch --partition");
    submitApp->add_option("--max-running", maxRunning, "At most this many tasks at once (--array=...%K)")
        ->check(numberRange(std::size_t{1}, kMaxShardCount));
    submitApp->add_option("--time", timeLimit, "sbatch --time of each task, e.g. 30 or 2:00:00");
    submitApp->add_option("--sbatch-arg", sbatchArguments,
                          "One more sbatch option for the script, e.g. --sbatch-arg=--mem=4G (repeatable)");
    submitApp->add_flag("--dry-run", dryRun, "Print the job script and the sbatch command; write and submit nothing");
    submitApp->add_option("--frames", frames, "Frames of every animated scene whose job does not say, e.g. 1-240x2");
    overrides.attach(*submitApp, "Worker threads per task (0 = all)", "Output path or pattern (one scene only)");
    submitApp->add_option("--claim-timeout", claimTimeoutSeconds, "versor batch --claim-timeout, seconds")
        ->check(numberRange(0.05, 86400.0));

    statusApp = farm->add_subcommand("status",
                                     "Per shard: complete, failed, incomplete, never ran or queued (exit 0 "
                                     "only when every frame is complete, 3 otherwise)");
    statusApp->add_option("dir", dir, "The farm folder")->required();
    recoverApp =
        farm->add_subcommand("recover", "Resubmit only the shards that are not complete, with the same script");
    recoverApp->add_option("dir", dir, "The farm folder")->required();
    recoverApp->add_flag("--dry-run", dryRun, "Print the sbatch command; submit nothing");
    reportApp = farm->add_subcommand("report", "One merged report of every shard: a table, JSON, HTML");
    reportApp->add_option("dir", dir, "The farm folder")->required();
    reportApp->add_option("--json", jsonPath, "Write the merged report as JSON (the batch report's form) to FILE");
    reportApp->add_option("--html", htmlPath, "Write an HTML page with a contact sheet per scene to FILE");
    return farm;
}

int FarmCommand::run() const {
    try {
        if (submitApp->parsed()) return runSubmit(*this);
        if (statusApp->parsed()) return runStatus(*this);
        if (recoverApp->parsed()) return runRecover(*this);
        if (reportApp->parsed()) return runReport(*this);
    } catch (const FarmInputError& e) {
        fmt::print(stderr, "versor: error: {}\n", e.what());
        return 2;
    }
    return 2;
}

}  // namespace versor::tools
