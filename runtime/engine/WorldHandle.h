// The opaque handle of the C ABI (vboxrt.h, vboxrt_outputs.h): one member, the World.
// Private to the runtime: only the C ABI translation units see its definition.
#pragma once

#include "engine/World.h"

struct vbox_world {
  vbox::World world;
};
