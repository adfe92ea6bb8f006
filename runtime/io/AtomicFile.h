// Files written under a temporary name and renamed into place, so a killed run never leaves a
// torn file (ARCHITECTURE.md §4).
#pragma once

#include "io/IoStatus.h"

#include <string>
#include <string_view>

namespace vbox::io {

/// A file being written. Bytes go to "<dir>/.<name>.tmp<pid>" in the target's directory (so the
/// rename never crosses a file system); commit() flushes them to disk (fsync), renames the file
/// onto the target and syncs the directory. A file destroyed without commit() is removed, and
/// the target keeps its previous content.
class AtomicFile {
public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile &) = delete;
  AtomicFile &operator=(const AtomicFile &) = delete;
  ~AtomicFile();

  /// Creates the temporary file. The target's directory must exist.
  IoStatus open(const std::string &targetPath);
  /// Appends bytes; the first failure sticks and is returned again by commit().
  IoStatus write(std::string_view bytes);
  /// fsync, close, rename onto the target, fsync the directory.
  IoStatus commit();

  const std::string &targetPath() const { return target_; }

private:
  void discard();

  std::string target_;
  std::string temp_;
  int fd_ = -1;
  IoStatus error_ = IoStatus::success();
};

/// The whole content at once: open, write, commit.
IoStatus writeFileAtomically(const std::string &path, std::string_view bytes);

/// Reads a whole file into `out`.
IoStatus readWholeFile(const std::string &path, std::string &out);

/// Creates a directory and its parents if missing (mkdir -p).
IoStatus makeDirectories(const std::string &path);

/// "a/b/c.dat" -> "a/b"; "c.dat" -> "."; "/c" -> "/".
std::string directoryOf(const std::string &path);
/// "a/b/c.dat" -> "c.dat".
std::string baseNameOf(const std::string &path);

/// "<dir>/<prefix><step, 10 digits><suffix>", VBOX's file naming (0000046000.sav).
std::string steppedFileName(const std::string &dir, std::string_view prefix, unsigned long long step,
                            std::string_view suffix);

} // namespace vbox::io
