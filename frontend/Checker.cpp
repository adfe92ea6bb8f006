//===- Checker.cpp - commands in order: state, values, structure (§2, §9) --===//
#include "CheckerImpl.h"

#include "Spelling.h"
#include "io/WorldCheckpoint.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace vbox {

Checker::Checker(Program &program, SourceManager &sm, DiagnosticsEngine &diags, const CheckOptions &options,
                 ProgramFacts &facts)
    : program_(program), sm_(sm), diags_(diags), options_(options), facts_(facts) {}

void Checker::run() {
  for (const auto &c : program_.commands) checkCommand(*c);
  finish();
}

//===----------------------------------------------------------------------===//
// Value helpers
//===----------------------------------------------------------------------===//

void Checker::positive(const std::optional<Num> &n, const char *what) {
  if (n && !(n->value > 0)) diags_.report(n->range.begin, diag::err_not_positive) << what << n->value << n->range;
}

void Checker::nonNegative(const std::optional<Num> &n, const char *what) {
  if (n && !(n->value >= 0)) diags_.report(n->range.begin, diag::err_negative) << what << n->value << n->range;
}

void Checker::outputInterval(const std::optional<Num> &n, const char *what) {
  if (n && !(n->value > 0 || n->value == -1))
    diags_.report(n->range.begin, diag::err_bad_interval_value) << what << n->value << n->range;
}

void Checker::outputInterval(const std::optional<Int> &n, const char *what) {
  if (n && !(n->value > 0 || n->value == -1))
    diags_.report(n->range.begin, diag::err_bad_interval_value) << what << n->value << n->range;
}

void Checker::assignGroup(const Word &group, const Command &by) {
  std::string key = toLower(group.text);
  auto [it, inserted] = groups_.try_emplace(key);
  if (inserted) {
    it->second.spelling = group.text;
    it->second.firstAssigned = &by;
    it->second.range = group.range;
    it->second.fromFile = by.kind == CommandKind::Load || by.kind == CommandKind::Restore;
    groupOrder_.push_back(key);
    facts_.groups.push_back(group.text);
  }
}

std::optional<std::string> Checker::resolveFile(const Word &name, bool isCheckpoint) {
  namespace fs = std::filesystem;
  fs::path p(name.text);
  if (p.is_relative()) {
    fs::path base = options_.baseDirectory.empty() ? fs::path(sm_.bufferName(program_.file)).parent_path()
                                                   : fs::path(options_.baseDirectory);
    p = base / p;
  }
  std::string path = p.lexically_normal().string();
  std::string why;
  std::optional<FileId> file = sm_.addFile(path, &why);
  if (!file) {
    diags_.report(name.range.begin, diag::err_file_unreadable) << name.text << why << name.range;
    if (path != name.text) diags_.report(name.range.begin, diag::note_file_searched) << path;
    if (isCheckpoint) diags_.report(name.range.begin, diag::note_file_made_by) << ".sav";
    return std::nullopt;
  }
  return path;
}

//===----------------------------------------------------------------------===//
// Program structure (LANGUAGE.md §2)
//===----------------------------------------------------------------------===//

