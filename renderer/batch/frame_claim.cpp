#include "renderer/batch/frame_claim.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <condition_variable>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "renderer/core/error.h"
#include "renderer/core/input_file.h"
#include "renderer/core/json_output.h"
#include "renderer/core/this_machine.h"
#include "renderer/core/utc_timestamp.h"

namespace versor {

namespace fs = std::filesystem;

namespace {

// The claim files this process holds or is creating: a claim naming this machine and this pid
// is live only if it is one of them (else it is a leftover of an earlier process that had the
// same pid). Counted, since two threads may try to create the same name at once.
std::mutex g_heldMutex;
std::map<std::string, int> g_held;

bool heldHere(const fs::path& path) {
    const std::lock_guard lock(g_heldMutex);
    return g_held.count(path.string()) > 0;
}

void registerHeld(const fs::path& path) {
    const std::lock_guard lock(g_heldMutex);
    ++g_held[path.string()];
}

void unregisterHeld(const fs::path& path) {
    const std::lock_guard lock(g_heldMutex);
    const auto it = g_held.find(path.string());
    if (it != g_held.end() && --it->second == 0) g_held.erase(it);
}

// A claim is a small file of ours, but in the user's output folder: whatever else sits under a
// claim's name (a FIFO would block the open) is read as an unreadable record, judged by its age.
std::string readClaimRecord(const fs::path& path) {
    try {
        return readInputFile(path.string(), 64 << 10);
    } catch (const InputFileError&) {
        return "";
    }
}

std::string holderJson(const ClaimHolder& holder) {
    const nlohmann::ordered_json json = {
        {"host", holder.host}, {"boot_id", holder.bootId}, {"pid", holder.pid}, {"started", holder.started}};
    return dumpJson(json) + "\n";
}

// Empty fields for a file that is not (yet) a holder record.
ClaimHolder parseHolder(const std::string& text) {
    ClaimHolder holder;
    const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
    if (!json.is_object()) return holder;
    holder.host = json.value("host", "");
    holder.bootId = json.value("boot_id", "");
    holder.pid = json.value("pid", std::int64_t{0});
    holder.started = json.value("started", "");
    return holder;
}

ClaimState judge(const fs::path& path, const ClaimHolder& holder, const struct stat& info,
                 const ClaimSettings& settings) {
    static const std::string host = hostName(), boot = bootId();
    if (!holder.host.empty() && holder.host == host && holder.bootId == boot) {
        const bool live = holder.pid == ::getpid() ? heldHere(path) : processRuns(holder.pid);
        if (!live) return ClaimState::StaleDeadProcess;
    }
    timespec now{};
    clock_gettime(CLOCK_REALTIME, &now);
    const double age = double(now.tv_sec - info.st_mtim.tv_sec) + 1e-9 * double(now.tv_nsec - info.st_mtim.tv_nsec);
    return age * 1000.0 > double(settings.timeout.count()) ? ClaimState::StaleByAge : ClaimState::Live;
}

// The generation of a claim file name of `frameName`, or 0.
std::uint64_t generationOf(const std::string& fileName, const std::string& frameName) {
    const std::string prefix = "." + frameName + ".", suffix = ".claim";
    if (fileName.size() <= prefix.size() + suffix.size() || !fileName.starts_with(prefix) ||
        !fileName.ends_with(suffix))
        return 0;
    const std::string_view digits(fileName.data() + prefix.size(), fileName.size() - prefix.size() - suffix.size());
    std::uint64_t generation = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), generation);
    if (error != std::errc() || end != digits.data() + digits.size() || digits.front() == '0') return 0;
    return generation;
}

fs::path folderOf(const fs::path& framePath) {
    return framePath.has_parent_path() ? framePath.parent_path() : fs::path(".");
}

}  // namespace

std::chrono::milliseconds ClaimSettings::effectiveRefreshInterval() const {
    if (refreshInterval.count() > 0) return refreshInterval;
    return std::clamp(timeout / 4, std::chrono::milliseconds(10), std::chrono::milliseconds(5000));
}

std::string ClaimHolder::describe() const {
    if (host.empty()) return "an unknown worker";
    return fmt::format("{} pid {} since {}", host, pid, started);
}

ClaimHolder currentClaimHolder() {
    return {hostName(), bootId(), static_cast<std::int64_t>(::getpid()), utcTimestamp()};
}

fs::path claimPath(const fs::path& framePath, std::uint64_t generation) {
    return folderOf(framePath) / fmt::format(".{}.{}.claim", framePath.filename().string(), generation);
}

