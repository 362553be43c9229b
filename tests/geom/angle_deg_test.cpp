#include "geom/angle_deg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ss2d {
namespace {

TEST(AngleDeg, NormalisesIntoHalfOpenRange) {
    EXPECT_DOUBLE_EQ(AngleDeg(0.0).degree(), 0.0);
    EXPECT_DOUBLE_EQ(AngleDeg(179.0).degree(), 179.0);
    EXPECT_DOUBLE_EQ(AngleDeg(180.0).degree(), -180.0);  // +180 is folded to -180
    EXPECT_DOUBLE_EQ(AngleDeg(-180.0).degree(), -180.0);
    EXPECT_DOUBLE_EQ(AngleDeg(190.0).degree(), -170.0);
    EXPECT_DOUBLE_EQ(AngleDeg(-190.0).degree(), 170.0);
    EXPECT_DOUBLE_EQ(AngleDeg(540.0).degree(), -180.0);
    EXPECT_DOUBLE_EQ(AngleDeg(720.0 + 45.0).degree(), 45.0);
    EXPECT_DOUBLE_EQ(AngleDeg(-3600.0 - 30.0).degree(), -30.0);
    EXPECT_DOUBLE_EQ(AngleDeg(360.0).degree(), 0.0);
}

TEST(AngleDeg, NormaliseNeverReturnsPlus180) {
    // Values that round onto the upper bound must still land in [-180, 180).
    for (double d : {180.0, 180.0 + 1e-14, -180.0 - 1e-14, 540.0, -1e-300, 1e10, -1e10}) {
        const double n = AngleDeg::normalize(d);
        EXPECT_GE(n, -180.0) << d;
        EXPECT_LT(n, 180.0) << d;
    }
}

TEST(AngleDeg, NonFiniteInputIsReportedNotHidden) {
    EXPECT_FALSE(AngleDeg(std::numeric_limits<double>::infinity()).isFinite());
    EXPECT_FALSE(AngleDeg(std::numeric_limits<double>::quiet_NaN()).isFinite());
    EXPECT_TRUE(AngleDeg(12.0).isFinite());
}

TEST(AngleDeg, ArithmeticWrapsAroundPlusMinus180) {
    EXPECT_DOUBLE_EQ((AngleDeg(170.0) + AngleDeg(20.0)).degree(), -170.0);
    EXPECT_DOUBLE_EQ((AngleDeg(-170.0) - AngleDeg(20.0)).degree(), 170.0);
    EXPECT_DOUBLE_EQ((AngleDeg(-170.0) - AngleDeg(170.0)).degree(), 20.0);
    EXPECT_DOUBLE_EQ((-AngleDeg(-180.0)).degree(), -180.0);
    EXPECT_DOUBLE_EQ((AngleDeg(100.0) * 2.0).degree(), -160.0);
    EXPECT_DOUBLE_EQ((3.0 * AngleDeg(90.0)).degree(), -90.0);
    EXPECT_DOUBLE_EQ((AngleDeg(-90.0) / 2.0).degree(), -45.0);
    AngleDeg a(150.0);
    a += 60.0;
    EXPECT_DOUBLE_EQ(a.degree(), -150.0);
    a -= 60.0;
    EXPECT_DOUBLE_EQ(a.degree(), 150.0);
    EXPECT_TRUE(AngleDeg(370.0) == AngleDeg(10.0));
    EXPECT_TRUE(AngleDeg(10.0) != AngleDeg(11.0));
}

TEST(AngleDeg, AbsAndTrig) {
    EXPECT_DOUBLE_EQ(AngleDeg(-135.0).abs(), 135.0);
    EXPECT_DOUBLE_EQ(AngleDeg(-180.0).abs(), 180.0);
    EXPECT_NEAR(AngleDeg(30.0).sin(), 0.5, 1e-15);
    EXPECT_NEAR(AngleDeg(60.0).cos(), 0.5, 1e-15);
    EXPECT_NEAR(AngleDeg(45.0).tan(), 1.0, 1e-15);
    EXPECT_NEAR(AngleDeg(-90.0).sin(), -1.0, 1e-15);
    EXPECT_NEAR(AngleDeg(180.0).cos(), -1.0, 1e-15);
    EXPECT_NEAR(AngleDeg(90.0).radian(), AngleDeg::kPi / 2.0, 1e-15);
}

TEST(AngleDeg, StaticHelpers) {
    EXPECT_DOUBLE_EQ(AngleDeg::deg2rad(180.0), AngleDeg::kPi);
    EXPECT_DOUBLE_EQ(AngleDeg::rad2deg(AngleDeg::kPi / 2.0), 90.0);
    EXPECT_DOUBLE_EQ(AngleDeg::atan2_deg(1.0, 1.0), 45.0);
    EXPECT_DOUBLE_EQ(AngleDeg::atan2_deg(1.0, 0.0), 90.0);
    EXPECT_DOUBLE_EQ(AngleDeg::atan2_deg(-1.0, 0.0), -90.0);
    EXPECT_DOUBLE_EQ(AngleDeg::atan2_deg(0.0, -1.0), 180.0);  // raw atan2; AngleDeg folds it
    EXPECT_DOUBLE_EQ(AngleDeg(AngleDeg::atan2_deg(0.0, -1.0)).degree(), -180.0);
    EXPECT_DOUBLE_EQ(AngleDeg::atan2_deg(0.0, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(AngleDeg::acos_deg(0.5), 60.0);
    EXPECT_DOUBLE_EQ(AngleDeg::acos_deg(1.0 + 1e-12), 0.0);  // clamped, not NaN
    EXPECT_DOUBLE_EQ(AngleDeg::asin_deg(-2.0), -90.0);
}

TEST(AngleDeg, LeftAndRight) {
    // Smaller angle = to the left in the server's y-down frame.
    EXPECT_TRUE(AngleDeg(-10.0).isLeftOf(AngleDeg(10.0)));
    EXPECT_FALSE(AngleDeg(-10.0).isRightOf(AngleDeg(10.0)));
    EXPECT_TRUE(AngleDeg(10.0).isRightOf(AngleDeg(-10.0)));
    // Across the +-180 seam: 170 is left of -170 (20 degrees rightwards reaches it).
    EXPECT_TRUE(AngleDeg(170.0).isLeftOf(AngleDeg(-170.0)));
    EXPECT_TRUE(AngleDeg(-170.0).isRightOf(AngleDeg(170.0)));
    // Equal and opposite are neither.
    EXPECT_FALSE(AngleDeg(30.0).isLeftOf(AngleDeg(30.0)));
    EXPECT_FALSE(AngleDeg(30.0).isRightOf(AngleDeg(30.0)));
    EXPECT_FALSE(AngleDeg(0.0).isLeftOf(AngleDeg(180.0)));
    EXPECT_FALSE(AngleDeg(0.0).isRightOf(AngleDeg(180.0)));
}

TEST(AngleDeg, IsWithinArc) {
    EXPECT_TRUE(AngleDeg(0.0).isWithin(-30.0, 30.0));
    EXPECT_TRUE(AngleDeg(-30.0).isWithin(-30.0, 30.0));  // ends included
    EXPECT_TRUE(AngleDeg(30.0).isWithin(-30.0, 30.0));
    EXPECT_FALSE(AngleDeg(31.0).isWithin(-30.0, 30.0));
    EXPECT_FALSE(AngleDeg(180.0).isWithin(-30.0, 30.0));
    // Swapped ends give the complementary (big) arc.
    EXPECT_TRUE(AngleDeg(180.0).isWithin(30.0, -30.0));
    EXPECT_FALSE(AngleDeg(0.0).isWithin(30.0, -30.0));
    // Arc across the seam: 170 -> -170.
    EXPECT_TRUE(AngleDeg(180.0).isWithin(170.0, -170.0));
    EXPECT_TRUE(AngleDeg(-175.0).isWithin(170.0, -170.0));
    EXPECT_TRUE(AngleDeg(175.0).isWithin(170.0, -170.0));
    EXPECT_FALSE(AngleDeg(0.0).isWithin(170.0, -170.0));
    EXPECT_FALSE(AngleDeg(-160.0).isWithin(170.0, -170.0));
    // Single-ray arc.
    EXPECT_TRUE(AngleDeg(45.0).isWithin(45.0, 45.0));
    EXPECT_FALSE(AngleDeg(46.0).isWithin(45.0, 45.0));
}

TEST(AngleDeg, AverageTakesTheShortArc) {
    EXPECT_DOUBLE_EQ(AngleDeg::average(10.0, 50.0).degree(), 30.0);
    EXPECT_DOUBLE_EQ(AngleDeg::average(50.0, 10.0).degree(), 30.0);
    EXPECT_DOUBLE_EQ(AngleDeg::average(170.0, -170.0).degree(), -180.0);
    EXPECT_DOUBLE_EQ(AngleDeg::average(-160.0, 160.0).degree(), -180.0);
    EXPECT_DOUBLE_EQ(AngleDeg::average(-10.0, 10.0).degree(), 0.0);
    // Exactly opposite: documented to turn left from the first argument.
    EXPECT_DOUBLE_EQ(AngleDeg::average(0.0, 180.0).degree(), -90.0);
    EXPECT_DOUBLE_EQ(AngleDeg::average(90.0, -90.0).degree(), 0.0);
}

}  // namespace
}  // namespace ss2d
