//===- Parser.cpp - one parseX() per command (LANGUAGE.md §1-§6) ----------===//
#include "Parser.h"

#include "Lexer.h"
#include "Spelling.h"

#include <cmath>
#include <cstring>

namespace vbox {

namespace {

using KeySpec = Parser::KeySpec;
using VK = Parser::ValueKind;

const char *kKeywordNames[] = {
#define KEYWORD(ENUM, SPELLING) SPELLING,
#include "Keywords.def"
};

struct ColourRow {
  int index;
  const char *word;
};
const ColourRow kColours[] = {
#define COLOUR(INDEX, WORD, R, G, B) {INDEX, WORD},
#include "Colours.def"
};

const char *describe(VK kind) {
  switch (kind) {
  case VK::Number: return "a number";
  case VK::Integer: return "a whole number";
  case VK::Name: return "a name";
  case VK::Colour: return "a colour";
  case VK::OnOff: return "on or off";
  case VK::Point: return "a point (x y)";
  case VK::TwoPoints: return "two points (x1 y1) (x2 y2)";
  case VK::Interval:
  case VK::CoordInterval: return "two bounds (low high)";
  case VK::RadiusList: return "DISCRETE and one or more radii";
  case VK::Flag: return "no value";
  case VK::OptionalNumber: return "an optional number";
  }
  return "a value";
}

std::string keyList(std::span<const KeySpec> specs) {
  std::vector<std::string> names;
  for (const KeySpec &s : specs) names.emplace_back(kKeywordNames[int(s.key)]);
  return joinAlternatives(names);
}

/// Range terms and operators (LANGUAGE.md §6).
constexpr KeySpec kRangeKeys[] = {{Keyword::X, VK::CoordInterval},     {Keyword::Y, VK::CoordInterval},
                                  {Keyword::P4, VK::Flag},            {Keyword::Ellipse, VK::Flag},
                                  {Keyword::Group, VK::Name},         {Keyword::And, VK::Flag},
                                  {Keyword::Or, VK::Flag}};

bool isIntegral(double v) { return std::floor(v) == v && std::fabs(v) <= 9007199254740992.0; }

} // namespace

const char *keywordName(Keyword k) { return kKeywordNames[int(k)]; }

const char *colourName(int index) {
  for (const ColourRow &c : kColours)
    if (c.index == index) return c.word;
  return "?";
}

Parser::Parser(const SourceManager &sm, FileId file, DiagnosticsEngine &diags)
    : sm_(sm), file_(file), diags_(diags), errorsAtStart_(diags.errorCount()) {
  tokens_ = Lexer(sm, file, diags).lexAll();
}

const Token &Parser::peek() const { return pending_ ? *pending_ : tokens_[index_]; }

Token Parser::consume() {
  if (pending_) {
    Token t = *pending_;
    pending_.reset();
    lastEnd_ = t.endLoc();
    return t;
  }
  Token t = tokens_[index_];
  if (!t.is(TokenKind::EndOfFile)) ++index_;
  if (!t.isEndOfCommand()) lastEnd_ = t.endLoc();
  return t;
}

void Parser::skipLine() {
  pending_.reset();
  while (!tokens_[index_].isEndOfCommand()) ++index_;
}

Program Parser::parseProgram() {
  Program program;
  program.file = file_;
  program.endLoc = sm_.locFor(file_, uint32_t(sm_.bufferText(file_).size()));
  while (!peek().is(TokenKind::EndOfFile)) {
    if (peek().is(TokenKind::EndOfLine)) {
      consume();
      continue;
    }
    if (auto cmd = parseCommand()) program.commands.push_back(std::move(cmd));
    // Whatever a parse function left on its line is already reported.
    skipLine();
  }
  program.parseErrors = diags_.errorCount() - errorsAtStart_;
  return program;
}

//===----------------------------------------------------------------------===//
// Command dispatch: the one place Commands.def is matched.
//===----------------------------------------------------------------------===//

namespace {
struct CommandRow {
  CommandKind kind;
  const char *full;
  const char *shortForm;
};
const CommandRow kCommands[] = {
#define COMMAND(KIND, FULL, SHORT, PARSE) {CommandKind::KIND, FULL, SHORT},
#include "Commands.def"
};
struct AliasRow {
  const char *spelling;
  CommandKind kind;
};
const AliasRow kAliases[] = {
#define COMMAND(KIND, FULL, SHORT, PARSE)
#define COMMAND_ALIAS(SPELLING, KIND) {SPELLING, CommandKind::KIND},
#include "Commands.def"
};

const CommandRow *matchCommand(std::string_view word) {
  for (const AliasRow &a : kAliases)
    if (equalsIgnoreCase(word, a.spelling)) return &kCommands[int(a.kind)];
  for (const CommandRow &row : kCommands)
    if (word.size() >= std::strlen(row.shortForm) && isPrefixIgnoreCase(word, row.full)) return &row;
  return nullptr;
}
} // namespace

const char *commandName(CommandKind k) { return kCommands[int(k)].full; }

std::unique_ptr<Command> Parser::parseCommand() {
  Token word = peek();
  if (word.is(TokenKind::Invalid)) return nullptr; // the lexer reported it
  if (!word.is(TokenKind::Word)) {
    diags_.report(word.loc, diag::err_expected_command) << word.text << word.range();
    return nullptr;
  }
  const CommandRow *row = matchCommand(word.text);
  if (!row) {
    // Too short an abbreviation of exactly one command?
    std::vector<const CommandRow *> longer;
    for (const CommandRow &r : kCommands)
      if (isPrefixIgnoreCase(word.text, r.full)) longer.push_back(&r);
    if (longer.size() == 1) {
      diags_.report(word.loc, diag::err_abbreviation_too_short)
          << word.text << longer[0]->full << longer[0]->shortForm << word.range()
          << FixIt::replace(word.range(), longer[0]->full);
      return nullptr;
    }
    if (longer.size() > 1) {
      std::vector<std::string> names;
      for (const CommandRow *r : longer) names.emplace_back(r->full);
      diags_.report(word.loc, diag::err_ambiguous_command) << word.text << joinAlternatives(names) << word.range();
      return nullptr;
    }
    // A command glued to a number: CYC5000.
    for (const CommandRow &r : kCommands) {
      size_t n = std::strlen(r.full);
      if (word.text.size() > n && isPrefixIgnoreCase(word.text.substr(0, n), r.full)) {
        double v;
        std::string_view rest = word.text.substr(n);
        if (Lexer::parseNumber(rest, v)) {
          SourceLoc split = word.loc.advanced(uint32_t(n));
          diags_.report(split, diag::err_glued_command) << word.text.substr(0, n) << rest << word.range()
                                                        << FixIt::insert(split, " ");
          consume();
          Token value;
          value.kind = TokenKind::Number;
          value.loc = split;
          value.text = rest;
          value.number = v;
          pending_ = value;
          word.text = word.text.substr(0, n);
          row = &r;
          break;
        }
      }
    }
    if (!row) {
      std::vector<std::string_view> names;
      for (const CommandRow &r : kCommands) names.emplace_back(r.full);
      diags_.report(word.loc, diag::err_unknown_command) << word.text << word.range();
      std::string near = nearestSpelling(word.text, names);
      if (!near.empty())
        diags_.report(word.loc, diag::note_did_you_mean) << near << FixIt::replace(word.range(), near);
      return nullptr;
    }
  } else {
    consume();
  }

  lastEnd_ = word.endLoc();
  switch (row->kind) {
#define COMMAND(KIND, FULL, SHORT, PARSE)                                                                    \
  case CommandKind::KIND: return PARSE(word.range());
#include "Commands.def"
  }
  return nullptr;
}

//===----------------------------------------------------------------------===//
// Keys and values
//===----------------------------------------------------------------------===//

const KeySpec *Parser::resolveKey(const Token &tok, std::span<const KeySpec> specs, bool &ambiguous,
                                  std::string_view commandName) {
  ambiguous = false;
  for (const KeySpec &s : specs)
    if (equalsIgnoreCase(tok.text, kKeywordNames[int(s.key)])) return &s;
  std::vector<const KeySpec *> matches;
  for (const KeySpec &s : specs)
    if (isPrefixIgnoreCase(tok.text, kKeywordNames[int(s.key)])) matches.push_back(&s);
  if (matches.size() == 1) return matches[0];
  if (matches.size() > 1) {
    ambiguous = true;
    std::vector<std::string> names;
    for (const KeySpec *m : matches) names.emplace_back(kKeywordNames[int(m->key)]);
    diags_.report(tok.loc, diag::err_ambiguous_keyword) << tok.text << commandName << joinAlternatives(names)
                                                        << tok.range();
  }
  return nullptr;
}

const KeySpec *Parser::splitGluedKey(const Token &tok, std::span<const KeySpec> specs) {
  std::string_view text = tok.text;
  for (size_t i = text.size() - 1; i >= 1; --i) {
    std::string_view head = text.substr(0, i), rest = text.substr(i);
    double number = 0;
    bool restIsNumber = Lexer::parseNumber(rest, number);
    const KeySpec *exact = nullptr;
    std::vector<const KeySpec *> prefixed;
    for (const KeySpec &s : specs) {
      if (equalsIgnoreCase(head, kKeywordNames[int(s.key)])) exact = &s;
      else if (isPrefixIgnoreCase(head, kKeywordNames[int(s.key)])) prefixed.push_back(&s);
    }
    const KeySpec *spec = exact ? exact : (prefixed.size() == 1 && restIsNumber ? prefixed[0] : nullptr);
    if (!spec) continue;
    bool fits = false;
    switch (spec->kind) {
    case VK::Number:
    case VK::Integer:
    case VK::Point:
    case VK::TwoPoints:
    case VK::Interval:
    case VK::CoordInterval:
    case VK::OptionalNumber: fits = restIsNumber; break;
    case VK::Colour:
      fits = restIsNumber;
      for (const ColourRow &c : kColours) fits |= equalsIgnoreCase(rest, c.word);
      break;
    case VK::OnOff: fits = equalsIgnoreCase(rest, "on") || equalsIgnoreCase(rest, "off"); break;
    case VK::Name: fits = exact != nullptr; break;
    case VK::RadiusList:
    case VK::Flag: fits = false; break;
    }
    if (!fits) continue;
    SourceLoc split = tok.loc.advanced(uint32_t(i));
    diags_.report(split, diag::err_glued_keyword) << head << rest << tok.range() << FixIt::insert(split, " ");
    consume();
    Token value;
    value.kind = restIsNumber ? TokenKind::Number : TokenKind::Word;
    value.loc = split;
    value.text = rest;
    value.number = number;
    pending_ = value;
    return spec;
  }
  return nullptr;
}

void Parser::reportUnknownKey(const Token &tok, std::span<const KeySpec> specs, std::string_view commandName,
                              bool inRange) {
  std::string where = inRange ? std::string("RANGE of ") + std::string(commandName) : std::string(commandName);
  diags_.report(tok.loc, diag::err_unknown_keyword) << tok.text << where << tok.range();
  if (inRange) {
    for (const KeySpec &s : currentSpecs_)
      if (s.key != Keyword::Range && isPrefixIgnoreCase(tok.text, kKeywordNames[int(s.key)])) {
        diags_.report(tok.loc, diag::note_range_is_last) << commandName << tok.text;
        return;
      }
  }
  std::vector<std::string_view> names;
  for (const KeySpec &s : specs) names.emplace_back(kKeywordNames[int(s.key)]);
  std::string near = nearestSpelling(tok.text, names);
  if (!near.empty())
    diags_.report(tok.loc, diag::note_did_you_mean) << near << FixIt::replace(tok.range(), near);
  else
    diags_.report(tok.loc, diag::note_valid_keywords) << where << keyList(specs);
}

bool Parser::isKeyOfCurrentCommand(std::string_view word) const {
  for (const KeySpec &s : currentSpecs_)
    if (isPrefixIgnoreCase(word, kKeywordNames[int(s.key)])) return true;
  return false;
}

bool Parser::parseNumber(std::string_view what, const Token &keyTok, Num &out) {
  const Token &t = peek();
  switch (t.kind) {
  case TokenKind::Number:
    out = {t.number, t.range()};
    consume();
    return true;
  case TokenKind::EndOfLine:
  case TokenKind::EndOfFile:
    diags_.report(keyTok.loc, diag::err_missing_value) << what << "a number" << keyTok.range();
    break;
  case TokenKind::Expression:
    diags_.report(t.loc, diag::err_expression_not_allowed) << what << t.range();
    consume();
    break;
  case TokenKind::Invalid: break;
  case TokenKind::Word:
    diags_.report(t.loc, diag::err_expected_number) << what << t.text << t.range();
    if (!isKeyOfCurrentCommand(t.text)) consume();
    break;
  }
  if (currentCmd_) currentCmd_->hadParseError = true;
  return false;
}

bool Parser::parseInteger(std::string_view what, const Token &keyTok, Int &out) {
  Num n;
  if (!parseNumber(what, keyTok, n)) return false;
  if (!isIntegral(n.value)) {
    bool huge = std::floor(n.value) == n.value;
    diags_.report(n.range.begin, huge ? diag::err_integer_out_of_range : diag::err_expected_integer)
        << what << sm_.text(n.range) << n.range;
    if (currentCmd_) currentCmd_->hadParseError = true;
    return false;
  }
  out = {int64_t(n.value), n.range};
  return true;
}

bool Parser::parseCoord(std::string_view what, const Token &keyTok, Coord &out) {
  const Token &t = peek();
  if (t.is(TokenKind::Expression)) {
    Token e = consume();
    out.range = e.range();
    if (parseExpression(e, out)) return true;
    if (currentCmd_) currentCmd_->hadParseError = true;
    return false;
  }
  Num n;
  if (!parseNumber(what, keyTok, n)) return false;
  out.value = n.value;
  out.range = n.range;
  return true;
}

bool Parser::parsePoint(std::string_view what, const Token &keyTok, Point &out) {
  if (!parseNumber(what, keyTok, out.x)) return false;
  if (!parseNumber(what, keyTok, out.y)) return false;
  out.range = SourceRange::join(out.x.range, out.y.range);
  return true;
}

bool Parser::parseValue(const KeySpec &spec, const Token &keyTok, KeyValue &kv) {
  std::string what = kKeywordNames[int(spec.key)];
  bool ok = true;
  switch (spec.kind) {
  case VK::Number: {
    Num n;
    if ((ok = parseNumber(what, keyTok, n))) kv.nums.push_back(n);
    break;
  }
  case VK::Integer: {
    Int i;
    if ((ok = parseInteger(what, keyTok, i))) kv.nums.push_back({double(i.value), i.range});
    break;
  }
  case VK::Name: {
    const Token &t = peek();
    if (t.is(TokenKind::Word) || t.is(TokenKind::Number)) {
      kv.word = {std::string(t.text), t.range()};
      consume();
    } else {
      ok = false;
      if (t.isEndOfCommand())
        diags_.report(keyTok.loc, diag::err_missing_value) << what << "a name" << keyTok.range();
      else if (!t.is(TokenKind::Invalid)) {
        diags_.report(t.loc, diag::err_expected_name) << what << t.text << t.range();
        consume();
      }
    }
    break;
  }
  case VK::Colour: {
    const Token &t = peek();
    if (t.isEndOfCommand()) {
      diags_.report(keyTok.loc, diag::err_missing_value) << what << "a colour" << keyTok.range();
      ok = false;
      break;
    }
    if (t.is(TokenKind::Invalid)) {
      ok = false;
      break;
    }
    Token c = consume();
    ok = false;
    if (c.is(TokenKind::Number) && isIntegral(c.number) && c.number >= 0 && c.number <= 9) {
      kv.colour = {int(c.number), c.range()};
      ok = true;
    } else {
      for (const ColourRow &row : kColours)
        if (equalsIgnoreCase(c.text, row.word)) {
          kv.colour = {row.index, c.range()};
          ok = true;
        }
    }
    if (!ok) {
      diags_.report(c.loc, diag::err_unknown_colour) << c.text << c.range();
      std::vector<std::string_view> words;
      for (const ColourRow &row : kColours) words.emplace_back(row.word);
      std::string near = nearestSpelling(c.text, words);
      if (!near.empty()) diags_.report(c.loc, diag::note_did_you_mean) << near << FixIt::replace(c.range(), near);
      else diags_.report(c.loc, diag::note_colour_list);
    }
    break;
  }
  case VK::OnOff: {
    const Token &t = peek();
    if (t.isEndOfCommand()) {
      diags_.report(keyTok.loc, diag::err_missing_value) << what << "on or off" << keyTok.range();
      ok = false;
    } else if (t.is(TokenKind::Invalid)) {
      ok = false;
    } else {
      Token w = consume();
      if (equalsIgnoreCase(w.text, "on")) kv.onOff = OnOff::On;
      else if (equalsIgnoreCase(w.text, "off")) kv.onOff = OnOff::Off;
      else {
        diags_.report(w.loc, diag::err_expected_on_off) << what << w.text << w.range();
        ok = false;
      }
      kv.range = w.range();
    }
    break;
  }
  // Multi-part values read every part even after a bad one, so that one bad
  // number does not make its neighbour look like an extra value.
  case VK::Point: {
    Point p;
    if ((ok = parsePoint(what, keyTok, p))) kv.nums = {p.x, p.y};
    break;
  }
  case VK::TwoPoints: {
    Point a, b;
    bool first = parsePoint(what, keyTok, a);
    bool second = !atEndOfCommand() && parsePoint(what, keyTok, b);
    if ((ok = first && second)) kv.nums = {a.x, a.y, b.x, b.y};
    else if (first && !second && atEndOfCommand() && !currentCmd_->hadParseError) {
      diags_.report(keyTok.loc, diag::err_missing_value) << what << describe(spec.kind) << keyTok.range();
      currentCmd_->hadParseError = true;
    }
    break;
  }
  case VK::Interval: {
    Num a, b;
    bool first = parseNumber(what, keyTok, a);
    bool second = (first || !atEndOfCommand()) && parseNumber(what, keyTok, b);
    if ((ok = first && second)) kv.nums = {a, b};
    break;
  }
  case VK::CoordInterval: {
    Coord a, b;
    bool first = parseCoord(what, keyTok, a);
    bool second = (first || !atEndOfCommand()) && parseCoord(what, keyTok, b);
    if ((ok = first && second)) kv.coords = {a, b};
    break;
  }
  case VK::RadiusList: {
    const Token &t = peek();
    if (t.is(TokenKind::Word) && isPrefixIgnoreCase(t.text, "DISCRETE")) {
      consume();
    } else if (t.is(TokenKind::Number)) {
      diags_.report(t.loc, diag::err_expected_discrete) << keyTok.range() << FixIt::insert(t.loc, "DISCRETE ");
      if (currentCmd_) currentCmd_->hadParseError = true;
    } else {
      if (t.isEndOfCommand())
        diags_.report(keyTok.loc, diag::err_missing_value) << what << "DISCRETE and one or more radii" << keyTok.range();
      else if (!t.is(TokenKind::Invalid))
        diags_.report(t.loc, diag::err_expected_discrete) << t.range();
      ok = false;
      break;
    }
    while (peek().is(TokenKind::Number)) {
      Token r = consume();
      kv.nums.push_back({r.number, r.range()});
    }
    if (kv.nums.empty()) {
      const Token &n = peek();
      if (n.isEndOfCommand())
        diags_.report(keyTok.loc, diag::err_missing_value) << "DISCRETE" << "one or more radii" << keyTok.range();
      else if (!n.is(TokenKind::Invalid))
        diags_.report(n.loc, diag::err_expected_number) << "DISCRETE" << n.text << n.range();
      ok = false;
    }
    break;
  }
  case VK::Flag: break;
  case VK::OptionalNumber:
    if (peek().is(TokenKind::Number)) {
      Token n = consume();
      kv.nums.push_back({n.number, n.range()});
    }
    break;
  }
  if (!ok && currentCmd_) currentCmd_->hadParseError = true;
  kv.hasValue = ok;
  kv.range = SourceRange(keyTok.loc, lastEnd_);
  return ok;
}

bool Parser::parseKeys(Command &cmd, std::span<const KeySpec> specs, std::vector<KeyValue> &out,
                       std::optional<RangeExpr> *range) {
  currentCmd_ = &cmd;
  currentSpecs_ = specs;
  std::string name = commandName(cmd.kind);
  while (!atEndOfCommand()) {
    const Token &t = peek();
    if (t.is(TokenKind::Invalid)) {
      cmd.hadParseError = true;
      skipLine();
      return false;
    }
    if (!t.is(TokenKind::Word)) {
      // A value where a keyword should be: an extra value after the last key.
      std::string after = out.empty() ? name : std::string(sm_.text(out.back().range));
      diags_.report(t.loc, diag::err_extra_value) << t.text << after << t.range();
      if (!out.empty()) {
        const KeySpec *last = nullptr;
        for (const KeySpec &s : specs)
          if (s.key == out.back().key) last = &s;
        if (last) diags_.report(t.loc, diag::note_takes) << kKeywordNames[int(last->key)] << describe(last->kind);
      }
      cmd.hadParseError = true;
      consume();
      continue;
    }
    bool ambiguous = false;
    Token keyTok = t;
    const KeySpec *spec = resolveKey(t, specs, ambiguous, name);
    if (ambiguous) {
      cmd.hadParseError = true;
      skipLine();
      return false;
    }
    if (spec) {
      consume();
    } else {
      SourceLoc at = t.loc;
      std::string_view whole = t.text;
      spec = splitGluedKey(t, specs);
      if (!spec && !range && equalsIgnoreCase(t.text, "RANGE")) {
        diags_.report(t.loc, diag::err_range_not_allowed) << name << t.range();
        cmd.hadParseError = true;
        skipLine();
        return false;
      }
      if (!spec) {
        reportUnknownKey(t, specs, name, false);
        cmd.hadParseError = true;
        skipLine();
        return false;
      }
      keyTok.loc = at;
      keyTok.text = whole.substr(0, size_t(peek().loc.raw() - at.raw()));
      cmd.hadParseError = true; // recovered as if split, but the line is wrong
    }
    if (spec->key == Keyword::Range) {
      if (!range) {
        diags_.report(keyTok.loc, diag::err_range_not_allowed) << name << keyTok.range();
        cmd.hadParseError = true;
        skipLine();
        return false;
      }
      return parseRange(cmd, keyTok, *range);
    }
    for (const KeyValue &prev : out)
      if (prev.key == spec->key) {
        diags_.report(keyTok.loc, diag::err_duplicate_key) << kKeywordNames[int(spec->key)] << name << keyTok.range();
        diags_.report(prev.keyRange.begin, diag::note_first_given_here) << prev.keyRange;
        cmd.hadParseError = true;
        break;
      }
    KeyValue kv;
    kv.key = spec->key;
    kv.keyRange = keyTok.range();
    parseValue(*spec, keyTok, kv);
    out.push_back(std::move(kv));
  }
  return true;
}

//===----------------------------------------------------------------------===//
// Expressions:  expr := term (('+'|'-') term)* ; term := unary (('*'|'/') unary)* ;
//               unary := ('+'|'-') unary | number | '{' name '}'
//===----------------------------------------------------------------------===//

namespace {
class ExprReader {
public:
  ExprReader(std::string_view text) : s_(text) {}
  bool read(std::vector<ExprOp> &code) {
    if (!expr(code)) return false;
    if (pos_ != s_.size()) return fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return true;
  }
  size_t pos_ = 0;
  std::string error;
  std::string unknownName;

private:
  bool fail(std::string why) {
    if (error.empty()) error = std::move(why);
    return false;
  }
  bool expr(std::vector<ExprOp> &code) {
    if (!term(code)) return false;
    while (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) {
      char op = s_[pos_++];
      if (!term(code)) return false;
      code.push_back({op == '+' ? ExprOp::Add : ExprOp::Sub, 0});
    }
    return true;
  }
  bool term(std::vector<ExprOp> &code) {
    if (!unary(code)) return false;
    while (pos_ < s_.size() && (s_[pos_] == '*' || s_[pos_] == '/')) {
      char op = s_[pos_++];
      if (!unary(code)) return false;
      code.push_back({op == '*' ? ExprOp::Mul : ExprOp::Div, 0});
    }
    return true;
  }
  bool unary(std::vector<ExprOp> &code) {
    if (depth_ > 64) return fail("too many signs");
    if (pos_ < s_.size() && (s_[pos_] == '-' || s_[pos_] == '+')) {
      char op = s_[pos_++];
      ++depth_;
      bool ok = unary(code);
      --depth_;
      if (!ok) return false;
      if (op == '-') code.push_back({ExprOp::Negate, 0});
      return true;
    }
    return primary(code);
  }
  bool primary(std::vector<ExprOp> &code) {
    if (pos_ >= s_.size()) return fail("a number or {name} is missing at the end");
    if (s_[pos_] == '{') {
      size_t close = s_.find('}', pos_);
      if (close == std::string_view::npos) return fail("'{' is not closed by '}'");
      std::string_view name = s_.substr(pos_ + 1, close - pos_ - 1);
      ExprOp op;
      if (equalsIgnoreCase(name, "left")) op.kind = ExprOp::Left;
      else if (equalsIgnoreCase(name, "right")) op.kind = ExprOp::Right;
      else if (equalsIgnoreCase(name, "bottom")) op.kind = ExprOp::Bottom;
      else if (equalsIgnoreCase(name, "top")) op.kind = ExprOp::Top;
      else {
        unknownName = std::string(name);
        return false;
      }
      pos_ = close + 1;
      code.push_back(op);
      return true;
    }
    size_t start = pos_;
    while (pos_ < s_.size() && ((s_[pos_] >= '0' && s_[pos_] <= '9') || s_[pos_] == '.')) ++pos_;
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      size_t save = pos_++;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      if (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') {
        while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
      } else {
        pos_ = save;
      }
    }
    double v = 0;
    if (pos_ == start) return fail("expected a number or {name} at '" + std::string(1, s_[pos_]) + "'");
    if (!Lexer::parseNumber(s_.substr(start, pos_ - start), v)) {
      pos_ = start;
      return fail("'" + std::string(s_.substr(start, pos_ - start)) + "' is not a number");
    }
    code.push_back({ExprOp::Number, v});
    return true;
  }
  std::string_view s_;
  int depth_ = 0;
};
} // namespace

