//===- Lexer.cpp - separators, comments, numbers, expressions --------------===//
#include "Lexer.h"

#include <charconv>
#include <cstdio>

namespace vbox {

const char *tokenKindName(TokenKind k) {
  switch (k) {
  case TokenKind::Word: return "word";
  case TokenKind::Number: return "number";
  case TokenKind::Expression: return "expression";
  case TokenKind::EndOfLine: return "eol";
  case TokenKind::EndOfFile: return "eof";
  case TokenKind::Invalid: return "invalid";
  }
  return "invalid";
}

namespace {
bool isSeparator(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == '(' || c == ')' ||
         c == '=' || c == ',';
}
bool isCommentStart(unsigned char c) { return c == '#' || c == '!' || c == ';'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// Decodes one UTF-8 sequence at text[pos]; returns its length (1 for an invalid byte).
uint32_t decodeUtf8(std::string_view text, uint32_t pos, uint32_t &cp) {
  unsigned char c = text[pos];
  uint32_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
  if (len == 1 || pos + len > text.size()) {
    cp = 0xFFFD;
    return 1;
  }
  cp = c & (0x7F >> len);
  for (uint32_t i = 1; i < len; ++i) {
    unsigned char cc = text[pos + i];
    if ((cc & 0xC0) != 0x80) {
      cp = 0xFFFD;
      return 1;
    }
    cp = (cp << 6) | (cc & 0x3F);
  }
  return len;
}

/// The ASCII character a full-width or typographic one stands for, or 0.
char asciiLookalike(uint32_t cp) {
  switch (cp) {
  case 0xFF08: return '(';
  case 0xFF09: return ')';
  case 0xFF0C: return ',';
  case 0xFF1D: return '=';
  case 0xFF1B: return ';';
  case 0xFF03: return '#';
  case 0xFF01: return '!';
  case 0x3000: return ' ';
  case 0x00A0: return ' ';
  case 0x2212: return '-';
  case 0x2013: return '-';
  case 0xFF0E: return '.';
  default: return 0;
  }
}
} // namespace

Lexer::Lexer(const SourceManager &sm, FileId file, DiagnosticsEngine &diags)
    : sm_(sm), file_(file), diags_(diags), text_(sm.bufferText(file)) {}

bool Lexer::parseNumber(std::string_view t, double &value, bool *outOfRange) {
  if (outOfRange) *outOfRange = false;
  size_t i = 0;
  bool negative = false;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
  size_t mantissaStart = i, digits = 0;
  while (i < t.size() && isDigit(t[i])) ++i, ++digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && isDigit(t[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    size_t expDigits = 0;
    while (i < t.size() && isDigit(t[i])) ++i, ++expDigits;
    if (expDigits == 0) return false;
  }
  if (i != t.size()) return false;
  double v = 0;
  auto res = std::from_chars(t.data() + mantissaStart, t.data() + t.size(), v, std::chars_format::general);
  if (res.ec == std::errc::result_out_of_range) {
    // Underflow to a denormal or zero is harmless; overflow is not a number we can use.
    bool tiny = false;
    for (size_t k = mantissaStart; k < t.size(); ++k)
      if ((t[k] == 'e' || t[k] == 'E') && k + 1 < t.size() && t[k + 1] == '-') tiny = true;
    if (!tiny) {
      if (outOfRange) *outOfRange = true;
      return false;
    }
    v = 0;
  } else if (res.ec != std::errc() || res.ptr != t.data() + t.size()) {
    return false;
  }
  value = negative ? -v : v;
  return true;
}

Token Lexer::make(TokenKind kind, uint32_t begin, uint32_t end) {
  Token t;
  t.kind = kind;
  t.loc = sm_.locFor(file_, begin);
  t.text = text_.substr(begin, end - begin);
  return t;
}

void Lexer::reportNonAscii(uint32_t at, uint32_t length, uint32_t cp) {
  SourceLoc loc = sm_.locFor(file_, at);
  SourceRange range(loc, loc.advanced(length));
  std::string shown(text_.substr(at, length));
  if (cp == 0xFFFD && length == 1) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "%02X", unsigned(static_cast<unsigned char>(text_[at])));
    diags_.report(loc, diag::err_invalid_utf8) << hex << range;
    return;
  }
  diags_.report(loc, diag::err_non_ascii) << shown << range;
  if (cp == 0x2192 || cp == 0x21AA || cp == 0x21B5)
    diags_.report(loc, diag::note_pdf_continuation) << shown;
  else if (char a = asciiLookalike(cp))
    diags_.report(loc, diag::note_ascii_lookalike) << shown << std::string(1, a)
                                                   << FixIt::replace(range, std::string(1, a));
  else
    diags_.report(loc, diag::note_comment_for_text);
}

Token Lexer::next() {
  while (pos_ < text_.size()) {
    unsigned char c = text_[pos_];
    if (c == '\n') {
      lineHasInvalid_ = false;
      ++pos_;
      return make(TokenKind::EndOfLine, pos_ - 1, pos_);
    }
    if (isSeparator(c)) {
      ++pos_;
      continue;
    }
    if (isCommentStart(c)) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      continue;
    }
    if (c >= 0x80) {
      uint32_t cp = 0;
      uint32_t len = decodeUtf8(text_, pos_, cp);
      uint32_t at = pos_;
      pos_ += len;
      if (lineHasInvalid_) continue;
      lineHasInvalid_ = true;
      reportNonAscii(at, len, cp);
      return make(TokenKind::Invalid, at, at + len);
    }
    if (c < 0x20 || c == 0x7F) {
      uint32_t at = pos_++;
      if (lineHasInvalid_) continue;
      lineHasInvalid_ = true;
      char hex[8];
      std::snprintf(hex, sizeof hex, "%02X", unsigned(c));
      SourceLoc loc = sm_.locFor(file_, at);
      diags_.report(loc, diag::err_control_character) << hex << SourceRange(loc, loc.advanced(1));
      return make(TokenKind::Invalid, at, at + 1);
    }
    uint32_t begin = pos_;
    bool hasBrace = false;
    while (pos_ < text_.size()) {
      unsigned char d = text_[pos_];
      if (isSeparator(d) || isCommentStart(d) || d == '\n' || d >= 0x80 || d < 0x20 || d == 0x7F) break;
      hasBrace |= d == '{' || d == '}';
      ++pos_;
    }
    Token t = make(TokenKind::Word, begin, pos_);
    if (hasBrace) {
      t.kind = TokenKind::Expression;
      return t;
    }
    bool outOfRange = false;
    if (parseNumber(t.text, t.number, &outOfRange)) {
      t.kind = TokenKind::Number;
    } else if (outOfRange) {
      diags_.report(t.loc, diag::err_number_out_of_range) << t.text << t.range();
      t.kind = TokenKind::Invalid;
    }
    return t;
  }
  Token eof = make(TokenKind::EndOfFile, uint32_t(text_.size()), uint32_t(text_.size()));
  return eof;
}

std::vector<Token> Lexer::lexAll() {
  std::vector<Token> tokens;
  tokens.reserve(text_.size() / 4 + 2);
  for (;;) {
    tokens.push_back(next());
    if (tokens.back().is(TokenKind::EndOfFile)) break;
  }
  return tokens;
}

} // namespace vbox
