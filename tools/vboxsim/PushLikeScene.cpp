// The push-like benchmark scene: vboxsim's lattice of 60/80 m spheres and its push.
#include "PushLikeScene.h"

namespace vbox {

int buildPushLikeScene(vbox_world *w, int columns, int rows, PushLikeBox *box) {
  const double spacing = 165.0, rowHeight = 150.0; // m
  const double width = spacing * (columns + 1), height = rowHeight * (rows + 2);
  *box = {width, height};
  int s;
  if ((s = vbox_set_param(w, VBOX_PARAM_DISK, 0.0)) != VBOX_OK ||
      (s = vbox_set_param(w, VBOX_PARAM_DT, 0.05)) != VBOX_OK ||
      (s = vbox_set_param(w, VBOX_PARAM_GRAVITY_Y, -9.8)) != VBOX_OK ||
      (s = vbox_set_box(w, -1000.0, -1000.0, width + 1000.0, height + 1000.0)) != VBOX_OK ||
      (s = vbox_wall_create(w, 0, 0.0, 0.0, width, 0.0, 0.0, 0.0, 0.0)) != VBOX_OK ||
      (s = vbox_wall_create(w, 1, 0.0, height, 0.0, 0.0, 0.0, 0.0, 0.0)) != VBOX_OK ||
      (s = vbox_wall_create(w, 2, width, 0.0, width, height, 0.0, 0.0, 0.0)) != VBOX_OK)
    return s;
  vbox_material m{};
  m.density = 2500.0;
  m.shear = 2.9e9;
  m.poiss = 0.2;
  m.damp = 0.4;
  m.model = VBOX_MODEL_HERTZ;
  if ((s = vbox_set_default_material(w, &m)) != VBOX_OK)
    return s;
  int32_t sand = vbox_group_index(w, "sand");
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      double r = ((i * 7919 + j * 104729) % 3 == 0) ? 80.0 : 60.0;
      double x = spacing * (i + 1) - (j % 2 ? 0.0 : spacing * 0.25);
      if ((s = vbox_add_particle(w, x, 85.0 + rowHeight * j, r, sand, nullptr)) != VBOX_OK)
        return s;
    }
  return VBOX_OK;
}

int startPushLikePush(vbox_world *w) {
  vbox_material fric{};
  fric.fric = 0.3;
  int s;
  if ((s = vbox_set_material(w, nullptr, VBOX_MAT_FRIC, &fric)) != VBOX_OK ||
      (s = vbox_bond_elastic(w, nullptr, 2e8, 2e8, 2e7, 4e7, 10.0, 1.0, 1, 0.3)) != VBOX_OK)
    return s;
  return vbox_wall_set_velocity(w, 1, 2.0, 0.0);
}

} // namespace vbox