void Checker::checkCommand(const Command &c) {
  if (stopCommand_) {
    if (!reportedAfterStop_) {
      diags_.report(c.nameRange.begin, diag::err_command_after_stop) << commandName(c.kind) << c.nameRange;
      diags_.report(stopCommand_->nameRange.begin, diag::note_stop_here) << stopCommand_->nameRange;
      reportedAfterStop_ = true;
    }
    return;
  }
  bool starts = c.kind == CommandKind::Start || c.kind == CommandKind::Restore || c.kind == CommandKind::Load;
  if (!startCommand_ || (!properlyStarted_ && starts)) {
    if (!starts) diags_.report(c.nameRange.begin, diag::err_program_must_start) << commandName(c.kind) << c.nameRange;
    // One report; the rest is checked as if it had started, and a START that
    // comes later is taken as the intended beginning.
    startCommand_ = &c;
    properlyStarted_ = starts;
    facts_.origin = c.kind == CommandKind::Restore ? ProgramFacts::Origin::Restore
                    : c.kind == CommandKind::Load  ? ProgramFacts::Origin::Load
                                                   : ProgramFacts::Origin::Start;
  } else if (c.kind == CommandKind::Start || c.kind == CommandKind::Restore) {
    diags_.report(c.nameRange.begin, diag::err_start_not_first) << commandName(c.kind) << c.nameRange;
    diags_.report(startCommand_->nameRange.begin, diag::note_began_here) << startCommand_->nameRange;
  }

  switch (c.kind) {
  case CommandKind::Start: break;
  case CommandKind::Restore: checkRestore(static_cast<const RestoreCmd &>(c)); break;
  case CommandKind::Load: checkLoad(static_cast<const LoadCmd &>(c)); break;
  case CommandKind::Box: checkBox(static_cast<const BoxCmd &>(c)); break;
  case CommandKind::Wall: checkWall(static_cast<const WallCmd &>(c)); break;
  case CommandKind::Ball: checkBall(static_cast<const BallCmd &>(c)); break;
  case CommandKind::Gen: checkGen(static_cast<const GenCmd &>(c)); break;
  case CommandKind::Gline: checkGline(static_cast<const GlineCmd &>(c)); break;
  case CommandKind::Del: {
    auto &d = static_cast<const DelCmd &>(c);
    if (d.selection) {
      checkRange(*d.selection);
      // Erosion: deleting everything above y lowers the top of the pile.
      const RangeExpr &r = *d.selection;
      if (r.terms.size() == 1 && r.terms[0].kind == RangeTerm::Rect && r.terms[0].y && !r.terms[0].x) {
        std::optional<double> lo = evaluate(r.terms[0].y->low, false), hi = evaluate(r.terms[0].y->high, false);
        if (lo && hi && *hi >= pileTop_) pileTop_ = std::min(pileTop_, *lo);
      }
    }
    break;
  }
  case CommandKind::Exp: {
    auto &e = static_cast<const ExpCmd &>(c);
    if (e.withGroup) allGroupsUsed_ = true;
    if (e.selection) checkRange(*e.selection);
    break;
  }
  case CommandKind::Save: groupsGoToCheckpoint(); break;
  case CommandKind::Set: checkSet(static_cast<const SetCmd &>(c)); break;
  case CommandKind::Prop: checkProp(static_cast<const PropCmd &>(c)); break;
  case CommandKind::Bond: {
    auto &b = static_cast<const BondCmd &>(c);
    if (b.selection) checkRange(*b.selection);
    break;
  }
  case CommandKind::Fix: {
    auto &f = static_cast<const FixCmd &>(c);
    if (f.selection) checkRange(*f.selection);
    break;
  }
  case CommandKind::Free: {
    auto &f = static_cast<const FreeCmd &>(c);
    if (f.selection) checkRange(*f.selection);
    break;
  }
  case CommandKind::Ini: {
    auto &i = static_cast<const IniCmd &>(c);
    for (const auto *v : {&i.xv, &i.yv})
      if (*v) fastestSpeed_ = std::max(fastestSpeed_, std::fabs((*v)->value));
    if (i.selection) checkRange(*i.selection);
    break;
  }
  case CommandKind::Cyc: {
    auto &cy = static_cast<const CycCmd &>(c);
    if (cy.steps && cy.steps->value <= 0)
      diags_.report(cy.steps->range.begin, diag::err_not_positive) << "CYC" << double(cy.steps->value) << cy.steps->range;
    checkRunCommon(c);
    break;
  }
  case CommandKind::Hist: checkHist(static_cast<const HistCmd &>(c)); break;
  case CommandKind::Plot: {
    auto &p = static_cast<const PlotCmd &>(c);
    for (const auto *id : {&p.yId, &p.xId})
      if (*id && !hists_.count((*id)->value))
        diags_.report((*id)->range.begin, diag::err_plot_unknown_hist) << (*id)->value << (*id)->range;
    break;
  }
  case CommandKind::Imple: checkImple(static_cast<const ImpleCmd &>(c)); break;
  case CommandKind::Stop:
    stopCommand_ = &c;
    facts_.endsWithStop = true;
    break;
  }
}

void Checker::checkRestore(const RestoreCmd &c) {
  facts_.restoredState = true;
  if (!c.file) return;
  std::optional<std::string> path = resolveFile(*c.file, true);
  if (!path) return;
  FileId file = FileId(sm_.bufferCount() - 1);
  // The runtime's own reader: a truncated, corrupted, foreign or newer file is named here.
  io::Checkpoint checkpoint;
  io::IoStatus status = io::decodeCheckpoint(sm_.bufferText(file), *path, checkpoint);
  if (status.ok()) status = restoredParticles(c, checkpoint, *path);
  if (!status.ok()) {
    diags_.report(c.file->range.begin, diag::err_checkpoint_invalid) << status.message() << c.file->range;
    diags_.report(c.file->range.begin, diag::note_file_made_by) << ".sav";
    return;
  }
  facts_.restores.push_back({&c, *path, std::move(checkpoint)});
}

