/* SceneSupport: the C interface between the `main` vboxc generates and the support code
 * compiled to bitcode and linked into every scene module (Halide's runtime pattern, STYLE.md
 * §4). Each scene op is one call with literal arguments; the support code turns it into the
 * engine's C ABI (runtime/include/vboxrt.h) and reports failures at the script line.
 * Every function returning int returns 0 to go on, or the exit code to stop with. */
#ifndef VBOXC_SCENE_SUPPORT_H
#define VBOXC_SCENE_SUPPORT_H

#include "vboxrt.h"

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vboxc_program vboxc_program;

/* An output writer (vboxc_write_*): main passes the address of the ones the scene uses, so
 * the others, and the VTK and cairo code behind them, are not linked. */
typedef int (*vboxc_writer)(vboxc_program *p);
/* Output kinds of vboxc_every_steps / vboxc_every_distance. */
enum { VBOXC_OUTPUT_PRINT = 0, VBOXC_OUTPUT_VTK = 1, VBOXC_OUTPUT_PS = 2, VBOXC_OUTPUT_SAV = 3,
       VBOXC_OUTPUT_KINDS = 4 };

/* One RANGE term as the Scene IR resolves it (ir/Scene.h SelectorTerm); kind 0 box, 1 quad,
 * 2 ellipse, 3 group; join 0 and, 1 or. Bounds that depend on {top} are written into the
 * term by generated code just before the op. */
typedef struct vboxc_term {
  int32_t kind, join, hasX, hasY;
  double xlo, xhi, ylo, yhi;
  double qx[4], qy[4];
  double ex, ey, ea, eb;
  int32_t group, reserved;
} vboxc_term;

/* Specialised step kernels for one run phase and what they assume. */
typedef struct vboxc_kernel_plan {
  uint32_t offFeatures;    /* feature bits compiled out: runs with any of them go generic */
  uint32_t uniformFields;  /* VBOX_UNIFORM_* bits: material fields the kernels have as the
                              literals below (every particle must hold them) */
  double fric, damp, kn, ks, shear, poiss;
  uint32_t model;
  uint32_t gravityBound;   /* 1: kernels have the gravity below as literals */
  double gx, gy;           /* m/s^2 */
  vbox_chunk_kernel forces, integrate;
  vbox_chunk_kernel unbondedForces; /* the force kernel without bond code, for a run that
                                       starts with no intact bond; NULL: the phase has none */
} vboxc_kernel_plan;

/* Reads the program's own options (-j N, --out DIR, --quiet, --help), creates the world and
 * registers the scene's groups in IR order. NULL: exit with *exitCode. */
vboxc_program *vboxc_begin(int argc, char **argv, const char *script, const char *const *groups,
                           int32_t groupCount, int *exitCode);
/* Prints the run's summary and writes DIR/summary.json, destroys the world; returns the exit
 * code (status when non-zero; 0 after a stop by signal, whose checkpoint is written). */
int vboxc_end(vboxc_program *p, int status);

double vboxc_top(vboxc_program *p); /* {top}: highest particle top, m */
double vboxc_box_left(vboxc_program *p);
double vboxc_box_right(vboxc_program *p);
double vboxc_box_bottom(vboxc_program *p);

int vboxc_box(vboxc_program *p, uint32_t line, double left, double right, double bottom, double height);
int vboxc_set_param(vboxc_program *p, uint32_t line, int32_t param, double value);
int vboxc_seed(vboxc_program *p, uint32_t line, double seed); /* SET SEED: GEN's generator */
int vboxc_set_gravity(vboxc_program *p, uint32_t line, double gx, double gy);
int vboxc_wall_create(vboxc_program *p, uint32_t line, int32_t id, double x1, double y1, double x2,
                      double y2, double kn, double ks, double fric, int32_t colour);
int vboxc_wall_colour(vboxc_program *p, uint32_t line, int32_t id, int32_t colour);
/* mask bits: 1 xv, 2 yv, 4 fric, 8 kn, 16 ks */
int vboxc_wall_modify(vboxc_program *p, uint32_t line, int32_t id, uint32_t mask, double xv,
                      double yv, double fric, double kn, double ks);
int vboxc_ball(vboxc_program *p, uint32_t line, int64_t id, double x, double y, double r,
               int32_t colour, int32_t group);
int vboxc_generate(vboxc_program *p, uint32_t line, uint64_t num, const double *radii,
                   int32_t radiusCount, double xlo, double xhi, double ylo, double yhi,
                   int32_t colour, int32_t group);
