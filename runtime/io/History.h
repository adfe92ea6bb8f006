// HIST (LANGUAGE.md §3, the ZDEM extension): histories of run quantities recorded every N steps
// and written to DIR/hist_<id>.csv (docs/formats.md "hist_<id>.csv"); PLOT draws two of them
// (draw/HistoryPlot.h).
#pragma once

#include "engine/World.h"
#include "io/IoStatus.h"

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vbox::io {

/// What a HIST records. The values are the C ABI's (codegen/support/SceneSupport.h VBOXC_HIST_*).
enum class HistoryQuantity : std::int32_t {
  Step = 0,       ///< the step number
  Time = 1,       ///< simulated time, s
  Kinetic = 2,    ///< kinetic energy, J
  Bonds = 3,      ///< intact bonds
  Residual = 4,   ///< the energy ledger's relative residual
  WallXForce = 5, ///< x force the particles exert on a wall, N
  WallYForce = 6, ///< y force the particles exert on a wall, N
  WallXDisp = 7,  ///< x displacement of a wall by its velocity since its creation, m
  WallYDisp = 8,  ///< y displacement, m
};
inline constexpr std::int32_t kHistoryQuantities = 9;

inline bool isWallQuantity(HistoryQuantity q) { return q >= HistoryQuantity::WallXForce; }

/// The force the particles exert on wall `index` in the last step (N): minus the sum of the
/// wall's contact forces on the particles, read from the neighbour list's ball-wall entries in
/// list order (so the same state gives the same bits). Zero before the first step.
std::array<double, 2> wallForce(const World &world, std::int32_t index);

/// One HIST.
struct History {
  std::int32_t id = 0;
  std::uint64_t interval = 1; ///< steps
  HistoryQuantity quantity = HistoryQuantity::Step;
  std::int32_t wall = 0; ///< wall id of the wall quantities
  std::vector<std::pair<std::uint64_t, double>> rows; ///< step, value

  /// The CSV column name: "kinetic", "wall_1_xforce", ...
  std::string columnName() const;
  /// The axis label of PLOT: "kinetic energy (J)", "wall 1 x force (N)", ...
  std::string label() const;
};

/// The histories of a program, in HIST order.
class HistoryRecorder {
public:
  /// Adds a HIST and records it at once when the step is a multiple of its interval. An error
  /// (the message) when the interval is 0, the id is taken or a wall quantity names no wall.
  std::string add(const World &world, std::int32_t id, std::uint64_t interval, HistoryQuantity quantity,
                  std::int32_t wall);
  /// Records every history whose interval divides the current step (once per step).
  void record(const World &world);
  /// Steps from `step` to the next record (UINT64_MAX without histories).
  std::uint64_t stepsToNextRecord(std::uint64_t step) const;
  /// The history with this id, or nullptr.
  const History *find(std::int32_t id) const;
  const std::vector<History> &histories() const { return histories_; }
  /// Writes DIR/hist_<id>.csv of every history (DIR created when missing); the first failure.
  IoStatus write(const std::string &dir) const;

private:
  std::vector<History> histories_;
};

/// "<dir>/hist_<id>.csv".
std::string historyFileName(const std::string &dir, std::int32_t id);
/// The CSV text of a history: "step,<column>" then "step,value" rows, values with 17 digits.
std::string historyCsv(const History &history);

} // namespace vbox::io