io::IoStatus Checker::restoredParticles(const RestoreCmd &c, const io::Checkpoint &checkpoint, const std::string &path) {
  const io::SavTable *table = checkpoint.table(io::kSavParticles);
  if (!table) return io::IoStatus::failure(path, "it has no particle table");
  if (table->rows() == 0) return io::IoStatus::success(); // no particles: nothing to estimate
  std::vector<double> x, y, r, mass;
  std::vector<std::uint8_t> model;
  struct Column {
    const char *name;
    PossibleValue Population::*value;
  } columns[] = {{"density", &Population::density}, {"shear", &Population::shear}, {"poiss", &Population::poiss},
                 {"kn", &Population::kn},           {"ks", &Population::ks},       {"fric", &Population::fric},
                 {"damp", &Population::damp}};
  for (auto [name, out] : {std::pair{"x", &x}, std::pair{"y", &y}, std::pair{"radius", &r}, std::pair{"mass", &mass}})
    if (io::IoStatus s = table->get(name, *out, path); !s.ok()) return s;
  if (io::IoStatus s = table->get("model", model, path); !s.ok()) return s;
  // Its particles, with the materials they hold, start the run (a population of known values).
  Population pop;
  pop.origin = &c;
  pop.anyGroup = true;
  pop.modelMaybeUnset = false;
  std::vector<double> values;
  for (const Column &col : columns) {
    if (io::IoStatus s = table->get(col.name, values, path); !s.ok()) return s;
    PossibleValue &v = pop.*col.value;
    for (double value : values) v.assign(value, false);
    v.maybeUnset = false;
  }
  double rMin = r[0], rMax = r[0];
  pop.yLow = y[0], pop.yHigh = y[0];
  for (size_t i = 0; i < r.size(); ++i) {
    rMin = std::min(rMin, r[i]), rMax = std::max(rMax, r[i]);
    pop.yLow = std::min(pop.yLow, y[i] - r[i]), pop.yHigh = std::max(pop.yHigh, y[i] + r[i]);
    (model[i] == VBOX_MODEL_HERTZ ? pop.maybeHertz : pop.maybeLinear) = true;
  }
  pop.radii = rMin == rMax ? std::vector<double>{rMin} : std::vector<double>{rMin, rMax};
  // Disc or sphere masses, as the run that wrote it had them.
  diskMasses_ = std::fabs(mass[0] - pop.density.lo * M_PI * r[0] * r[0]) <= 1e-9 * mass[0] ||
                std::fabs(mass[0] - pop.density.hi * M_PI * r[0] * r[0]) <= 1e-9 * mass[0];
  for (const std::string &g : checkpoint.groupNames) assignGroup(Word{g, c.file->range}, c);
  // Its particles start in contact: each one's material, and its intact bonds.
  StartingPack pack;
  pack.restored = true;
  pack.hertz.resize(model.size());
  for (size_t i = 0; i < model.size(); ++i) pack.hertz[i] = model[i] == VBOX_MODEL_HERTZ;
  for (auto [name, out] : {std::pair{"density", &pack.density}, std::pair{"kn", &pack.kn}, std::pair{"ks", &pack.ks},
                           std::pair{"shear", &pack.shear}, std::pair{"poiss", &pack.poiss},
                           std::pair{"fric", &pack.fric}, std::pair{"damp", &pack.damp}})
    if (io::IoStatus s = table->get(name, *out, path); !s.ok()) return s;
  if (io::IoStatus s = restoredBonds(checkpoint, path, r.size(), pack.bonds, pop); !s.ok()) return s;
  if (io::IoStatus s = restoredWalls(checkpoint, path); !s.ok()) return s;
  double mode = 0;
  if (checkpoint.value("hertz_wall_mode", mode, path).ok() && mode >= 0 && mode <= 2)
    hertzWallMode_ = stability::HertzWallMode(int(mode));
  pack.restoredValues = pop;
  pack.population = populations_.size();
  addPopulation(std::move(pop));
  restoredParticles_ = true;
  pack.x = std::move(x), pack.y = std::move(y), pack.r = std::move(r);
  startingPacks_.push_back(std::move(pack));
  double dt = 0;
  if (checkpoint.value("dt", dt, path).ok() && dt > 0 && !dt_) dt_ = dt, dtRange_ = c.file->range;
  return io::IoStatus::success();
}

io::IoStatus Checker::restoredBonds(const io::Checkpoint &checkpoint, const std::string &path, size_t particles,
                                    std::vector<stability::PackBond> &out, Population &pop) {
  const io::SavTable *table = checkpoint.table(io::kSavBonds);
  if (!table) return io::IoStatus::failure(path, "it has no bond table");
  std::vector<std::uint32_t> a, b, kind, broken;
  std::vector<double> knA, ksA, knI;
  for (auto [name, column] : {std::pair{"a", &a}, std::pair{"b", &b}, std::pair{"kind", &kind}, std::pair{"broken", &broken}})
    if (io::IoStatus s = table->get(name, *column, path); !s.ok()) return s;
  for (auto [name, column] : {std::pair{"knA", &knA}, std::pair{"ksA", &ksA}, std::pair{"knI", &knI}})
    if (io::IoStatus s = table->get(name, *column, path); !s.ok()) return s;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a[k] >= particles || b[k] >= particles)
      return io::IoStatus::failure(path, "corrupted: bond " + std::to_string(k) + " names a particle it does not hold");
    if (broken[k]) continue;
    bool elastic = kind[k] == VBOX_BOND_ELASTIC;
    if (!elastic) pop.maybeContactBond = true; // its shear springs stick whatever FRIC is
    out.push_back({a[k], b[k], elastic ? stability::BondKind::Elastic : stability::BondKind::Contact, knA[k], ksA[k],
                   knI[k]});
  }
  return io::IoStatus::success();
}

