// Writing a file so that it appears under its final name complete or not at all. A batch
// resume treats an existing frame as done, so a crash, a kill or a full disk must never leave
// a half-written file under the target name. The bytes go to a fresh temporary file in the
// target's directory (same file system, so the rename is atomic); commit() flushes it to disk
// (fsync), renames it over the target and syncs the directory. Until then the target, if it
// existed, is untouched; if the AtomicFile is destroyed uncommitted the temporary is removed.
// Only a regular file that is not one of the run's inputs is ever replaced: the target is
// checked (renderer/core/output_target.h) before the temporary is made and again before the
// rename, and refused with an IoError naming it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace versor {

class AtomicFile {
public:
    /// Creates missing parent directories of `target` and a new temporary file beside it,
    /// named ".<target name>.<machine>-<pid>-<n>.tmp" (hidden, and not matching "*.exr" or
    /// "*.png", so a crash leftover is never taken for a frame; the machine (thisMachineToken(),
    /// core/this_machine.h) and pid let a later run tell a dead writer's leftover from a live
    /// one's, renderer/sequence/stale_temporaries.h). Throws IoError(target, ...) on failure, and
    /// when the target must not be replaced (checkOutputTarget), before anything is created.
    explicit AtomicFile(std::filesystem::path target);
    /// Removes the temporary file unless commit() succeeded.
    ~AtomicFile();

    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// Appends `size` bytes at the current position. Throws IoError(target, ...) on failure
    /// (e.g. "No space left on device"); after a failure every later call throws too.
    void write(const void* data, std::size_t size);
    /// Moves the write position to `offset` bytes from the start.
    void seek(std::uint64_t offset);
    /// The current write position.
    std::uint64_t tell() const { return m_position; }

    /// Flushes, syncs and closes the temporary file, checks the target again (checkOutputTarget)
    /// and renames the temporary over it. Throws IoError(target, ...) and removes the temporary
    /// on failure.
    void commit();

    /// The final name.
    const std::filesystem::path& target() const { return m_target; }
    /// The temporary file's name (empty once it has been removed after a failure).
    const std::filesystem::path& temporaryPath() const { return m_temporary; }

private:
    void flush();
    void writeAt(const unsigned char* bytes, std::size_t size, std::uint64_t offset);
    [[noreturn]] void fail(const std::string& what, int error);
    void checkUsable() const;

    std::filesystem::path m_target;
    std::filesystem::path m_temporary;
    int m_fd = -1;
    bool m_failed = false;
    bool m_committed = false;
    std::uint64_t m_position = 0;     // logical write position
    std::uint64_t m_bufferStart = 0;  // file offset of m_buffer[0]
    std::vector<unsigned char> m_buffer;
};

/// A new AtomicFile for `target` holding the `size` bytes at `data` (a file encoded in memory,
/// such as a picture), not yet committed. Throws IoError(target, ...) on any failure.
std::unique_ptr<AtomicFile> atomicFileHolding(const std::filesystem::path& target, const void* data, std::size_t size);

}  // namespace versor
