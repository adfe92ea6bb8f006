// Pass: runs a pipeline of Scene IR passes in order, stopping at the first error.
#include "ir/Pass.h"

namespace vbox::ir {

bool ScenePassManager::run(Scene &scene, std::vector<Issue> &issues) {
  for (const auto &pass : passes_) {
    pass->run(scene, issues);
    if (hasErrors(issues))
      return false;
  }
  return true;
}

} // namespace vbox::ir
