//===- Token.h - the tokens of a VBOX script (LANGUAGE.md §1) --------------===//
#pragma once

#include "SourceManager.h"

#include <string_view>

namespace vbox {

enum class TokenKind {
  Word,       // a command word, keyword, colour, group or file name: any other run of ASCII
  Number,     // a C-style decimal with optional exponent: 2.5e3, -9.8, .5, 0e10
  Expression, // a run containing '{': {top}-1000.0 (GEN and RANGE coordinates)
  EndOfLine,  // one command per line: the parser's unit of recovery
  EndOfFile,
  Invalid,    // the lexer reported it (non-ASCII, out-of-range number); the parser skips the line
};

const char *tokenKindName(TokenKind k);

struct Token {
  TokenKind kind = TokenKind::EndOfFile;
  SourceLoc loc;
  std::string_view text; // views the SourceManager's buffer
  double number = 0;     // for Number

  SourceRange range() const { return {loc, loc.advanced(uint32_t(text.size()))}; }
  SourceLoc endLoc() const { return loc.advanced(uint32_t(text.size())); }
  bool is(TokenKind k) const { return kind == k; }
  bool isEndOfCommand() const { return kind == TokenKind::EndOfLine || kind == TokenKind::EndOfFile; }
};

} // namespace vbox
