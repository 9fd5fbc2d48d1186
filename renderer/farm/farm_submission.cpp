#include "renderer/farm/farm_submission.h"

#include <unistd.h>

#include <fmt/format.h>

#include "renderer/batch/plan_file.h"
#include "renderer/core/error.h"
#include "renderer/core/plural.h"
#include "renderer/core/utc_timestamp.h"
#include "renderer/farm/farm_error.h"
#include "renderer/farm/job_script.h"
#include "renderer/farm/slurm_client.h"
#include "renderer/image/atomic_file.h"

namespace versor {

namespace fs = std::filesystem;

namespace {

std::string absoluteText(const fs::path& workdir, const std::string& path) {
    return fs::path(path).is_absolute() ? path : (workdir / path).lexically_normal().string();
}

std::string executablePath(const fs::path& workdir, const std::optional<std::string>& given) {
    if (given) {
        const fs::path path = workdir / *given;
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

std::vector<std::size_t> everyShard(std::size_t count) {
    std::vector<std::size_t> all(count);
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    return all;
}

}  // namespace

PreparedFarmJob prepareFarmJob(const FarmSubmitRequest& request) {
    PreparedFarmJob prepared;
    FarmJob& job = prepared.job;
    job.batch = request.batch;
    for (std::string& scene : job.batch.scenes) scene = absoluteText(request.workdir, scene);
    if (job.batch.jobFile) job.batch.jobFile = absoluteText(request.workdir, *job.batch.jobFile);
    prepared.plan = planBatch(job.batch.jobs(), job.batch.sceneOverrides());
    const std::size_t units = prepared.plan.units.size();
    if (request.shards > units)
        throw FarmInputError(fmt::format("--shards {}: the batch has only {}; ask for at most {} shards",
                                         request.shards, plural(units, "frame"), units));
    job.name = request.name ? *request.name : prepared.plan.fingerprint;
    if (job.name.empty() || job.name.find_first_of(" \t\n/'\"$`\\") != std::string::npos)
        throw FarmInputError(fmt::format("--name \"{}\": expected a name without spaces, quotes or slashes", job.name));
    prepared.dir = (request.workdir / (request.farmDir ? fs::path(*request.farmDir) : fs::path("farm") / job.name))
                       .lexically_normal();
    const fs::path& dir = prepared.dir;
    if (dir.string().find_first_of(" \t\n") != std::string::npos)
        throw FarmInputError(
            fmt::format("--farm-dir {}: expected a path without spaces (sbatch reads the log paths from #SBATCH lines)",
                        dir.string()));
    if (fs::exists(FarmPaths{dir}.jobFile()))
        throw FarmInputError(
            fmt::format("{}: already holds a farm job; see versor farm status {} (or recover), or give "
                        "another --farm-dir",
                        dir.string(), dir.string()));
    job.versor = executablePath(request.workdir, request.versor);
    job.workdir = request.workdir.string();
    job.shardCount = request.shards;
    job.unitCount = units;
    job.fingerprint = prepared.plan.fingerprint;
    job.slurm = request.slurm;
    prepared.script = makeJobScript(job, dir);
    prepared.array = arraySpec(everyShard(job.shardCount), job.slurm.maxRunning);
    return prepared;
}

std::string submitFarmJob(PreparedFarmJob& prepared) {
    FarmJob& job = prepared.job;
    const fs::path& dir = prepared.dir;
    const FarmPaths paths{dir};
    requireProgram("sbatch");  // before anything is written
    fs::create_directories(paths.reports());
    fs::create_directories(paths.logs());
    // Planned once here, for every task (renderer/batch/plan_file.h).
    writePlanFile(paths.plan().string(), prepared.plan);
    writeText(paths.script(), prepared.script);
    fs::permissions(paths.script(), fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
    writeFarmJob(dir, job);
    std::string jobId;
    try {
        jobId = submitArrayJob(paths.script(), prepared.array);
    } catch (const Error& e) {
        throw Error(
            fmt::format("{}\nnothing was submitted; the job folder {} is ready: fix the cause, then run versor "
                        "farm recover {}",
                        e.what(), dir.string(), dir.string()));
    }
    job.submissions.push_back({jobId, formatArrayIndices(everyShard(job.shardCount)), "submit", utcTimestamp()});
    writeFarmJob(dir, job);
    return jobId;
}

FarmRecovery planRecovery(const LoadedFarm& farm) {
    FarmRecovery recovery;
    recovery.shards = farm.state.shardsToRecover();
    if (recovery.shards.empty()) return recovery;
    if (!fs::exists(FarmPaths{farm.dir}.script()))
        throw FarmInputError(fmt::format("{}: no job script (job.sbatch) to resubmit", farm.dir.string()));
    recovery.array = arraySpec(recovery.shards, farm.job.slurm.maxRunning);
    return recovery;
}

std::string resubmitShards(LoadedFarm& farm, const FarmRecovery& recovery) {
    const std::string jobId = submitArrayJob(FarmPaths{farm.dir}.script(), recovery.array);
    farm.job.submissions.push_back({jobId, formatArrayIndices(recovery.shards), "recover", utcTimestamp()});
    writeFarmJob(farm.dir, farm.job);
    return jobId;
}

}  // namespace versor
