// The C ABI of vboxrt.h over vbox::World: selection conversion, status codes, no exceptions out.
#include "vboxrt.h"

#include "engine/MemoryPolicy.h"
#include "engine/WorldHandle.h"

#include <exception>
#include <new>
#include <string>
#include <unordered_map>

namespace {

using vbox::Selection;
using vbox::Status;

int code(Status s) { return static_cast<int>(s); }

// Run f; a C++ exception (only bad_alloc is expected) becomes an error code and message.
template <typename F> int guarded(vbox_world *w, F &&f) {
  try {
    return code(f());
  } catch (const std::exception &e) {
    w->world.reportFailure(std::string("internal error: ") + e.what());
    return code(Status::InvalidInput);
  }
}

Selection resolve(const vbox::World &world, const vbox_selection *sel) {
  const vbox::ParticleStore &p = world.particles();
  Selection out;
  if (sel && sel->ids) {
    std::unordered_map<uint64_t, uint32_t> index;
    index.reserve(p.size());
    for (uint32_t i = 0; i < p.size(); ++i)
      index.emplace(p.id[i], i);
    for (uint64_t k = 0; k < sel->count; ++k)
      if (auto it = index.find(sel->ids[k]); it != index.end())
        out.push_back(it->second);
    return out;
  }
  for (uint32_t i = 0; i < p.size(); ++i)
    if (!sel || !sel->contains || sel->contains(sel->user, p.x[i], p.y[i], p.group[i]))
      out.push_back(i);
  return out;
}

vbox::Material toMaterial(const vbox_material &m) {
  vbox::Material out;
  out.density = m.density;
  out.fric = m.fric;
  out.damp = m.damp;
  out.kn = m.kn;
  out.ks = m.ks;
  out.shear = m.shear;
  out.poiss = m.poiss;
  out.model = static_cast<uint8_t>(m.model);
  return out;
}

} // namespace

