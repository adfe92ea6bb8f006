// Passes: factories of the Scene IR passes, one pass per file (STYLE.md §2). The pipeline
// that orders them is written once, in codegen/Pipeline.cpp.
#pragma once

#include "ir/Pass.h"

#include <memory>

namespace vbox::ir {

/// Structural invariants (Verifier.cpp); also callable directly as verifyScene().
std::unique_ptr<ScenePass> createVerifierPass();
/// Creates Scene::phases and fills each phase's material table and material kinds.
std::unique_ptr<ScenePass> createMaterialTablePass();
/// Fills each phase's feature set and time step, and the program's union (needs materials).
std::unique_ptr<ScenePass> createFeatureSetPass();
/// Fills each phase's stability summary (needs materials and features).
std::unique_ptr<ScenePass> createStabilityEstimatePass();

} // namespace vbox::ir
