// The SAV checkpoint (SAV, SET SAV, IMPLE ... SAVE, RES): byte layout, version and compatibility
// rules, and the in-memory form the engine fills. Described for users in docs/formats.md "SAV".
//
// Layout (all integers little-endian):
//
//   header   magic "VBOXSAV\x1a" (8 bytes), u32 format version, u32 header size (32),
//            u64 feature bits of the program that wrote it, u32 section count, u32 0
//   section  u32 tag (four ASCII letters), u32 0, u64 payload length, payload   (repeated)
//   trailer  "VBOXEND\0" (8 bytes), u64 XXH3-64 of every byte before the trailer
//
// Sections:
//   "STAT"  u64 step, f64 simulated time (s), u64 feature bits again (must match the header)
//   "RNG "  4 x u64: the generator state (xoshiro256**), so GEN after RES draws what it would have
//   "VALS"  named scalars: u32 count, then per value: string name, f64 value (engine run state:
//           time step, IMPLE progress, ... whatever the engine needs to continue exactly)
//   "GRPS"  group names: u32 count, strings (index = ParticleStore::group)
//   "TABL"  one column table per section: string table name ("particles", "walls", "contacts",
//           "bonds", ...), u64 rows, u32 column count, then per column: string name, u8 type
//           (ColumnType), rows x element bytes
//   strings are u32 length + bytes.
//
// Compatibility: decodeCheckpoint accepts every version <= kSavFormatVersion (so `vboxc --check`
// still reads an older file's particles); a newer file is refused with both versions named.
// Resuming (restoreWorldState, WorldCheckpoint.h) needs the state of kSavFormatVersion and
// refuses an older file with what it lacks. Version history: 1 first format; 2 adds the walls'
// nodes at the last list build and their displacement by velocity, the ledger's gravitational
// energy at its start, and whether the lists were due for a rebuild and the state edited since
// the last step (without them a resumed run could rebuild its lists one step later).
// Unknown sections are skipped (so adding one keeps the version); changing the meaning of an
// existing one, or adding state a resume needs, bumps it. Tables are looked up by name and
// columns by name and type (the reader reports a missing column by name). Writing is atomic
// (AtomicFile): a killed run leaves the previous checkpoint.
#pragma once

#include "io/IoStatus.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace vbox::io {

inline constexpr char kSavMagic[8] = {'V', 'B', 'O', 'X', 'S', 'A', 'V', '\x1a'};
inline constexpr char kSavTrailerMagic[8] = {'V', 'B', 'O', 'X', 'E', 'N', 'D', '\0'};
inline constexpr std::uint32_t kSavFormatVersion = 2;
inline constexpr std::uint32_t kSavHeaderSize = 32;

enum class ColumnType : std::uint8_t { F64 = 1, U64 = 2, I64 = 3, U32 = 4, I32 = 5, U8 = 6 };

template <typename T> constexpr ColumnType columnTypeOf() {
  if constexpr (std::is_same_v<T, double>)
    return ColumnType::F64;
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return ColumnType::U64;
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return ColumnType::I64;
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return ColumnType::U32;
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return ColumnType::I32;
  else {
    static_assert(std::is_same_v<T, std::uint8_t>, "checkpoint columns are f64, u64, i64, u32, i32 or u8");
    return ColumnType::U8;
  }
}

size_t columnTypeSize(ColumnType type);
const char *columnTypeName(ColumnType type);

/// A named, typed column of raw little-endian values.
struct SavColumn {
  std::string name;
  ColumnType type;
  std::string bytes;
};

/// A table of equal-length columns (one per stored array: particles x, y, ..., walls x1, ...).
class SavTable {
public:
  SavTable() = default;
  SavTable(std::string name, std::uint64_t rows) : name_(std::move(name)), rows_(rows) {}

  const std::string &name() const { return name_; }
  std::uint64_t rows() const { return rows_; }
  const std::vector<SavColumn> &columns() const { return columns_; }

  /// Adds a column; its length must be rows() (a programming error otherwise: asserted).
  template <typename T> void add(std::string name, std::span<const T> values) {
    addRaw(std::move(name), columnTypeOf<T>(), values.size(), values.data(), values.size_bytes());
  }
  template <typename T> void add(std::string name, const std::vector<T> &values) {
    add(std::move(name), std::span<const T>(values));
  }

  /// Reads a column into `out`; an error (naming the file, table, column and what differs) when
  /// the column is missing or has another type.
  template <typename T> IoStatus get(const std::string &name, std::vector<T> &out, const std::string &path) const {
    const SavColumn *c = nullptr;
    if (IoStatus s = find(name, columnTypeOf<T>(), path, c); !s.ok())
      return s;
    out.resize(rows_);
    if (rows_)
      std::memcpy(out.data(), c->bytes.data(), c->bytes.size());
    return IoStatus::success();
  }

  bool has(const std::string &name) const;
  /// Used by the reader.
  void addColumn(SavColumn column) { columns_.push_back(std::move(column)); }

private:
  void addRaw(std::string name, ColumnType type, size_t count, const void *data, size_t bytes);
  IoStatus find(const std::string &name, ColumnType type, const std::string &path, const SavColumn *&out) const;

  std::string name_;
  std::uint64_t rows_ = 0;
  std::vector<SavColumn> columns_;
};

/// A named scalar of the engine's run state.
struct SavValue {
  std::string name;
  double value;
};

/// Everything a checkpoint holds, in memory.
struct Checkpoint {
  std::uint32_t version = kSavFormatVersion; ///< the file's format version (decoding sets it)
  std::uint64_t features = 0; ///< the writer's feature bits (Scene IR feature set)
  std::uint64_t step = 0;
  double time = 0; ///< s
  std::array<std::uint64_t, 4> rngState{};
  std::vector<SavValue> values;
  std::vector<std::string> groupNames;
  std::vector<SavTable> tables;

  const SavTable *table(const std::string &name) const;
  /// The named value, or an error naming the file.
  IoStatus value(const std::string &name, double &out, const std::string &path) const;
};

/// "<dir>/<step, 10 digits>.sav", VBOX's name (0000046000.sav).
std::string savFileName(const std::string &dir, std::uint64_t step);

/// The file's bytes.
std::string encodeCheckpoint(const Checkpoint &checkpoint);
/// encodeCheckpoint() written atomically.
IoStatus writeCheckpoint(const Checkpoint &checkpoint, const std::string &path);

/// Decodes and checks a checkpoint: a file that is not one, is newer than this program, is cut
/// short or fails its checksum gets an error naming the file and what is wrong.
IoStatus decodeCheckpoint(std::string_view bytes, const std::string &path, Checkpoint &out);
IoStatus readCheckpoint(const std::string &path, Checkpoint &out);

} // namespace vbox::io