bool Coord::dependsOnTop() const {
  for (const ExprOp &op : expr)
    if (op.kind == ExprOp::Top) return true;
  return false;
}

bool Parser::parseExpression(const Token &tok, Coord &out) {
  ExprReader reader(tok.text);
  std::vector<ExprOp> code;
  if (reader.read(code)) {
    out.expr = std::move(code);
    if (out.expr.size() == 1 && out.expr[0].kind == ExprOp::Number) {
      out.value = out.expr[0].value;
      out.expr.clear();
    }
    return true;
  }
  SourceLoc at = tok.loc.advanced(uint32_t(std::min(reader.pos_, tok.text.size())));
  if (!reader.unknownName.empty()) {
    diags_.report(at, diag::err_unknown_expression_name) << reader.unknownName << tok.range();
    diags_.report(at, diag::note_expression_names);
  } else {
    diags_.report(at, diag::err_bad_expression) << tok.text << reader.error << tok.range();
  }
  return false;
}

//===----------------------------------------------------------------------===//
// RANGE := term (('AND' | 'OR') term)*
// term  := X (a b) [Y (c d)] | Y (c d) [X (a b)] | P4 (x y) x4 | ELLIPSE (x0 y0) a b | GROUP name
//===----------------------------------------------------------------------===//

bool Parser::parseRangeTerm(Command &cmd, RangeTerm &term) {
  std::string where = std::string("RANGE of ") + commandName(cmd.kind);
  const Token &t = peek();
  if (t.is(TokenKind::Invalid)) {
    cmd.hadParseError = true;
    return false;
  }
  if (!t.is(TokenKind::Word)) {
    diags_.report(t.loc, diag::err_extra_value) << t.text << "RANGE term" << t.range();
    cmd.hadParseError = true;
    return false;
  }
  bool ambiguous = false;
  const KeySpec *spec = resolveKey(t, kRangeKeys, ambiguous, where);
  if (!spec || spec->key == Keyword::And || spec->key == Keyword::Or) {
    if (!ambiguous) reportUnknownKey(t, std::span<const KeySpec>(kRangeKeys, 5), commandName(cmd.kind), true);
    cmd.hadParseError = true;
    return false;
  }
  Token keyTok = consume();
  term.range.begin = keyTok.loc;
  switch (spec->key) {
  case Keyword::X:
  case Keyword::Y: {
    term.kind = RangeTerm::Rect;
    Keyword axis = spec->key;
    for (int i = 0; i < 2; ++i) {
      KeyValue kv;
      if (!parseValue(kRangeKeys[axis == Keyword::X ? 0 : 1], keyTok, kv)) return false;
      (axis == Keyword::X ? term.x : term.y) = IntervalExpr{kv.coords[0], kv.coords[1], kv.range};
      const Token &n = peek();
      if (i == 1 || !n.is(TokenKind::Word)) break;
      bool otherAmb = false;
      const KeySpec *other = resolveKey(n, std::span<const KeySpec>(kRangeKeys, 2), otherAmb, where);
      if (!other) break;
      if (other->key == axis) {
        diags_.report(n.loc, diag::err_duplicate_key) << kKeywordNames[int(axis)] << "RANGE" << n.range();
        diags_.report(keyTok.loc, diag::note_first_given_here) << keyTok.range();
        cmd.hadParseError = true;
        return false;
      }
      keyTok = consume();
      axis = other->key;
    }
    break;
  }
  case Keyword::P4:
    term.kind = RangeTerm::P4;
    for (Point &p : term.corners)
      if (!parsePoint("P4", keyTok, p)) return false;
    break;
  case Keyword::Ellipse:
    term.kind = RangeTerm::Ellipse;
    if (!parsePoint("ELLIPSE", keyTok, term.centre) || !parseNumber("ELLIPSE", keyTok, term.a) ||
        !parseNumber("ELLIPSE", keyTok, term.b))
      return false;
    break;
  case Keyword::Group: {
    term.kind = RangeTerm::Group;
    KeyValue kv;
    if (!parseValue(*spec, keyTok, kv)) return false;
    term.group = kv.word;
    break;
  }
  default: break;
  }
  term.range.end = lastEnd_;
  return true;
}

