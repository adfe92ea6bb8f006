/* vboxrt: the C ABI of the VBOX DEM runtime, called by vboxc-generated programs and tools.
 * Every function takes the world first; errors come back as a VBOX_* code (the project's exit
 * codes) with a message from vbox_last_error(). Nothing here aborts. Units are SI. */
#ifndef VBOXRT_H
#define VBOXRT_H

#include <stdint.h>

#include "vbox_kernel.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vbox_world vbox_world;

/* Status codes; equal to the exit codes of TEAM.md. */
enum { VBOX_OK = 0, VBOX_ERR_INPUT = 1, VBOX_ERR_INSTABILITY = 3, VBOX_ERR_IO = 4 };

/* A selection of particles: the stable ids in `ids` (count entries) when ids != NULL;
 * otherwise every particle for which contains(user, x, y, group) != 0 (the scene area's
 * Selector::contains); with both NULL, every particle. */
typedef int (*vbox_contains_fn)(void *user, double x, double y, int32_t group);
typedef struct vbox_selection {
  const uint64_t *ids;
  uint64_t count;
  vbox_contains_fn contains;
  void *user;
} vbox_selection;

/* Material fields of vbox_set_material (mask bits) and their values. */
enum {
  VBOX_MAT_DENSITY = 1u << 0, VBOX_MAT_FRIC = 1u << 1, VBOX_MAT_DAMP = 1u << 2,
  VBOX_MAT_KN = 1u << 3, VBOX_MAT_KS = 1u << 4, VBOX_MAT_SHEAR = 1u << 5,
  VBOX_MAT_POISS = 1u << 6, VBOX_MAT_MODEL = 1u << 7
};
typedef struct vbox_material {
  double density, fric, damp, kn, ks, shear, poiss;
  uint32_t model; /* VBOX_MODEL_LINEAR or VBOX_MODEL_HERTZ */
} vbox_material;

/* Velocity components of vbox_set_velocity (mask bits). */
enum { VBOX_VEL_X = 1u, VBOX_VEL_Y = 2u, VBOX_VEL_SPIN = 4u };

/* SET parameters of vbox_set_param. */
enum {
  VBOX_PARAM_DT = 0,              /* s */
  VBOX_PARAM_GRAVITY_X = 1,       /* m/s^2 */
  VBOX_PARAM_GRAVITY_Y = 2,       /* m/s^2 */
  VBOX_PARAM_DISK = 3,            /* 1 on (disk mass), 0 off (sphere mass) */
  VBOX_PARAM_HERTZ_WALL_MODE = 4, /* VBOX_HERTZ_WALL_A/B/C */
  VBOX_PARAM_BOND_SECTION = 5,    /* -1 follow DISK, 0 circle, 1 slab */
  VBOX_PARAM_THREADS = 6,         /* 0: OpenMP default */
  VBOX_PARAM_SKIN = 7,            /* Verlet skin / largest radius */
  VBOX_PARAM_RESORT_EVERY = 8,    /* list builds between Morton re-sorts, 0 never */
  VBOX_PARAM_FRAC = 9             /* SET FRAC: DT = frac x critical step (SET DT clears it) */
};

/* The energy ledger (ARCHITECTURE.md §5), J. */
typedef struct vbox_energy {
  double kinetic, gravity, contactStrain, bondStrain;
  double slip, damping, bondBreak;
  double wallWork, prescribedWork, commandWork;
  double residual, relativeResidual;
} vbox_energy;

/* Deep contacts the instability guard judged physical (docs/physics.md "Instability guard"):
 * past half the smaller radius and closing fast, with DT below their particles' guaranteed
 * step. contacts: distinct contacts; deepestRatio: overlap / smaller radius, at deepestStep, on
 * particle deepestId; largestStepRatio: max DT / that guaranteed step. All 0 without any. */
typedef struct vbox_deep_overlaps {
  uint64_t contacts;
  double deepestRatio;
  uint64_t deepestStep, deepestId;
  double largestStepRatio;
} vbox_deep_overlaps;

/* Read-only view of the particle arrays for writers (valid until the next mutating call). */
typedef struct vbox_particle_view {
  uint64_t n;
  const double *x, *y, *vx, *vy, *spin, *fx, *fy, *moment, *radius, *mass, *inertia;
  const double *density, *fric, *damp, *kn, *ks, *shear, *poiss;
  const uint8_t *model, *colour, *fixFlags;
  const int32_t *group;
  const uint64_t *id;
} vbox_particle_view;

vbox_world *vbox_create(void);
void vbox_destroy(vbox_world *w);
/* The message of the last failed call ("" when none). */
const char *vbox_last_error(const vbox_world *w);

int vbox_set_box(vbox_world *w, double xmin, double ymin, double xmax, double ymax);
int vbox_set_param(vbox_world *w, int param, double value);

