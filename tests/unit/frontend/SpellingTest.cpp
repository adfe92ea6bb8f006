//===- SpellingTest.cpp - prefix matching and nearest spellings -----------===//
#include "Spelling.h"

#include <gtest/gtest.h>

using namespace vbox;

TEST(Spelling, EditDistanceCountsTranspositionsOnce) {
  EXPECT_EQ(editDistance("blakc", "black", 3), 1u);
  EXPECT_EQ(editDistance("GENN", "gen", 3), 1u);
  EXPECT_EQ(editDistance("heart", "START", 3), 2u);
  EXPECT_EQ(editDistance("abcdefgh", "x", 2), 3u); // stops early: limit + 1
}

TEST(Spelling, NearestSpellingOnlyForLikelyTypos) {
  std::vector<std::string_view> commands = {"START", "STOP", "GEN", "GLINE", "PROP"};
  EXPECT_EQ(nearestSpelling("GENN", commands), "GEN");
  EXPECT_EQ(nearestSpelling("PORP", commands), "PROP");
  EXPECT_EQ(nearestSpelling("heart", commands), "");
  EXPECT_EQ(nearestSpelling("x", commands), "");
}

TEST(Spelling, PrefixAndCase) {
  EXPECT_TRUE(isPrefixIgnoreCase("den", "DENSITY"));
  EXPECT_FALSE(isPrefixIgnoreCase("density2", "DENSITY"));
  EXPECT_TRUE(equalsIgnoreCase("Hertz", "HERTZ"));
  EXPECT_EQ(joinAlternatives({"A", "B", "C"}), "A, B or C");
}
