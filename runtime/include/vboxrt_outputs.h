/* vboxrt_outputs: the C ABI of checkpoints and stop signals (SAV, SET SAV, IMPLE SAVE, RES,
 * SIGTERM/SIGINT), called by vboxc-generated programs; a thin layer over io/WorldCheckpoint,
 * World::restore and io/StopSignal (docs/outputs.md "What the engine calls, and when"). PRINT,
 * VTK and PS are vbox::io::RunOutputs, called from C++ only by programs that have them, so
 * programs without them link no cairo or VTK code. Errors come back as VBOX_* codes with the
 * message in vbox_last_error(w). */
#ifndef VBOXRT_OUTPUTS_H
#define VBOXRT_OUTPUTS_H

#include "vboxrt.h"

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* WALL ... COLOR of the script: a wall's colour (0-9), kept with the checkpoint so a resumed
 * run draws its walls as the uninterrupted one does. */
typedef struct vbox_wall_colour {
  int32_t id, colour;
} vbox_wall_colour;

/* SAV: the checkpoint of the world now, with the model's random state (GEN's generator) and
 * the wall colours (colourCount entries, the last one of a wall counts), at path, or at
 * dir/<step, 10 digits>.sav when path is NULL or "" (dir created when missing); the path
 * written is copied into savedPath (capacity bytes, NUL-terminated) when not NULL. Written
 * atomically: a killed run leaves the previous file. */
int vbox_save_checkpoint(vbox_world *w, const uint64_t rngState[4], const vbox_wall_colour *colours,
                         uint64_t colourCount, const char *path, const char *dir, char *savedPath,
                         uint64_t capacity);

/* RES: the world becomes the checkpoint at path (World::restore): particles, walls, bonds,
 * neighbour lists with their shear history, parameters, step, time and energy ledger.
 * rngState receives GEN's generator state, *features (when not NULL) the feature bits of the
 * program that wrote it, colours (up to colourCapacity entries) the saved wall colours and
 * *colourCount their number. VBOX_ERR_IO for a file that cannot be read or is not a
 * checkpoint, or that holds more wall colours than colourCapacity. */
int vbox_restore(vbox_world *w, const char *path, uint64_t rngState[4], uint64_t *features,
                 vbox_wall_colour *colours, uint64_t colourCapacity, uint64_t *colourCount);

/* SIGTERM, SIGINT, SIGXCPU: install / remove the flag-setting handlers; the signal received
 * (0: none); and the message to print after the stop checkpoint (static storage). */
void vbox_stop_handlers_install(void);
void vbox_stop_handlers_remove(void);
int vbox_stop_signal(void);
const char *vbox_stop_resume_hint(int signal, uint64_t step, const char *savPath);

#ifdef __cplusplus
}

namespace vbox {
class World;
}
/* The engine World behind a handle, for runtime C++ (the scene commands of
 * runtime/generate/SceneCommands.h) called by generated programs' support code. */
vbox::World &vbox_world_engine(vbox_world *w);
#endif

#endif
