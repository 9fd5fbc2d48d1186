#include "tools/batch_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <fmt/core.h>

#include "renderer/batch/batch_error.h"
#include "renderer/batch/batch_plan.h"
#include "renderer/batch/batch_runner.h"
#include "renderer/batch/job_list.h"
#include "renderer/batch/plan_file.h"
#include "renderer/batch/shard.h"
#include "renderer/core/duration_text.h"
#include "renderer/core/plural.h"
#include "renderer/scene/scene_overrides.h"
#include "renderer/sequence/frame_list.h"
#include "tools/batch_dry_run.h"
#include "tools/interrupt.h"
#include "tools/number_range.h"
#include "tools/progress_display.h"

namespace versor::tools {

namespace {

// The report's default name: one per shard, so the workers of one farm job never share one.
std::string defaultReportPath(const ShardSpec& shard) {
    return shard.isWhole() ? "batch-report.json"
                           : fmt::format("batch-report.shard-{}-of-{}.json", shard.index, shard.count);
}

std::string frameLabel(const SceneRecord& scene, const FrameRecord& frame, std::size_t index, std::size_t count) {
    return fmt::format("[{}/{}] {} frame {}", index + 1, count, scene.path, frame.frame);
}

// A finished frame's line; `eta` is the whole batch's time left (FramesRemaining::text()).
void printFrame(const SceneRecord& scene, const FrameRecord& frame, std::size_t index, std::size_t count,
                const std::string& eta) {
    const std::string label = frameLabel(scene, frame, index, count);
    switch (frame.status) {
        case FrameRecordStatus::Rendered:
            fmt::print(stderr, "versor: {}: {:.2f} s, {:.2f} M samples/s -> {}{}\n", label, frame.seconds,
                       frame.samplesPerSecond / 1e6, frame.output, eta);
            break;
        case FrameRecordStatus::CompleteSkipped:
            fmt::print(stderr, "versor: {}: already complete, skipped{}{}\n", label,
                       frame.note.empty() ? "" : " (" + frame.note + ")", eta);
            break;
        case FrameRecordStatus::ClaimedByOther:
            fmt::print(stderr, "versor: {}: {}, left to it{}\n", label, frame.note, eta);
            break;
        default: break;
    }
}

// The closing table: one line per scene of the shard, then the totals.
void printSummary(const BatchReport& report) {
    std::size_t width = 5;
    for (const SceneRecord& scene : report.scenes) width = std::max(width, scene.path.size());
    fmt::print(stderr, "\n{:<{}}  {:>8}  {:>7}  {:>5}  {:>6}  {:>11}  {}\n", "scene", width, "rendered", "skipped",
               "other", "failed", "time", "status");
    for (const SceneRecord& scene : report.scenes) {
        std::size_t counts[4] = {};
        for (const FrameRecord& frame : scene.frames) {
            counts[0] += frame.status == FrameRecordStatus::Rendered;
            counts[1] += frame.status == FrameRecordStatus::CompleteSkipped;
            counts[2] += frame.status == FrameRecordStatus::ClaimedByOther;
            counts[3] += frame.status == FrameRecordStatus::Failed;
        }
        if (scene.frames.empty() && scene.status == SceneRecordStatus::Failed) counts[3] = 1;
        fmt::print(stderr, "{:<{}}  {:>8}  {:>7}  {:>5}  {:>6}  {:>11}  {}\n", scene.path, width, counts[0], counts[1],
                   counts[2], counts[3], formatSeconds(scene.seconds), sceneRecordStatusName(scene.status));
    }
    const ReportTotals t = report.totals();
    double seconds = 0;
    for (const SceneRecord& scene : report.scenes) seconds += scene.seconds;
    fmt::print(stderr, "{:<{}}  {:>8}  {:>7}  {:>5}  {:>6}  {:>11}  {}\n", "total", width, t.rendered,
               t.completeSkipped, t.claimedByOther, t.failed, formatSeconds(seconds), report.state);
}

std::vector<BatchJob> collectJobs(const BatchCommand& command) {
    std::vector<BatchJob> jobs;
    for (const std::string& argument : command.scenes)
        for (std::string& path : expandScenePath(argument)) jobs.push_back({std::move(path), "command line", {}});
    if (command.jobFile)
        for (BatchJob& job : readJobFile(*command.jobFile)) jobs.push_back(std::move(job));
    if (jobs.empty()) throw BatchInputError("expected scene files, folders or globs, or --job-file FILE; found none");
    return jobs;
}

SceneOverrides withoutThreadsOverride(SceneOverrides overrides) {
    overrides.threads.reset();
    return overrides;
}

SceneOverrides commandLineOverrides(const BatchCommand& command) {
    try {
        SceneOverrides overrides = command.overrides.sceneOverrides();
        if (command.frames) setOverride(overrides, "--frames", *command.frames);
        return overrides;
    } catch (const Error& e) {
        throw BatchInputError(e.what());
    }
}

// The batch this run renders: planned here (every scene loaded once), or read from --plan
// (no scene loaded; only the job list, if given, read again to check the plan against it).
BatchPlan obtainPlan(const BatchCommand& command) {
    if (!command.planFile) return planBatch(collectJobs(command), commandLineOverrides(command));
    if (command.writePlan) throw BatchInputError("--write-plan: expected the batch's scenes, not --plan");
    SceneOverrides overrides = commandLineOverrides(command);
    const bool hasJobs = !command.scenes.empty() || command.jobFile;
    if (!hasJobs && !withoutThreadsOverride(overrides).empty())
        throw BatchInputError(
            fmt::format("--plan {}: the plan holds the overrides; give {} only together with the "
                        "batch's scenes or job file, to check the plan against them",
                        *command.planFile, withoutThreadsOverride(overrides).toString()));
    BatchPlan plan = readPlanFile(*command.planFile);
    if (hasJobs) checkPlanMatchesJobs(plan, collectJobs(command), overrides, *command.planFile);
    // The thread count is this machine's choice: it changes no pixel and is not in the fingerprint.
    if (command.overrides.threads)
        for (PlannedJob& job : plan.jobs) job.job.overrides.threads = command.overrides.threads;
    return plan;
}

}  // namespace

CLI::App* BatchCommand::attach(CLI::App& app) {
    CLI::App* sub = app.add_subcommand("batch", "Render many scene files, or one shard of them, with a JSON report");
    sub->footer(
        "Exit codes: 0 every frame done, 1 something failed (the report says what), 2 the input is wrong and nothing "
        "was written, 130 interrupted.");
    sub->add_option(
        "scenes", scenes,
        "Scene files (JSON or glTF), folders of them (*.json, *.gltf, *.glb) or quoted globs ('scenes/*.json')");
    sub->add_option("--job-file", jobFile,
                    "A job file: one scene per line with optional overrides, e.g. 'a.json --frames 1-24x2 --spp 16 -o "
                    "out/a.####.exr' (a glTF file's line may also give --gltf-scene, --camera, --animation and "
                    "--fps, as versor render takes them); its relative paths (scenes and -o) are relative to the job "
                    "file's folder");
    sub->add_option("--shard", shard,
                    "Render only shard INDEX/COUNT of all frames of all scenes, INDEX from 0 (e.g. 3/8)");
    sub->add_option("--plan", planFile,
                    "Read the batch from this plan file (versor batch --write-plan, versor farm submit) instead of "
                    "loading every scene to plan it; scenes and --job-file, if given, must match it");
    sub->add_option("--write-plan", writePlan,
                    "Plan the batch, write the plan to FILE for the workers' --plan, render nothing");
    sub->add_flag("--resume", resume, "Skip frames whose file is complete and was rendered with these same settings");
    sub->add_option("--report", report,
                    "Where the JSON report goes (default batch-report.json, or batch-report.shard-I-of-N.json)");
    sub->add_option("--claim-timeout", claimTimeoutSeconds,
                    "Seconds after which a claim that is not refreshed is taken for a dead worker's (default 120)")
        ->check(numberRange(0.05, 86400.0));
    CLI::Option* dryRunFlag = sub->add_flag(
        "--dry-run", dryRun,
        "Print the frames this shard would render and where they go (with --resume: which are complete), render "
        "nothing");
    sub->add_flag("--estimate", estimate,
                  "Each scene's time, from a probe render of its first frame to render at a "
                  "reduced resolution (then sample count; at most 524288 samples) that writes nothing. Measured "
                  "(benchmarks/batch_estimate_accuracy.sh, 5 runs on a shared 2-core machine): median error 10% "
                  "per scene, 12% for the whole batch; off by as much as the machine's speed changes between the "
                  "estimate and the run (65% in one run)")
        ->needs(dryRunFlag);
    sub->add_option("--frames", frames, "Frames of every animated scene whose job does not say, e.g. 1-240x2");
    overrides.attach(*sub, "Worker threads (0 = all); the image does not depend on it",
                     "Output path or pattern for every job that does not say (one scene only), relative to the "
                     "current folder; a job file's -o is relative to the job file, a scene's /output/path to the "
                     "scene file");
    sub->add_flag("-q,--quiet", quiet, "Nothing on stderr but warnings, errors and the summary");
    return sub;
}

int BatchCommand::run() const {
    ShardSpec shardSpec;
    BatchPlan plan;
    std::string reportPath;
    try {
        if (shard) shardSpec = ShardSpec::parse(*shard);
        plan = obtainPlan(*this);
        reportPath = report ? *report : defaultReportPath(shardSpec);
    } catch (const BatchInputError& e) {
        fmt::print(stderr, "versor: error: {}\n", e.what());
        return 2;
    }
    if (writePlan) {
        writePlanFile(*writePlan, plan);
        fmt::print(stderr, "versor: plan of batch {} ({}, {}): {}\n", plan.fingerprint,
                   plural(plan.jobs.size(), "scene"), plural(plan.units.size(), "frame"), *writePlan);
        return 0;
    }
    if (dryRun) return printDryRun(plan, shardSpec, {resume, estimate, &installInterruptHandler()});
    checkOutputsWritable(plan, shardSpec, reportPath);

    const UnitRange range = shardUnits(plan.units.size(), shardSpec);
    // Frames that will render: a scene that failed to load holds a unit but no frame, and
    // the counter ([i/n]) counts only frames.
    const auto framesIn = [&](std::size_t begin, std::size_t end) {
        return std::size_t(std::count_if(plan.units.begin() + std::ptrdiff_t(begin),
                                         plan.units.begin() + std::ptrdiff_t(end),
                                         [&](const BatchUnit& unit) { return !plan.jobs[unit.job].failed(); }));
    };
    if (!quiet) {
        const std::size_t failed = std::size_t(
            std::count_if(plan.jobs.begin(), plan.jobs.end(), [](const PlannedJob& job) { return job.failed(); }));
        fmt::print(stderr, "versor: batch of {}, {} (job {}){}; shard {}: {} of them\n",
                   plural(plan.jobs.size(), "scene"), plural(framesIn(0, plan.units.size()), "frame"), plan.fingerprint,
                   failed > 0 ? fmt::format(", {} failing to load", failed) : "", shardSpec.toString(),
                   framesIn(range.begin, range.end));
    }

    BatchOptions options;
    options.shard = shardSpec;
    options.resume = resume;
    options.claims.timeout = std::chrono::milliseconds(static_cast<long long>(claimTimeoutSeconds * 1000.0));
    options.reportPath = reportPath;
    options.cancel = &installInterruptHandler();
    std::optional<ProgressDisplay> progress;
    FramesRemaining remaining(framesIn(range.begin, range.end), std::chrono::steady_clock::now());
    BatchCallbacks callbacks;
    callbacks.frameStarted = [&](const SceneRecord& scene, const FrameRecord& frame, std::size_t index,
                                 std::size_t count) {
        // The previous frame may still be committing (its line comes once it is on disk).
        if (progress) progress->finish();
        progress.emplace(frameLabel(scene, frame, index, count), !quiet);
    };
    callbacks.tileProgress = [&](int done, int total) {
        if (progress) progress->update(done, total);
    };
    callbacks.frameFinished = [&](const SceneRecord& scene, const FrameRecord& frame, std::size_t index,
                                  std::size_t count) {
        if (progress) progress->finish();
        remaining.finished(frame.status == FrameRecordStatus::Rendered);
        if (!quiet) printFrame(scene, frame, index, count, remaining.text());
    };
    callbacks.sceneFailed = [&](const SceneRecord& scene) {
        if (progress) progress->finish();
        // Its frames that did not finish will not: they leave the batch's time left.
        for (const FrameRecord& frame : scene.frames)
            if (frame.status == FrameRecordStatus::Failed) remaining.finished(false);
        fmt::print(stderr, "versor: error: scene {} ({}) failed: {}\n", scene.path, scene.origin, scene.error);
    };
    callbacks.sequenceDenoised = [&](const SceneRecord& scene, std::size_t frames, bool leftToOther) {
        if (quiet) return;
        if (leftToOther)
            fmt::print(stderr,
                       "versor: scene {} ({}): its frames are denoised with their neighbours by the worker that "
                       "renders its last ones\n",
                       scene.path, scene.origin);
        else
            fmt::print(stderr, "versor: scene {} ({}): denoised {} again with their neighbouring frames\n", scene.path,
                       scene.origin, plural(frames, "frame"));
    };
    const BatchReport result = runBatch(plan, options, callbacks);
    if (progress) progress->finish();
    printSummary(result);
    fmt::print(stderr, "versor: report: {}\n", reportPath);
    if (result.state == "interrupted") {
        fmt::print(stderr, "versor: interrupted; kept every finished frame, no partial frame or claim is left\n");
        return 130;
    }
    return result.totals().failed > 0 ? 1 : 0;
}

}  // namespace versor::tools