io::IoStatus Checker::restoredWalls(const io::Checkpoint &checkpoint, const std::string &path) {
  const io::SavTable *table = checkpoint.table(io::kSavWalls);
  if (!table) return io::IoStatus::failure(path, "it has no wall table");
  std::vector<std::int32_t> ids;
  std::vector<double> x1, y1, x2, y2, vx, vy, kn, ks, fric;
  if (io::IoStatus s = table->get("id", ids, path); !s.ok()) return s;
  for (auto [name, column] : {std::pair{"x1", &x1}, std::pair{"y1", &y1}, std::pair{"x2", &x2}, std::pair{"y2", &y2},
                              std::pair{"vx", &vx}, std::pair{"vy", &vy}, std::pair{"kn", &kn},
                              std::pair{"ks", &ks}, std::pair{"fric", &fric}})
    if (io::IoStatus s = table->get(name, *column, path); !s.ok()) return s;
  // The walls as the run left them (they replace the script's): stiffness, friction, place
  // and velocity.
  walls_.clear();
  for (size_t k = 0; k < ids.size(); ++k) {
    auto [it, first] = walls_.try_emplace(ids[k]);
    WallState &w = it->second;
    if (first) {
      w.restored = true;
      w.kn = kn[k], w.ks = ks[k], w.fric = fric[k], w.xv = vx[k], w.yv = vy[k];
      facts_.walls[ids[k]] = WallFacts{ids[k], nullptr, vx[k] != 0 || vy[k] != 0};
    }
    w.segments.push_back({x1[k], y1[k], x2[k], y2[k], kn[k], ks[k], fric[k]});
    fastestSpeed_ = std::max(fastestSpeed_, std::hypot(vx[k], vy[k]));
  }
  ++wallsVersion_;
  return io::IoStatus::success();
}

SourceLoc Checker::dataFileLoc(FileId file, const InputError &err) const {
  // The reader names places `path:line[:col]`, path being the buffer's name.
  const std::string &name = sm_.bufferName(file);
  std::string_view where = err.location;
  if (where.size() <= name.size() || where.substr(0, name.size()) != name || where[name.size()] != ':')
    return sm_.locFor(file, 0);
  where.remove_prefix(name.size() + 1);
  uint32_t line = 0, column = 1;
  size_t i = 0;
  for (; i < where.size() && where[i] >= '0' && where[i] <= '9'; ++i) line = line * 10 + uint32_t(where[i] - '0');
  if (i < where.size() && where[i] == ':') {
    column = 0;
    for (++i; i < where.size() && where[i] >= '0' && where[i] <= '9'; ++i)
      column = column * 10 + uint32_t(where[i] - '0');
  }
  std::string_view text = sm_.bufferText(file);
  size_t offset = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0; // the reader skips a byte-order mark
  for (uint32_t l = 1; l < line && offset < text.size(); ++l) {
    size_t nl = text.find('\n', offset);
    offset = nl == std::string_view::npos ? text.size() : nl + 1;
  }
  return sm_.locFor(file, uint32_t(std::min(text.size(), offset + (column > 0 ? column - 1 : 0))));
}

void Checker::checkLoad(const LoadCmd &c) {
  LoadRequest request;
  if (c.scale) {
    LoadRequest scaleOnly;
    scaleOnly.scale = c.scale->value;
    if (std::optional<InputError> err = validateLoad(scaleOnly))
      diags_.report(c.scale->range.begin, diag::err_load_scale) << err->message << c.scale->range;
    else request.scale = c.scale->value;
  }
  struct Window {
    const std::optional<IntervalExpr> &iv;
    const char *axis;
    std::optional<Interval> &into;
  } windows[] = {{c.x, "x", request.x}, {c.y, "y", request.y}};
  for (const Window &w : windows) {
    if (!w.iv) continue;
    checkInterval(*w.iv, w.axis);
    std::optional<double> lo = evaluate(w.iv->low, false), hi = evaluate(w.iv->high, false);
    if (lo && hi && !validateInterval(w.axis, Interval{*lo, *hi})) w.into = Interval{*lo, *hi};
  }
  if (!c.file) return;
  std::optional<std::string> path = resolveFile(*c.file, false);
  if (!path) return;
  FileId file = FileId(sm_.bufferCount() - 1);
  LoadResult loaded = parseXyr(sm_.bufferText(file), sm_.bufferName(file), request);
  for (const InputError &err : loaded.errors) {
    diags_.report(dataFileLoc(file, err), diag::err_xyr_line) << err.message;
    diags_.report(c.file->range.begin, diag::note_loaded_here) << c.file->range;
  }
  const XyrParticles &kept = loaded.particles;
  if (kept.r.empty() && loaded.errors.empty())
    diags_.report(c.file->range.begin, diag::warn_xyr_empty) << c.file->text << c.file->range;
  if (!kept.r.empty()) {
    Population pop;
    pop.origin = &c;
    double rMin = kept.r[0], rMax = kept.r[0];
    pop.yLow = kept.y[0], pop.yHigh = kept.y[0];
    std::vector<bool> groupSeen(kept.groupNames.size(), false);
    for (size_t i = 0; i < kept.r.size(); ++i) {
      rMin = std::min(rMin, kept.r[i]), rMax = std::max(rMax, kept.r[i]);
      pop.yLow = std::min(pop.yLow, kept.y[i] - kept.r[i]), pop.yHigh = std::max(pop.yHigh, kept.y[i] + kept.r[i]);
      if (kept.group[i] == kNoGroup) pop.groups.insert("");
      else groupSeen[size_t(kept.group[i])] = true;
    }
    for (size_t g = 0; g < groupSeen.size(); ++g)
      if (groupSeen[g]) {
        pop.groups.insert(toLower(kept.groupNames[g]));
        assignGroup(Word{kept.groupNames[g], c.file->range}, c);
      }
    pop.radii = rMin == rMax ? std::vector<double>{rMin} : std::vector<double>{rMin, rMax};
    // Particles that start in contact load it from the first step (docs/stability.md §4).
    StartingPack pack;
    pack.population = populations_.size();
    pack.x = kept.x, pack.y = kept.y, pack.r = kept.r;
    startingPacks_.push_back(std::move(pack));
    addPopulation(std::move(pop));
  }
  facts_.loads.push_back({&c, *path, std::move(loaded.particles)});
}