bool Parser::parseRange(Command &cmd, const Token &rangeTok, std::optional<RangeExpr> &out) {
  RangeExpr r;
  r.range.begin = rangeTok.loc;
  if (atEndOfCommand()) {
    diags_.report(rangeTok.loc, diag::err_empty_range) << rangeTok.range();
    cmd.hadParseError = true;
    return false;
  }
  std::string where = std::string("RANGE of ") + commandName(cmd.kind);
  for (;;) {
    RangeTerm term;
    if (!parseRangeTerm(cmd, term)) {
      skipLine();
      return false;
    }
    r.terms.push_back(std::move(term));
    if (atEndOfCommand()) break;
    const Token &t = peek();
    bool ambiguous = false;
    const KeySpec *spec = t.is(TokenKind::Word) ? resolveKey(t, kRangeKeys, ambiguous, where) : nullptr;
    if (spec && (spec->key == Keyword::And || spec->key == Keyword::Or)) {
      Token op = consume();
      r.ops.push_back(spec->key == Keyword::And ? RangeOp::And : RangeOp::Or);
      if (atEndOfCommand()) {
        diags_.report(op.loc, diag::err_range_trailing_operator) << op.text << op.range();
        cmd.hadParseError = true;
        return false;
      }
      continue;
    }
    if (spec) {
      diags_.report(t.loc, diag::err_range_missing_operator) << t.text << t.range();
    } else if (!ambiguous && t.is(TokenKind::Word)) {
      reportUnknownKey(t, std::span<const KeySpec>(kRangeKeys), commandName(cmd.kind), true);
    } else if (!ambiguous && !t.is(TokenKind::Invalid)) {
      diags_.report(t.loc, diag::err_extra_value) << t.text << sm_.text(r.terms.back().range) << t.range();
    }
    cmd.hadParseError = true;
    skipLine();
    return false;
  }
  r.range.end = lastEnd_;
  out = std::move(r);
  return true;
}

