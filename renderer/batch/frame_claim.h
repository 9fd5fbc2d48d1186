// Claims: how several workers sharing one output folder (one machine or a network file system)
// agree that only one of them renders a frame, without a server. Before rendering a frame a
// worker creates a claim file beside it; whoever creates it renders, the others leave the frame.
//
// Protocol. The claims of frame "renders/shot.0012.exr" are the files
// "renders/.shot.0012.exr.<g>.claim", g = 1, 2, ... (the generation). Each holds one JSON line:
// host, boot id, pid, start time. The frame is held while ANY of its claim files is live; a
// claim file is stale when its modification time is older than the timeout, or at once when it
// names this machine (host name and boot id) and a process that no longer runs. The holder
// refreshes its claim's modification time from a background thread, a few times per timeout.
//
// To claim, a worker lists the frame's claim files. If one is live, the frame is held by
// another. Otherwise (none, or all stale) it creates generation max+1 with O_CREAT|O_EXCL,
// which exactly one creator of that name wins, locally and over NFSv3+. A loser (EEXIST) leaves
// the frame to the winner. Nothing is ever renamed over or deleted before the winner owns the
// frame, so two workers that both see the same stale claim cannot both take it over: that is
// the race a "delete the stale claim, then create" scheme loses (the slower one deletes the
// faster one's fresh claim). On release the owner deletes the stale generations it took over,
// then its own; since its live file goes last, the frame reads as held until it is free.
//
// Assumptions: the clocks of the machines agree to well within the timeout (modification
// times are set by the file server), and a worker that stalls for longer than the timeout
// (suspended, swapping) may find its frame taken over; both then render it, and both write
// the same pixels through the atomic writer, so the frame is still whole.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace versor {

/// How long a claim lives without a refresh, and how often it is refreshed.
struct ClaimSettings {
    /// A claim not refreshed for this long is stale (its holder is taken for dead).
    std::chrono::milliseconds timeout{std::chrono::seconds(120)};
    /// How often a held claim is refreshed; zero means a quarter of the timeout, at most 5 s.
    std::chrono::milliseconds refreshInterval{0};

    /// The refresh interval in use.
    std::chrono::milliseconds effectiveRefreshInterval() const;
};

/// Who a claim file says holds it (empty fields when the file could not be read, e.g. just
/// created and not yet written).
struct ClaimHolder {
    std::string host;
    /// /proc/sys/kernel/random/boot_id: with the host name, identifies this machine since boot.
    std::string bootId;
    std::int64_t pid = 0;
    /// When the claim was made, UTC, ISO 8601.
    std::string started;

    /// "host pid 123 since 2024-05-01T10:00:00Z", or "an unknown worker".
    std::string describe() const;
};

/// The holder record of this process.
ClaimHolder currentClaimHolder();

/// Why a claim file is or is not stale.
enum class ClaimState { Live, StaleByAge, StaleDeadProcess };

/// One claim file of a frame, as judged now.
struct ClaimFile {
    std::filesystem::path path;
    std::uint64_t generation = 0;
    ClaimHolder holder;
    ClaimState state = ClaimState::Live;
};

/// The path of generation `generation` of `framePath`'s claim.
std::filesystem::path claimPath(const std::filesystem::path& framePath, std::uint64_t generation);

/// The claim files of `framePath` that exist now, by generation, each judged with `settings`.
/// Throws IoError if the folder exists but cannot be listed.
std::vector<ClaimFile> inspectClaims(const std::filesystem::path& framePath, const ClaimSettings& settings);

class FrameClaim;

/// The result of FrameClaim::acquire().
struct ClaimAttempt {
    /// The claim, when this worker won it; null when another worker holds the frame.
    std::unique_ptr<FrameClaim> claim;
    /// Who holds the frame when `claim` is null.
    ClaimHolder holder;
    /// The stale claims this one took over (for messages).
    std::vector<ClaimFile> takenOver;
};

/// A claim this worker holds: refreshed in the background while it lives, released (its file
/// and the stale ones it took over removed) by release() or the destructor.
class FrameClaim {
public:
    /// Tries to claim `framePath` (protocol in the file comment). Creates the frame's folder if
    /// missing. Throws IoError if the claim file can neither be created nor found to exist.
    static ClaimAttempt acquire(const std::filesystem::path& framePath, const ClaimSettings& settings);

    ~FrameClaim();
    FrameClaim(const FrameClaim&) = delete;
    FrameClaim& operator=(const FrameClaim&) = delete;

    /// Stops refreshing and removes the claim files. Idempotent; never throws.
    void release() noexcept;

    /// The claim file held.
    const std::filesystem::path& path() const { return m_path; }
    /// Its generation.
    std::uint64_t generation() const { return m_generation; }
    /// Whether another worker has since made a newer claim on the frame (it took this one for
    /// stale: this worker stalled for longer than the timeout).
    bool supersededByOther() const;

    struct Heartbeat;

private:
    FrameClaim(std::filesystem::path framePath, std::filesystem::path path, std::uint64_t generation, int fd,
               std::vector<std::filesystem::path> staleFiles, const ClaimSettings& settings);

    std::filesystem::path m_framePath;
    std::filesystem::path m_path;
    std::uint64_t m_generation;
    int m_fd;
    std::vector<std::filesystem::path> m_staleFiles;
    ClaimSettings m_settings;
    std::unique_ptr<Heartbeat> m_heartbeat;
    bool m_released = false;
};

}  // namespace versor
