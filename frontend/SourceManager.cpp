//===- SourceManager.cpp - buffers, location decoding ----------------------===//
#include "SourceManager.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/stat.h>

namespace vbox {

FileId SourceManager::addBuffer(std::string name, std::string text) {
  // Keep the 32-bit address space: a buffer that does not fit is truncated to
  // what fits (a 4 GiB script is not a real input; the lexer still ends cleanly).
  uint64_t room = std::numeric_limits<uint32_t>::max() - uint64_t(nextBase_) - 1;
  if (text.size() > room) text.resize(room);
  auto b = std::make_unique<Buffer>();
  b->name = std::move(name);
  b->text = std::move(text);
  b->base = nextBase_;
  nextBase_ += uint32_t(b->text.size()) + 1; // +1: the end-of-buffer location is distinct
  buffers_.push_back(std::move(b));
  return FileId(buffers_.size() - 1);
}

std::optional<FileId> SourceManager::addFile(const std::string &path, std::string *errorText) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    if (errorText) *errorText = std::strerror(errno);
    return std::nullopt;
  }
  if (S_ISDIR(st.st_mode)) {
    if (errorText) *errorText = "it is a directory";
    return std::nullopt;
  }
  // Devices and pipes (/dev/zero) could be endless; scripts and data are files.
  if (!S_ISREG(st.st_mode)) {
    if (errorText) *errorText = "it is not a regular file";
    return std::nullopt;
  }
  if (uint64_t(st.st_size) >= std::numeric_limits<uint32_t>::max() / 2) {
    if (errorText) *errorText = "it is larger than 2 GiB";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (errorText) *errorText = std::strerror(errno);
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    if (errorText) *errorText = "read error";
    return std::nullopt;
  }
  return addBuffer(path, ss.str());
}

FileId SourceManager::fileOf(SourceLoc loc) const {
  // Buffers are in increasing base order: binary search for the last base <= raw.
  auto it = std::upper_bound(buffers_.begin(), buffers_.end(), loc.raw(),
                             [](uint32_t raw, const std::unique_ptr<Buffer> &b) { return raw < b->base; });
  return FileId((it - buffers_.begin()) - 1);
}

const std::vector<uint32_t> &SourceManager::lineStarts(const Buffer &b) const {
  if (b.lineStarts.empty()) {
    b.lineStarts.push_back(0);
    for (uint32_t i = 0; i < b.text.size(); ++i)
      if (b.text[i] == '\n') b.lineStarts.push_back(i + 1);
  }
  return b.lineStarts;
}

PresumedLoc SourceManager::decode(SourceLoc loc) const {
  if (!loc.isValid() || buffers_.empty()) return {};
  const Buffer &b = *buffers_[fileOf(loc)];
  uint32_t off = loc.raw() - b.base;
  const auto &starts = lineStarts(b);
  auto it = std::upper_bound(starts.begin(), starts.end(), off);
  uint32_t line = uint32_t(it - starts.begin());
  return {b.name, line, off - starts[line - 1] + 1};
}

std::string_view SourceManager::lineText(SourceLoc loc) const {
  if (!loc.isValid() || buffers_.empty()) return {};
  const Buffer &b = *buffers_[fileOf(loc)];
  uint32_t off = loc.raw() - b.base;
  const auto &starts = lineStarts(b);
  auto it = std::upper_bound(starts.begin(), starts.end(), off);
  uint32_t start = *(it - 1);
  uint32_t end = start;
  while (end < b.text.size() && b.text[end] != '\n' && b.text[end] != '\r') ++end;
  return std::string_view(b.text).substr(start, end - start);
}

std::string_view SourceManager::text(SourceRange range) const {
  if (!range.isValid()) return {};
  const Buffer &b = *buffers_[fileOf(range.begin)];
  uint32_t from = range.begin.raw() - b.base;
  uint32_t to = range.end.isValid() ? range.end.raw() - b.base : from;
  if (to < from || to > b.text.size()) to = from;
  return std::string_view(b.text).substr(from, to - from);
}

} // namespace vbox