std::vector<ClaimFile> inspectClaims(const fs::path& framePath, const ClaimSettings& settings) {
    const fs::path folder = folderOf(framePath);
    const std::string frameName = framePath.filename().string();
    std::vector<ClaimFile> claims;
    std::error_code error;
    fs::directory_iterator entries(folder, error);
    if (error == std::errc::no_such_file_or_directory) return claims;
    if (error) throw IoError(folder.string(), "cannot list the folder for claims: " + error.message());
    for (const fs::directory_entry& entry : entries) {
        const std::uint64_t generation = generationOf(entry.path().filename().string(), frameName);
        if (generation == 0) continue;
        struct stat info {};
        if (::stat(entry.path().c_str(), &info) != 0) continue;  // released meanwhile
        ClaimFile claim{entry.path(), generation, parseHolder(readClaimRecord(entry.path())), ClaimState::Live};
        claim.state = judge(claim.path, claim.holder, info, settings);
        claims.push_back(std::move(claim));
    }
    std::sort(claims.begin(), claims.end(),
              [](const ClaimFile& a, const ClaimFile& b) { return a.generation < b.generation; });
    return claims;
}

// Refreshes the claim's modification time every interval until stopped. Through the open file
// descriptor, so it touches this claim's own file even after it was taken over (never a newer
// owner's file of the same name).
struct FrameClaim::Heartbeat {
    std::mutex mutex;
    std::condition_variable wake;
    bool stop = false;
    std::thread thread;

    Heartbeat(int fd, std::chrono::milliseconds interval) {
        thread = std::thread([this, fd, interval] {
            std::unique_lock lock(mutex);
            while (!wake.wait_for(lock, interval, [this] { return stop; })) ::futimens(fd, nullptr);
        });
    }
    ~Heartbeat() {
        {
            const std::lock_guard lock(mutex);
            stop = true;
        }
        wake.notify_all();
        thread.join();
    }
};

ClaimAttempt FrameClaim::acquire(const fs::path& framePath, const ClaimSettings& settings) {
    ClaimAttempt attempt;
    const std::vector<ClaimFile> claims = inspectClaims(framePath, settings);
    for (const ClaimFile& claim : claims) {
        if (claim.state != ClaimState::Live) continue;
        attempt.holder = claim.holder;
        return attempt;
    }
    const std::uint64_t generation = claims.empty() ? 1 : claims.back().generation + 1;
    const fs::path path = claimPath(framePath, generation);
    // Registered before it exists, so that no other thread of this process, seeing it with this
    // pid before it is registered, takes it for a leftover.
    registerHeld(path);
    int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0 && errno == ENOENT) {
        std::error_code ignored;
        fs::create_directories(folderOf(framePath), ignored);
        fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    }
    if (fd < 0) {
        const int error = errno;
        unregisterHeld(path);
        errno = error;
        if (errno != EEXIST)
            throw IoError(path.string(), fmt::format("cannot create the claim: {}", std::strerror(errno)));
        // Another worker made this generation first: it owns the frame.
        attempt.holder = parseHolder(readClaimRecord(path));
        return attempt;
    }
    ClaimHolder self = currentClaimHolder();
    const std::string record = holderJson(self);
    // A short write only leaves the record unreadable, and an unreadable claim is judged by its
    // age alone, so it still protects the frame. Not synced: only a worker on this machine
    // (which sees the page cache) acts on the record; elsewhere it only names the holder in
    // messages, and the age decides.
    [[maybe_unused]] const ssize_t written = ::write(fd, record.data(), record.size());
    std::vector<fs::path> stale;
    for (const ClaimFile& claim : claims) stale.push_back(claim.path);
    attempt.takenOver = claims;
    attempt.holder = std::move(self);
    attempt.claim.reset(new FrameClaim(framePath, path, generation, fd, std::move(stale), settings));
    return attempt;
}

FrameClaim::FrameClaim(fs::path framePath, fs::path path, std::uint64_t generation, int fd,
                       std::vector<fs::path> staleFiles, const ClaimSettings& settings)
    : m_framePath(std::move(framePath)), m_path(std::move(path)), m_generation(generation), m_fd(fd),
      m_staleFiles(std::move(staleFiles)), m_settings(settings),
      m_heartbeat(std::make_unique<Heartbeat>(fd, settings.effectiveRefreshInterval())) {}

FrameClaim::~FrameClaim() { release(); }

void FrameClaim::release() noexcept {
    if (m_released) return;
    m_released = true;
    m_heartbeat.reset();
    // The stale files first, this claim's own file last: the frame reads as held until it is free.
    for (const fs::path& stale : m_staleFiles) ::unlink(stale.c_str());
    ::unlink(m_path.c_str());
    ::close(m_fd);
    unregisterHeld(m_path);
}

bool FrameClaim::supersededByOther() const {
    for (const ClaimFile& claim : inspectClaims(m_framePath, m_settings))
        if (claim.generation > m_generation) return true;
    return false;
}

}  // namespace versor