extern "C" {

// Every program that runs the engine creates a world first: the allocator's policy for its
// arrays is set here (MemoryPolicy.h).
vbox_world *vbox_create(void) {
  vbox::keepFreedMemoryMapped();
  return new (std::nothrow) vbox_world;
}
void vbox_destroy(vbox_world *w) { delete w; }
const char *vbox_last_error(const vbox_world *w) { return w->world.lastError().c_str(); }

int vbox_set_box(vbox_world *w, double xmin, double ymin, double xmax, double ymax) {
  return guarded(w, [&] { return w->world.setBox(xmin, ymin, xmax, ymax); });
}

int vbox_set_param(vbox_world *w, int param, double value) {
  return guarded(w, [&] {
    vbox::World &world = w->world;
    vbox::ExecutionPlan plan = world.plan();
    switch (param) {
    case VBOX_PARAM_DT:
      return world.setTimeStep(value);
    case VBOX_PARAM_GRAVITY_X:
      return world.setGravity(value, world.params().gy);
    case VBOX_PARAM_GRAVITY_Y:
      return world.setGravity(world.params().gx, value);
    case VBOX_PARAM_DISK:
      return world.setDisk(value != 0.0);
    case VBOX_PARAM_HERTZ_WALL_MODE:
      return world.setHertzWallMode(static_cast<unsigned>(value));
    case VBOX_PARAM_BOND_SECTION:
      return world.setBondSection(static_cast<int>(value));
    case VBOX_PARAM_FRAC:
      return world.setTimeFraction(value);
    case VBOX_PARAM_THREADS:
      if (!(value >= 0.0 && value < 4096.0))
        break;
      plan.threads = static_cast<int>(value);
      world.setPlan(plan);
      return Status::Ok;
    case VBOX_PARAM_SKIN:
      if (!(value > 0.0 && value < 10.0))
        break;
      plan.skinFactor = value;
      world.setPlan(plan);
      return Status::Ok;
    case VBOX_PARAM_RESORT_EVERY:
      if (!(value >= 0.0))
        break;
      plan.resortEvery = static_cast<uint64_t>(value);
      world.setPlan(plan);
      return Status::Ok;
    default:
      break;
    }
    world.reportFailure("unknown SET parameter " + std::to_string(param) +
                        " or value out of range");
    return Status::InvalidInput;
  });
}

int vbox_wall_create(vbox_world *w, int32_t id, double x1, double y1, double x2, double y2,
                     double kn, double ks, double fric) {
  return guarded(w, [&] { return w->world.createWall(id, x1, y1, x2, y2, kn, ks, fric); });
}
int vbox_wall_set_velocity(vbox_world *w, int32_t id, double vx, double vy) {
  return guarded(w, [&] { return w->world.setWallVelocity(id, vx, vy); });
}
int vbox_wall_set_properties(vbox_world *w, int32_t id, uint32_t mask, double kn, double ks,
                             double fric) {
  return guarded(w, [&] { return w->world.setWallProperties(id, mask, kn, ks, fric); });
}
int vbox_wall_set_nodes(vbox_world *w, int32_t id, double x1, double y1, double x2, double y2) {
  return guarded(w, [&] { return w->world.setWallNodes(id, x1, y1, x2, y2); });
}
double vbox_wall_travelled(const vbox_world *w, int32_t id) {
  int32_t i = w->world.walls().find(id);
  return i < 0 ? -1.0 : w->world.walls().travelled(i);
}

int32_t vbox_group_index(vbox_world *w, const char *name) {
  return w->world.particles().groupIndex(name ? name : "");
}
int vbox_add_particle(vbox_world *w, double x, double y, double r, int32_t group,
                      uint64_t *stableId) {
  return guarded(w, [&] { return w->world.addParticle(x, y, r, group, stableId); });
}
int vbox_set_default_material(vbox_world *w, const vbox_material *m) {
  w->world.setDefaultMaterial(toMaterial(*m));
  return VBOX_OK;
}

int vbox_set_material(vbox_world *w, const vbox_selection *sel, uint32_t mask,
                      const vbox_material *m) {
  return guarded(w, [&] { return w->world.setMaterial(resolve(w->world, sel), mask, toMaterial(*m)); });
}
int vbox_set_colour(vbox_world *w, const vbox_selection *sel, int colour) {
  return guarded(w, [&] { return w->world.setColour(resolve(w->world, sel), colour); });
}
int vbox_set_group(vbox_world *w, const vbox_selection *sel, int32_t group) {
  return guarded(w, [&] { return w->world.setGroup(resolve(w->world, sel), group); });
}
int vbox_fix(vbox_world *w, const vbox_selection *sel, uint32_t fixFlags) {
  return guarded(w, [&] { return w->world.fix(resolve(w->world, sel), static_cast<uint8_t>(fixFlags)); });
}
int vbox_free(vbox_world *w, const vbox_selection *sel, uint32_t fixFlags) {
  return guarded(w, [&] { return w->world.free(resolve(w->world, sel), static_cast<uint8_t>(fixFlags)); });
}
int vbox_set_velocity(vbox_world *w, const vbox_selection *sel, uint32_t mask, double vx,
                      double vy, double spin) {
  return guarded(w, [&] { return w->world.setVelocity(resolve(w->world, sel), mask, vx, vy, spin); });
}
int vbox_delete(vbox_world *w, const vbox_selection *sel) {
  return guarded(w, [&] { return w->world.deleteParticles(resolve(w->world, sel)); });
}

int vbox_bond_contact(vbox_world *w, const vbox_selection *sel, double nBond, double sBond,
                      double tolerate, double rext) {
  return guarded(w, [&] {
    return w->world.createContactBonds(resolve(w->world, sel), nBond, sBond, tolerate, rext);
  });
}
int vbox_bond_elastic(vbox_world *w, const vbox_selection *sel, double ebmod, double gbmod,
                      double tstrength, double sstrength, double tolerate, double rext,
                      int setFric, double fric) {
  return guarded(w, [&] {
    return w->world.createElasticBonds(resolve(w->world, sel), ebmod, gbmod, tstrength,
                                       sstrength, tolerate, rext, setFric != 0, fric);
  });
}
int vbox_bond_break(vbox_world *w, const vbox_selection *sel) {
  return guarded(w, [&] { return w->world.breakBonds(resolve(w->world, sel)); });
}
uint64_t vbox_bond_count_intact(const vbox_world *w) { return w->world.intactBondCount(); }
uint64_t vbox_bond_count_broken(const vbox_world *w) { return w->world.brokenBondCount(); }

int vbox_cycle(vbox_world *w, uint64_t steps) {
  return guarded(w, [&] { return w->world.cycle(steps); });
}
int vbox_run_wall_distance(vbox_world *w, int32_t id, double distance, uint64_t maxSteps) {
  return guarded(w, [&] { return w->world.runUntilWallMoved(id, distance, maxSteps); });
}

double vbox_top(vbox_world *w, const vbox_selection *sel) {
  if (!sel)
    return w->world.top(nullptr);
  Selection s = resolve(w->world, sel);
  return w->world.top(&s);
}
double vbox_critical_time_step(vbox_world *w) {
  try {
    return w->world.criticalTimeStep();
  } catch (const std::exception &e) {
    w->world.reportFailure(std::string("internal error: ") + e.what());
    return 0.0;
  }
}
double vbox_time_step(const vbox_world *w) { return w->world.params().dt; }

uint64_t vbox_particle_count(const vbox_world *w) { return w->world.particles().size(); }
uint64_t vbox_removed_count(const vbox_world *w) { return w->world.removedCount(); }
uint64_t vbox_list_builds(const vbox_world *w) { return w->world.neighbours().builds(); }
uint64_t vbox_step(const vbox_world *w) { return w->world.step(); }
double vbox_time(const vbox_world *w) { return w->world.time(); }

void vbox_energy_get(const vbox_world *w, vbox_energy *out) {
  const vbox::EnergyLedger &l = w->world.ledger();
  out->kinetic = l.kinetic;
  out->gravity = l.gravity;
  out->contactStrain = l.contactStrain;
  out->bondStrain = l.bondStrain;
  out->slip = l.slip;
  out->damping = l.damping;
  out->bondBreak = l.bondBreak;
  out->wallWork = l.wallWork;
  out->prescribedWork = l.prescribedWork;
  out->commandWork = l.commandWork;
  out->residual = l.residual();
  out->relativeResidual = l.relativeResidual();
}

void vbox_deep_overlaps_get(const vbox_world *w, vbox_deep_overlaps *out) {
  const vbox::DeepOverlapReport &r = w->world.deepOverlaps();
  out->contacts = r.contacts;
  out->deepestRatio = r.deepestRatio;
  out->deepestStep = r.deepestStep;
  out->deepestId = r.deepestId;
  out->largestStepRatio = r.largestStepRatio;
}

uint64_t vbox_wall_crossings_get(const vbox_world *w) { return w->world.wallCrossings(); }

void vbox_particles_view(const vbox_world *w, vbox_particle_view *out) {
  const vbox::ParticleStore &p = w->world.particles();
  out->n = p.size();
  out->x = p.x.data();
  out->y = p.y.data();
  out->vx = p.vx.data();
  out->vy = p.vy.data();
  out->spin = p.spin.data();
  out->fx = p.fx.data();
  out->fy = p.fy.data();
  out->moment = p.moment.data();
  out->radius = p.radius.data();
  out->mass = p.mass.data();
  out->inertia = p.inertia.data();
  out->density = p.density.data();
  out->fric = p.fric.data();
  out->damp = p.damp.data();
  out->kn = p.kn.data();
  out->ks = p.ks.data();
  out->shear = p.shear.data();
  out->poiss = p.poiss.data();
  out->model = p.model.data();
  out->colour = p.colour.data();
  out->fixFlags = p.fixFlags.data();
  out->group = p.group.data();
  out->id = p.id.data();
}

void vbox_kernel_config_get(const vbox_world *w, vbox_kernel_config *out) {
  *out = w->world.kernelConfig();
}

void vbox_set_step_kernels(vbox_world *w, uint32_t supported, vbox_chunk_kernel forces,
                           vbox_chunk_kernel integrate) {
  w->world.setStepKernels(supported, forces, integrate);
}

void vbox_set_instability_hook(vbox_world *w, vbox_world_hook hook, void *user) {
  if (!hook) {
    w->world.setInstabilityHook(nullptr);
    return;
  }
  w->world.setInstabilityHook([w, hook, user](vbox::World &) { hook(user, w); });
}

void vbox_set_warning_hook(vbox_world *w, vbox_message_hook hook, void *user) {
  if (!hook) {
    w->world.setWarningHook(nullptr);
    return;
  }
  w->world.setWarningHook([hook, user](const std::string &message) { hook(user, message.c_str()); });
}

} // extern "C"
