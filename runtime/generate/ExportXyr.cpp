// ExportXyr: writing EXP files (LANGUAGE.md §3 EXP); format rules in ExportXyr.h.
#include "generate/ExportXyr.h"

#include "io/AtomicFile.h"
#include "io/NumberText.h"

#include <cassert>

namespace vbox {

std::string formatXyr(const XyrView& p, std::span<const std::size_t> indices, bool withGroup) {
  std::string out;
  out.reserve(indices.size() * 64);
  for (std::size_t i : indices) {
    assert(i < p.x.size());
    io::appendNumber(out, p.x[i]);
    out += ' ';
    io::appendNumber(out, p.y[i]);
    out += ' ';
    io::appendNumber(out, p.r[i]);
    if (withGroup && p.group[i] >= 0) {
      assert(static_cast<std::size_t>(p.group[i]) < p.groupNames.size());
      out += ' ';
      out += p.groupNames[static_cast<std::size_t>(p.group[i])];
    }
    out += '\n';
  }
  return out;
}

io::IoStatus exportXyr(const std::string& path, const XyrView& particles,
                       std::span<const std::size_t> indices, bool withGroup) {
  return io::writeFileAtomically(path, formatXyr(particles, indices, withGroup));
}

} // namespace vbox
