// RestoredState: a RES checkpoint's state as the Scene IR analyses need it (RestoredState.h).
#include "ir/RestoredState.h"

#include "io/WorldCheckpoint.h"
#include "vbox_kernel.h"

#include <algorithm>

namespace vbox::ir {
namespace {

/// Adds `v` to `values` unless present or two are kept already.
void note(std::vector<double> &values, double v) {
  if (values.size() < 2 && std::find(values.begin(), values.end(), v) == values.end())
    values.push_back(v);
}

bool readParticles(const io::Checkpoint &c, const std::string &path, RestoredState &out) {
  const io::SavTable *t = c.table(io::kSavParticles);
  if (!t)
    return false;
  out.particles = t->rows();
  const std::pair<MaterialParam, const char *> doubles[] = {
      {MaterialParam::Density, "density"}, {MaterialParam::Fric, "fric"}, {MaterialParam::Damp, "damp"},
      {MaterialParam::Kn, "kn"},           {MaterialParam::Ks, "ks"},     {MaterialParam::Shear, "shear"},
      {MaterialParam::Poiss, "poiss"}};
  std::vector<double> column;
  for (const auto &[param, name] : doubles) {
    if (!t->get(name, column, path).ok())
      return false;
    for (double v : column)
      note(out.values[static_cast<std::size_t>(param)], v);
  }
  std::vector<std::uint8_t> model, fix;
  if (!t->get("model", model, path).ok() || !t->get("fixFlags", fix, path).ok())
    return false;
  for (std::uint8_t m : model)
    note(out.values[static_cast<std::size_t>(MaterialParam::Model)], m == VBOX_MODEL_HERTZ ? 1.0 : 0.0);
  for (std::uint8_t f : fix)
    out.fixedAxes |= ((f & VBOX_FIX_X) ? kAxisX : 0u) | ((f & VBOX_FIX_Y) ? kAxisY : 0u) |
                     ((f & VBOX_FIX_SPIN) ? kAxisSpin : 0u);
  return true;
}

bool readBonds(const io::Checkpoint &c, const std::string &path, RestoredState &out) {
  const io::SavTable *t = c.table(io::kSavBonds);
  std::vector<std::uint32_t> kind, broken;
  if (!t || !t->get("kind", kind, path).ok() || !t->get("broken", broken, path).ok())
    return false;
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (!broken[i])
      (kind[i] == VBOX_BOND_CONTACT ? out.contactBonds : out.parallelBonds) = true;
  return true;
}

bool readWalls(const io::Checkpoint &c, const std::string &path, RestoredState &out) {
  const io::SavTable *t = c.table(io::kSavWalls);
  std::vector<std::int32_t> ids;
  std::vector<double> vx, vy, fric;
  if (!t || !t->get("id", ids, path).ok() || !t->get("vx", vx, path).ok() || !t->get("vy", vy, path).ok() ||
      !t->get("fric", fric, path).ok())
    return false;
  for (std::size_t i = 0; i < ids.size(); ++i)
    out.walls.push_back({ids[i], vx[i], vy[i], fric[i]});
  return true;
}

} // namespace

std::optional<RestoredState> restoredState(const io::Checkpoint &c, const std::string &path) {
  // An older format cannot be resumed (restoreWorldState refuses it), so it tells nothing.
  if (c.version != io::kSavFormatVersion)
    return std::nullopt;
  RestoredState state;
  double disk = 1;
  if (!readParticles(c, path, state) || !readBonds(c, path, state) || !readWalls(c, path, state) ||
      !c.value("gx", state.gx, path).ok() || !c.value("gy", state.gy, path).ok() ||
      !c.value("disk", disk, path).ok())
    return std::nullopt;
  state.disk = disk != 0;
  return state;
}

} // namespace vbox::ir