//===----------------------------------------------------------------------===//
// Helpers for the command parsers
//===----------------------------------------------------------------------===//

namespace {
template <class T> const T *findKey(const std::vector<T> &kvs, Keyword k) {
  const T *found = nullptr;
  for (const T &kv : kvs)
    if (kv.key == k && kv.hasValue) found = &kv; // the last one wins (duplicates are reported)
  return found;
}
} // namespace

#define KV_NUM(FIELD, KEY)                                                                                   \
  if (auto *kv = findKey(keys, Keyword::KEY)) cmd->FIELD = kv->nums[0]
#define KV_INT(FIELD, KEY)                                                                                   \
  if (auto *kv = findKey(keys, Keyword::KEY)) cmd->FIELD = Int{int64_t(kv->nums[0].value), kv->nums[0].range}
#define KV_FLAG(FIELD, KEY)                                                                                  \
  if (auto *kv = findKey(keys, Keyword::KEY)) cmd->FIELD = Flag{kv->keyRange}
#define KV_COLOUR(FIELD)                                                                                     \
  if (auto *kv = findKey(keys, Keyword::Color)) cmd->FIELD = kv->colour
#define KV_WORD(FIELD, KEY)                                                                                  \
  if (auto *kv = findKey(keys, Keyword::KEY)) cmd->FIELD = kv->word
