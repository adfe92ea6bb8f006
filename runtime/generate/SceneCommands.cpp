// SceneCommands: the scene commands applied to a World (LANGUAGE.md §3, §6); contract in
// SceneCommands.h.
#include "generate/SceneCommands.h"

#include "generate/BoxCheck.h"
#include "generate/ExportXyr.h"

#include <span>
#include <utility>
#include <vector>

namespace vbox {

namespace {

Status failWith(World& world, Status status, const InputError& err) {
  world.reportFailure(err.location.empty() ? err.message : err.location + ": " + err.message);
  return status;
}

/// BOX check of candidate centres before any is added; the World's BOX, when set.
std::optional<InputError> checkInBox(const World& world, std::span<const double> x,
                                     std::span<const double> y, std::span<const double> r,
                                     const char* command) {
  if (!world.hasBox())
    return std::nullopt;
  const double* b = world.box(); // xmin, ymin, xmax, ymax
  const ModelBox box{b[0], b[2], b[1], b[3]};
  return checkCreatedInsideBox(box, x, y, r, 0, command);
}

/// Adds checked particles; they cannot fail the World's own checks any more.
Status addAll(World& world, std::span<const double> x, std::span<const double> y,
              std::span<const double> r, std::span<const std::int32_t> groups, Created& out) {
  out.indices.clear();
  out.indices.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    out.indices.push_back(static_cast<std::uint32_t>(world.particles().size()));
    if (const Status s = world.addParticle(x[i], y[i], r[i], groups[i], nullptr); s != Status::Ok)
      return s;
  }
  return Status::Ok;
}

} // namespace

std::int32_t groupFor(World& world, std::string_view name) {
  ParticleStore& p = world.particles();
  const std::vector<std::string>& names = p.groupNames();
  for (std::size_t g = 0; g < names.size(); ++g)
    if (sameGroupName(names[g], name))
      return static_cast<std::int32_t>(g);
  return p.groupIndex(name);
}

Status selectParticles(World& world, Selector& range, Selection& out) {
  if (auto err = range.resolveGroups(world.particles().groupNames()))
    return failWith(world, Status::InvalidInput, *err);
  const ParticleStore& p = world.particles();
  std::vector<std::size_t> picked;
  range.select(p.x, p.y, p.group, picked);
  out.assign(picked.begin(), picked.end());
  return Status::Ok;
}

Status runGen(World& world, Random& random, const GenRequest& request, std::int32_t group,
              Created& out) {
  if (auto err = validateGen(request))
    return failWith(world, Status::InvalidInput, *err);
  const ParticleStore& p = world.particles();
  GenResult placed = placeParticles(request, ExistingDisks{p.x, p.y, p.radius}, random);
  if (auto err = checkInBox(world, placed.x, placed.y, placed.r, "GEN"))
    return failWith(world, Status::InvalidInput, *err);
  const std::vector<std::int32_t> groups(placed.x.size(), group);
  out.full = placed.full;
  return addAll(world, placed.x, placed.y, placed.r, groups, out);
}

Status runGLine(World& world, const GLineRequest& request, std::int32_t group, Created& out) {
  if (auto err = validateGLine(request))
    return failWith(world, Status::InvalidInput, *err);
  std::vector<double> x, y;
  placeRow(request, x, y);
  const std::vector<double> r(x.size(), request.radius);
  if (auto err = checkInBox(world, x, y, r, "GLINE"))
    return failWith(world, Status::InvalidInput, *err);
  const std::vector<std::int32_t> groups(x.size(), group);
  return addAll(world, x, y, r, groups, out);
}

Status runBall(World& world, const BallRequest& request, std::int32_t group, Created& out) {
  ParticleStore& p = world.particles();
  if (auto err = validateBall(request, p.id))
    return failWith(world, Status::InvalidInput, *err);
  const auto wanted = static_cast<std::uint64_t>(request.id);
  // The store hands out ids from a counter; an id at or above it would collide with a later
  // particle, and the store cannot yet be told to skip ids (docs/generation.md "BALL").
  if (wanted > p.nextId())
    return failWith(world, Status::InvalidInput,
                    InputError("BALL ID " + std::to_string(wanted) +
                               " is above the next free id " + std::to_string(p.nextId()) +
                               "; give BALL IDs in order from " + std::to_string(p.nextId())));
  const double x[1] = {request.x}, y[1] = {request.y}, r[1] = {request.radius};
  if (auto err = checkInBox(world, x, y, r, "BALL"))
    return failWith(world, Status::InvalidInput, *err);
  const std::int32_t groups[1] = {group};
  if (const Status s = addAll(world, x, y, r, groups, out); s != Status::Ok)
    return s;
  p.id[out.indices.front()] = wanted; // unused (checked) and below the counter
  return Status::Ok;
}

Status runLoad(World& world, const std::string& path, const LoadRequest& request, Created& out) {
  if (auto err = validateLoad(request))
    return failWith(world, Status::InvalidInput, *err);
  LoadResult loaded = loadXyr(path, request);
  if (!loaded.errors.empty()) {
    std::string all;
    for (const InputError& e : loaded.errors) {
      if (!all.empty())
        all += '\n';
      all += e.location.empty() ? e.message : e.location + ": " + e.message;
    }
    world.reportFailure(std::move(all));
    return loaded.ioFailure ? Status::Io : Status::InvalidInput;
  }
  XyrParticles& f = loaded.particles;
  if (auto err = checkInBox(world, f.x, f.y, f.r, "LOAD"))
    return failWith(world, Status::InvalidInput, *err);
  std::vector<std::int32_t> toWorld(f.groupNames.size());
  for (std::size_t g = 0; g < f.groupNames.size(); ++g)
    toWorld[g] = groupFor(world, f.groupNames[g]);
  std::vector<std::int32_t> groups(f.x.size());
  for (std::size_t i = 0; i < f.x.size(); ++i)
    groups[i] = f.group[i] == kNoGroup ? kNoGroup : toWorld[static_cast<std::size_t>(f.group[i])];
  out.outsideWindow = loaded.outsideWindow;
  return addAll(world, f.x, f.y, f.r, groups, out);
}

Status runExport(World& world, const std::string& path, Selector& range, bool withGroup,
                 std::size_t& written) {
  Selection picked;
  if (const Status s = selectParticles(world, range, picked); s != Status::Ok)
    return s;
  const ParticleStore& p = world.particles();
  const std::vector<std::size_t> indices(picked.begin(), picked.end());
  const XyrView view{p.x, p.y, p.radius, p.group, p.groupNames()};
  if (const io::IoStatus status = exportXyr(path, view, indices, withGroup); !status.ok()) {
    world.reportFailure(status.message());
    return Status::Io;
  }
  written = indices.size();
  return Status::Ok;
}

Status runDelete(World& world, Selector& range, std::size_t& deleted) {
  Selection picked;
  if (const Status s = selectParticles(world, range, picked); s != Status::Ok)
    return s;
  deleted = picked.size();
  return world.deleteParticles(picked);
}

} // namespace vbox
