// HIST recording and hist_<id>.csv (History.h).
#include "io/History.h"

#include "io/AtomicFile.h"

#include <algorithm>
#include <cstdio>

namespace vbox::io {

namespace {

struct QuantityText {
  const char *column; ///< CSV column (after "wall_<id>_" for wall quantities)
  const char *label;  ///< axis label, with the unit
};
constexpr QuantityText kQuantityText[kHistoryQuantities] = {
    {"step", "step"},         {"time", "time (s)"},        {"kinetic", "kinetic energy (J)"},
    {"bonds", "intact bonds"}, {"residual", "relative energy residual"},
    {"xforce", "x force (N)"}, {"yforce", "y force (N)"}, {"xdisp", "x displacement (m)"},
    {"ydisp", "y displacement (m)"}};

const QuantityText &textOf(HistoryQuantity q) { return kQuantityText[static_cast<std::int32_t>(q)]; }

/// The value of a history now; the wall quantities need the wall's index.
double valueNow(const World &world, HistoryQuantity q, std::int32_t wallIndex) {
  switch (q) {
  case HistoryQuantity::Step: return static_cast<double>(world.step());
  case HistoryQuantity::Time: return world.time();
  case HistoryQuantity::Kinetic: return world.ledger().kinetic;
  case HistoryQuantity::Bonds: return static_cast<double>(world.intactBondCount());
  case HistoryQuantity::Residual: return world.ledger().relativeResidual();
  case HistoryQuantity::WallXForce: return wallForce(world, wallIndex)[0];
  case HistoryQuantity::WallYForce: return wallForce(world, wallIndex)[1];
  case HistoryQuantity::WallXDisp: return world.walls().movedX(wallIndex);
  case HistoryQuantity::WallYDisp: return world.walls().movedY(wallIndex);
  }
  return 0.0;
}

} // namespace

std::array<double, 2> wallForce(const World &world, std::int32_t index) {
  const VerletList &list = world.neighbours();
  double fx = 0.0, fy = 0.0;
  if (list.wallFx.size() != list.wallIndex.size())
    return {0.0, 0.0};
  for (std::size_t e = 0; e < list.wallIndex.size(); ++e)
    if (list.wallIndex[e] == static_cast<std::uint32_t>(index)) {
      fx -= list.wallFx[e];
      fy -= list.wallFy[e];
    }
  return {fx, fy};
}

std::string History::columnName() const {
  if (isWallQuantity(quantity))
    return "wall_" + std::to_string(wall) + "_" + textOf(quantity).column;
  return textOf(quantity).column;
}

std::string History::label() const {
  if (isWallQuantity(quantity))
    return "wall " + std::to_string(wall) + " " + textOf(quantity).label;
  return textOf(quantity).label;
}

std::string HistoryRecorder::add(const World &world, std::int32_t id, std::uint64_t interval,
                                 HistoryQuantity quantity, std::int32_t wall) {
  if (interval == 0)
    return "HIST " + std::to_string(id) + ": the interval must be at least one step";
  if (find(id))
    return "HIST " + std::to_string(id) + " is defined twice";
  if (isWallQuantity(quantity) && world.walls().find(wall) < 0)
    return "HIST " + std::to_string(id) + ": there is no wall with ID " + std::to_string(wall);
  histories_.push_back(History{id, interval, quantity, wall, {}});
  record(world);
  return {};
}

void HistoryRecorder::record(const World &world) {
  const std::uint64_t step = world.step();
  for (History &h : histories_) {
    if (step % h.interval != 0 || (!h.rows.empty() && h.rows.back().first == step))
      continue;
    const std::int32_t wallIndex = isWallQuantity(h.quantity) ? world.walls().find(h.wall) : -1;
    h.rows.emplace_back(step, valueNow(world, h.quantity, wallIndex));
  }
}

std::uint64_t HistoryRecorder::stepsToNextRecord(std::uint64_t step) const {
  std::uint64_t next = UINT64_MAX;
  for (const History &h : histories_)
    next = std::min(next, h.interval - step % h.interval);
  return next;
}

const History *HistoryRecorder::find(std::int32_t id) const {
  for (const History &h : histories_)
    if (h.id == id)
      return &h;
  return nullptr;
}

std::string historyFileName(const std::string &dir, std::int32_t id) {
  return dir + "/hist_" + std::to_string(id) + ".csv";
}

std::string historyCsv(const History &h) {
  std::string text = "step," + h.columnName() + "\n";
  char row[64];
  for (const auto &[step, value] : h.rows) {
    std::snprintf(row, sizeof row, "%llu,%.17g\n", static_cast<unsigned long long>(step), value);
    text += row;
  }
  return text;
}

IoStatus HistoryRecorder::write(const std::string &dir) const {
  if (histories_.empty())
    return IoStatus::success();
  if (IoStatus s = makeDirectories(dir); !s.ok())
    return s;
  for (const History &h : histories_)
    if (IoStatus s = writeFileAtomically(historyFileName(dir, h.id), historyCsv(h)); !s.ok())
      return s;
  return IoStatus::success();
}

} // namespace vbox::io
