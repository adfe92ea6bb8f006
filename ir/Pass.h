// Pass: a Scene IR pass (verifier or analysis) and the manager that runs a pipeline of them
// in order (STYLE.md §2: one pass per file, factories in Passes.h, pipeline written once).
#pragma once

#include "ir/Issue.h"
#include "ir/Scene.h"

#include <memory>
#include <vector>

namespace vbox::ir {

class ScenePass {
public:
  virtual ~ScenePass() = default;
  virtual const char *name() const = 0;
  /// Reads or annotates `scene`; problems go to `issues`.
  virtual void run(Scene &scene, std::vector<Issue> &issues) = 0;
};

class ScenePassManager {
public:
  void add(std::unique_ptr<ScenePass> pass) { passes_.push_back(std::move(pass)); }
  /// Runs the passes in order and stops after the first one that reports an error.
  /// Returns false if any error was reported.
  bool run(Scene &scene, std::vector<Issue> &issues);

private:
  std::vector<std::unique_ptr<ScenePass>> passes_;
};

} // namespace vbox::ir
