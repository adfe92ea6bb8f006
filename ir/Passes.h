// Passes: factories of the Scene IR passes, one pass per file (STYLE.md §2). The pipeline
// that orders them is written once, in codegen/Pipeline.cpp.
#pragma once

#include "ir/Pass.h"

#include <memory>

namespace vbox::ir {

/// Structural invariants (Verifier.cpp); also callable directly as verifyScene().
std::unique_ptr<ScenePass> createVerifierPass();
/// Creates Scene::phases and fills each phase's material table.
std::unique_ptr<ScenePass> createMaterialTablePass();
/// Fills each phase's feature set and time step, and the program's union (needs materials).
std::unique_ptr<ScenePass> createFeatureSetPass();
/// Gives each phase the checker's stability estimate of its run (Scene::checkedTimeSteps).
std::unique_ptr<ScenePass> createStabilityEstimatePass();

} // namespace vbox::ir
