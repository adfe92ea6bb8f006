// Temporary-file-and-rename writing (ARCHITECTURE.md §4): the only place that opens output files.
#include "io/AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vbox::io {

std::string directoryOf(const std::string &path) {
  auto slash = path.rfind('/');
  if (slash == std::string::npos)
    return ".";
  if (slash == 0)
    return "/";
  return path.substr(0, slash);
}

std::string baseNameOf(const std::string &path) {
  auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
    ::unlink(temp_.c_str());
  }
}

IoStatus AtomicFile::open(const std::string &targetPath) {
  discard();
  target_ = targetPath;
  // Same directory as the target, so rename() never crosses a file system.
  auto slash = targetPath.rfind('/');
  std::string dirPrefix = slash == std::string::npos ? std::string() : targetPath.substr(0, slash + 1);
  temp_ = dirPrefix + "." + baseNameOf(targetPath) + ".tmp" + std::to_string(::getpid());
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    error_ = IoStatus::fromErrno("create a temporary file for", targetPath, errno);
    return error_;
  }
  error_ = IoStatus::success();
  return error_;
}

IoStatus AtomicFile::write(std::string_view bytes) {
  if (!error_.ok())
    return error_;
  if (fd_ < 0) {
    error_ = IoStatus::failure(target_, "write to a file that is not open");
    return error_;
  }
  while (!bytes.empty()) {
    ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR)
        continue;
      error_ = IoStatus::fromErrno("write", target_, errno);
      return error_;
    }
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return IoStatus::success();
}

IoStatus AtomicFile::commit() {
  if (!error_.ok()) {
    discard();
    return error_;
  }
  if (fd_ < 0)
    return IoStatus::failure(target_, "commit of a file that is not open");
  if (::fsync(fd_) != 0) {
    IoStatus s = IoStatus::fromErrno("flush", target_, errno);
    discard();
    return s;
  }
  int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    IoStatus s = IoStatus::fromErrno("close", target_, errno);
    ::unlink(temp_.c_str());
    return s;
  }
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    IoStatus s = IoStatus::fromErrno("rename a temporary file onto", target_, errno);
    ::unlink(temp_.c_str());
    return s;
  }
  // The rename is durable only once the directory entry is on disk.
  int dirFd = ::open(directoryOf(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dirFd >= 0) {
    ::fsync(dirFd);
    ::close(dirFd);
  }
  return IoStatus::success();
}

IoStatus writeFileAtomically(const std::string &path, std::string_view bytes) {
  AtomicFile file;
  if (IoStatus s = file.open(path); !s.ok())
    return s;
  if (IoStatus s = file.write(bytes); !s.ok())
    return s;
  return file.commit();
}

IoStatus readWholeFile(const std::string &path, std::string &out) {
  out.clear();
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    return IoStatus::fromErrno("open", path, errno);
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    return IoStatus::fromErrno("read", path, EISDIR);
  }
  char buffer[1 << 16];
  for (;;) {
    ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      IoStatus s = IoStatus::fromErrno("read", path, errno);
      ::close(fd);
      return s;
    }
    if (n == 0)
      break;
    out.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return IoStatus::success();
}

IoStatus makeDirectories(const std::string &path) {
  if (path.empty())
    return IoStatus::success();
  for (size_t pos = 1; pos <= path.size(); ++pos) {
    if (pos != path.size() && path[pos] != '/')
      continue;
    std::string prefix = path.substr(0, pos);
    if (::mkdir(prefix.c_str(), 0755) != 0 && errno != EEXIST)
      return IoStatus::fromErrno("create directory", prefix, errno);
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    return IoStatus::fromErrno("create directory", path, ENOTDIR);
  return IoStatus::success();
}

std::string steppedFileName(const std::string &dir, std::string_view prefix, unsigned long long step,
                            std::string_view suffix) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%010llu", step);
  std::string name = dir.empty() ? std::string() : dir + "/";
  name.append(prefix);
  name.append(digits);
  name.append(suffix);
  return name;
}

} // namespace vbox::io
