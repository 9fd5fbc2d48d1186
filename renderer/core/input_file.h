// Every file a user names as input (a scene, a job file, a plan, a mesh or its MTL, a texture, an
// environment map, a turntable model, a compare input, a frame checked by --resume) is opened
// through here. Only a regular file is read: /dev/zero or /dev/urandom would be read until memory
// runs out, a FIFO blocks forever, and OpenImageIO hangs on both, so anything else is refused
// before a single byte is read. Text inputs are read whole, under a size limit, so that a huge
// file is a clear error instead of an exhausted machine.
#pragma once

#include <cstdint>
#include <string>

#include "renderer/core/error.h"

namespace versor {

/// The most bytes a JSON input (a scene, a job file, a batch plan) may have: 256 MiB, far above
/// any scene written by hand or by the turntable, far below the memory its parse needs.
inline constexpr std::uintmax_t kMaxJsonInputBytes = std::uintmax_t(256) << 20;
/// The most bytes an OBJ or MTL file may have: 2 GiB (read whole, then parsed; about 60 million
/// triangles of text).
inline constexpr std::uintmax_t kMaxMeshInputBytes = std::uintmax_t(2) << 30;

/// Thrown when an input cannot be read; what() is "path: reason", reason() the part after it
/// (e.g. "not a regular file (a FIFO)", "No such file or directory"), for callers that name the
/// kind of file themselves.
class InputFileError : public IoError {
public:
    InputFileError(const std::string& path, const std::string& reason) : IoError(path, reason), m_reason(reason) {}
    const std::string& reason() const { return m_reason; }

private:
    std::string m_reason;
};

/// Throws InputFileError unless `path` (symbolic links followed) names an existing regular file.
/// For libraries that open files by name (OpenImageIO, OpenEXR); reading here is safer, below.
void requireRegularFile(const std::string& path);

/// The whole content of the regular file at `path`. It is opened without blocking (a FIFO would
/// otherwise block the open itself) and checked on the open descriptor, so what is read is what
/// was checked. Throws InputFileError when it does not exist, is not a regular file, cannot be
/// read, or has more than `maxBytes` bytes (the message gives both sizes).
std::string readInputFile(const std::string& path, std::uintmax_t maxBytes);

/// readInputFile for a document of the run (a scene, a job file, a plan): its failure is an
/// IoError "<path>: cannot read <what>: <reason>".
std::string readInputDocument(const std::string& path, std::uintmax_t maxBytes, const std::string& what);

/// "a FIFO", "a directory", "a character device", ... for a st_mode that is not a regular file.
const char* fileTypeName(unsigned mode);

/// "3.5 GiB", "12.0 MiB", "512 bytes": a byte count for people.
std::string formatBytes(std::uintmax_t bytes);

}  // namespace versor