/* Walls: WALL ID id NODES (x1,y1)(x2,y2) KN KS FRIC; WALL ID id XV YV; modify. */
int vbox_wall_create(vbox_world *w, int32_t id, double x1, double y1, double x2, double y2,
                     double kn, double ks, double fric);
int vbox_wall_set_velocity(vbox_world *w, int32_t id, double vx, double vy);
/* mask: VBOX_MAT_KN, VBOX_MAT_KS, VBOX_MAT_FRIC */
int vbox_wall_set_properties(vbox_world *w, int32_t id, uint32_t mask, double kn, double ks,
                             double fric);
int vbox_wall_set_nodes(vbox_world *w, int32_t id, double x1, double y1, double x2, double y2);
/* Distance wall id has travelled since creation (m), or -1 when there is no such wall. */
double vbox_wall_travelled(const vbox_world *w, int32_t id);

/* Groups: index of the name, created when missing; -1 means "no group". */
int32_t vbox_group_index(vbox_world *w, const char *name);
/* Add particles; the material is the default set by vbox_set_default_material. stableIds
 * may be NULL. */
int vbox_add_particle(vbox_world *w, double x, double y, double r, int32_t group,
                      uint64_t *stableId);
int vbox_set_default_material(vbox_world *w, const vbox_material *m);

int vbox_set_material(vbox_world *w, const vbox_selection *sel, uint32_t mask,
                      const vbox_material *m);
int vbox_set_colour(vbox_world *w, const vbox_selection *sel, int colour);
int vbox_set_group(vbox_world *w, const vbox_selection *sel, int32_t group);
int vbox_fix(vbox_world *w, const vbox_selection *sel, uint32_t fixFlags);  /* VBOX_FIX_* */
int vbox_free(vbox_world *w, const vbox_selection *sel, uint32_t fixFlags);
int vbox_set_velocity(vbox_world *w, const vbox_selection *sel, uint32_t mask, double vx,
                      double vy, double spin);
int vbox_delete(vbox_world *w, const vbox_selection *sel);

/* Bonds, PHYSICS.md §7 and §8. */
int vbox_bond_contact(vbox_world *w, const vbox_selection *sel, double nBond, double sBond,
                      double tolerate, double rext);
int vbox_bond_elastic(vbox_world *w, const vbox_selection *sel, double ebmod, double gbmod,
                      double tstrength, double sstrength, double tolerate, double rext,
                      int setFric, double fric);
int vbox_bond_break(vbox_world *w, const vbox_selection *sel);
uint64_t vbox_bond_count_intact(const vbox_world *w);
uint64_t vbox_bond_count_broken(const vbox_world *w);

/* CYC n; and cycling until wall id has moved `distance` from now (maxSteps 0: no cap). */
int vbox_cycle(vbox_world *w, uint64_t steps);
int vbox_run_wall_distance(vbox_world *w, int32_t id, double distance, uint64_t maxSteps);

/* The PFC critical time step of the current state (s), PHYSICS.md §9; the current DT. */
double vbox_critical_time_step(vbox_world *w);
double vbox_time_step(const vbox_world *w);

/* Queries. {top} is the highest particle top y + r (over sel when not NULL). */
double vbox_top(vbox_world *w, const vbox_selection *sel);
uint64_t vbox_particle_count(const vbox_world *w);
uint64_t vbox_removed_count(const vbox_world *w);
/* Neighbour-list builds so far (diagnostics for benchmarks). */
uint64_t vbox_list_builds(const vbox_world *w);
uint64_t vbox_step(const vbox_world *w);
double vbox_time(const vbox_world *w);
void vbox_energy_get(const vbox_world *w, vbox_energy *out);
void vbox_deep_overlaps_get(const vbox_world *w, vbox_deep_overlaps *out);
/* Wall crossings so far (docs/physics.md "Instability guard"): steps in which a particle went
 * from touching a wall on its active side to behind the wall's line, within the segment. */
uint64_t vbox_wall_crossings_get(const vbox_world *w);
void vbox_particles_view(const vbox_world *w, vbox_particle_view *out);
/* The config the next cycle would use (features, uniform material). */
void vbox_kernel_config_get(const vbox_world *w, vbox_kernel_config *out);

/* Specialised kernels from generated code, valid for the feature bits `supported`. */
void vbox_set_step_kernels(vbox_world *w, uint32_t supported, vbox_chunk_kernel forces,
                           vbox_chunk_kernel integrate);
/* Called with the last good state restored before VBOX_ERR_INSTABILITY returns (SAV hook). */
typedef void (*vbox_world_hook)(void *user, vbox_world *w);
void vbox_set_instability_hook(vbox_world *w, vbox_world_hook hook, void *user);
/* Called once with a warning text (no "warning:" prefix, no newline) at the first physically
 * deep contact of the run, and once at the first wall crossing. */
typedef void (*vbox_message_hook)(void *user, const char *message);
void vbox_set_warning_hook(vbox_world *w, vbox_message_hook hook, void *user);

#ifdef __cplusplus
}
#endif

#endif