#define KV_POINT(FIELD, KEY)                                                                                 \
  if (auto *kv = findKey(keys, Keyword::KEY))                                                               \
  cmd->FIELD = Point{kv->nums[0], kv->nums[1], SourceRange::join(kv->nums[0].range, kv->nums[1].range)}
#define KV_INTERVAL(FIELD, KEY)                                                                              \
  if (auto *kv = findKey(keys, Keyword::KEY)) {                                                              \
    IntervalExpr iv;                                                                                             \
    if (!kv->coords.empty()) iv = IntervalExpr{kv->coords[0], kv->coords[1], kv->range};                         \
    else iv = IntervalExpr{Coord{kv->nums[0].value, {}, kv->nums[0].range}, Coord{kv->nums[1].value, {}, kv->nums[1].range}, kv->range}; \
    cmd->FIELD = iv;                                                                                         \
  }

void Parser::requireKey(Command &cmd, bool present, std::string_view what) {
  if (present || cmd.hadParseError) return;
  diags_.report(cmd.nameRange.begin, diag::err_missing_key) << commandName(cmd.kind) << what << cmd.nameRange;
  cmd.hadParseError = true;
}

bool Parser::expectEndOfCommand(Command &cmd, std::string_view after, std::string_view takes) {
  if (atEndOfCommand()) return true;
  const Token &t = peek();
  if (!t.is(TokenKind::Invalid)) {
    diags_.report(t.loc, diag::err_extra_value) << t.text << after << t.range();
    diags_.report(t.loc, diag::note_takes) << commandName(cmd.kind) << takes;
  }
  cmd.hadParseError = true;
  skipLine();
  return false;
}

void Parser::finish(Command &cmd) {
  cmd.range = SourceRange(cmd.nameRange.begin, lastEnd_);
  currentCmd_ = nullptr;
  currentSpecs_ = {};
}

template <class T> static std::unique_ptr<T> makeNode(SourceRange nameRange) {
  auto node = std::make_unique<T>();
  node->nameRange = nameRange;
  return node;
}

Token Parser::nameToken(const Command &cmd) const {
  Token t;
  t.kind = TokenKind::Word;
  t.loc = cmd.nameRange.begin;
  t.text = sm_.text(cmd.nameRange);
  return t;
}

bool Parser::parseFileName(Command &cmd, std::optional<Word> &out) {
  const Token &t = peek();
  if (t.isEndOfCommand()) {
    diags_.report(cmd.nameRange.begin, diag::err_missing_value) << commandName(cmd.kind) << "a file name"
                                                                << cmd.nameRange;
    cmd.hadParseError = true;
    return false;
  }
  if (t.is(TokenKind::Invalid)) {
    cmd.hadParseError = true;
    return false;
  }
  Token f = consume();
  out = Word{std::string(f.text), f.range()};
  return true;
}

//===----------------------------------------------------------------------===//
// The commands, in Commands.def order
//===----------------------------------------------------------------------===//

/// start := 'START'
std::unique_ptr<Command> Parser::parseStart(SourceRange nameRange) {
  auto cmd = makeNode<StartCmd>(nameRange);
  expectEndOfCommand(*cmd, "START", "no arguments");
  finish(*cmd);
  return cmd;
}

