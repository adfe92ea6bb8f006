// The C ABI of vboxrt_outputs.h: SAV and RES over io/WorldCheckpoint and World::restore, and
// io/StopSignal; status codes, messages in the world's last error, no exceptions out. (PRINT,
// VTK and PS are io::RunOutputs, which pulls in cairo and the VTK writer; generated programs
// call it only when the scene has those outputs, so it is not behind this always-linked file.)
#include "vboxrt_outputs.h"

#include "engine/WorldHandle.h"
#include "io/AtomicFile.h"
#include "io/StopSignal.h"
#include "io/WorldCheckpoint.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <exception>
#include <new>
#include <string>

namespace {

/// Runs a writer; a failure (or an exception, only bad_alloc is expected) becomes the world's
/// last error and VBOX_ERR_IO.
template <typename F> int written(vbox_world *w, F &&write) {
  try {
    const vbox::io::IoStatus status = write();
    if (status.ok())
      return VBOX_OK;
    w->world.reportFailure(status.message());
  } catch (const std::exception &e) {
    w->world.reportFailure(std::string("internal error while writing output: ") + e.what());
  }
  return VBOX_ERR_IO;
}

using vbox::io::IoStatus;

} // namespace

vbox::World &vbox_world_engine(vbox_world *w) { return w->world; }

extern "C" {

int vbox_save_checkpoint(vbox_world *w, const uint64_t rngState[4], const vbox_wall_colour *colours,
                         uint64_t colourCount, const char *path, const char *dir, char *savedPath,
                         uint64_t capacity) {
  const std::array<std::uint64_t, 4> rng{rngState[0], rngState[1], rngState[2], rngState[3]};
  vbox::io::WallColours wallColours;
  for (uint64_t k = 0; k < colourCount; ++k)
    wallColours.emplace_back(colours[k].id, colours[k].colour);
  std::string target = path ? path : "";
  const int status = written(w, [&] {
    if (target.empty()) {
      if (IoStatus s = vbox::io::makeDirectories(dir); !s.ok())
        return s;
      target = vbox::io::savFileName(dir, w->world.step());
    }
    return vbox::io::writeCheckpoint(vbox::io::captureWorld(w->world, rng, wallColours), target);
  });
  if (savedPath && capacity > 0) {
    const std::size_t n = std::min<std::size_t>(target.size(), capacity - 1);
    std::memcpy(savedPath, target.data(), n);
    savedPath[n] = '\0';
  }
  return status;
}

int vbox_restore(vbox_world *w, const char *path, uint64_t rngState[4], uint64_t *features,
                 vbox_wall_colour *colours, uint64_t colourCapacity, uint64_t *colourCount) {
  try {
    vbox::io::Checkpoint checkpoint;
    vbox::WorldState state;
    vbox::io::WallColours wallColours;
    IoStatus s = vbox::io::readCheckpoint(path, checkpoint);
    if (s.ok())
      s = vbox::io::restoreWorldState(checkpoint, path, state);
    if (s.ok())
      s = vbox::io::restoreWallColours(checkpoint, path, wallColours);
    if (s.ok() && wallColours.size() > colourCapacity)
      s = IoStatus::failure(path, "holds " + std::to_string(wallColours.size()) + " wall colours, more than the " +
                                      std::to_string(colourCapacity) + " this program keeps");
    if (!s.ok()) {
      w->world.reportFailure(s.message());
      return VBOX_ERR_IO;
    }
    if (const vbox::Status restored = w->world.restore(std::move(state)); restored != vbox::Status::Ok)
      return static_cast<int>(restored);
    for (int k = 0; k < 4; ++k)
      rngState[k] = checkpoint.rngState[k];
    if (features)
      *features = checkpoint.features;
    for (std::size_t k = 0; k < wallColours.size(); ++k)
      colours[k] = vbox_wall_colour{wallColours[k].first, wallColours[k].second};
    *colourCount = wallColours.size();
    return VBOX_OK;
  } catch (const std::exception &e) {
    w->world.reportFailure(std::string("internal error while restoring: ") + e.what());
    return VBOX_ERR_IO;
  }
}

void vbox_stop_handlers_install(void) { vbox::io::installStopHandlers(); }
void vbox_stop_handlers_remove(void) { vbox::io::removeStopHandlers(); }
int vbox_stop_signal(void) { return vbox::io::stopSignalReceived(); }

const char *vbox_stop_resume_hint(int signal, uint64_t step, const char *savPath) {
  static std::string hint;
  hint = vbox::io::resumeHint(signal, static_cast<unsigned long long>(step), savPath ? savPath : "");
  return hint.c_str();
}

} // extern "C"
