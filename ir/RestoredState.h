// RestoredState: a RES checkpoint, as the checker decoded it at compile time, for the analyses
// (ARCHITECTURE.md §1): the materials, bonds, fixities, walls and gravity its world resumes with.
#pragma once

#include "io/SavFormat.h"
#include "ir/Scene.h"

#include <optional>
#include <string>

namespace vbox::ir {

/// The state of checkpoint `c` (decoded from `path` by the runtime's own reader); empty when it
/// is not one this program could resume (the analyses then assume every feature).
std::optional<RestoredState> restoredState(const io::Checkpoint &c, const std::string &path);

} // namespace vbox::ir
