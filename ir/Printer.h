// Printer: the stable text form of the Scene IR (`vboxc --emit-scene`), one op per line with
// its script line, then the analyses per run phase when they have run.
#pragma once

#include "ir/Scene.h"

#include <string>

namespace vbox::ir {

std::string printScene(const Scene &scene);
/// A selector in the printer's words: `all`, `y [0, 500) and group sed`.
std::string printSelector(const Scene &scene, const Selector &selector);

} // namespace vbox::ir
