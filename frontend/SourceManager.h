//===- SourceManager.h - script buffers and 32-bit source locations -------===//
// Owns every buffer the front end reads (scripts and LOAD data files) and the
// compact SourceLoc that points into them (STYLE.md §1: clang's SourceLocation).
// Line and column are decoded only when a diagnostic is printed.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vbox {

/// A position in some buffer: one 32-bit offset into the SourceManager's
/// concatenated address space. 0 is the invalid location.
class SourceLoc {
public:
  SourceLoc() = default;
  static SourceLoc fromRaw(uint32_t raw) { SourceLoc l; l.raw_ = raw; return l; }
  uint32_t raw() const { return raw_; }
  bool isValid() const { return raw_ != 0; }
  SourceLoc advanced(uint32_t by) const { return fromRaw(raw_ + by); }
  friend bool operator==(SourceLoc a, SourceLoc b) { return a.raw_ == b.raw_; }
  friend bool operator<(SourceLoc a, SourceLoc b) { return a.raw_ < b.raw_; }

private:
  uint32_t raw_ = 0;
};

/// A half-open character range [begin, end) inside one buffer.
struct SourceRange {
  SourceLoc begin, end;
  SourceRange() = default;
  SourceRange(SourceLoc b, SourceLoc e) : begin(b), end(e) {}
  bool isValid() const { return begin.isValid(); }
  /// The smallest range covering both.
  static SourceRange join(SourceRange a, SourceRange b) {
    if (!a.isValid()) return b;
    if (!b.isValid()) return a;
    return {a.begin < b.begin ? a.begin : b.begin, a.end < b.end ? b.end : a.end};
  }
};

using FileId = uint32_t;

/// What a renderer prints: file name, 1-based line, 1-based byte column.
struct PresumedLoc {
  std::string_view file;
  uint32_t line = 0;
  uint32_t column = 0;
};

class SourceManager {
public:
  /// Adds an in-memory buffer (a script, a LOAD file, a test string).
  FileId addBuffer(std::string name, std::string text);
  /// Reads a file from disk; nullopt when it cannot be read (errorText says why).
  std::optional<FileId> addFile(const std::string &path, std::string *errorText = nullptr);

  std::string_view bufferText(FileId id) const { return buffers_[id]->text; }
  const std::string &bufferName(FileId id) const { return buffers_[id]->name; }
  size_t bufferCount() const { return buffers_.size(); }
  /// The location of byte `offset` of buffer `id` (offset may equal the size: end of buffer).
  SourceLoc locFor(FileId id, uint32_t offset) const { return SourceLoc::fromRaw(buffers_[id]->base + offset); }

  FileId fileOf(SourceLoc loc) const;
  uint32_t offsetOf(SourceLoc loc) const { return loc.raw() - buffers_[fileOf(loc)]->base; }
  PresumedLoc decode(SourceLoc loc) const;
  /// The text of the line holding `loc`, without its line terminator.
  std::string_view lineText(SourceLoc loc) const;
  /// The text covered by `range`.
  std::string_view text(SourceRange range) const;

private:
  struct Buffer {
    std::string name;
    std::string text;
    uint32_t base = 0;                       // raw value of offset 0
    mutable std::vector<uint32_t> lineStarts; // filled on first decode
  };
  const std::vector<uint32_t> &lineStarts(const Buffer &b) const;
  std::vector<std::unique_ptr<Buffer>> buffers_; // stable: tokens view their text
  uint32_t nextBase_ = 1; // raw 0 stays invalid
};

} // namespace vbox
