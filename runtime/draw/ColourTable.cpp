// The manual's chapter 8 colour table and the --colormap file reader.
#include "draw/ColourTable.h"

#include "io/AtomicFile.h"
#include "io/NumberText.h"
#include "io/TextFields.h"

#include <cstdlib>
#include <sys/stat.h>
#include <vector>

namespace vbox::draw {

ColourTable defaultColourTable() {
  return {{{0.85, 0.85, 0.85},
           {0.00, 1.00, 0.00},
           {1.00, 1.00, 0.00},
           {1.00, 0.00, 0.00},
           {0.90, 0.90, 0.90},
           {0.15, 0.15, 0.15},
           {0.50, 0.50, 0.50},
           {0.00, 0.00, 1.00},
           {0.00, 1.00, 1.00},
           {1.00, 0.00, 1.00}}};
}

io::IoStatus parseColourTable(const std::string &text, const std::string &path, ColourTable &out) {
  size_t row = 0, lineNo = 0, pos = 0;
  while (pos <= text.size() && pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos)
      end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNo;
    std::vector<std::string_view> words = io::splitFields(line, " \t\r,");
    if (words.empty() || words[0][0] == '#')
      continue;
    auto bad = [&](const std::string &what) {
      return io::IoStatus::failure(path, "line " + std::to_string(lineNo) + ": " + what);
    };
    if (row == 10)
      return bad("more than ten colours (a colormap has ten lines of r g b)");
    if (words.size() != 3)
      return bad("expected three numbers r g b, found " + std::to_string(words.size()) + " values");
    double v[3];
    for (int c = 0; c < 3; ++c)
      if (!io::parseNumber(words[c], v[c]) || v[c] < 0 || v[c] > 1)
        return bad("'" + std::string(words[c]) + "' is not a number between 0 and 1");
    out[row++] = Rgb{v[0], v[1], v[2]};
  }
  if (row != 10)
    return io::IoStatus::failure(path, "has " + std::to_string(row) + " colours; a colormap needs ten lines of r g b");
  return io::IoStatus::success();
}

std::string findColourMapFile(const std::string &name, const std::string &dataDir) {
  if (name.find('/') != std::string::npos)
    return name;
  struct stat st {};
  std::vector<std::string> candidates{name};
  if (!dataDir.empty())
    candidates.push_back(dataDir + "/" + name);
  if (const char *home = std::getenv("HOME"))
    candidates.push_back(std::string(home) + "/" + name);
  for (const std::string &c : candidates)
    if (::stat(c.c_str(), &st) == 0 && S_ISREG(st.st_mode))
      return c;
  return name;
}

io::IoStatus loadColourTable(const std::string &name, const std::string &dataDir, ColourTable &out) {
  std::string path = findColourMapFile(name, dataDir);
  std::string text;
  if (io::IoStatus s = io::readWholeFile(path, text); !s.ok())
    return s;
  return parseColourTable(text, path, out);
}

} // namespace vbox::draw
