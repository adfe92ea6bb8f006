// Analyses: text forms of the analysis results, for --emit-scene and messages.
#include "ir/Analyses.h"

#include "ir/Value.h"

namespace vbox::ir {

const char *contactModelName(ContactModel model) {
  return model == ContactModel::Hertz ? "hertz" : "linear";
}

const char *materialParamName(MaterialParam param) {
  switch (param) {
#define MATERIAL_PARAM(Name, Key, Unit)                                                           \
  case MaterialParam::Name:                                                                       \
    return Key;
#include "ir/MaterialParams.def"
  }
  return "?";
}

FeatureSet &FeatureSet::operator|=(const FeatureSet &o) {
  linear |= o.linear;
  hertz |= o.hertz;
  parallelBonds |= o.parallelBonds;
  contactBonds |= o.contactBonds;
  walls = (walls < 0 || o.walls < 0) ? -1 : std::max(walls, o.walls);
  movingWalls |= o.movingWalls;
  fixedParticles |= o.fixedParticles;
  prescribedVelocity |= o.prescribedVelocity;
  gravity |= o.gravity;
  diskMass |= o.diskMass;
  sphereMass |= o.sphereMass;
  damping |= o.damping;
  friction |= o.friction;
  fracTimeStep |= o.fracTimeStep;
  restored |= o.restored;
  printOutput |= o.printOutput;
  psOutput |= o.psOutput;
  vtkOutput |= o.vtkOutput;
  savOutput |= o.savOutput;
  exportFile |= o.exportFile;
  saveFile |= o.saveFile;
  history |= o.history;
  plot |= o.plot;
  return *this;
}

std::string FeatureSet::str() const {
  std::string text;
  auto word = [&text](bool on, const char *name) {
    if (!on)
      return;
    if (!text.empty())
      text += ' ';
    text += name;
  };
  word(linear, "linear");
  word(hertz, "hertz");
  word(parallelBonds, "parallel-bonds");
  word(contactBonds, "contact-bonds");
  if (walls != 0)
    word(true, walls < 0 ? "walls=?" : ("walls=" + std::to_string(walls)).c_str());
  word(movingWalls, "moving-walls");
  word(fixedParticles, "fixed");
  word(prescribedVelocity, "prescribed-velocity");
  word(gravity, "gravity");
  word(diskMass, "disk-mass");
  word(sphereMass, "sphere-mass");
  word(damping, "damping");
  word(friction, "friction");
  word(fracTimeStep, "frac");
  word(restored, "restored");
  word(printOutput, "out:print");
  word(psOutput, "out:ps");
  word(vtkOutput, "out:vtk");
  word(savOutput, "out:sav");
  word(exportFile, "out:export");
  word(saveFile, "out:save");
  word(history, "out:history");
  word(plot, "out:plot");
  return text.empty() ? "none" : text;
}

std::string MaterialTable::str() const {
  std::string text;
  for (std::size_t i = 0; i < kMaterialParamCount; ++i) {
    const ParamState &state = params[i];
    if (!text.empty())
      text += ' ';
    text += materialParamName(static_cast<MaterialParam>(i));
    text += '=';
    if (state.kind == ParamState::Unset)
      text += "unset";
    else if (state.kind == ParamState::Varying)
      text += "varying";
    else if (static_cast<MaterialParam>(i) == MaterialParam::Model)
      text += contactModelName(state.value != 0 ? ContactModel::Hertz : ContactModel::Linear);
    else
      text += formatNumber(state.value);
  }
  return text;
}

} // namespace vbox::ir