void Checker::checkBox(const BoxCmd &c) {
  if (c.left && c.right && !(c.left->value < c.right->value))
    diags_.report(c.right->range.begin, diag::err_box_left_right) << c.left->value << c.right->value
                                                                  << c.left->range << c.right->range;
  positive(c.height, "BOX HEIGHT");
  nonNegative(c.kn, "BOX KN");
  nonNegative(c.ks, "BOX KS");
  nonNegative(c.fric, "BOX FRIC");
  if (!(c.left && c.right && c.bottom && c.height)) return;
  if (!(c.left->value < c.right->value && c.height->value > 0)) return; // reported above
  bool first = !box_;
  box_ = BoxBounds{c.left->value, c.right->value, c.bottom->value, c.bottom->value + c.height->value, &c};
  if (first) {
    for (const WallCmd *w : wallsAwaitingBox_) checkWallInBox(*w);
    for (const GenCmd *g : gensAwaitingBox_) checkGenInBox(*g);
    wallsAwaitingBox_.clear();
    gensAwaitingBox_.clear();
  }
}

void Checker::checkWallInBox(const WallCmd &w) {
  const BoxBounds &b = *box_;
  double tol = 1e-9 * std::max<double>({1.0, std::fabs(b.right - b.left), std::fabs(b.top - b.bottom)});
  for (const Point &p : *w.nodes)
    if (p.x.value < b.left - tol || p.x.value > b.right + tol || p.y.value < b.bottom - tol || p.y.value > b.top + tol) {
      diags_.report(p.range.begin, diag::warn_wall_outside_box) << w.id->value << p.x.value << p.y.value << p.range;
      return;
    }
}

void Checker::checkWall(const WallCmd &c) {
  ++wallsVersion_;
  if (!c.id) return;
  int64_t id = c.id->value;
  nonNegative(c.kn, "WALL KN");
  nonNegative(c.ks, "WALL KS");
  nonNegative(c.fric, "WALL FRIC");
  auto it = walls_.find(id);
  if (c.creates()) {
    if (it != walls_.end() && it->second.created) {
      diags_.report(c.id->range.begin, diag::err_wall_exists) << id << c.id->range;
      diags_.report(it->second.created->nameRange.begin, diag::note_wall_created_here) << id
                                                                                       << it->second.created->range;
      return;
    }
    const auto &n = *c.nodes;
    if (n[0].x.value == n[1].x.value && n[0].y.value == n[1].y.value)
      diags_.report(n[0].range.begin, diag::err_wall_zero_length) << id << c.nodesRange;
    WallState s;
    s.created = &c;
    s.segments.push_back({n[0].x.value, n[0].y.value, n[1].x.value, n[1].y.value, 0, 0, 0});
    walls_[id] = s;
    facts_.walls[id] = WallFacts{id, &c, false};
    if (box_) checkWallInBox(c);
    else wallsAwaitingBox_.push_back(&c);
    it = walls_.find(id);
  } else if (it == walls_.end()) {
    if (!facts_.restoredState) {
      diags_.report(c.id->range.begin, diag::err_wall_not_created) << id << c.id->range;
      diags_.report(c.id->range.begin, diag::note_create_wall) << id;
      return;
    }
    // From the checkpoint: its velocity is unknown until this script sets it.
    WallState s;
    s.velocityKnown = false;
    it = walls_.emplace(id, s).first;
    facts_.walls[id] = WallFacts{id, nullptr, false};
  }
  WallState &s = it->second;
  if (c.kn) s.kn = c.kn->value;
  if (c.ks) s.ks = c.ks->value;
  if (c.fric) s.fric = c.fric->value;
  for (stability::PackWall &seg : s.segments) seg.kn = s.kn, seg.ks = s.ks, seg.fric = s.fric;
  if (c.xv) s.xv = c.xv->value;
  if (c.yv) s.yv = c.yv->value;
  if (c.xv || c.yv) s.velocitySetBy = &c;
  if (c.xv && c.yv) s.velocityKnown = true;
  else if ((c.xv || c.yv) && s.created) s.velocityKnown = true;
  if ((c.xv && c.xv->value != 0) || (c.yv && c.yv->value != 0)) {
    facts_.walls[id].moves = true;
    fastestSpeed_ = std::max(fastestSpeed_, std::hypot(s.xv, s.yv));
  }
}