/// A command that takes one file name and nothing else.
template <class T> std::unique_ptr<Command> Parser::parseFileCommand(SourceRange nameRange) {
  auto cmd = makeNode<T>(nameRange);
  if (parseFileName(*cmd, cmd->file)) expectEndOfCommand(*cmd, cmd->file->text, "one file name");
  finish(*cmd);
  return cmd;
}

/// restore := 'RES[TORE]' file
std::unique_ptr<Command> Parser::parseRestore(SourceRange nameRange) { return parseFileCommand<RestoreCmd>(nameRange); }

/// load := 'LOA[D]' file ['SCALE' <f>] ['X' <f> <f>] ['Y' <f> <f>]
std::unique_ptr<Command> Parser::parseLoad(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {
      {Keyword::Scale, VK::Number}, {Keyword::X, VK::Interval}, {Keyword::Y, VK::Interval}};
  auto cmd = makeNode<LoadCmd>(nameRange);
  currentCmd_ = cmd.get();
  if (parseFileName(*cmd, cmd->file)) {
    std::vector<KeyValue> keys;
    parseKeys(*cmd, specs, keys, nullptr);
    KV_NUM(scale, Scale);
    KV_INTERVAL(x, X);
    KV_INTERVAL(y, Y);
  }
  finish(*cmd);
  return cmd;
}

/// box := 'BOX' 'LEFT' <f> 'RIGHT' <f> 'BOTTOM' <f> 'HEIGHT' <f> ['KN' <f>] ['KS' <f>] ['FRIC' <f>]
std::unique_ptr<Command> Parser::parseBox(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::Left, VK::Number},   {Keyword::Right, VK::Number},
                                      {Keyword::Bottom, VK::Number}, {Keyword::Height, VK::Number},
                                      {Keyword::Kn, VK::Number},     {Keyword::Ks, VK::Number},
                                      {Keyword::Fric, VK::Number}};
  auto cmd = makeNode<BoxCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, nullptr);
  KV_NUM(left, Left);
  KV_NUM(right, Right);
  KV_NUM(bottom, Bottom);
  KV_NUM(height, Height);
  KV_NUM(kn, Kn);
  KV_NUM(ks, Ks);
  KV_NUM(fric, Fric);
  requireKey(*cmd, cmd->left.has_value(), "LEFT <f>");
  requireKey(*cmd, cmd->right.has_value(), "RIGHT <f>");
  requireKey(*cmd, cmd->bottom.has_value(), "BOTTOM <f>");
  requireKey(*cmd, cmd->height.has_value(), "HEIGHT <f>");
  finish(*cmd);
  return cmd;
}

/// wall := 'WAL[L]' 'ID' <i> 'NODES' (x1 y1) (x2 y2) ['KN' <f>] ['KS' <f>] ['FRIC' <f>] ['COLOR' <c>]
///       | 'WAL[L]' 'ID' <i> ['XV' <f>] ['YV' <f>] ['FRIC' <f>] ['KN' <f>] ['KS' <f>] ['COLOR' <c>]
std::unique_ptr<Command> Parser::parseWall(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::Id, VK::Integer}, {Keyword::Nodes, VK::TwoPoints},
                                      {Keyword::Kn, VK::Number},  {Keyword::Ks, VK::Number},
                                      {Keyword::Fric, VK::Number}, {Keyword::Color, VK::Colour},
                                      {Keyword::Xv, VK::Number},  {Keyword::Yv, VK::Number}};
  auto cmd = makeNode<WallCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, nullptr);
  KV_INT(id, Id);
  if (auto *kv = findKey(keys, Keyword::Nodes)) {
    const auto &n = kv->nums;
    cmd->nodes = std::array<Point, 2>{Point{n[0], n[1], SourceRange::join(n[0].range, n[1].range)},
                                      Point{n[2], n[3], SourceRange::join(n[2].range, n[3].range)}};
    cmd->nodesRange = kv->range;
  }
  KV_NUM(kn, Kn);
  KV_NUM(ks, Ks);
  KV_NUM(fric, Fric);
  KV_COLOUR(colour);
  KV_NUM(xv, Xv);
  KV_NUM(yv, Yv);
  requireKey(*cmd, cmd->id.has_value(), "ID <i>");
  finish(*cmd);
  return cmd;
}

/// ball := 'BAL[L]' 'ID' <i> 'X' <f> 'Y' <f> 'RAD' <f> ['COLOR' <c>] ['GROUP' <s>]
std::unique_ptr<Command> Parser::parseBall(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::Id, VK::Integer}, {Keyword::X, VK::Number},
                                      {Keyword::Y, VK::Number},   {Keyword::Rad, VK::Number},
                                      {Keyword::Color, VK::Colour}, {Keyword::Group, VK::Name}};
  auto cmd = makeNode<BallCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, nullptr);
  KV_INT(id, Id);
  KV_NUM(x, X);
  KV_NUM(y, Y);
  KV_NUM(rad, Rad);
  KV_COLOUR(colour);
  KV_WORD(group, Group);
  requireKey(*cmd, cmd->id.has_value(), "ID <i>");
  requireKey(*cmd, cmd->x.has_value(), "X <f>");
  requireKey(*cmd, cmd->y.has_value(), "Y <f>");
  requireKey(*cmd, cmd->rad.has_value(), "RAD <f>");
  finish(*cmd);
  return cmd;
}

/// gen := 'GEN' 'NUM' <i> 'RAD' 'DISCRETE' <f>... 'X' (a b) 'Y' (c d) ['COLOR' <c>] ['GROUP' <s>]
std::unique_ptr<Command> Parser::parseGen(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::Num, VK::Integer},      {Keyword::Rad, VK::RadiusList},
                                      {Keyword::X, VK::CoordInterval},  {Keyword::Y, VK::CoordInterval},
                                      {Keyword::Color, VK::Colour},     {Keyword::Group, VK::Name}};
  auto cmd = makeNode<GenCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, nullptr);
  KV_INT(num, Num);
  if (auto *kv = findKey(keys, Keyword::Rad)) {
    cmd->radii = kv->nums;
    cmd->radRange = kv->range;
  }
  KV_INTERVAL(x, X);
  KV_INTERVAL(y, Y);
  KV_COLOUR(colour);
  KV_WORD(group, Group);
  requireKey(*cmd, cmd->num.has_value(), "NUM <i>");
  requireKey(*cmd, !cmd->radii.empty(), "RAD DISCRETE <f>...");
  requireKey(*cmd, cmd->x.has_value(), "X (<f> <f>)");
  requireKey(*cmd, cmd->y.has_value(), "Y (<f> <f>)");
  finish(*cmd);
  return cmd;
}

/// gline := 'GLI[NE]' 'P1' (x y) 'P2' (x y) 'RAD' <f> ['KN' <f>] ['KS' <f>] ['FRIC' <f>]
///          ['COLOR' <c>] ['GROUP' <s>] ['CRATIO' <f>]
std::unique_ptr<Command> Parser::parseGline(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::P1, VK::Point},     {Keyword::P2, VK::Point},
                                      {Keyword::Rad, VK::Number},   {Keyword::Kn, VK::Number},
                                      {Keyword::Ks, VK::Number},    {Keyword::Fric, VK::Number},
                                      {Keyword::Color, VK::Colour}, {Keyword::Group, VK::Name},
                                      {Keyword::Cratio, VK::Number}};
  auto cmd = makeNode<GlineCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, nullptr);
  KV_POINT(p1, P1);
  KV_POINT(p2, P2);
  KV_NUM(rad, Rad);
  KV_NUM(kn, Kn);
  KV_NUM(ks, Ks);
  KV_NUM(fric, Fric);
  KV_COLOUR(colour);
  KV_WORD(group, Group);
  KV_NUM(cratio, Cratio);
  requireKey(*cmd, cmd->p1.has_value(), "P1 (<f> <f>)");
  requireKey(*cmd, cmd->p2.has_value(), "P2 (<f> <f>)");
  requireKey(*cmd, cmd->rad.has_value(), "RAD <f>");
  finish(*cmd);
  return cmd;
}

