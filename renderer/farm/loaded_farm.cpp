#include "renderer/farm/loaded_farm.h"

#include <map>

#include <fmt/format.h>

#include "renderer/batch/batch_error.h"
#include "renderer/batch/plan_file.h"
#include "renderer/core/error.h"
#include "renderer/farm/farm_error.h"
#include "renderer/farm/slurm_client.h"

namespace versor {

namespace fs = std::filesystem;

BatchPlan reconcileJobPlan(const FarmJob& job, const fs::path& dir, const FarmWarning& warning) {
    const fs::path planPath = FarmPaths{dir}.plan();
    if (!fs::exists(planPath)) {
        BatchPlan plan = planBatch(job.batch.jobs(), job.batch.sceneOverrides());
        if (plan.fingerprint != job.fingerprint)
            warning(
                fmt::format("the batch has changed since it was submitted (batch {} then, {} now: a scene, the job "
                            "file or a frame range); reports of the old batch are left out",
                            job.fingerprint, plan.fingerprint));
        return plan;
    }
    BatchPlan plan = readPlanFile(planPath.string());
    if (plan.fingerprint != job.fingerprint)
        throw FarmInputError(
            fmt::format("{}: batch {}, but job.json records batch {}: the farm folder was changed by hand",
                        planPath.string(), plan.fingerprint, job.fingerprint));
    try {
        checkPlanMatchesJobs(plan, job.batch.jobs(), job.batch.sceneOverrides(), planPath.string());
    } catch (const BatchInputError& e) {
        warning(fmt::format("{}; its tasks would refuse to start", e.what()));
    }
    return plan;
}

std::set<std::size_t> queuedShards(const FarmJob& job, const FarmWarning& warning) {
    std::set<std::size_t> shards;
    std::map<std::string, std::set<std::size_t>> tasks;
    try {
        tasks = queuedArrayTasks("versor-" + job.name);
    } catch (const Error& e) {
        warning(fmt::format("cannot ask Slurm which tasks are still queued: {}", e.what()));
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

LoadedFarm loadFarm(const std::string& dir, const FarmWarning& warning) {
    LoadedFarm farm;
    farm.dir = fs::absolute(dir).lexically_normal();
    farm.job = readFarmJob(farm.dir);
    farm.plan = reconcileJobPlan(farm.job, farm.dir, warning);
    farm.attempts = readTaskAttempts(FarmPaths{farm.dir}.reports());
    const std::vector<bool> complete = completeUnitsOnDisk(farm.plan, farm.job.workdir);
    farm.state =
        computeFarmState(farm.plan, farm.job.shardCount, complete, farm.attempts, queuedShards(farm.job, warning));
    return farm;
}

}  // namespace versor
