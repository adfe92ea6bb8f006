// RestoredState: reads a RES checkpoint at compile time for the analyses (ARCHITECTURE.md §1):
// the materials, bonds, fixities, walls and gravity its world resumes with.
#pragma once

#include "ir/Scene.h"

#include <optional>
#include <string>

namespace vbox::ir {

/// The state of the checkpoint at `path`, through the runtime's own reader; empty when it
/// cannot be read as one this program could resume (the analyses then assume every feature).
std::optional<RestoredState> readRestoredState(const std::string &path);

} // namespace vbox::ir