/// del := 'DEL' 'RANGE' range
std::unique_ptr<Command> Parser::parseDel(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::Range, VK::Flag}};
  auto cmd = makeNode<DelCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, &cmd->selection);
  requireKey(*cmd, cmd->selection.has_value(), "RANGE ... (to delete every particle, give a range that covers them)");
  finish(*cmd);
  return cmd;
}

/// exp := 'EXP[XYR]' file ['GROUP'] ['RANGE' range]
std::unique_ptr<Command> Parser::parseExp(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::Group, VK::Flag}, {Keyword::Range, VK::Flag}};
  auto cmd = makeNode<ExpCmd>(nameRange);
  currentCmd_ = cmd.get();
  if (parseFileName(*cmd, cmd->file)) {
    std::vector<KeyValue> keys;
    parseKeys(*cmd, specs, keys, &cmd->selection);
    KV_FLAG(withGroup, Group);
  }
  finish(*cmd);
  return cmd;
}

/// save := 'SAV[E]' file
std::unique_ptr<Command> Parser::parseSave(SourceRange nameRange) { return parseFileCommand<SaveCmd>(nameRange); }

/// set := 'SET' (key value)+   key := DT GRAVITY DISK STEPBAR SAVE PRINT PS VTK SEED FRAC
std::unique_ptr<Command> Parser::parseSet(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::Dt, VK::Number},       {Keyword::Gravity, VK::Point},
                                      {Keyword::Disk, VK::OnOff},      {Keyword::Stepbar, VK::Integer},
                                      {Keyword::Save, VK::Integer},    {Keyword::Print, VK::Integer},
                                      {Keyword::Ps, VK::Integer},      {Keyword::Vtk, VK::Integer},
                                      {Keyword::Seed, VK::Integer},    {Keyword::Frac, VK::Number}};
  auto cmd = makeNode<SetCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, nullptr);
  KV_NUM(dt, Dt);
  KV_NUM(frac, Frac);
  KV_POINT(gravity, Gravity);
  if (auto *kv = findKey(keys, Keyword::Disk)) {
    cmd->disk = kv->onOff;
    cmd->diskRange = kv->range;
  }
  KV_INT(stepbar, Stepbar);
  KV_INT(save, Save);
  KV_INT(print, Print);
  KV_INT(ps, Ps);
  KV_INT(vtk, Vtk);
  KV_INT(seed, Seed);
  requireKey(*cmd, !keys.empty(), "a key and its value: DT, GRAVITY, DISK, STEPBAR, SAVE, PRINT, PS, VTK, SEED or FRAC");
  finish(*cmd);
  return cmd;
}

/// prop := 'PRO[P]' (key value)+ ['RANGE' range]     (LANGUAGE.md §5)
std::unique_ptr<Command> Parser::parseProp(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {
      {Keyword::Density, VK::Number},   {Keyword::Fric, VK::Number},      {Keyword::Shear, VK::Number},
      {Keyword::Poiss, VK::Number},     {Keyword::Damp, VK::Number},      {Keyword::Hertz, VK::Flag},
      {Keyword::Kn, VK::Number},        {Keyword::Ks, VK::Number},        {Keyword::Ebmod, VK::Number},
      {Keyword::Gbmod, VK::Number},     {Keyword::Tstrength, VK::Number}, {Keyword::Sstrength, VK::Number},
      {Keyword::Tolerate, VK::OptionalNumber}, {Keyword::Rext, VK::Number}, {Keyword::NBond, VK::Number},
      {Keyword::SBond, VK::Number},     {Keyword::Color, VK::Colour},     {Keyword::Group, VK::Name},
      {Keyword::Xv, VK::Number},        {Keyword::Yv, VK::Number},        {Keyword::Spin, VK::Number},
      {Keyword::Range, VK::Flag}};
  auto cmd = makeNode<PropCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, &cmd->selection);
  KV_NUM(density, Density);
  KV_NUM(fric, Fric);
  KV_NUM(shear, Shear);
  KV_NUM(poiss, Poiss);
  KV_NUM(damp, Damp);
  KV_FLAG(hertz, Hertz);
  KV_NUM(kn, Kn);
  KV_NUM(ks, Ks);
  KV_NUM(ebmod, Ebmod);
  KV_NUM(gbmod, Gbmod);
  KV_NUM(tstrength, Tstrength);
  KV_NUM(sstrength, Sstrength);
  if (auto *kv = findKey(keys, Keyword::Tolerate)) {
    OptionalNum t;
    t.range = kv->keyRange;
    if (!kv->nums.empty()) t.value = kv->nums[0];
    cmd->tolerate = t;
  }
  KV_NUM(rext, Rext);
  KV_NUM(nBond, NBond);
  KV_NUM(sBond, SBond);
  KV_COLOUR(colour);
  KV_WORD(group, Group);
  KV_NUM(xv, Xv);
  KV_NUM(yv, Yv);
  KV_NUM(spin, Spin);
  requireKey(*cmd, !keys.empty(), "at least one property (DENSITY, FRIC, COLOR, GROUP, ...)");
  finish(*cmd);
  return cmd;
}

/// bond := 'BON[D]' 'BREAK' ['RANGE' range]
std::unique_ptr<Command> Parser::parseBond(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::Break, VK::Flag}, {Keyword::Range, VK::Flag}};
  auto cmd = makeNode<BondCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, &cmd->selection);
  KV_FLAG(breakWord, Break);
  requireKey(*cmd, cmd->breakWord.has_value(), "BREAK");
  finish(*cmd);
  return cmd;
}

namespace {
constexpr KeySpec kFixitySpecs[] = {
    {Keyword::X, VK::Flag}, {Keyword::Y, VK::Flag}, {Keyword::Spin, VK::Flag}, {Keyword::Range, VK::Flag}};
}

/// The FIX and FREE grammar: [X] [Y] [SPIN] [RANGE range], at least one of the three.
template <class T> std::unique_ptr<Command> Parser::parseFixity(SourceRange nameRange) {
  auto cmd = makeNode<T>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, kFixitySpecs, keys, &cmd->selection);
  KV_FLAG(x, X);
  KV_FLAG(y, Y);
  KV_FLAG(spin, Spin);
  requireKey(*cmd, cmd->x || cmd->y || cmd->spin, "at least one of X, Y, SPIN");
  finish(*cmd);
  return cmd;
}

/// fix := 'FIX' ['X'] ['Y'] ['SPIN'] ['RANGE' range]
std::unique_ptr<Command> Parser::parseFix(SourceRange nameRange) { return parseFixity<FixCmd>(nameRange); }

/// free := 'FREE' ['X'] ['Y'] ['SPIN'] ['RANGE' range]
std::unique_ptr<Command> Parser::parseFree(SourceRange nameRange) { return parseFixity<FreeCmd>(nameRange); }