void Checker::checkBall(const BallCmd &c) {
  positive(c.rad, "BALL RAD");
  if (c.id) {
    auto [it, inserted] = balls_.try_emplace(c.id->value, &c);
    if (!inserted) {
      diags_.report(c.id->range.begin, diag::err_ball_id_exists) << c.id->value << c.id->range;
      diags_.report(it->second->nameRange.begin, diag::note_ball_created_here) << c.id->value << it->second->range;
    }
  }
  if (c.group) assignGroup(*c.group, c);
  if (c.rad && c.rad->value > 0 && c.y) {
    Population p;
    p.origin = &c;
    p.radii = {c.rad->value};
    p.yLow = c.y->value - c.rad->value;
    p.yHigh = c.y->value + c.rad->value;
    p.groups.insert(c.group ? toLower(c.group->text) : "");
    addPopulation(std::move(p));
  }
}

void Checker::checkGenInBox(const GenCmd &g) {
  const BoxBounds &b = *box_;
  struct Axis {
    const char *name;
    const std::optional<IntervalExpr> &iv;
    double lo, hi;
  } axes[] = {{"X", g.x, b.left, b.right}, {"Y", g.y, b.bottom, b.top}};
  for (const Axis &a : axes) {
    if (!a.iv) continue;
    std::optional<double> lo = evaluate(a.iv->low, false), hi = evaluate(a.iv->high, false);
    if (lo && hi && (*lo < a.lo || *hi > a.hi))
      diags_.report(a.iv->range.begin, diag::warn_gen_outside_box) << a.name << *lo << *hi << a.lo << a.hi
                                                                     << a.iv->range;
  }
}

void Checker::checkGen(const GenCmd &c) {
  if (c.num && c.num->value <= 0)
    diags_.report(c.num->range.begin, diag::err_not_positive) << "GEN NUM" << double(c.num->value) << c.num->range;
  bool radiiOk = !c.radii.empty();
  for (const Num &r : c.radii)
    if (!(r.value > 0)) {
      diags_.report(r.range.begin, diag::err_not_positive) << "GEN radius" << r.value << r.range;
      radiiOk = false;
    }
  if (c.x) checkInterval(*c.x, "x");
  if (c.y) checkInterval(*c.y, "y");
  if (c.group) assignGroup(*c.group, c);
  if (c.x && c.y) {
    if (box_) checkGenInBox(c);
    else gensAwaitingBox_.push_back(&c);
  }
  if (radiiOk && c.y) {
    Population p;
    p.origin = &c;
    for (const Num &r : c.radii)
      if (std::find(p.radii.begin(), p.radii.end(), r.value) == p.radii.end()) p.radii.push_back(r.value);
    std::optional<double> lo = evaluate(c.y->low, false), hi = evaluate(c.y->high, false);
    std::optional<double> xlo = evaluate(c.x ? c.x->low : c.y->low, false);
    std::optional<double> xhi = evaluate(c.x ? c.x->high : c.y->low, false);
    double width = c.x && xlo && xhi ? *xhi - *xlo : 0.0;
    // A {top}-relative region is placed on top of the pile.
    double base = std::isfinite(pileTop_) ? pileTop_ : 0.0;
    p.yLow = lo ? *lo : base;
    p.yHigh = hi ? *hi : p.yLow;
    if (box_) {
      p.yLow = std::max(p.yLow, box_->bottom);
      p.yHigh = std::min(p.yHigh, box_->top);
    }
    if (c.num && width > 0 && p.yHigh > p.yLow) {
      stability::GenRegion region{double(c.num->value), {}, width, p.yHigh - p.yLow};
      for (const Num &r : c.radii) region.radii.push_back(r.value);
      pendingCollapses_.push_back({&c, populations_.size(), std::move(region)});
    }
    // GEN stops when the region is full, so the pile is at most what NUM
    // particles fill across the region's width (random packing, area fraction 0.85).
    if (c.num && width > 0) {
      double meanSquare = 0;
      for (double r : p.radii) meanSquare += r * r / double(p.radii.size());
      double filled = double(c.num->value) * M_PI * meanSquare / 0.85 / width;
      p.yHigh = std::min(p.yHigh, p.yLow + filled);
    }
    p.groups.insert(c.group ? toLower(c.group->text) : "");
    addPopulation(std::move(p));
  }
}

void Checker::checkGline(const GlineCmd &c) {
  positive(c.rad, "GLINE RAD");
  nonNegative(c.kn, "GLINE KN");
  nonNegative(c.ks, "GLINE KS");
  nonNegative(c.fric, "GLINE FRIC");
  if (c.cratio && !(c.cratio->value > 0 && c.cratio->value <= 1))
    diags_.report(c.cratio->range.begin, diag::err_out_of_interval) << "GLINE CRATIO" << "(0, 1]" << c.cratio->value
                                                                    << c.cratio->range;
  if (c.group) assignGroup(*c.group, c);
  if (c.rad && c.rad->value > 0 && c.p1 && c.p2) {
    Population p;
    p.origin = &c;
    p.radii = {c.rad->value};
    p.yLow = std::min(c.p1->y.value, c.p2->y.value) - c.rad->value;
    p.yHigh = std::max(c.p1->y.value, c.p2->y.value) + c.rad->value;
    p.groups.insert(c.group ? toLower(c.group->text) : "");
    // GLINE's own KN/KS/FRIC set the linear material of its particles.
    if (c.kn) p.kn.assign(c.kn->value, true), p.maybeLinear = true, p.modelMaybeUnset = false;
    if (c.ks) p.ks.assign(c.ks->value, true);
    if (c.fric) p.fric.assign(c.fric->value, true);
    addPopulation(std::move(p));
  }
}

