// The result of a file operation: success, or the path and what went wrong (exit code 4 upstream).
#pragma once

#include <string>
#include <utility>

namespace vbox::io {

/// An I/O failure is a value, not an exception: writers return it, the run loop turns it into
/// a message and exit code 4 (TEAM.md "Exit codes").
class [[nodiscard]] IoStatus {
public:
  static IoStatus success() { return IoStatus(); }
  /// A failure of a system call: "cannot <action> '<path>': <strerror(errnum)>".
  static IoStatus fromErrno(const std::string &action, const std::string &path, int errnum);
  /// A failure found by our own checks (bad format, truncated file, ...).
  static IoStatus failure(const std::string &path, std::string what);

  bool ok() const { return message_.empty(); }
  explicit operator bool() const { return ok(); }
  const std::string &path() const { return path_; }
  /// The whole message, naming the file.
  const std::string &message() const { return message_; }
  /// errno of the failed call, 0 for format errors.
  int errnum() const { return errnum_; }

private:
  IoStatus() = default;
  IoStatus(std::string path, std::string message, int errnum)
      : path_(std::move(path)), message_(std::move(message)), errnum_(errnum) {}

  std::string path_;
  std::string message_;
  int errnum_ = 0;
};

/// The exit code for an I/O failure (TEAM.md: 0 done, 1 script, 2 usage, 3 instability, 4 I/O).
inline constexpr int kExitIoError = 4;

} // namespace vbox::io
