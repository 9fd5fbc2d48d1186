#include "renderer/image/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <system_error>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/output_target.h"
#include "renderer/core/this_machine.h"

namespace versor {

namespace {

// Large enough that OpenEXR's many small header writes cost one system call, small enough not
// to matter beside a frame.
constexpr std::size_t kBufferBytes = std::size_t{1} << 16;

std::string describe(int error) { return std::system_category().message(error); }

std::atomic<unsigned> g_temporaryCounter{0};

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : m_target(std::move(target)) {
    const std::string where = m_target.string();
    if (!m_target.has_filename()) throw IoError(where, "not a file name");
    checkOutputTarget(where);
    const std::filesystem::path parent = m_target.parent_path();
    if (!parent.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(parent, ec);
        if (ec) throw IoError(where, fmt::format("cannot create directory {}: {}", parent.string(), ec.message()));
    }
    // O_EXCL makes the name ours even if another process (or a crashed one with a recycled
    // pid) uses the same scheme; retry with the next counter value in that case.
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string name = fmt::format(".{}.{}-{}-{}.tmp", m_target.filename().string(), thisMachineToken(),
                                             ::getpid(), g_temporaryCounter.fetch_add(1));
        m_temporary = parent / name;
        m_fd = ::open(m_temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (m_fd >= 0) break;
        if (errno != EEXIST) {
            const int error = errno;
            m_temporary.clear();
            throw IoError(where, fmt::format("cannot create a temporary file in {}: {}",
                                             parent.empty() ? std::string(".") : parent.string(), describe(error)));
        }
    }
    if (m_fd < 0) {
        m_temporary.clear();
        throw IoError(where, "cannot find a free temporary file name");
    }
    m_buffer.reserve(kBufferBytes);
}

AtomicFile::~AtomicFile() {
    if (m_fd >= 0) ::close(m_fd);
    if (!m_committed && !m_temporary.empty()) ::unlink(m_temporary.c_str());
}

void AtomicFile::checkUsable() const {
    if (m_failed || m_committed) throw IoError(m_target.string(), "file is no longer open for writing");
}

void AtomicFile::fail(const std::string& what, int error) {
    m_failed = true;
    if (m_fd >= 0) ::close(m_fd);
    m_fd = -1;
    ::unlink(m_temporary.c_str());
    m_temporary.clear();
    throw IoError(m_target.string(), error != 0 ? what + ": " + describe(error) : what);
}

void AtomicFile::writeAt(const unsigned char* bytes, std::size_t size, std::uint64_t offset) {
    while (size > 0) {
        const ssize_t n = ::pwrite(m_fd, bytes, size, static_cast<off_t>(offset));
        if (n < 0 && errno == EINTR) continue;
        // A write of 0 bytes makes no progress; report it as the disk being full.
        if (n <= 0) fail("cannot write", n < 0 ? errno : ENOSPC);
        bytes += n;
        size -= std::size_t(n);
        offset += std::uint64_t(n);
    }
}

void AtomicFile::flush() {
    writeAt(m_buffer.data(), m_buffer.size(), m_bufferStart);
    m_buffer.clear();
    m_bufferStart = m_position;
}

void AtomicFile::write(const void* data, std::size_t size) {
    checkUsable();
    const auto* bytes = static_cast<const unsigned char*>(data);
    if (m_buffer.size() + size > kBufferBytes) flush();
    if (size >= kBufferBytes) {
        writeAt(bytes, size, m_position);
        m_position += size;
        m_bufferStart = m_position;
        return;
    }
    m_buffer.insert(m_buffer.end(), bytes, bytes + size);
    m_position += size;
}

void AtomicFile::seek(std::uint64_t offset) {
    checkUsable();
    flush();
    m_position = offset;
    m_bufferStart = offset;
}

void AtomicFile::commit() {
    checkUsable();
    flush();
    if (::fsync(m_fd) != 0) fail("cannot flush to disk", errno);
    const int fd = m_fd;
    m_fd = -1;
    if (::close(fd) != 0) fail("cannot close", errno);
    // Again, as late as possible: the target may have become a link, a device or an input
    // while the file was written.
    try {
        checkOutputTarget(m_target.string());
    } catch (const IoError&) {
        m_failed = true;
        ::unlink(m_temporary.c_str());
        m_temporary.clear();
        throw;
    }
    if (::rename(m_temporary.c_str(), m_target.c_str()) != 0)
        fail(fmt::format("cannot rename {} to it", m_temporary.string()), errno);
    m_committed = true;
    // Make the rename itself durable. Best effort: the file is complete under its name already,
    // and some file systems cannot sync a directory.
    const std::filesystem::path parent = m_target.parent_path();
    const int dir = ::open(parent.empty() ? "." : parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

std::unique_ptr<AtomicFile> atomicFileHolding(const std::filesystem::path& target, const void* data, std::size_t size) {
    try {
        auto file = std::make_unique<AtomicFile>(target);
        file->write(data, size);
        return file;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw IoError(target.string(), e.what());
    }
}

}  // namespace versor
