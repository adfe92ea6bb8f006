//===- JsonDiagnosticRenderer.cpp - diagnostics as JSON for editors and CI -===//
// Written straight into one string (keys in sorted order, two-space indent): building a
// JSON tree first cost more than lexing, parsing and checking the script together.
#include "DiagnosticRenderer.h"

#include <ostream>
#include <string>
#include <vector>

namespace vbox {

namespace {
/// Length of the valid UTF-8 sequence at s[i], or 0 when the bytes there are not one.
size_t utf8Length(std::string_view s, size_t i) {
  unsigned char c = static_cast<unsigned char>(s[i]);
  size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  unsigned char c1 = static_cast<unsigned char>(n > 1 ? s[i + 1] : 0);
  // Overlong forms, surrogates and code points above U+10FFFF are not UTF-8.
  if ((n == 2 && c < 0xC2) || (n == 3 && c == 0xE0 && c1 < 0xA0) || (n == 3 && c == 0xED && c1 >= 0xA0) ||
      (n == 4 && c == 0xF0 && c1 < 0x90) || (n == 4 && (c > 0xF4 || (c == 0xF4 && c1 >= 0x90))))
    return 0;
  return n;
}

class JsonWriter {
public:
  std::string out;

  /// A string value, escaped; bytes that are not UTF-8 (scripts may hold any in comments)
  /// become U+FFFD rather than an error.
  void string(std::string_view s) {
    out += '"';
    for (size_t i = 0; i < s.size();) {
      unsigned char c = static_cast<unsigned char>(s[i]);
      size_t n = utf8Length(s, i);
      if (n == 0) {
        out += "\xEF\xBF\xBD";
        ++i;
        continue;
      }
      if (n > 1) {
        out.append(s.substr(i, n));
      } else if (c == '"' || c == '\\') {
        out += '\\', out += char(c);
      } else if (c < 0x20) {
        static const char *kShort[] = {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                                       "\\b",   "\\t",   "\\n",   nullptr, "\\f",   "\\r"};
        if (c < 14 && kShort[c]) {
          out += kShort[c];
        } else {
          static const char kHex[] = "0123456789abcdef";
          out += "\\u00", out += kHex[c >> 4], out += kHex[c & 15];
        }
      } else {
        out += char(c);
      }
      i += n;
    }
    out += '"';
  }
  void number(uint64_t v) { out += std::to_string(v); }

  /// `"key": ` after the separator and indentation of a new member.
  void key(const char *k) {
    member();
    string(k);
    out += ": ";
  }
  /// Separator and indentation of a new array element.
  void member() {
    if (!first_.back()) out += ',';
    first_.back() = false;
    out += '\n';
    out.append(2 * depth_, ' ');
  }
  void open(char bracket) {
    out += bracket;
    ++depth_;
    first_.push_back(true);
  }
  void close(char bracket) {
    --depth_;
    if (!first_.back()) {
      out += '\n';
      out.append(2 * depth_, ' ');
    }
    first_.pop_back();
    out += bracket;
  }

private:
  size_t depth_ = 0;
  std::vector<bool> first_;
};

void position(JsonWriter &w, const char *name, const SourceManager &sm, SourceLoc loc) {
  PresumedLoc p = sm.decode(loc);
  w.key(name);
  w.open('{');
  w.key("column");
  w.number(p.column);
  w.key("line");
  w.number(p.line);
  w.close('}');
}

void span(JsonWriter &w, const SourceManager &sm, SourceRange r) {
  position(w, "end", sm, r.end.isValid() ? r.end : r.begin);
  position(w, "start", sm, r.begin);
}

void diagnostic(JsonWriter &w, const Diagnostic &d, const SourceManager &sm) {
  PresumedLoc p;
  if (d.loc.isValid()) p = sm.decode(d.loc);
  w.open('{');
  if (d.loc.isValid()) {
    w.key("column");
    w.number(p.column);
    w.key("file");
    w.string(p.file);
  }
  w.key("fixits");
  w.open('[');
  for (const FixIt &f : d.fixIts) {
    w.member();
    w.open('{');
    span(w, sm, f.range);
    w.key("text");
    w.string(f.text);
    w.close('}');
  }
  w.close(']');
  w.key("id");
  w.string(diagInfo(d.id).name);
  if (d.loc.isValid()) {
    w.key("line");
    w.number(p.line);
  }
  w.key("message");
  w.string(d.message);
  if (d.severity != Severity::Note) {
    w.key("notes");
    w.open('[');
    for (const Diagnostic &n : d.notes) {
      w.member();
      diagnostic(w, n, sm);
    }
    w.close(']');
  }
  w.key("ranges");
  w.open('[');
  for (const SourceRange &r : d.ranges) {
    w.member();
    w.open('{');
    span(w, sm, r);
    w.close('}');
  }
  w.close(']');
  w.key("severity");
  w.string(severityName(d.severity));
  w.close('}');
}
} // namespace

void renderJson(const DiagnosticsEngine &diags, const SourceManager &sm, std::ostream &os) {
  JsonWriter w;
  w.open('{');
  w.key("diagnostics");
  w.open('[');
  for (const Diagnostic &d : diags.diagnostics()) {
    w.member();
    diagnostic(w, d, sm);
  }
  w.close(']');
  w.key("errors");
  w.number(diags.errorCount());
  w.key("warnings");
  w.number(diags.warningCount());
  w.close('}');
  w.out += '\n';
  os << w.out;
}

} // namespace vbox
