//===- Lexer.h - VBOX script to tokens (LANGUAGE.md §1) --------------------===//
// Separators `( ) = ,` and blanks carry no meaning; `# ! ;` start comments that
// may hold any bytes (UTF-8 Chinese, even GBK); anywhere else a non-ASCII
// character is an error. The lexer knows nothing of commands or keywords.
#pragma once

#include "Diagnostic.h"
#include "Token.h"

#include <vector>

namespace vbox {

class Lexer {
public:
  Lexer(const SourceManager &sm, FileId file, DiagnosticsEngine &diags);
  /// The next token; EndOfFile forever once the buffer is done.
  Token next();
  /// Every token of the buffer, ending with EndOfFile.
  std::vector<Token> lexAll();

  /// True when `text` is a whole C-style decimal number; stores its value.
  /// Out-of-range numbers (1e999) return false and set *outOfRange.
  static bool parseNumber(std::string_view text, double &value, bool *outOfRange = nullptr);

private:
  Token make(TokenKind kind, uint32_t begin, uint32_t end);
  void reportNonAscii(uint32_t at, uint32_t length, uint32_t codepoint);

  const SourceManager &sm_;
  FileId file_;
  DiagnosticsEngine &diags_;
  std::string_view text_;
  uint32_t pos_ = 0;
  bool lineHasInvalid_ = false; // one non-ASCII error per line is enough
};

} // namespace vbox