void Checker::checkSet(const SetCmd &c) {
  if (c.dt) {
    positive(c.dt, "DT");
    if (c.dt->value > 0) dt_ = c.dt->value, dtRange_ = c.dt->range;
  }
  if (c.frac) {
    if (!(c.frac->value > 0 && c.frac->value <= 1))
      diags_.report(c.frac->range.begin, diag::err_out_of_interval) << "FRAC" << "(0, 1]" << c.frac->value
                                                                    << c.frac->range;
    else frac_ = c.frac->value;
  }
  if (c.gravity) gravity_ = std::hypot(c.gravity->x.value, c.gravity->y.value);
  if (c.disk) diskMasses_ = *c.disk == OnOff::On;
  if (c.stepbar && c.stepbar->value <= 0)
    diags_.report(c.stepbar->range.begin, diag::err_not_positive) << "STEPBAR" << double(c.stepbar->value)
                                                                  << c.stepbar->range;
  if (c.seed && c.seed->value < 0)
    diags_.report(c.seed->range.begin, diag::err_negative) << "SEED" << double(c.seed->value) << c.seed->range;
  struct Out {
    const char *key;
    const std::optional<Int> &v;
  } outs[] = {{"SAVE", c.save}, {"PRINT", c.print}, {"PS", c.ps}, {"VTK", c.vtk}};
  for (const Out &o : outs) {
    outputInterval(o.v, o.key);
    if (o.v && o.v->value > 0) pendingOutputs_.push_back({o.key, o.v->value, o.v->range});
  }
  if (c.save) savesCheckpoints_ = c.save->value > 0;
}

void Checker::groupsGoToCheckpoint() {
  // Groups are only ever added: each is marked once (linear in the script's size).
  for (; groupsInCheckpoint_ < groupOrder_.size(); ++groupsInCheckpoint_)
    groups_[groupOrder_[groupsInCheckpoint_]].inCheckpoint = true;
}

void Checker::checkProp(const PropCmd &c) {
  positive(c.density, "DENSITY");
  nonNegative(c.fric, "FRIC");
  positive(c.shear, "SHEAR");
  if (c.poiss && !(c.poiss->value > -1 && c.poiss->value < 0.5))
    diags_.report(c.poiss->range.begin, diag::err_out_of_interval) << "POISS" << "(-1, 0.5)" << c.poiss->value
                                                                   << c.poiss->range;
  if (c.damp && !(c.damp->value >= 0 && c.damp->value < 1))
    diags_.report(c.damp->range.begin, diag::err_out_of_interval) << "DAMP" << "[0, 1)" << c.damp->value
                                                                  << c.damp->range;
  positive(c.kn, "KN");
  nonNegative(c.ks, "KS");
  positive(c.ebmod, "EBMOD");
  positive(c.gbmod, "GBMOD");
  nonNegative(c.tstrength, "TSTRENGTH");
  nonNegative(c.sstrength, "SSTRENGTH");
  if (c.tolerate && c.tolerate->value) nonNegative(c.tolerate->value, "TOLERATE");
  positive(c.rext, "REXT");
  nonNegative(c.nBond, "N_BOND");
  nonNegative(c.sBond, "S_BOND");
  if (c.hertz) {
    for (auto [v, name] : {std::pair{&c.kn, "KN"}, std::pair{&c.ks, "KS"}})
      if (*v) diags_.report((*v)->range.begin, diag::err_hertz_with_linear) << name << (*v)->range << c.hertz->range;
  }
  if (c.setsElasticBond()) {
    struct Part {
      const char *name;
      bool present;
    } parts[] = {{"EBMOD", bool(c.ebmod)}, {"GBMOD", bool(c.gbmod)}, {"TSTRENGTH", bool(c.tstrength)},
                 {"SSTRENGTH", bool(c.sstrength)}};
    for (const Part &p : parts)
      if (!p.present) diags_.report(c.nameRange.begin, diag::err_elastic_bond_incomplete) << p.name << c.range;
  }
  if (c.setsContactBond()) {
    if (!c.nBond) diags_.report(c.nameRange.begin, diag::err_contact_bond_incomplete) << "N_BOND" << c.range;
    if (!c.sBond) diags_.report(c.nameRange.begin, diag::err_contact_bond_incomplete) << "S_BOND" << c.range;
  }
  if (c.setsElasticBond() && c.setsContactBond()) diags_.report(c.nameRange.begin, diag::err_bond_kinds_mixed) << c.range;
  if (!c.setsElasticBond() && !c.setsContactBond()) {
    if (c.tolerate) diags_.report(c.tolerate->range.begin, diag::err_tolerate_without_bond) << "TOLERATE" << c.tolerate->range;
    if (c.rext) diags_.report(c.rext->range.begin, diag::err_tolerate_without_bond) << "REXT" << c.rext->range;
  }
  for (const auto *v : {&c.xv, &c.yv})
    if (*v) fastestSpeed_ = std::max(fastestSpeed_, std::fabs((*v)->value));
  if (c.selection) checkRange(*c.selection);
  applyMaterial(c);
  if (c.group) assignGroup(*c.group, c);
}

