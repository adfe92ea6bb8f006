// Tests of runtime/generate/BallCommand: the id rule and validation.
#include "generate/BallCommand.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace vbox;

TEST(BallCommand, ManualExampleIsValid) {
  // BALL ID=0 X=2.0 Y=0.5 RAD=0.5 COLOR=blue
  const BallRequest ball{0, 2.0, 0.5, 0.5};
  EXPECT_FALSE(validateBall(ball, {}));
  const std::vector<std::uint64_t> ids{1, 2, 3};
  EXPECT_FALSE(validateBall(ball, ids));
}

TEST(BallCommand, TakenIdNamesTheNextFreeOne) {
  const std::vector<std::uint64_t> ids{0, 1, 2, 7, 4};
  auto err = validateBall(BallRequest{7, 0.0, 0.0, 1.0}, ids);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "BALL ID 7 is already the id of another particle; the next free id is 8");
  EXPECT_TRUE(err->location.empty());
}

TEST(BallCommand, BadValues) {
  EXPECT_EQ(validateBall(BallRequest{-1, 0.0, 0.0, 1.0}, {})->message,
            "BALL ID -1 must not be negative");
  EXPECT_EQ(validateBall(BallRequest{1, 0.0, 0.0, 0.0}, {})->message,
            "BALL RAD 0 must be a positive finite number");
  EXPECT_EQ(validateBall(BallRequest{1, INFINITY, 0.0, 1.0}, {})->message,
            "BALL X and Y must be finite numbers");
}
