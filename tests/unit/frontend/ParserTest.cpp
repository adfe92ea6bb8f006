//===- ParserTest.cpp - the AST of LANGUAGE.md §3-§6 ----------------------===//
#include "Parser.h"

#include <gtest/gtest.h>

using namespace vbox;

namespace {
struct Parsed {
  SourceManager sm;
  DiagnosticsEngine diags;
  Program program;
  explicit Parsed(std::string text) {
    FileId f = sm.addBuffer("t.py", std::move(text));
    program = parseBuffer(sm, f, diags);
  }
  template <class T> const T *at(size_t i) const { return asCommand<T>(program.commands.at(i).get()); }
};
} // namespace

TEST(Parser, WallCreateAndModify) {
  Parsed p("WALL ID 0, NODES ( 0.0 , 10.0 ) ( 40000.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.3 COLOR black\n"
           "WAL id 1 xv 2.0");
  ASSERT_FALSE(p.diags.hasErrors());
  const WallCmd *w = p.at<WallCmd>(0);
  ASSERT_TRUE(w && w->creates());
  EXPECT_EQ(w->id->value, 0);
  EXPECT_DOUBLE_EQ((*w->nodes)[1].x.value, 40000.0);
  EXPECT_DOUBLE_EQ(w->fric->value, 0.3);
  EXPECT_EQ(w->colour->index, 5);
  const WallCmd *m = p.at<WallCmd>(1);
  ASSERT_TRUE(m);
  EXPECT_FALSE(m->creates());
  EXPECT_DOUBLE_EQ(m->xv->value, 2.0);
}

TEST(Parser, GluedKeywordRecoversAsIfSplit) {
  Parsed p("WALL ID 0 NODES (0 0) (1 0) fric0.25 COLORred");
  EXPECT_EQ(p.diags.errorCount(), 2u);
  const WallCmd *w = p.at<WallCmd>(0);
  ASSERT_TRUE(w);
  EXPECT_DOUBLE_EQ(w->fric->value, 0.25);
  EXPECT_EQ(w->colour->index, 3);
  ASSERT_EQ(p.diags.diagnostics()[0].fixIts.size(), 1u);
  EXPECT_EQ(p.diags.diagnostics()[0].fixIts[0].text, " ");
}

TEST(Parser, RangeTermsJoinLeftToRight) {
  Parsed p("PROP COLOR red RANGE x (1.0 10.0) y (1.0 10.0) AND GROUP sed OR ellipse (0 0) 1 2");
  ASSERT_FALSE(p.diags.hasErrors());
  const PropCmd *c = p.at<PropCmd>(0);
  ASSERT_TRUE(c && c->selection);
  const RangeExpr &r = *c->selection;
  ASSERT_EQ(r.terms.size(), 3u);
  EXPECT_EQ(r.terms[0].kind, RangeTerm::Rect);
  EXPECT_DOUBLE_EQ(r.terms[0].y->high.value, 10.0);
  EXPECT_EQ(r.terms[1].kind, RangeTerm::Group);
  EXPECT_EQ(r.terms[1].group.text, "sed");
  EXPECT_EQ(r.terms[2].kind, RangeTerm::Ellipse);
  EXPECT_DOUBLE_EQ(r.terms[2].b.value, 2.0);
  EXPECT_EQ(r.ops, (std::vector<RangeOp>{RangeOp::And, RangeOp::Or}));
}

TEST(Parser, TopExpressionStaysSymbolic) {
  Parsed p("GEN NUM 10 RAD DISCRETE 60 X (0 100) Y ({top}-1000.0 {top})");
  ASSERT_FALSE(p.diags.hasErrors());
  const GenCmd *g = p.at<GenCmd>(0);
  ASSERT_TRUE(g && g->y);
  EXPECT_TRUE(g->y->low.dependsOnTop());
  ASSERT_EQ(g->y->low.expr.size(), 3u);
  EXPECT_EQ(g->y->low.expr[2].kind, ExprOp::Sub);
  EXPECT_FALSE(g->x->low.isExpression());
}

TEST(Parser, IntegralFloatIsAnInteger) {
  Parsed p("GEN NUM 100000.0 RAD DISCRETE 60 X (0 1) Y (0 1)\nCYC 2.5");
  EXPECT_EQ(p.at<GenCmd>(0)->num->value, 100000);
  EXPECT_EQ(p.diags.errorCount(), 1u);
  EXPECT_EQ(p.diags.diagnostics()[0].id, diag::err_expected_integer);
}

TEST(Parser, RecoveryIsPerLine) {
  Parsed p("GENN 1\nCYC 10\nPROP FROC 0.3\nSTOP");
  EXPECT_EQ(p.diags.errorCount(), 2u);
  ASSERT_EQ(p.program.commands.size(), 3u); // the PROP is kept, marked
  EXPECT_TRUE(p.program.commands[1]->hadParseError);
  EXPECT_TRUE(p.at<StopCmd>(2));
}

TEST(Parser, AbbreviationsFollowTheManual) {
  Parsed p("star\nres a.sav\nexpxyr a.dat\nINIT XV 1\nimp wall id 1 xm 5");
  ASSERT_FALSE(p.diags.hasErrors());
  EXPECT_TRUE(p.at<StartCmd>(0));
  EXPECT_TRUE(p.at<RestoreCmd>(1));
  EXPECT_TRUE(p.at<ExpCmd>(2));
  EXPECT_TRUE(p.at<IniCmd>(3));
  EXPECT_DOUBLE_EQ(p.at<ImpleCmd>(4)->xmove->value, 5.0);
}
