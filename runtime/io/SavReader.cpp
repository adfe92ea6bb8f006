// Decoding and validation of SAV checkpoints (layout in SavFormat.h): every defect is an error
// that names the file and what is wrong, never a crash.
#include "io/SavFormat.h"

#include "io/AtomicFile.h"

#include <xxhash.h>

namespace vbox::io {

namespace {

/// Bounds-checked reading of a byte range.
class Bytes {
public:
  explicit Bytes(std::string_view data) : data_(data) {}

  template <typename T> bool get(T &v) {
    if (data_.size() - pos_ < sizeof v)
      return false;
    std::memcpy(&v, data_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return true;
  }
  bool getString(std::string &s) {
    std::uint32_t n = 0;
    if (!get(n) || data_.size() - pos_ < n)
      return false;
    s.assign(data_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  bool getBytes(size_t n, std::string &s) {
    if (data_.size() - pos_ < n)
      return false;
    s.assign(data_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  size_t position() const { return pos_; }
  bool atEnd() const { return pos_ == data_.size(); }

private:
  std::string_view data_;
  size_t pos_ = 0;
};

std::string tagText(std::string_view tag) {
  std::string t;
  for (char c : tag)
    t += (c >= 32 && c < 127) ? c : '?';
  return t;
}

bool validColumnType(std::uint8_t t) { return t >= 1 && t <= 6; }

} // namespace

IoStatus decodeCheckpoint(std::string_view bytes, const std::string &path, Checkpoint &out) {
  out = Checkpoint();
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSavMagic, 8) != 0)
    return IoStatus::failure(path, "not a vboxc checkpoint (it does not start with the SAV magic "
                                   "\"VBOXSAV\"; files of the original VBOX cannot be read)");
  Bytes header(bytes.substr(8));
  std::uint32_t version = 0, headerSize = 0, sections = 0, reserved = 0;
  std::uint64_t features = 0;
  if (!header.get(version) || !header.get(headerSize) || !header.get(features) || !header.get(sections) ||
      !header.get(reserved))
    return IoStatus::failure(path, "truncated: the file ends inside its header (" + std::to_string(bytes.size()) +
                                       " bytes)");
  if (version > kSavFormatVersion || version == 0)
    return IoStatus::failure(path, "checkpoint format version " + std::to_string(version) +
                                       " is newer than this program reads (version " +
                                       std::to_string(kSavFormatVersion) + "); use a newer vboxc");
  if (headerSize != kSavHeaderSize)
    return IoStatus::failure(path, "corrupted header (header size " + std::to_string(headerSize) + ")");
  out.version = version;
  out.features = features;

  // Walk the sections first: a cut-short file is "truncated", not "corrupted".
  size_t pos = kSavHeaderSize;
  std::vector<std::pair<std::string, std::string_view>> found;
  for (std::uint32_t s = 0; s < sections; ++s) {
    if (bytes.size() - pos < 16)
      return IoStatus::failure(path, "truncated: the file ends at byte " + std::to_string(bytes.size()) +
                                         " where section " + std::to_string(s + 1) + " of " +
                                         std::to_string(sections) + " begins");
    std::string tag(bytes.data() + pos, 4);
    std::uint64_t length = 0;
    std::memcpy(&length, bytes.data() + pos + 8, 8);
    pos += 16;
    if (bytes.size() - pos < length)
      return IoStatus::failure(path, "truncated: section '" + tagText(tag) + "' needs " + std::to_string(length) +
                                         " bytes but the file ends " + std::to_string(bytes.size() - pos) +
                                         " bytes after its start");
    found.emplace_back(tag, bytes.substr(pos, length));
    pos += length;
  }
  if (bytes.size() - pos < 16)
    return IoStatus::failure(path, "truncated: the checksum trailer is missing (file cut at byte " +
                                       std::to_string(bytes.size()) + ")");
  if (std::memcmp(bytes.data() + pos, kSavTrailerMagic, 8) != 0)
    return IoStatus::failure(path, "corrupted: no trailer where the last section ends (byte " + std::to_string(pos) +
                                       ")");
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + pos + 8, 8);
  if (XXH3_64bits(bytes.data(), pos) != stored)
    return IoStatus::failure(path, "corrupted: the checksum (XXH3) does not match the content");
  if (bytes.size() != pos + 16)
    return IoStatus::failure(path, "corrupted: " + std::to_string(bytes.size() - pos - 16) +
                                       " unexpected bytes after the trailer");

  // The checksum holds, so a malformed section is our own writer's bug or a foreign writer; still
  // an error, never a crash.
  bool haveStat = false;
  for (const auto &[tag, payload] : found) {
    Bytes b(payload);
    auto malformed = [&, tag = tag] {
      return IoStatus::failure(path, "corrupted: section '" + tagText(tag) + "' is malformed");
    };
    if (tag == "STAT") {
      std::uint64_t again = 0;
      if (!b.get(out.step) || !b.get(out.time) || !b.get(again) || again != features)
        return malformed();
      haveStat = true;
    } else if (tag == "RNG ") {
      for (std::uint64_t &w : out.rngState)
        if (!b.get(w))
          return malformed();
    } else if (tag == "VALS") {
      std::uint32_t n = 0;
      if (!b.get(n))
        return malformed();
      for (std::uint32_t k = 0; k < n; ++k) {
        SavValue v;
        if (!b.getString(v.name) || !b.get(v.value))
          return malformed();
        out.values.push_back(std::move(v));
      }
    } else if (tag == "GRPS") {
      std::uint32_t n = 0;
      if (!b.get(n))
        return malformed();
      out.groupNames.resize(n);
      for (std::string &g : out.groupNames)
        if (!b.getString(g))
          return malformed();
    } else if (tag == "TABL") {
      std::string name;
      std::uint64_t rows = 0;
      std::uint32_t columns = 0;
      if (!b.getString(name) || !b.get(rows) || !b.get(columns))
        return malformed();
      SavTable table(name, rows);
      for (std::uint32_t k = 0; k < columns; ++k) {
        SavColumn col;
        std::uint8_t type = 0;
        if (!b.getString(col.name) || !b.get(type) || !validColumnType(type))
          return malformed();
        col.type = static_cast<ColumnType>(type);
        size_t size = columnTypeSize(col.type);
        if (rows > payload.size() / size || !b.getBytes(rows * size, col.bytes))
          return malformed();
        table.addColumn(std::move(col));
      }
      out.tables.push_back(std::move(table));
    } else {
      continue; // a section of a later minor revision: skipped by design
    }
    if (!b.atEnd())
      return malformed();
  }
  if (!haveStat)
    return IoStatus::failure(path, "corrupted: the checkpoint has no STAT section");
  return IoStatus::success();
}

IoStatus readCheckpoint(const std::string &path, Checkpoint &out) {
  std::string bytes;
  if (IoStatus s = readWholeFile(path, bytes); !s.ok())
    return s;
  return decodeCheckpoint(bytes, path, out);
}

} // namespace vbox::io