/* mask bits of vboxrt.h VBOX_MAT_* for kn, ks, fric */
int vboxc_gline(vboxc_program *p, uint32_t line, double x1, double y1, double x2, double y2,
                double r, double cratio, uint32_t mask, double kn, double ks, double fric,
                int32_t colour, int32_t group);
/* The ops over a RANGE take the terms (count 0: every particle). */
int vboxc_set_material(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                       uint32_t mask, const vbox_material *m);
int vboxc_set_colour(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                     int32_t colour);
int vboxc_set_group(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                    int32_t group);
int vboxc_bond_elastic(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                       double ebmod, double gbmod, double tstrength, double sstrength,
                       double tolerate, double rext);
int vboxc_bond_contact(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                       double nbond, double sbond, double tolerate, double rext);
int vboxc_bond_break(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count);
int vboxc_fix(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count, uint32_t axes);
int vboxc_free(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count, uint32_t axes);
/* mask bits of vboxrt.h VBOX_VEL_* */
int vboxc_velocity(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                   uint32_t mask, double xv, double yv, double spin);
int vboxc_delete(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count);
/* LOAD file [SCALE] [X lo hi] [Y lo hi]: particles of an "x y r [group]" file; a bad line is a
 * script error at the file's line and column. */
int vboxc_load(vboxc_program *p, uint32_t line, const char *path, double scale, int32_t hasX,
               double xlo, double xhi, int32_t hasY, double ylo, double yhi);
/* EXP file [GROUP] [RANGE]: DIR/file. */
int vboxc_export(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                 const char *path, int32_t withGroup);

/* HIST quantities (io::HistoryQuantity's values): the wall ones are of the wall `wall`. */
enum { VBOXC_HIST_STEP = 0, VBOXC_HIST_TIME = 1, VBOXC_HIST_KINETIC = 2, VBOXC_HIST_BONDS = 3,
       VBOXC_HIST_RESIDUAL = 4, VBOXC_HIST_WALL_XFORCE = 5, VBOXC_HIST_WALL_YFORCE = 6,
       VBOXC_HIST_WALL_XDISP = 7, VBOXC_HIST_WALL_YDISP = 8, VBOXC_HIST_QUANTITIES = 9 };
/* HIST ID id INTERVAL n quantity [WALL wall]: recorded during runs at the steps that are
 * multiples of n, written to DIR/hist_<id>.csv at the end (docs/formats.md). */
int vboxc_history(vboxc_program *p, uint32_t line, int32_t id, uint64_t interval, int32_t quantity, int32_t wall);
/* PLOT yId xId: at the end, DIR/plot_<yId>_<xId>.png of history yId against history xId. */
int vboxc_plot(vboxc_program *p, uint32_t line, int32_t yId, int32_t xId);

/* SET STEPBAR n: a progress line every n steps (default 1000; none with --quiet). */
int vboxc_stepbar(vboxc_program *p, uint32_t line, uint64_t steps);
/* SET PRINT/VTK/PS/SAV n: writer every n steps from now on (0: off), in CYC and IMPLE. */
int vboxc_every_steps(vboxc_program *p, uint32_t line, int32_t kind, uint64_t steps, vboxc_writer writer);
/* IMPLE ... PRINT/VTK/PS/SAVE d: writer every d m of the next IMPLE's wall travel. */
int vboxc_every_distance(vboxc_program *p, uint32_t line, int32_t kind, double distance, vboxc_writer writer);
int vboxc_write_print(vboxc_program *p); /* DIR/all_<step>.dat */
int vboxc_write_vtk(vboxc_program *p);   /* DIR/particles_<step>.vtu, walls_<step>.vtu, vbox.pvd */
int vboxc_write_ps(vboxc_program *p);    /* DIR/all_<step>.ps */
int vboxc_write_sav(vboxc_program *p);   /* DIR/<step>.sav */
/* SAV [file]: the checkpoint (with GEN's random state) at DIR/file, or DIR/<step>.sav. */
int vboxc_save(vboxc_program *p, uint32_t line, const char *path);

/* RES file: the world, GEN's generator and the VTK collection continue from the checkpoint at
 * path (as the checker resolved it, beside the script); compiledOff: the feature bits the program was compiled
 * without (a checkpoint using them gets a note; each run checks its kernels anyway). */
int vboxc_restore(vboxc_program *p, uint32_t line, const char *path, uint32_t compiledOff);

/* Runs: the phase's kernels (plan NULL: the generic reference path), then the steps. */
int vboxc_run(vboxc_program *p, uint32_t line, const vboxc_kernel_plan *plan, uint64_t steps);
int vboxc_run_wall(vboxc_program *p, uint32_t line, const vboxc_kernel_plan *plan, int32_t wall,
                   double distance);
#ifdef __cplusplus
}
#endif

#endif
