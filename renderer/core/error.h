// Versor's error types. User errors (a bad scene, a bad flag, an unreadable file) are exceptions
// derived from versor::Error; the library never calls exit(). Each tool's main catches Error and
// turns it into a message and an exit code.
#pragma once

#include <stdexcept>
#include <string>

namespace versor {

/// Base of every error Versor reports to a user. what() is the complete, printable message.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A mathematical precondition a caller broke with its data, e.g. normalizing a zero quaternion
/// or converting a matrix that is not a rotation. Scene loading catches it and adds the location.
class MathError : public Error {
public:
    using Error::Error;
};

/// A file that could not be read or written; the message starts with the path.
class IoError : public Error {
public:
    IoError(const std::string& path, const std::string& what);
    /// The file, and what went wrong with it (the message without "path: "), for a caller that
    /// says more about the same failure.
    const std::string& path() const { return m_path; }
    const std::string& reason() const { return m_reason; }

private:
    std::string m_path, m_reason;
};

}  // namespace versor
