// Tests of runtime/generate/BoxCheck: creation errors, particles leaving the box, NaN.
#include "generate/BoxCheck.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace vbox;

namespace {

ModelBox pushBox() {
  // BOX left 0.0 right 41000.0 bottom 0.0 height 11000.0
  ModelBox box;
  EXPECT_FALSE(makeModelBox(0.0, 41000.0, 0.0, 11000.0, box));
  return box;
}

} // namespace

TEST(BoxCheck, MakeModelBox) {
  const ModelBox box = pushBox();
  EXPECT_EQ(box.top, 11000.0);
  ModelBox out;
  EXPECT_EQ(makeModelBox(10.0, 5.0, 0.0, 1.0, out)->message, "BOX left 10 must be below right 5");
  EXPECT_EQ(makeModelBox(0.0, 5.0, 0.0, 0.0, out)->message, "BOX height 0 must be positive");
  EXPECT_EQ(makeModelBox(0.0, NAN, 0.0, 1.0, out)->message, "BOX bounds must be finite numbers");
}

TEST(BoxCheck, ClosedBoxAndNaN) {
  const ModelBox box = pushBox();
  EXPECT_FALSE(outsideBox(box, 0.0, 0.0));
  EXPECT_FALSE(outsideBox(box, 41000.0, 11000.0));
  EXPECT_TRUE(outsideBox(box, -1e-9, 5.0));
  EXPECT_TRUE(outsideBox(box, 5.0, 11000.000001));
  EXPECT_FALSE(outsideBox(box, NAN, 5.0)); // the instability guard's business
}

TEST(BoxCheck, FindsParticlesThatLeft) {
  const ModelBox box = pushBox();
  const std::vector<double> x{100.0, -5.0, 20000.0, 41001.0, 300.0};
  const std::vector<double> y{100.0, 50.0, 11500.0, 10.0, -0.1};
  std::vector<std::size_t> out{42};
  findOutsideBox(box, x, y, out);
  EXPECT_EQ(out, (std::vector<std::size_t>{1, 2, 3, 4}));
}

TEST(BoxCheck, CreationOutsideIsAnErrorNamingTheFirst) {
  const ModelBox box = pushBox();
  // Two old particles (not checked), then a GEN whose rectangle pokes out on the right.
  const std::vector<double> x{-100.0, 5.0, 40000.0, 41060.0, 41080.0};
  const std::vector<double> y{5.0, 5.0, 70.0, 70.0, 250.0};
  const std::vector<double> r{60.0, 60.0, 60.0, 60.0, 80.0};
  auto err = checkCreatedInsideBox(box, x, y, r, 2, "GEN");
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "2 particles made by GEN have their centre outside BOX [0, 41000] x "
                          "[0, 11000]; the first is at (41060 70) with radius 60");
  EXPECT_FALSE(checkCreatedInsideBox(box, x, y, r, 5, "GEN"));
  auto boxErr = checkCreatedInsideBox(box, x, y, r, 0, "BOX");
  ASSERT_TRUE(boxErr);
  EXPECT_EQ(boxErr->message.substr(0, 59),
            "3 particles already in the model have their centre outside ");
  const std::vector<double> one{-1.0}, oneY{0.0}, oneR{1.0};
  EXPECT_EQ(checkCreatedInsideBox(box, one, oneY, oneR, 0, "BALL")->message,
            "1 particle made by BALL has its centre outside BOX [0, 41000] x [0, 11000]; the "
            "first is at (-1 0) with radius 1");
}
