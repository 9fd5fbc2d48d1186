#include "tools/farm_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <fmt/core.h>

#include "renderer/batch/batch_error.h"
#include "renderer/batch/batch_plan.h"
#include "renderer/batch/batch_report.h"
#include "renderer/batch/plan_file.h"
#include "renderer/batch/shard.h"
#include "renderer/core/json_output.h"
#include "renderer/farm/farm_error.h"
#include "renderer/farm/farm_job.h"
#include "renderer/farm/farm_state.h"
#include "renderer/farm/job_script.h"
#include "renderer/farm/merged_report.h"
#include "renderer/farm/slurm_client.h"
#include "renderer/farm/task_attempt.h"
#include "renderer/image/atomic_file.h"
#include "renderer/turntable/contact_sheet.h"

namespace versor::tools {

namespace fs = std::filesystem;

namespace {

constexpr int kIncomplete = 3;

std::string absoluteText(const fs::path& workdir, const std::string& path) {
    return fs::path(path).is_absolute() ? path : (workdir / path).lexically_normal().string();
}

FarmBatchArguments batchArguments(const FarmCommand& c, const fs::path& workdir) {
    FarmBatchArguments batch;
    for (const std::string& scene : c.scenes) batch.scenes.push_back(absoluteText(workdir, scene));
    if (c.jobFile) batch.jobFile = absoluteText(workdir, *c.jobFile);
    const auto add = [&](const char* option, const auto& value) {
        if (value) batch.overrides.emplace_back(option, fmt::format("{}", *value));
    };
    add("--frames", c.frames);
    for (auto& pair : c.overrides.arguments()) batch.overrides.push_back(std::move(pair));
    batch.claimTimeoutSeconds = c.claimTimeoutSeconds;
    return batch;
}

std::string executablePath(const std::optional<std::string>& given) {
    if (given) {
        const fs::path path = fs::absolute(*given);
        if (::access(path.c_str(), X_OK) != 0)
            throw FarmInputError(fmt::format("--versor {}: not an executable file", *given));
        return path.string();
    }
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    if (error) throw Error("cannot tell where this versor executable is (/proc/self/exe); give it with --versor PATH");
    return self.string();
}

void writeText(const fs::path& path, const std::string& text) {
    AtomicFile file(path);
    file.write(text.data(), text.size());
    file.commit();
}

// The batch the tasks render: the plan written at submission (plan.json), or for a folder of
// an older versor without one, the batch planned again. Either way it is checked against the
// job's arguments now, so that a changed job list or scene is said, not silently rendered.
BatchPlan planJob(const FarmJob& job, const fs::path& dir) {
    const fs::path planPath = FarmPaths{dir}.plan();
    if (!fs::exists(planPath)) {
        BatchPlan plan = planBatch(job.batch.jobs(), job.batch.sceneOverrides());
        if (plan.fingerprint != job.fingerprint)
            fmt::print(stderr,
                       "versor: warning: the batch has changed since it was submitted (batch {} then, {} now: a scene, "
                       "the job file or a frame range); reports of the old batch are left out\n",
                       job.fingerprint, plan.fingerprint);
        return plan;
    }
    BatchPlan plan = readPlanFile(planPath.string());
    if (plan.fingerprint != job.fingerprint)
        throw FarmInputError(fmt::format("{}: batch {}, but job.json records batch {}: the farm folder was changed by hand",
                                         planPath.string(), plan.fingerprint, job.fingerprint));
    try {
        checkPlanMatchesJobs(plan, job.batch.jobs(), job.batch.sceneOverrides(), planPath.string());
    } catch (const BatchInputError& e) {
        fmt::print(stderr, "versor: warning: {}; its tasks would refuse to start\n", e.what());
    }
    return plan;
}

// The shards Slurm still has queued or running for any submission of `job`; none, with a
// warning, when squeue is not there to ask.
std::set<std::size_t> queuedShards(const FarmJob& job) {
    std::set<std::size_t> shards;
    std::map<std::string, std::set<std::size_t>> tasks;
    try {
        tasks = queuedArrayTasks("versor-" + job.name);
    } catch (const Error& e) {
        fmt::print(stderr, "versor: warning: cannot ask Slurm which tasks are still queued: {}\n", e.what());
        return shards;
    }
    for (const FarmSubmission& submission : job.submissions) {
        const auto it = tasks.find(submission.jobId);
        if (it != tasks.end())
            for (std::size_t t : it->second)
                if (t < job.shardCount) shards.insert(t);
    }
    return shards;
}

struct LoadedFarm {
    fs::path dir;
    FarmJob job;
    BatchPlan plan;
    std::vector<TaskAttempt> attempts;
    FarmState state;
};

LoadedFarm loadFarm(const std::string& dirText) {
    LoadedFarm farm;
    farm.dir = fs::absolute(dirText).lexically_normal();
    farm.job = readFarmJob(farm.dir);
    farm.plan = planJob(farm.job, farm.dir);
    farm.attempts = readTaskAttempts(FarmPaths{farm.dir}.reports());
    const std::vector<bool> complete = completeUnitsOnDisk(farm.plan, farm.job.workdir);
    farm.state = computeFarmState(farm.plan, farm.job.shardCount, complete, farm.attempts, queuedShards(farm.job));
    return farm;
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
        const std::string missing = shard.missing.empty()                  ? ""
                                    : shard.missing.size() == units.size() ? "; missing all"
                                                                           : "; missing " + describeUnits(farm.plan, shard.missing);
        fmt::print("shard {} ({}): {}{}{}{}\n", shard.index, describeUnits(farm.plan, units), shardStatusName(shard.status),
                   attempts.empty() ? "" : fmt::format("; attempts {}", attempts),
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

// The job `c` asks for, checked, and its folder. Throws BatchInputError and FarmInputError.
FarmJob prepareJob(const FarmCommand& c, fs::path& dir, BatchPlan& plan) {
    const fs::path workdir = fs::current_path();
    FarmJob job;
    job.batch = batchArguments(c, workdir);
    plan = planBatch(job.batch.jobs(), job.batch.sceneOverrides());
    if (c.shards > plan.units.size())
        throw FarmInputError(fmt::format("--shards {}: the batch has only {} frame{}; ask for at most {} shards", c.shards,
                                         plan.units.size(), plan.units.size() == 1 ? "" : "s", plan.units.size()));
    job.name = c.name ? *c.name : plan.fingerprint;
    if (job.name.empty() || job.name.find_first_of(" \t\n/'\"$`\\") != std::string::npos)
        throw FarmInputError(fmt::format("--name \"{}\": expected a name without spaces, quotes or slashes", job.name));
    dir = fs::absolute(c.farmDir ? fs::path(*c.farmDir) : fs::path("farm") / job.name).lexically_normal();
    if (dir.string().find_first_of(" \t\n") != std::string::npos)
        throw FarmInputError(fmt::format(
            "--farm-dir {}: expected a path without spaces (sbatch reads the log paths from #SBATCH lines)", dir.string()));
    if (fs::exists(FarmPaths{dir}.jobFile()))
        throw FarmInputError(fmt::format("{}: already holds a farm job; see versor farm status {} (or recover), or give "
                                         "another --farm-dir",
                                         dir.string(), dir.string()));
    job.versor = executablePath(c.versorPath);
    job.workdir = workdir.string();
    job.shardCount = c.shards;
    job.unitCount = plan.units.size();
    job.fingerprint = plan.fingerprint;
    job.slurm = {c.partition, c.timeLimit, c.maxRunning, c.sbatchArguments};
    return job;
}

int runSubmit(const FarmCommand& c) {
    FarmJob job;
    fs::path dir;
    BatchPlan plan;
    try {
        job = prepareJob(c, dir, plan);
    } catch (const BatchInputError& e) {
        fmt::print(stderr, "versor: error: {}\n", e.what());
        return 2;
    }
    std::vector<std::size_t> all(job.shardCount);
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    const std::string array = arraySpec(all, job.slurm.maxRunning);
    const FarmPaths paths{dir};
    const std::string script = makeJobScript(job, dir);
    if (c.dryRun) {
        fmt::print("{}", script);
        fmt::print("# versor farm submit would write this to {} and run:\n# sbatch --parsable --array={} {}\n",
                   paths.script().string(), array, paths.script().string());
        return 0;
    }
    requireProgram("sbatch");  // before anything is written
    fs::create_directories(paths.reports());
    fs::create_directories(paths.logs());
    // Planned once here, for every task (renderer/batch/plan_file.h).
    writePlanFile(paths.plan().string(), plan);
    writeText(paths.script(), script);
    fs::permissions(paths.script(), fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
    writeFarmJob(dir, job);
    std::string jobId;
    try {
        jobId = submitArrayJob(paths.script(), array);
    } catch (const Error& e) {
        throw Error(fmt::format("{}\nnothing was submitted; the job folder {} is ready: fix the cause, then run versor "
                                "farm recover {}",
                                e.what(), dir.string(), dir.string()));
    }
    job.submissions.push_back({jobId, formatArrayIndices(all), "submit", utcTimestamp()});
    writeFarmJob(dir, job);
    fmt::print("submitted Slurm job {}: array {} ({} shards of {} frames, batch {}); folder {}\n", jobId, array,
               job.shardCount, job.unitCount, job.fingerprint, dir.string());
    return 0;
}

int runStatus(const FarmCommand& c) {
    const LoadedFarm farm = loadFarm(c.dir);
    printStatus(farm);
    return farm.state.complete() ? 0 : kIncomplete;
}

int runRecover(const FarmCommand& c) {
    LoadedFarm farm = loadFarm(c.dir);
    const std::vector<std::size_t> indices = farm.state.shardsToRecover();
    if (indices.empty()) {
        fmt::print("nothing to recover: {}\n", farm.state.complete() ? "every shard is complete"
                                                                     : "the shards that are not complete are still queued");
        return 0;
    }
    const FarmPaths paths{farm.dir};
    if (!fs::exists(paths.script()))
        throw FarmInputError(fmt::format("{}: no job script (job.sbatch) to resubmit", farm.dir.string()));
    const std::string array = arraySpec(indices, farm.job.slurm.maxRunning);
    for (std::size_t i : indices) {
        const ShardState& shard = farm.state.shards[i];
        fmt::print("shard {}: {}; missing {}\n", i, shardStatusName(shard.status), describeUnits(farm.plan, shard.missing));
    }
    if (c.dryRun) {
        fmt::print("would run: sbatch --parsable --array={} {}\n", array, paths.script().string());
        return 0;
    }
    const std::string jobId = submitArrayJob(paths.script(), array);
    farm.job.submissions.push_back({jobId, formatArrayIndices(indices), "recover", utcTimestamp()});
    writeFarmJob(farm.dir, farm.job);
    fmt::print("resubmitted shards {} as Slurm job {}\n", array, jobId);
    return 0;
}

// One contact sheet per scene with complete frames, beside the page: <page stem>.<scene>.png.
std::vector<std::string> writeSheets(const MergedReport& merged, const fs::path& page) {
    std::vector<std::string> sheets;
    for (std::size_t s = 0; s < merged.batch.scenes.size(); ++s) {
        std::vector<std::string> frames;
        for (const FrameRecord& frame : merged.batch.scenes[s].frames)
            if (merged.state.units[frame.unit].complete) frames.push_back(resolveIn(merged.job.workdir, frame.output).string());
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
    LoadedFarm farm = loadFarm(c.dir);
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
    farm->require_subcommand(1);

    submitApp = farm->add_subcommand("submit", "Write the array job script of a batch and submit it with sbatch");
    submitApp->add_option("scenes", scenes, "Scene files, folders of them (*.json) or quoted globs, as for versor batch");
    submitApp->add_option("--job-file", jobFile, "A job file, as for versor batch");
    submitApp->add_option("--shards", shards, "Split the batch into this many shards, one array task each")
        ->required()
        ->check(CLI::Range(std::size_t{1}, kMaxShardCount));
    submitApp->add_option("--farm-dir", farmDir, "The job's folder, on a file system every node sees (default farm/NAME)");
    submitApp->add_option("--name", name, "The job's name (default: the batch's fingerprint); Slurm's is versor-NAME");
    submitApp->add_option("--versor", versorPath, "The versor executable the tasks run (default: this one)");
    submitApp->add_option("--partition", partition, "sbatch --partition");
    submitApp->add_option("--max-running", maxRunning, "At most this many tasks at once (--array=...%K)")
        ->check(CLI::Range(std::size_t{1}, kMaxShardCount));
    submitApp->add_option("--time", timeLimit, "sbatch --time of each task, e.g. 30 or 2:00:00");
    submitApp->add_option("--sbatch-arg", sbatchArguments,
                          "One more sbatch option for the script, e.g. --sbatch-arg=--mem=4G (repeatable)");
    submitApp->add_flag("--dry-run", dryRun, "Print the job script and the sbatch command; write and submit nothing");
    submitApp->add_option("--frames", frames, "Frames of every animated scene whose job does not say, e.g. 1-240x2");
    overrides.attach(*submitApp, "Worker threads per task (0 = all)", "Output path or pattern (one scene only)");
    submitApp->add_option("--claim-timeout", claimTimeoutSeconds, "versor batch --claim-timeout, seconds")
        ->check(CLI::Range(0.05, 86400.0));

    statusApp = farm->add_subcommand("status", "Per shard: complete, failed, incomplete, never ran or queued (exit 0 "
                                               "only when every frame is complete, 3 otherwise)");
    statusApp->add_option("dir", dir, "The farm folder")->required();
    recoverApp = farm->add_subcommand("recover", "Resubmit only the shards that are not complete, with the same script");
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
