// LoadXyr: reading `x y r [group]` files for LOAD (LANGUAGE.md §3 LOAD); rules in LoadXyr.h.
#include "generate/LoadXyr.h"

#include "io/AtomicFile.h"
#include "io/NumberText.h"

#include <charconv>
#include <cmath>
#include <string>

namespace vbox {

namespace {

bool isSeparator(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\v' || c == '\f'; }

struct Field {
  std::string_view text;
  std::size_t column; // 1-based
};

class XyrParser {
public:
  XyrParser(const std::string& fileName, const LoadRequest& req, LoadResult& result)
      : fileName_(fileName), req_(req), result_(result) {
    if (req.x || req.y)
      window_.addBox(req.x, req.y); // validated by validateLoad
  }

  /// Parses one line (without its newline); false once too many errors were reported.
  bool line(std::string_view text, std::size_t lineNo) {
    if (!text.empty() && text.back() == '\r')
      text.remove_suffix(1);
    const std::size_t comment = text.find_first_of("#!;");
    if (comment != std::string_view::npos)
      text = text.substr(0, comment);

    Field fields[5];
    std::size_t count = 0;
    for (std::size_t i = 0; i < text.size();) {
      while (i < text.size() && isSeparator(text[i]))
        ++i;
      if (i == text.size())
        break;
      const std::size_t start = i;
      while (i < text.size() && !isSeparator(text[i]))
        ++i;
      if (count < 5)
        fields[count] = Field{text.substr(start, i - start), start + 1};
      ++count;
    }
    if (count == 0)
      return true;
    if (count < 3)
      return error(lineNo, text.size() + 1,
                   "expected 'x y r [group]' but the line has only " + std::to_string(count) +
                       (count == 1 ? " field" : " fields"));
    if (count > 4)
      return error(lineNo, fields[4].column,
                   "unexpected field '" + std::string(fields[4].text) +
                       "': a line holds 'x y r [group]'");

    double v[3];
    static const char* const names[3] = {"x", "y", "r"};
    bool ok = true;
    for (int k = 0; k < 3; ++k)
      if (!number(fields[k], names[k], lineNo, v[k])) {
        ok = false;
        if (tooMany())
          return false;
      }
    if (!ok)
      return true;
    if (!(v[2] > 0))
      return error(lineNo, fields[2].column,
                   "radius " + numberText(v[2]) + " must be positive");
    std::int32_t group = kNoGroup;
    if (count == 4) {
      for (char c : fields[3].text)
        if (static_cast<unsigned char>(c) < 0x21 || static_cast<unsigned char>(c) > 0x7e)
          return error(lineNo, fields[3].column,
                       "group name '" + std::string(fields[3].text) +
                           "' has a control or non-ASCII character");
      group = groupIndex(fields[3].text);
    }

    const double x = v[0] * req_.scale, y = v[1] * req_.scale, r = v[2] * req_.scale;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(r) || !(r > 0))
      return error(lineNo, fields[0].column,
                   "scaled by " + numberText(req_.scale) + " the particle (" + numberText(x) +
                       " " + numberText(y) + " " + numberText(r) +
                       ") is not finite with a positive radius");
    if (!window_.empty() && !window_.contains(x, y, group)) {
      ++result_.outsideWindow;
      return true;
    }
    XyrParticles& p = result_.particles;
    p.x.push_back(x);
    p.y.push_back(y);
    p.r.push_back(r);
    p.group.push_back(group);
    return true;
  }

private:
  bool tooMany() const { return result_.errors.size() >= kMaxLoadErrors; }

  /// Records an error; false when the limit is reached (a last error says so).
  bool error(std::size_t lineNo, std::size_t column, std::string message) {
    result_.errors.push_back(InputError{
        std::move(message), fileName_ + ":" + std::to_string(lineNo) + ":" + std::to_string(column)});
    if (result_.errors.size() == kMaxLoadErrors) {
      result_.errors.push_back(InputError{"too many errors in this file; stopped reading",
                                          fileName_ + ":" + std::to_string(lineNo)});
      return false;
    }
    return true;
  }

  bool number(const Field& f, const char* name, std::size_t lineNo, double& value) {
    if (io::parseNumber(f.text, value)) {
      if (std::isfinite(value))
        return true;
      error(lineNo, f.column, std::string(name) + " value '" + std::string(f.text) +
                                  "' is not a finite number");
      return false;
    }
    std::string_view t = f.text;
    if (!t.empty() && t.front() == '+')
      t.remove_prefix(1);
    double ignored;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), ignored);
    if (res.ec == std::errc::result_out_of_range && res.ptr == t.data() + t.size())
      error(lineNo, f.column, std::string(name) + " value '" + std::string(f.text) +
                                  "' is out of the range of a double");
    else
      error(lineNo, f.column, std::string(name) + " value '" + std::string(f.text) +
                                  "' is not a number");
    return false;
  }

  std::int32_t groupIndex(std::string_view name) {
    std::vector<std::string>& names = result_.particles.groupNames;
    if (lastGroup_ != kNoGroup && sameGroupName(names[lastGroup_], name))
      return lastGroup_;
    for (std::size_t g = 0; g < names.size(); ++g)
      if (sameGroupName(names[g], name))
        return lastGroup_ = static_cast<std::int32_t>(g);
    names.emplace_back(name);
    return lastGroup_ = static_cast<std::int32_t>(names.size() - 1);
  }

  const std::string& fileName_;
  const LoadRequest& req_;
  LoadResult& result_;
  Selector window_;
  std::int32_t lastGroup_ = kNoGroup;
};

} // namespace

std::optional<InputError> validateLoad(const LoadRequest& req) {
  if (!std::isfinite(req.scale) || !(req.scale > 0))
    return InputError{"LOAD scale " + numberText(req.scale) + " must be a positive finite number"};
  if (req.x)
    if (auto err = validateInterval("x", *req.x))
      return err;
  if (req.y)
    if (auto err = validateInterval("y", *req.y))
      return err;
  return std::nullopt;
}

LoadResult parseXyr(std::string_view text, const std::string& fileName, const LoadRequest& req) {
  LoadResult result;
  XyrParser parser(fileName, req, result);
  // A UTF-8 byte-order mark, which Windows editors write (the manual's chapter 2 workflow).
  if (text.substr(0, 3) == "\xEF\xBB\xBF")
    text.remove_prefix(3);
  std::size_t lineNo = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos)
      end = text.size();
    if (!parser.line(text.substr(pos, end - pos), ++lineNo))
      break;
    pos = end + 1;
  }
  if (!result.errors.empty())
    result.particles = XyrParticles{};
  return result;
}

LoadResult loadXyr(const std::string& path, const LoadRequest& req) {
  std::string content;
  const io::IoStatus status = io::readWholeFile(path, content);
  if (!status.ok()) {
    LoadResult result;
    result.errors.push_back(InputError{status.message(), ""});
    result.ioFailure = true;
    return result;
  }
  return parseXyr(content, path, req);
}

} // namespace vbox
