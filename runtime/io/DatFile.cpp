// Writer and reader of the all_*.dat ASCII particle files (docs/formats.md "all_<step>.dat").
#include "io/DatFile.h"

#include "io/AtomicFile.h"
#include "io/NumberText.h"
#include "io/TextFields.h"

#include <algorithm>
#include <array>
#include <unordered_map>
#include <vector>

namespace vbox::io {

namespace {

constexpr std::string_view kMagicLine = "# vboxc particle data, format ";

enum class Column { Id, X, Y, R, Vx, Vy, Spin, Colour, Group, Fx, Fy, Fix, Sxx, Syy, Sxy };

struct ColumnName {
  std::string_view name;
  Column column;
};

constexpr std::array<ColumnName, 15> kColumns{{{"id", Column::Id},
                                               {"x", Column::X},
                                               {"y", Column::Y},
                                               {"r", Column::R},
                                               {"vx", Column::Vx},
                                               {"vy", Column::Vy},
                                               {"spin", Column::Spin},
                                               {"colour", Column::Colour},
                                               {"group", Column::Group},
                                               {"fx", Column::Fx},
                                               {"fy", Column::Fy},
                                               {"fix", Column::Fix},
                                               {"sxx", Column::Sxx},
                                               {"syy", Column::Syy},
                                               {"sxy", Column::Sxy}}};

} // namespace

std::string datFileName(const std::string &dir, std::uint64_t step) {
  return steppedFileName(dir, "all_", step, ".dat");
}

std::string formatDat(const Frame &frame) {
  const ParticleColumns &p = frame.particles;
  std::string out;
  out.reserve(128 + p.size() * 120 + frame.bonds.size() * 40);
  out += kMagicLine;
  out += std::to_string(kDatFormatVersion);
  out += " (docs/formats.md)\n# step ";
  appendNumber(out, frame.step);
  out += "\n# time ";
  appendNumber(out, frame.time);
  out += "\n# groups";
  for (const std::string &name : frame.groupNames) {
    out += ' ';
    out += name.empty() ? std::string("-") : name;
  }
  out += "\n# wall: id x1 y1 x2 y2 vx vy colour\n";
  for (const WallSegment &w : frame.walls) {
    out += "#wall ";
    out += std::to_string(w.id);
    for (double v : {w.x1, w.y1, w.x2, w.y2, w.vx, w.vy}) {
      out += ' ';
      appendNumber(out, v);
    }
    out += ' ';
    out += std::to_string(w.colour);
    out += '\n';
  }
  out += "# bond: id_a id_b intact normal_force(N, + tension)\n";
  for (const BondLink &b : frame.bonds) {
    out += "#bond ";
    appendNumber(out, p.id[b.a]);
    out += ' ';
    appendNumber(out, p.id[b.b]);
    out += b.intact ? " 1 " : " 0 ";
    appendNumber(out, b.normalForce);
    out += '\n';
  }
  out += "# columns id x y r vx vy spin colour group fx fy fix";
  if (p.hasStress())
    out += " sxx syy sxy";
  out += '\n';
  for (size_t i = 0; i < p.size(); ++i) {
    appendNumber(out, p.id[i]);
    for (double v : {p.x[i], p.y[i], p.radius[i], p.vx[i], p.vy[i], p.spin[i]}) {
      out += ' ';
      appendNumber(out, v);
    }
    out += ' ';
    out += std::to_string(p.colour[i]);
    out += ' ';
    out += std::to_string(p.group[i]);
    out += ' ';
    appendNumber(out, p.fx[i]);
    out += ' ';
    appendNumber(out, p.fy[i]);
    out += ' ';
    out += std::to_string(p.fixFlags[i]);
    if (p.hasStress()) {
      for (double v : {p.sxx[i], p.syy[i], p.sxy[i]}) {
        out += ' ';
        appendNumber(out, v);
      }
    }
    out += '\n';
  }
  return out;
}

IoStatus writeDat(const Frame &frame, const std::string &path) {
  return writeFileAtomically(path, formatDat(frame));
}

IoStatus readDat(const std::string &path, FrameData &out) {
  std::string text;
  if (IoStatus s = readWholeFile(path, text); !s.ok())
    return s;
  return parseDat(text, path, out);
}

IoStatus parseDat(const std::string &text, const std::string &path, FrameData &out) {
  out = FrameData();
  struct PendingBond {
    std::uint64_t a, b;
    bool intact;
    double force;
    size_t line;
  };
  std::vector<PendingBond> pendingBonds;
  std::vector<Column> columns;
  bool haveColumns = false;
  size_t lineNo = 0;
  auto bad = [&](const std::string &what) {
    return IoStatus::failure(path, "line " + std::to_string(lineNo) + ": " + what);
  };

  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos)
      end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (lineNo == 1 && line.substr(0, kMagicLine.size()) == kMagicLine) {
      auto words = splitFields(line.substr(kMagicLine.size()));
      int version = 0;
      if (words.empty() || !parseNumber(words[0], version))
        return bad("unreadable format version");
      if (version > kDatFormatVersion)
        return bad("format version " + std::to_string(version) + " is newer than this program reads (" +
                   std::to_string(kDatFormatVersion) + ")");
      continue;
    }
    auto words = splitFields(line);
    if (words.empty())
      continue;
    if (words[0].front() == '#') {
      std::string_view key = words[0] == "#" && words.size() > 1 ? words[1] : words[0].substr(1);
      size_t first = words[0] == "#" ? 2 : 1;
      std::vector<std::string_view> args(words.begin() + static_cast<long>(std::min(first, words.size())),
                                         words.end());
      if (key == "step" && args.size() == 1) {
        if (!parseNumber(args[0], out.step))
          return bad("bad step '" + std::string(args[0]) + "'");
      } else if (key == "time" && args.size() == 1) {
        if (!parseNumber(args[0], out.time))
          return bad("bad time '" + std::string(args[0]) + "'");
      } else if (key == "groups") {
        for (auto a : args)
          out.groupNames.emplace_back(a == "-" ? std::string_view() : a);
      } else if (words[0] == "#wall") {
        if (args.size() != 8)
          return bad("a wall line needs 8 values (id x1 y1 x2 y2 vx vy colour), found " +
                     std::to_string(args.size()));
        WallSegment w;
        if (!parseNumber(args[0], w.id) || !parseNumber(args[1], w.x1) || !parseNumber(args[2], w.y1) ||
            !parseNumber(args[3], w.x2) || !parseNumber(args[4], w.y2) || !parseNumber(args[5], w.vx) ||
            !parseNumber(args[6], w.vy) || !parseNumber(args[7], w.colour))
          return bad("a wall line has a value that is not a number");
        out.walls.push_back(w);
      } else if (words[0] == "#bond") {
        PendingBond b{};
        int intact = 0;
        if (args.size() != 4 || !parseNumber(args[0], b.a) || !parseNumber(args[1], b.b) ||
            !parseNumber(args[2], intact) || !parseNumber(args[3], b.force) || (intact != 0 && intact != 1))
          return bad("a bond line needs: id_a id_b intact(0|1) normal_force");
        b.intact = intact == 1;
        b.line = lineNo;
        pendingBonds.push_back(b);
      } else if (key == "columns") {
        columns.clear();
        for (auto a : args) {
          bool known = false;
          for (const ColumnName &c : kColumns)
            if (c.name == a) {
              columns.push_back(c.column);
              known = true;
            }
          if (!known)
            return bad("unknown column '" + std::string(a) + "'");
        }
        auto has = [&](Column c) { return std::find(columns.begin(), columns.end(), c) != columns.end(); };
        if (!has(Column::Id) || !has(Column::X) || !has(Column::Y) || !has(Column::R))
          return bad("the columns must include id, x, y and r");
        haveColumns = true;
      }
      continue;
    }
    if (!haveColumns)
      return bad("particle data before the '# columns' line");
    if (words.size() != columns.size())
      return bad("expected " + std::to_string(columns.size()) + " values, found " + std::to_string(words.size()));
    std::uint64_t pid = 0;
    double px = 0, py = 0, r = 0, vx = 0, vy = 0, spin = 0, fx = 0, fy = 0, sxx = 0, syy = 0, sxy = 0;
    unsigned colour = 0, fix = 0;
    std::int32_t group = 0;
    bool stress = false;
    for (size_t c = 0; c < columns.size(); ++c) {
      bool okValue = true;
      switch (columns[c]) {
      case Column::Id: okValue = parseNumber(words[c], pid); break;
      case Column::X: okValue = parseNumber(words[c], px); break;
      case Column::Y: okValue = parseNumber(words[c], py); break;
      case Column::R: okValue = parseNumber(words[c], r) && r > 0; break;
      case Column::Vx: okValue = parseNumber(words[c], vx); break;
      case Column::Vy: okValue = parseNumber(words[c], vy); break;
      case Column::Spin: okValue = parseNumber(words[c], spin); break;
      case Column::Colour: okValue = parseNumber(words[c], colour) && colour <= 9; break;
      case Column::Group: okValue = parseNumber(words[c], group) && group >= -1; break;
      case Column::Fx: okValue = parseNumber(words[c], fx); break;
      case Column::Fy: okValue = parseNumber(words[c], fy); break;
      case Column::Fix: okValue = parseNumber(words[c], fix) && fix <= 7; break;
      case Column::Sxx: okValue = parseNumber(words[c], sxx); stress = true; break;
      case Column::Syy: okValue = parseNumber(words[c], syy); stress = true; break;
      case Column::Sxy: okValue = parseNumber(words[c], sxy); stress = true; break;
      }
      if (!okValue)
        return bad("bad value '" + std::string(words[c]) + "' in column " + std::to_string(c + 1) + " (" +
                   std::string(kColumns[static_cast<size_t>(columns[c])].name) + ")");
    }
    if (!out.groupNames.empty() && group >= 0 && static_cast<size_t>(group) >= out.groupNames.size())
      return bad("group index " + std::to_string(group) + " is not in the '# groups' line");
    out.addParticle(pid, px, py, r, static_cast<std::uint8_t>(colour), group);
    out.vx.back() = vx;
    out.vy.back() = vy;
    out.spin.back() = spin;
    out.fx.back() = fx;
    out.fy.back() = fy;
    out.fixFlags.back() = static_cast<std::uint8_t>(fix);
    if (stress) {
      out.sxx.push_back(sxx);
      out.syy.push_back(syy);
      out.sxy.push_back(sxy);
    }
  }
  if (!haveColumns)
    return IoStatus::failure(path, "not a particle data file (no '# columns' line)");

  std::unordered_map<std::uint64_t, std::uint32_t> indexOfId;
  indexOfId.reserve(out.size());
  for (size_t i = 0; i < out.size(); ++i)
    if (!indexOfId.emplace(out.id[i], static_cast<std::uint32_t>(i)).second)
      return IoStatus::failure(path, "particle id " + std::to_string(out.id[i]) + " appears twice");
  for (const PendingBond &b : pendingBonds) {
    auto ia = indexOfId.find(b.a), ib = indexOfId.find(b.b);
    if (ia == indexOfId.end() || ib == indexOfId.end()) {
      lineNo = b.line;
      return bad("bond names a particle id that is not in the file");
    }
    out.bonds.push_back(BondLink{ia->second, ib->second, b.intact, b.force});
  }
  return IoStatus::success();
}

} // namespace vbox::io
