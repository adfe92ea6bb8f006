// SceneCommands: GEN, GLINE, BALL, LOAD, EXP, DEL and RANGE applied to the engine's World,
// for the C ABI to call (LANGUAGE.md §3, §6; docs/generation.md "Calling the scene commands").
//
// Each function checks everything first and changes the World only when the whole command
// is valid: a GEN whose particles would leave BOX, or a LOAD file with one bad line, creates
// nothing. Failures are recorded with World::reportFailure (the text vbox_last_error gives)
// and returned as Status::InvalidInput (script errors, exit code 1) or Status::Io (exit 4).
// A failure's text is `<location>: <message>` when the error has its own location (a LOAD
// line); otherwise just the message, for the caller to place at the command's location.
#pragma once

#include "engine/World.h"
#include "generate/BallCommand.h"
#include "generate/GLine.h"
#include "generate/GenPlacement.h"
#include "generate/LoadXyr.h"
#include "generate/Random.h"
#include "select/Selector.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace vbox {

/// What a creating command made: the new particles' current indices (ascending; for the
/// COLOR, KN/KS/FRIC options that follow), whether GEN stopped because the region was full,
/// and how many LOAD lines the x/y window left out.
struct Created {
  Selection indices;
  bool full = false;
  std::size_t outsideWindow = 0;
};

/// The group index of `name`, matched case-insensitively against the existing groups
/// (LANGUAGE.md §1) and created when missing. Use it instead of ParticleStore::groupIndex for
/// names from scripts and files.
std::int32_t groupFor(World& world, std::string_view name);

/// RANGE: resolves the selector's groups against the World's and returns the selected
/// particles. Error: a group never assigned.
Status selectParticles(World& world, Selector& range, Selection& out);

/// GEN into the World with its default material, in group `group` (kNoGroup for none),
/// avoiding every existing particle; draws from `random`, the model's generator.
Status runGen(World& world, Random& random, const GenRequest& request, std::int32_t group,
              Created& out);

/// GLINE.
Status runGLine(World& world, const GLineRequest& request, std::int32_t group, Created& out);

/// BALL: one particle whose stable id is the BALL ID (BallCommand.h).
Status runBall(World& world, const BallRequest& request, std::int32_t group, Created& out);

/// LOAD of the file at `path`; each line's group joins the World's groups (groupFor).
Status runLoad(World& world, const std::string& path, const LoadRequest& request, Created& out);

/// EXP path [GROUP] [RANGE ...]: writes the particles in range in their current order.
Status runExport(World& world, const std::string& path, Selector& range, bool withGroup,
                 std::size_t& written);

/// DEL RANGE ...: removes the particles in range (the World removes their contacts and bonds).
Status runDelete(World& world, Selector& range, std::size_t& deleted);

} // namespace vbox