/// ini := 'INI[T]' ['XV' <f>] ['YV' <f>] ['SPIN' <f>] ['RANGE' range]
std::unique_ptr<Command> Parser::parseIni(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::Xv, VK::Number}, {Keyword::Yv, VK::Number},
                                      {Keyword::Spin, VK::Number}, {Keyword::Range, VK::Flag}};
  auto cmd = makeNode<IniCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, &cmd->selection);
  KV_NUM(xv, Xv);
  KV_NUM(yv, Yv);
  KV_NUM(spin, Spin);
  requireKey(*cmd, cmd->xv || cmd->yv || cmd->spin, "at least one of XV, YV, SPIN");
  finish(*cmd);
  return cmd;
}

/// cyc := 'CYC' <i>
std::unique_ptr<Command> Parser::parseCyc(SourceRange nameRange) {
  auto cmd = makeNode<CycCmd>(nameRange);
  currentCmd_ = cmd.get();
  Token name = nameToken(*cmd);
  Int steps;
  if (parseInteger("CYC", name, steps)) {
    cmd->steps = steps;
    expectEndOfCommand(*cmd, sm_.text(SourceRange(cmd->nameRange.begin, lastEnd_)), "one whole number of steps");
  }
  finish(*cmd);
  return cmd;
}

/// hist := 'HIST' 'ID' <i> 'INTERVAL' <i> quantity
/// quantity := STEP | TIME | KINETIC | BONDS | RESIDUAL | 'WALL' <i> (XFORCE | YFORCE | XDISP | YDISP)
std::unique_ptr<Command> Parser::parseHist(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {
      {Keyword::Id, VK::Integer},   {Keyword::Interval, VK::Integer}, {Keyword::Step, VK::Flag},
      {Keyword::Time, VK::Flag},    {Keyword::Kinetic, VK::Flag},     {Keyword::Bonds, VK::Flag},
      {Keyword::Residual, VK::Flag}, {Keyword::Wall, VK::Integer},    {Keyword::Xforce, VK::Flag},
      {Keyword::Yforce, VK::Flag},  {Keyword::Xdisp, VK::Flag},       {Keyword::Ydisp, VK::Flag}};
  static constexpr std::pair<Keyword, HistQuantity> plain[] = {{Keyword::Step, HistQuantity::Step},
                                                               {Keyword::Time, HistQuantity::Time},
                                                               {Keyword::Kinetic, HistQuantity::Kinetic},
                                                               {Keyword::Bonds, HistQuantity::Bonds},
                                                               {Keyword::Residual, HistQuantity::Residual}};
  static constexpr std::pair<Keyword, HistQuantity> ofWall[] = {{Keyword::Xforce, HistQuantity::WallXForce},
                                                                {Keyword::Yforce, HistQuantity::WallYForce},
                                                                {Keyword::Xdisp, HistQuantity::WallXDisp},
                                                                {Keyword::Ydisp, HistQuantity::WallYDisp}};
  auto cmd = makeNode<HistCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, nullptr);
  KV_INT(id, Id);
  KV_INT(interval, Interval);
  KV_INT(wallId, Wall);
  int plainCount = 0, wallCount = 0;
  for (auto [k, q] : plain)
    if (auto *kv = findKey(keys, k)) {
      ++plainCount;
      cmd->quantity = q;
      cmd->quantityRange = kv->keyRange;
    }
  for (auto [k, q] : ofWall)
    if (auto *kv = findKey(keys, k)) {
      ++wallCount;
      cmd->quantity = q;
      cmd->quantityRange = kv->keyRange;
    }
  requireKey(*cmd, cmd->id.has_value(), "ID <i>");
  requireKey(*cmd, cmd->interval.has_value(), "INTERVAL <i>");
  bool wellFormed = (plainCount == 1 && wallCount == 0 && !cmd->wallId) ||
                    (plainCount == 0 && wallCount == 1 && cmd->wallId);
  if (!wellFormed && !cmd->hadParseError) {
    diags_.report(cmd->nameRange.begin, diag::err_hist_quantity) << cmd->nameRange;
    cmd->hadParseError = true;
  }
  finish(*cmd);
  return cmd;
}

/// plot := 'PLOT' <id-y> <id-x>
std::unique_ptr<Command> Parser::parsePlot(SourceRange nameRange) {
  auto cmd = makeNode<PlotCmd>(nameRange);
  currentCmd_ = cmd.get();
  Token name = nameToken(*cmd);
  Int y, x;
  if (parseInteger("PLOT", name, y) && parseInteger("PLOT", name, x)) {
    cmd->yId = y;
    cmd->xId = x;
    expectEndOfCommand(*cmd, sm_.text(SourceRange(cmd->nameRange.begin, lastEnd_)), "two history ids: <id-y> <id-x>");
  }
  finish(*cmd);
  return cmd;
}

/// imple := 'IMP[LE]' 'WALL' 'ID' <i> ['XMOVE' <f>] ['YMOVE' <f>] ['SAVE' <f>] ['PRINT' <f>] ['PS' <f>] ['VTK' <f>]
std::unique_ptr<Command> Parser::parseImple(SourceRange nameRange) {
  static constexpr KeySpec specs[] = {{Keyword::Wall, VK::Flag},   {Keyword::Id, VK::Integer},
                                      {Keyword::Xmove, VK::Number}, {Keyword::Ymove, VK::Number},
                                      {Keyword::Save, VK::Number},  {Keyword::Print, VK::Number},
                                      {Keyword::Ps, VK::Number},    {Keyword::Vtk, VK::Number}};
  auto cmd = makeNode<ImpleCmd>(nameRange);
  std::vector<KeyValue> keys;
  parseKeys(*cmd, specs, keys, nullptr);
  KV_INT(wallId, Id);
  KV_NUM(xmove, Xmove);
  KV_NUM(ymove, Ymove);
  KV_NUM(save, Save);
  KV_NUM(print, Print);
  KV_NUM(ps, Ps);
  KV_NUM(vtk, Vtk);
  requireKey(*cmd, findKey(keys, Keyword::Wall) != nullptr, "WALL ID <i>: IMPLE moves a wall");
  requireKey(*cmd, cmd->wallId.has_value(), "WALL ID <i>");
  requireKey(*cmd, cmd->xmove || cmd->ymove, "XMOVE <f> or YMOVE <f>");
  finish(*cmd);
  return cmd;
}

/// stop := 'STOP'
std::unique_ptr<Command> Parser::parseStop(SourceRange nameRange) {
  auto cmd = makeNode<StopCmd>(nameRange);
  expectEndOfCommand(*cmd, "STOP", "no arguments");
  finish(*cmd);
  return cmd;
}

const char *histQuantityName(HistQuantity q) {
  switch (q) {
  case HistQuantity::Step: return "STEP";
  case HistQuantity::Time: return "TIME";
  case HistQuantity::Kinetic: return "KINETIC";
  case HistQuantity::Bonds: return "BONDS";
  case HistQuantity::Residual: return "RESIDUAL";
  case HistQuantity::WallXForce: return "XFORCE";
  case HistQuantity::WallYForce: return "YFORCE";
  case HistQuantity::WallXDisp: return "XDISP";
  case HistQuantity::WallYDisp: return "YDISP";
  }
  return "?";
}

Program parseBuffer(const SourceManager &sm, FileId file, DiagnosticsEngine &diags) {
  return Parser(sm, file, diags).parseProgram();
}

} // namespace vbox