void Checker::checkRunCommon(const Command &c) {
  if (!dt_ && !frac_ && !facts_.restoredState && !reportedNoDt_) {
    diags_.report(c.nameRange.begin, diag::err_dt_not_set) << commandName(c.kind) << c.nameRange;
    diags_.report(c.nameRange.begin, diag::note_set_dt);
    reportedNoDt_ = true;
  }
  pendingOutputs_.clear();
  bool impleSaves = c.kind == CommandKind::Imple && static_cast<const ImpleCmd &>(c).save &&
                    static_cast<const ImpleCmd &>(c).save->value > 0;
  if (savesCheckpoints_ || impleSaves) groupsGoToCheckpoint();
  checkRunPhase(c);
}

void Checker::checkImple(const ImpleCmd &c) {
  outputInterval(c.save, "IMPLE SAVE");
  outputInterval(c.print, "IMPLE PRINT");
  outputInterval(c.ps, "IMPLE PS");
  outputInterval(c.vtk, "IMPLE VTK");
  if (c.wallId) {
    int64_t id = c.wallId->value;
    auto it = walls_.find(id);
    if (it == walls_.end() && !facts_.restoredState) {
      diags_.report(c.wallId->range.begin, diag::err_wall_not_created) << id << c.wallId->range;
      diags_.report(c.wallId->range.begin, diag::note_create_wall) << id;
    } else if (it != walls_.end() && it->second.velocityKnown) {
      struct Move {
        const std::optional<Num> &move;
        const char *moveName, *velocityName;
        double velocity;
      } moves[] = {{c.xmove, "XMOVE", "XV", it->second.xv}, {c.ymove, "YMOVE", "YV", it->second.yv}};
      for (const Move &m : moves) {
        if (!m.move) continue;
        if (m.move->value == 0) {
          diags_.report(m.move->range.begin, diag::err_imple_zero_move) << m.moveName << m.move->range;
        } else if (m.velocity == 0) {
          diags_.report(m.move->range.begin, diag::err_imple_wall_at_rest) << id << m.moveName << m.move->value
                                                                           << m.velocityName << m.move->range;
          diags_.report(c.wallId->range.begin, diag::note_set_wall_velocity) << id << m.velocityName;
        } else if ((m.velocity > 0) != (m.move->value > 0)) {
          diags_.report(m.move->range.begin, diag::err_imple_wrong_way) << id << m.moveName << m.move->value
                                                                        << m.velocityName << m.velocity << m.move->range;
        }
      }
    }
  }
  checkRunCommon(c);
}

void Checker::checkHist(const HistCmd &c) {
  if (c.interval && c.interval->value <= 0)
    diags_.report(c.interval->range.begin, diag::err_not_positive) << "HIST INTERVAL" << double(c.interval->value)
                                                                   << c.interval->range;
  if (c.wallId && !walls_.count(c.wallId->value) && !facts_.restoredState) {
    diags_.report(c.wallId->range.begin, diag::err_wall_not_created) << c.wallId->value << c.wallId->range;
    diags_.report(c.wallId->range.begin, diag::note_create_wall) << c.wallId->value;
  }
  if (c.id && !hists_.try_emplace(c.id->value, &c).second)
    diags_.report(c.id->range.begin, diag::err_hist_id_exists) << c.id->value << c.id->range;
}

void Checker::finish() {
  if (!stopCommand_ && !program_.commands.empty()) {
    std::string_view text = sm_.bufferText(program_.file);
    bool endsWithNewline = !text.empty() && text.back() == '\n';
    diags_.report(program_.endLoc, diag::warn_missing_stop)
        << FixIt::insert(program_.endLoc, endsWithNewline ? "STOP\n" : "\nSTOP\n");
  }
  for (const PendingOutput &o : pendingOutputs_)
    diags_.report(o.range.begin, diag::warn_output_never_runs) << o.key << o.interval << o.range;
  if (!allGroupsUsed_)
    for (const std::string &key : groupOrder_) {
      const GroupState &g = groups_[key];
      if (!g.used && !g.fromFile && !g.inCheckpoint)
        diags_.report(g.range.begin, diag::warn_group_unused) << g.spelling << g.range;
    }
}

CheckedProgram checkProgram(Program program, SourceManager &sm, DiagnosticsEngine &diags, const CheckOptions &options) {
  CheckedProgram result;
  result.program = std::move(program);
  unsigned before = diags.errorCount();
  Checker checker(result.program, sm, diags, options, result.facts);
  checker.run();
  result.ok = result.program.parseErrors == 0 && diags.errorCount() == before;
  return result;
}

} // namespace vbox
