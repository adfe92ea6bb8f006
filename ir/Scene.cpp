// Scene: the Scene IR's small helpers (names of enums, the group table).
#include "ir/Scene.h"

#include <strings.h>

namespace vbox::ir {

int Selector::onlyGroup() const {
  if (terms.size() == 1 && terms[0].kind == SelectorTerm::Kind::Group)
    return terms[0].group;
  return kNoGroup;
}

const char *histQuantityName(HistQuantity quantity) {
  switch (quantity) {
  case HistQuantity::Step: return "step";
  case HistQuantity::Time: return "time";
  case HistQuantity::Kinetic: return "kinetic";
  case HistQuantity::Bonds: return "bonds";
  case HistQuantity::Residual: return "residual";
  case HistQuantity::WallXForce: return "wall-xforce";
  case HistQuantity::WallYForce: return "wall-yforce";
  case HistQuantity::WallXDisp: return "wall-xdisp";
  case HistQuantity::WallYDisp: return "wall-ydisp";
  }
  return "?";
}

const char *setParamName(SetParamOp::Key key) {
  switch (key) {
  case SetParamOp::Key::Dt: return "dt";
  case SetParamOp::Key::Frac: return "frac";
  case SetParamOp::Key::Gravity: return "gravity";
  case SetParamOp::Key::Disk: return "disk";
  case SetParamOp::Key::StepBar: return "stepbar";
  case SetParamOp::Key::SaveInterval: return "save.interval";
  case SetParamOp::Key::PrintInterval: return "print.interval";
  case SetParamOp::Key::PsInterval: return "ps.interval";
  case SetParamOp::Key::VtkInterval: return "vtk.interval";
  case SetParamOp::Key::Seed: return "seed";
  }
  return "?";
}

const char *opMnemonic(OpKind kind) {
  switch (kind) {
#define SCENE_OP(Name, Mnemonic)                                                                  \
  case OpKind::Name:                                                                              \
    return Mnemonic;
#include "ir/SceneOps.def"
  }
  return "?";
}

int Scene::group(const std::string &name) {
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (strcasecmp(groups[i].c_str(), name.c_str()) == 0)
      return static_cast<int>(i);
  groups.push_back(name);
  return static_cast<int>(groups.size() - 1);
}

} // namespace vbox::ir
