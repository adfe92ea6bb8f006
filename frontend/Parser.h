//===- Parser.h - recursive descent over one command per line -------------===//
// Syntax only (LANGUAGE.md §1-§6): command words by prefix through Commands.def,
// keywords by prefix through the key table above each parseX(), values by type.
// No meaning is checked here (the Checker does that). Recovery is per line: a
// syntax error is reported and the rest of its line skipped; the command keeps
// what was parsed, with hadParseError set, so later lines are not misjudged.
#pragma once

#include "Ast.h"
#include "Diagnostic.h"
#include "Token.h"

#include <optional>
#include <span>
#include <vector>

namespace vbox {

class Parser {
public:
  Parser(const SourceManager &sm, FileId file, DiagnosticsEngine &diags);
  Program parseProgram();

  /// What a keyword takes after it.
  enum class ValueKind {
    Number,        // <f>
    Integer,       // <i>
    Name,          // <s>: a group name
    Colour,        // a colour word or 0..9
    OnOff,         // on | off
    Point,         // (x y)
    TwoPoints,     // (x1 y1) (x2 y2)
    Interval,      // (a b), numbers only
    CoordInterval, // (a b), numbers or {..} expressions
    RadiusList,    // DISCRETE <f> <f> ...
    Flag,          // nothing
    OptionalNumber // [<f>]
  };
  struct KeySpec {
    Keyword key;
    ValueKind kind;
  };

private:
  /// One keyword and the value parsed after it.
  struct KeyValue {
    Keyword key{};
    SourceRange keyRange, range;
    std::vector<Num> nums;
    std::vector<Coord> coords;
    Word word;
    Colour colour;
    OnOff onOff = OnOff::Off;
    bool hasValue = false;
  };

  const Token &peek() const;
  Token consume();
  void skipLine();
  bool atEndOfCommand() const { return peek().isEndOfCommand(); }

  std::unique_ptr<Command> parseCommand();
#define COMMAND(KIND, FULL, SHORT, PARSE) std::unique_ptr<Command> PARSE(SourceRange nameRange);
#include "Commands.def"

  /// Parses `key value` pairs to the end of the line. With `range` non-null, a
  /// RANGE keyword ends the list and the rest of the line is the range.
  /// Returns false after a syntax error (the line has been skipped).
  bool parseKeys(Command &cmd, std::span<const KeySpec> specs, std::vector<KeyValue> &out,
                 std::optional<RangeExpr> *range);
  bool parseValue(const KeySpec &spec, const Token &keyTok, KeyValue &kv);
  bool parseNumber(std::string_view what, const Token &keyTok, Num &out);
  bool parseInteger(std::string_view what, const Token &keyTok, Int &out);
  bool parseCoord(std::string_view what, const Token &keyTok, Coord &out);
  bool parsePoint(std::string_view what, const Token &keyTok, Point &out);
  bool parseFileName(Command &cmd, std::optional<Word> &out);
  template <class T> std::unique_ptr<Command> parseFixity(SourceRange nameRange);
  template <class T> std::unique_ptr<Command> parseFileCommand(SourceRange nameRange);
  /// The command word as a token, for messages about positional values (CYC, PLOT).
  Token nameToken(const Command &cmd) const;
  bool parseExpression(const Token &tok, Coord &out);
  bool parseRange(Command &cmd, const Token &rangeTok, std::optional<RangeExpr> &out);
  bool parseRangeTerm(Command &cmd, RangeTerm &term);
  /// Resolves a word against the key table: exact, else unique prefix. Reports
  /// ambiguity; returns nullptr with `ambiguous` set, or nullptr for unknown.
  const KeySpec *resolveKey(const Token &tok, std::span<const KeySpec> specs, bool &ambiguous,
                            std::string_view commandName);
  /// `fric0.0`: a keyword glued to a valid value. Reports with a fix-it and
  /// leaves the split value as the next token.
  const KeySpec *splitGluedKey(const Token &tok, std::span<const KeySpec> specs);
  void reportUnknownKey(const Token &tok, std::span<const KeySpec> specs, std::string_view commandName,
                        bool inRange);
  /// True when `word` names (or prefixes) a key of the command being parsed:
  /// then it starts the next clause rather than being a bad value.
  bool isKeyOfCurrentCommand(std::string_view word) const;
  /// Checks that the line is over; reports extra tokens.
  bool expectEndOfCommand(Command &cmd, std::string_view after, std::string_view takes);
  void finish(Command &cmd);
  /// Reports `cmd` missing a required key unless the line already had an error.
  void requireKey(Command &cmd, bool present, std::string_view what);

  const SourceManager &sm_;
  FileId file_;
  DiagnosticsEngine &diags_;
  unsigned errorsAtStart_;
  std::vector<Token> tokens_;
  size_t index_ = 0;
  std::optional<Token> pending_; // the value half of a split glued keyword
  SourceLoc lastEnd_;            // end of the last consumed token
  Command *currentCmd_ = nullptr;
  std::span<const KeySpec> currentSpecs_;
};

/// Parses one buffer (lexing included).
Program parseBuffer(const SourceManager &sm, FileId file, DiagnosticsEngine &diags);

} // namespace vbox
