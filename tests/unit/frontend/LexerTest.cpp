//===- LexerTest.cpp - tokens of LANGUAGE.md §1 ---------------------------===//
#include "Lexer.h"

#include <gtest/gtest.h>

using namespace vbox;

namespace {
struct Lexed {
  SourceManager sm;
  DiagnosticsEngine diags;
  std::vector<Token> tokens;
  explicit Lexed(std::string text) {
    FileId f = sm.addBuffer("t.py", std::move(text));
    tokens = Lexer(sm, f, diags).lexAll();
  }
};
} // namespace

TEST(Lexer, SeparatorsCarryNoMeaning) {
  Lexed a("GRAVITY (0.0, -9.8)"), b("GRAVITY 0.0 -9.8"), c("gravity=0.0,-9.8");
  for (Lexed *l : {&a, &b, &c}) {
    ASSERT_EQ(l->tokens.size(), 4u);
    EXPECT_EQ(l->tokens[0].kind, TokenKind::Word);
    EXPECT_EQ(l->tokens[1].kind, TokenKind::Number);
    EXPECT_DOUBLE_EQ(l->tokens[1].number, 0.0);
    EXPECT_DOUBLE_EQ(l->tokens[2].number, -9.8);
    EXPECT_EQ(l->tokens[3].kind, TokenKind::EndOfFile);
    EXPECT_FALSE(l->diags.hasErrors());
  }
}

TEST(Lexer, NumbersWithExponents) {
  Lexed l("2.5e3 0e10 -9.8 .5 1. 5e-2 +3 1e 0000046000.sav");
  std::vector<double> want = {2500, 0, -9.8, 0.5, 1.0, 0.05, 3};
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(l.tokens[i].kind, TokenKind::Number) << i;
    EXPECT_DOUBLE_EQ(l.tokens[i].number, want[i]) << i;
  }
  EXPECT_EQ(l.tokens[7].kind, TokenKind::Word);
  EXPECT_EQ(l.tokens[8].kind, TokenKind::Word);
}

TEST(Lexer, CommentsHoldAnyBytes) {
  Lexed l("CYC 5000 # 计算 5000 步\n! note\n; \xff\xfe bytes\nSTOP");
  EXPECT_FALSE(l.diags.hasErrors());
  std::vector<TokenKind> kinds;
  for (const Token &t : l.tokens) kinds.push_back(t.kind);
  std::vector<TokenKind> want = {TokenKind::Word, TokenKind::Number, TokenKind::EndOfLine, TokenKind::EndOfLine,
                                 TokenKind::EndOfLine, TokenKind::Word, TokenKind::EndOfFile};
  EXPECT_EQ(kinds, want);
}

TEST(Lexer, NonAsciiOutsideCommentIsOneErrorPerLine) {
  Lexed l("PROP 密度 2.5e3 密度\nSTOP");
  EXPECT_EQ(l.diags.errorCount(), 1u);
  EXPECT_EQ(l.diags.diagnostics()[0].id, diag::err_non_ascii);
  EXPECT_EQ(l.tokens[1].kind, TokenKind::Invalid);
}

TEST(Lexer, PdfContinuationMarkGetsANote) {
  Lexed l("↪0.0 COLOR black");
  ASSERT_EQ(l.diags.diagnostics().size(), 1u);
  ASSERT_EQ(l.diags.diagnostics()[0].notes.size(), 1u);
  EXPECT_EQ(l.diags.diagnostics()[0].notes[0].id, diag::note_pdf_continuation);
}

TEST(Lexer, BracesMakeAnExpressionToken) {
  Lexed l("y ({top}-1000.0 {top})");
  EXPECT_EQ(l.tokens[1].kind, TokenKind::Expression);
  EXPECT_EQ(l.tokens[1].text, "{top}-1000.0");
  EXPECT_EQ(l.tokens[2].kind, TokenKind::Expression);
}

TEST(Lexer, HugeNumberIsAnError) {
  Lexed l("CYC 1e999");
  EXPECT_EQ(l.diags.errorCount(), 1u);
  EXPECT_EQ(l.diags.diagnostics()[0].id, diag::err_number_out_of_range);
  Lexed tiny("DT 1e-999");
  EXPECT_FALSE(tiny.diags.hasErrors());
}
