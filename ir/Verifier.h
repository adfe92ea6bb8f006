// Verifier: the Scene IR's structural invariants, checked after building and before
// codegen, so a builder bug is reported at its op and never reaches LLVM.
#pragma once

#include "ir/Issue.h"
#include "ir/Scene.h"

#include <vector>

namespace vbox::ir {

/// Appends one Error per broken invariant; returns true if none was found.
bool verifyScene(const Scene &scene, std::vector<Issue> &issues);

} // namespace vbox::ir
