// The push-like benchmark scene (docs/performance.md, "The scene"), built through the C ABI:
// the lattice and its walls, then the push that follows settling.
#ifndef VBOX_TOOLS_PUSH_LIKE_SCENE_H
#define VBOX_TOOLS_PUSH_LIKE_SCENE_H

#include "vboxrt.h"

namespace vbox {

struct PushLikeBox {
  double width, height; // m: the floor's length and the side walls' height
};

// A box of three walls (floor, left pusher, right) and columns x rows Hertz spheres of radius
// 60 or 80 m on a staggered lattice, ready to settle. The caller sets the thread count (and
// any skin) first. Returns VBOX_OK or the status of the first call that failed.
int buildPushLikeScene(vbox_world *w, int columns, int rows, PushLikeBox *box);

// After settling: friction 0.3, elastic bonds between touching particles, and the left wall
// pushing at 2 m/s. Returns VBOX_OK or the status of the first call that failed.
int startPushLikePush(vbox_world *w);

} // namespace vbox

#endif
