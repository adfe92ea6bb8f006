// Encoding and atomic writing of SAV checkpoints (layout in SavFormat.h).
#include "io/SavFormat.h"

#include "io/AtomicFile.h"

#include <cassert>
#include <xxhash.h>

namespace vbox::io {

namespace {

template <typename T> void put(std::string &out, T v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char *>(&v), sizeof v);
}

void putString(std::string &out, std::string_view s) {
  put<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

void putSection(std::string &out, const char tag[4], const std::string &payload) {
  out.append(tag, 4);
  put<std::uint32_t>(out, 0);
  put<std::uint64_t>(out, payload.size());
  out += payload;
}

} // namespace

size_t columnTypeSize(ColumnType type) {
  switch (type) {
  case ColumnType::F64:
  case ColumnType::U64:
  case ColumnType::I64: return 8;
  case ColumnType::U32:
  case ColumnType::I32: return 4;
  case ColumnType::U8: return 1;
  }
  return 0;
}

const char *columnTypeName(ColumnType type) {
  switch (type) {
  case ColumnType::F64: return "f64";
  case ColumnType::U64: return "u64";
  case ColumnType::I64: return "i64";
  case ColumnType::U32: return "u32";
  case ColumnType::I32: return "i32";
  case ColumnType::U8: return "u8";
  }
  return "unknown";
}

void SavTable::addRaw(std::string name, ColumnType type, size_t count, const void *data, size_t bytes) {
  assert(count == rows_ && "every column of a checkpoint table has the table's row count");
  (void)count;
  columns_.push_back(SavColumn{std::move(name), type, std::string(static_cast<const char *>(data), bytes)});
}

bool SavTable::has(const std::string &name) const {
  for (const SavColumn &c : columns_)
    if (c.name == name)
      return true;
  return false;
}

IoStatus SavTable::find(const std::string &name, ColumnType type, const std::string &path,
                        const SavColumn *&out) const {
  for (const SavColumn &c : columns_) {
    if (c.name != name)
      continue;
    if (c.type != type)
      return IoStatus::failure(path, "column '" + name + "' of table '" + name_ + "' holds " +
                                         columnTypeName(c.type) + ", this program expects " + columnTypeName(type));
    out = &c;
    return IoStatus::success();
  }
  return IoStatus::failure(path, "table '" + name_ + "' has no column '" + name + "'");
}

const SavTable *Checkpoint::table(const std::string &name) const {
  for (const SavTable &t : tables)
    if (t.name() == name)
      return &t;
  return nullptr;
}

IoStatus Checkpoint::value(const std::string &name, double &out, const std::string &path) const {
  for (const SavValue &v : values)
    if (v.name == name) {
      out = v.value;
      return IoStatus::success();
    }
  return IoStatus::failure(path, "the checkpoint has no value '" + name + "'");
}

std::string savFileName(const std::string &dir, std::uint64_t step) { return steppedFileName(dir, "", step, ".sav"); }

std::string encodeCheckpoint(const Checkpoint &c) {
  std::string out;
  out.append(kSavMagic, 8);
  put<std::uint32_t>(out, kSavFormatVersion);
  put<std::uint32_t>(out, kSavHeaderSize);
  put<std::uint64_t>(out, c.features);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(4 + c.tables.size()));
  put<std::uint32_t>(out, 0);

  std::string p;
  put<std::uint64_t>(p, c.step);
  put<double>(p, c.time);
  put<std::uint64_t>(p, c.features);
  putSection(out, "STAT", p);

  p.clear();
  for (std::uint64_t w : c.rngState)
    put<std::uint64_t>(p, w);
  putSection(out, "RNG ", p);

  p.clear();
  put<std::uint32_t>(p, static_cast<std::uint32_t>(c.values.size()));
  for (const SavValue &v : c.values) {
    putString(p, v.name);
    put<double>(p, v.value);
  }
  putSection(out, "VALS", p);

  p.clear();
  put<std::uint32_t>(p, static_cast<std::uint32_t>(c.groupNames.size()));
  for (const std::string &g : c.groupNames)
    putString(p, g);
  putSection(out, "GRPS", p);

  for (const SavTable &t : c.tables) {
    p.clear();
    putString(p, t.name());
    put<std::uint64_t>(p, t.rows());
    put<std::uint32_t>(p, static_cast<std::uint32_t>(t.columns().size()));
    for (const SavColumn &col : t.columns()) {
      putString(p, col.name);
      put<std::uint8_t>(p, static_cast<std::uint8_t>(col.type));
      p += col.bytes;
    }
    putSection(out, "TABL", p);
  }

  std::uint64_t sum = XXH3_64bits(out.data(), out.size());
  out.append(kSavTrailerMagic, 8);
  put<std::uint64_t>(out, sum);
  return out;
}

IoStatus writeCheckpoint(const Checkpoint &c, const std::string &path) {
  return writeFileAtomically(path, encodeCheckpoint(c));
}

} // namespace vbox::io
