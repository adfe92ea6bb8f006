// BuildScene: the Scene IR of a checked VBOX program (frontend/Checker.h), in resolved form:
// SI values, defaults filled, groups as indices, BOX bounds folded into expressions.
#pragma once

#include "ir/Scene.h"

#include <string>

namespace vbox {
struct CheckedProgram;
class SourceManager;
} // namespace vbox

namespace vbox::ir {

/// Precondition: `checked.ok` (the checker's invariants hold, so every required value is
/// present). `name` is the script's name for messages and the printer.
Scene buildScene(const CheckedProgram &checked, const SourceManager &sm, const std::string &name);

} // namespace vbox::ir
