#include "renderer/core/input_file.h"

#include <fcntl.h>
#include <fmt/core.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>

#include "renderer/core/error.h"

namespace versor {
namespace {

std::string notRegular(unsigned mode) { return fmt::format("not a regular file ({})", fileTypeName(mode)); }

class Descriptor {
public:
    explicit Descriptor(int fd) : m_fd(fd) {}
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    ~Descriptor() {
        if (m_fd >= 0) ::close(m_fd);
    }
    int get() const { return m_fd; }

private:
    int m_fd;
};

}  // namespace

std::string readInputDocument(const std::string& path, std::uintmax_t maxBytes, const std::string& what) {
    try {
        return readInputFile(path, maxBytes);
    } catch (const InputFileError& e) {
        throw IoError(path, "cannot read " + what + ": " + e.reason());
    }
}

const char* fileTypeName(unsigned mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISREG(mode)) return "a regular file";
    return "an unknown kind of file";
}

std::string formatBytes(std::uintmax_t bytes) {
    if (bytes < 1024) return fmt::format("{} bytes", bytes);
    const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    double value = static_cast<double>(bytes) / 1024.0;
    int unit = 0;
    while (value >= 1024.0 && unit < 5) {
        value /= 1024.0;
        ++unit;
    }
    return fmt::format("{:.1f} {}", value, units[unit]);
}

void requireRegularFile(const std::string& path) {
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0) throw InputFileError(path, std::strerror(errno));
    if (!S_ISREG(status.st_mode)) throw InputFileError(path, notRegular(status.st_mode));
}

std::string readInputFile(const std::string& path, std::uintmax_t maxBytes) {
    // O_NONBLOCK: opening a FIFO for reading otherwise waits for a writer. It has no effect on
    // reading a regular file, the only kind read below.
    const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
    if (fd.get() < 0) throw InputFileError(path, std::strerror(errno));
    struct stat status {};
    if (::fstat(fd.get(), &status) != 0) throw InputFileError(path, std::strerror(errno));
    if (!S_ISREG(status.st_mode)) throw InputFileError(path, notRegular(status.st_mode));
    const auto size = static_cast<std::uintmax_t>(status.st_size);
    if (size > maxBytes)
        throw InputFileError(path, fmt::format("the file is {}, more than the {} an input of this kind may have",
                                               formatBytes(size), formatBytes(maxBytes)));
    std::string text(static_cast<std::size_t>(size), '\0');
    std::size_t done = 0;
    // A file that grows while it is read is read up to the size it had when checked.
    while (done < text.size()) {
        const ssize_t got = ::read(fd.get(), text.data() + done, text.size() - done);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) throw InputFileError(path, std::string("read error: ") + std::strerror(errno));
        if (got == 0) break;
        done += static_cast<std::size_t>(got);
    }
    text.resize(done);
    return text;
}

}  // namespace versor
