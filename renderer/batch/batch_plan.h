// A batch before it renders: every job's scene loaded once to learn its frames and where they
// are written, the flat list of units (one per frame of every scene, in job order) that shards
// divide, and the fingerprint that names the whole job. Everything wrong with what the user
// asked for (a bad override for a scene, two jobs writing one file) is found here, before any
// file is written; a scene that fails to load is not: it becomes one failed unit, so that
// exactly one shard reports it and the other scenes render.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "renderer/batch/job_list.h"
#include "renderer/batch/shard.h"
#include "renderer/scene/scene.h"

namespace versor {

/// One job, planned.
struct PlannedJob {
    /// The job, its overrides merged with the command line's (see planBatch()).
    BatchJob job;
    /// The frames to render, ascending (a still's one frame); empty when the scene failed.
    std::vector<std::int32_t> frames;
    /// Each frame's output file.
    std::vector<std::string> outputPaths;
    /// Whether the scene is an animation (frames go to a pattern) or a still.
    bool animated = false;
    /// Where the output path came from, for messages ("--output", "a.json: /output/path").
    std::string outputOrigin;
    /// Why the scene cannot be rendered (it failed to load); empty when it can.
    std::string error;

    /// Whether the scene failed to load.
    bool failed() const { return !error.empty(); }
};

/// One unit of work: a frame of a job, or a job whose scene failed (frameIndex unused).
struct BatchUnit {
    std::size_t job = 0;
    /// Index into the job's frames.
    std::size_t frameIndex = 0;
};

/// The whole batch.
struct BatchPlan {
    std::vector<PlannedJob> jobs;
    /// Every unit in job order: a job's frames are consecutive.
    std::vector<BatchUnit> units;
    /// 16 hex digits: a hash of every job's scene path, merged overrides and resolved frames (or
    /// that it failed), in order. Equal for every shard of one job; a change to the job list,
    /// an override or a scene's frame range changes it.
    std::string fingerprint;
};

/// Plans `jobs`. A job's own overrides win over `commandLine`'s, field by field (the command
/// line sets defaults for every job; a job file line is more specific). Loads each scene (then
/// drops it; runBatch() loads again only the scenes of its shard). Throws BatchInputError
/// for an override that does not fit its scene (frames of a still or outside the animation, an
/// invalid output pattern given as an override) and for two units writing the same file, naming
/// the jobs (`jobs.txt:4: b.json frame 3 writes out/x.0003.exr, as jobs.txt:2 (a.json) does`).
BatchPlan planBatch(const std::vector<BatchJob>& jobs, const SceneOverrides& commandLine);

/// The units of `jobs` in job order, as BatchPlan::units: one per frame, one for a job whose
/// scene failed.
std::vector<BatchUnit> planUnits(const std::vector<PlannedJob>& jobs);

/// The fingerprint of `jobs`, as BatchPlan::fingerprint (see there for what it covers).
std::string planFingerprint(const std::vector<PlannedJob>& jobs);

/// What `job`'s output paths were resolved against, for messages about them: "relative to the job
/// file jobs/night.txt" (its line's -o), "relative to the current folder" (the command line's -o),
/// or the scene file's /output/path (see sceneOutputBasis()).
std::string outputPathBasis(const PlannedJob& job);

/// Loads `job`'s scene with its overrides applied and checks that it still has the planned
/// frames and outputs. Throws versor::Error (SceneError, IoError, ...) when it fails to load, and
/// Error when it has changed since it was planned.
Scene loadPlannedScene(const PlannedJob& job);

}  // namespace versor
