// A batch planned once and written down, so that the workers of a farm job read their frames
// and outputs instead of planning the whole batch again each. Planning loads every scene of the
// batch (meshes included: the scene loader has no lighter mode, and a scene's frame range and
// output pattern may depend on anything in it); a farm of n tasks paid that n times, and the
// shared file system served n x scenes full reads. With the plan file it is paid once, by
// `versor farm submit` (or `versor batch --write-plan`), and each task loads only its own scenes.
//
//     {
//       "format": "versor-batch-plan", "version": 1,
//       "fingerprint": "3f2a...", "units": 24,
//       "jobs": [{"scene": "/shots/a.json", "origin": "jobs.txt:1",
//                 "overrides": [["--spp", "16"], ["--frames", "1-12"]],
//                 "animated": true, "output_origin": "/shots/a.json: /output/path",
//                 "frames": [1, 2, ...], "outputs": ["out/a.0001.exr", ...], "error": null}, ...]
//     }
//
// What keeps a stale or damaged plan from rendering the wrong thing: reading recomputes the
// fingerprint from the jobs and refuses a file whose recorded one differs (an edited or damaged
// file); each task still loads its scenes with loadPlannedScene(), which refuses a scene whose
// frames or outputs are no longer the planned ones; and checkPlanMatchesJobs() compares the
// plan with a job list read again (cheap: no scene is loaded), refusing a changed job list.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/batch/batch_plan.h"
#include "renderer/batch/job_list.h"
#include "renderer/scene/scene_overrides.h"

namespace versor {

/// The plan as JSON (layout in the file comment).
nlohmann::ordered_json planToJson(const BatchPlan& plan);

/// Parses planToJson()'s form read from the file `origin`. Throws BatchInputError
/// `<origin>: <JSON path>: expected ..., found ...` for anything else, for a unit count that is
/// not the jobs', and for a fingerprint that is not the jobs' (the file was edited or damaged).
BatchPlan planFromJson(const nlohmann::json& json, const std::string& origin);

/// Writes `plan` to `path` atomically (renderer/image/atomic_file.h). Throws IoError.
void writePlanFile(const std::string& path, const BatchPlan& plan);

/// Reads the plan file at `path` (messages name it as given). Throws IoError when it does not
/// exist or cannot be read, BatchInputError when it is not valid JSON or not a plan. The file
/// becomes an input of the run (core/run_inputs.h), which no output may replace.
BatchPlan readPlanFile(const std::string& path);

/// Throws BatchInputError naming `planPath` and the first difference when `jobs` with
/// `commandLine`'s overrides (what planBatch() would be given now) are not the jobs of `plan`:
/// another scene, another order or count, other overrides. The thread count and each job's
/// origin (its line in a job file) are not compared: neither changes a pixel.
void checkPlanMatchesJobs(const BatchPlan& plan, const std::vector<BatchJob>& jobs, const SceneOverrides& commandLine,
                          const std::string& planPath);

}  // namespace versor
