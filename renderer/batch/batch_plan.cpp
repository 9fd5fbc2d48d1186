#include "renderer/batch/batch_plan.h"

#include <map>

#include <fmt/format.h>

#include "renderer/batch/batch_error.h"
#include "renderer/core/exception_message.h"
#include "renderer/core/fingerprint.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/scene/scene_loader.h"
#include "renderer/sequence/frame_list.h"
#include "renderer/sequence/sequence_error.h"

namespace versor {

namespace {

// Fills the frames and outputs of `planned` from its loaded, overridden scene. An error in
// an override is the batch's input error; one in the scene file itself fails only the scene.
void resolveOutputs(PlannedJob& planned, const Scene& scene, const SceneOverrides& own) {
    const SceneOverrides& overrides = planned.job.overrides;
    planned.animated = scene.animation.animated;
    if (overrides.frames) {
        const std::string origin = own.frames ? planned.job.origin + ": --frames" : "--frames";
        if (!scene.animation.animated)
            throw BatchInputError(fmt::format("{} {}: {} has no \"animation\" section, so it has one frame only",
                                              origin, *overrides.frames, planned.job.scenePath));
        try {
            planned.frames = parseFrameList(*overrides.frames, origin);
            checkFramesInRange(planned.frames, scene.animation.firstFrame, scene.animation.lastFrame, *overrides.frames,
                               origin);
        } catch (const Error& e) {
            throw BatchInputError(fmt::format("{} ({}): {}", planned.job.origin, planned.job.scenePath, e.what()));
        }
    } else {
        planned.frames = selectedFrames(scene, {});
    }
    planned.outputOrigin = own.output         ? planned.job.origin + ": --output"
                           : overrides.output ? std::string("--output")
                                              : scene.sourcePath + ": /output/path";
    try {
        for (const std::int32_t frame : planned.frames)
            planned.outputPaths.push_back(frameOutputPath(scene, frame, planned.outputOrigin));
    } catch (const SequenceError& e) {
        if (overrides.output) throw BatchInputError(e.what());
        throw;
    }
}

PlannedJob planJob(const BatchJob& job, const SceneOverrides& commandLine) {
    PlannedJob planned;
    planned.job = job;
    planned.job.overrides = job.overrides.over(commandLine);
    try {
        Scene scene = loadScene(job.scenePath, planned.job.overrides.gltfChoicesFor(job.scenePath));
        planned.job.overrides.applyTo(scene);
        resolveOutputs(planned, scene, job.overrides);
    } catch (const BatchInputError&) {
        throw;
    } catch (const GltfChoiceError& e) {
        // A --camera, --animation or --gltf-scene the file lacks is the job line's mistake, as it
        // is a bad command line for `versor render`.
        throw BatchInputError(fmt::format("{}: {}", job.origin, e.what()));
    } catch (const std::exception& e) {
        // Whatever the scene throws (a versor::Error, or anything else that escaped, such as an
        // allocation too large), it is this scene's failure: the batch renders the others.
        planned.frames.clear();
        planned.outputPaths.clear();
        planned.error = describeException(e);
    }
    return planned;
}

void checkNoSharedOutputs(const BatchPlan& plan) {
    std::map<std::string, std::pair<std::size_t, std::int32_t>> writers;  // path -> job, frame
    for (std::size_t j = 0; j < plan.jobs.size(); ++j) {
        const PlannedJob& job = plan.jobs[j];
        for (std::size_t f = 0; f < job.frames.size(); ++f) {
            const auto [it, inserted] = writers.try_emplace(job.outputPaths[f], j, job.frames[f]);
            if (inserted) continue;
            const PlannedJob& first = plan.jobs[it->second.first];
            const auto frameText = [](const PlannedJob& p, std::int32_t frame) {
                return p.animated ? fmt::format(" frame {}", frame) : std::string();
            };
            throw BatchInputError(
                fmt::format("{}: {}{} writes {}, as {} ({}{}) does; give the jobs different outputs (-o)",
                            job.job.origin, job.job.scenePath, frameText(job, job.frames[f]), job.outputPaths[f],
                            first.job.origin, first.job.scenePath, frameText(first, it->second.second)));
        }
    }
}

}  // namespace

BatchPlan planBatch(const std::vector<BatchJob>& jobs, const SceneOverrides& commandLine) {
    BatchPlan plan;
    for (const BatchJob& job : jobs) plan.jobs.push_back(planJob(job, commandLine));
    plan.units = planUnits(plan.jobs);
    checkNoSharedOutputs(plan);
    plan.fingerprint = planFingerprint(plan.jobs);
    return plan;
}

std::vector<BatchUnit> planUnits(const std::vector<PlannedJob>& jobs) {
    std::vector<BatchUnit> units;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        if (jobs[j].failed()) {
            units.push_back({j, 0});
        } else {
            for (std::size_t f = 0; f < jobs[j].frames.size(); ++f) units.push_back({j, f});
        }
    }
    return units;
}

std::string planFingerprint(const std::vector<PlannedJob>& jobs) {
    std::string identity = "versor-batch 1\n";
    for (const PlannedJob& planned : jobs) {
        // The thread count is left out: it does not change a pixel, and machines of one farm
        // job may well be given different counts.
        SceneOverrides pixels = planned.job.overrides;
        pixels.threads.reset();
        identity += fmt::format("{}\t{}\t{}\n", planned.job.scenePath, pixels.toString(),
                                planned.failed() ? "unloadable" : formatFrameList(planned.frames));
    }
    return fingerprint(identity);
}

std::string outputPathBasis(const PlannedJob& job) {
    if (job.outputOrigin == job.job.origin + ": --output")
        return "relative to the job file " + job.job.origin.substr(0, job.job.origin.rfind(':'));
    if (job.outputOrigin == "--output") return "relative to the current folder";
    return sceneOutputBasis(job.job.scenePath);
}

Scene loadPlannedScene(const PlannedJob& job) {
    Scene scene = loadScene(job.job.scenePath, job.job.overrides.gltfChoicesFor(job.job.scenePath));
    job.job.overrides.applyTo(scene);
    const std::vector<std::int32_t> all = selectedFrames(scene, {});
    bool same = scene.animation.animated == job.animated;
    for (std::size_t f = 0; same && f < job.frames.size(); ++f)
        same = job.frames[f] >= all.front() && job.frames[f] <= all.back() &&
               frameOutputPath(scene, job.frames[f], job.outputOrigin) == job.outputPaths[f];
    if (!same)
        throw Error(fmt::format("{}: the scene's frames or output changed since the batch started; run the batch again",
                                job.job.scenePath));
    return scene;
}

}  // namespace versor
