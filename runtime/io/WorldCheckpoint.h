// The engine's state in a SAV checkpoint (SavFormat.h container): every array and value of a
// World that is reachable from outside it, under fixed table and column names
// (docs/formats.md "SAV", docs/outputs.md "Checkpoint contents").
#pragma once

#include "engine/World.h"
#include "io/SavFormat.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace vbox::io {

/// Table names.
inline constexpr const char *kSavParticles = "particles";      ///< one row per particle, store order
inline constexpr const char *kSavWalls = "walls";              ///< one row per wall, creation order
inline constexpr const char *kSavBonds = "bonds";              ///< one row per bond (its vbox_bond and vbox_bond_cold)
inline constexpr const char *kSavPairs = "pairs";              ///< neighbour-list rows with shear history
inline constexpr const char *kSavWallContacts = "wall_contacts"; ///< ball-wall entries with shear history
inline constexpr const char *kSavWallColours = "wall_colours"; ///< WALL ... COLOR of the script, by wall id

/// WALL ... COLOR: (wall id, colour 0-9) in the order the script set them (the last one counts).
using WallColours = std::vector<std::pair<std::int32_t, std::int32_t>>;

/// The checkpoint of `world` now: particles (every ParticleStore array and the positions at the
/// last list build), walls (nodes, velocity, material, partners, travelled distance, displacement
/// by velocity, nodes at the last list build), bonds (every field of both bond records), the neighbour list
/// (pairs i < j with bond index, shear force and last forces; ball-wall entries with theirs), and
/// the values step, time, dt, gravity, frac, disk, Hertz wall mode, bond section, box, removed
/// count, next id, list builds, lists due for a rebuild, state edited since the last step and
/// the energy ledger's sums and starting values. `rngState` is the model's random generator
/// (generate/Random.h); `wallColours` the script's wall colours, so the resumed run's pictures
/// and data files draw the walls as the uninterrupted run's do.
Checkpoint captureWorld(const World &world, const std::array<std::uint64_t, 4> &rngState,
                        const WallColours &wallColours = {});

/// RES: the World::restore state of a checkpoint, the inverse of captureWorld (bond values the
/// engine derives at creation recomputed by its own formulas, contact/ElasticBond.h). A file of
/// an older format version, which lacks state an exact resume needs, and missing or mistyped
/// tables, columns and values are errors naming the file.
IoStatus restoreWorldState(const Checkpoint &checkpoint, const std::string &path, WorldState &state);

/// The wall colours saved by captureWorld (none in a checkpoint without the table).
IoStatus restoreWallColours(const Checkpoint &checkpoint, const std::string &path, WallColours &out);

/// Fills `store` from the checkpoint's particle table and group names: every array, in the saved
/// order, groups re-created with the same indices. Errors name the file and the missing or
/// mistyped column. (The store's next id is `Checkpoint::value("next_id")`; setting it, and the
/// rest of a World's private state, is the engine's restore.)
IoStatus restoreParticleStore(const Checkpoint &checkpoint, const std::string &path, ParticleStore &store);

} // namespace vbox::io
