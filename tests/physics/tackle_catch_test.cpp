// Tackle (tackle_dist 2, tackle_back_dist 0, tackle_width 1.25, tackle_exponent 6,
// foul_exponent 10, tackle_power_rate 0.027, max_tackle_power 100, max_back 0,
// tackle_rand_factor 2) and catch (catchable_area_l 1.2, catchable_area_w 1).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/catch_model.h"
#include "physics/tackle_model.h"

namespace ss2d {
namespace {

TEST(TackleModel, SuccessProbability) {
    const TackleModel m;
    // (1/2)^6 = 0.015625
    EXPECT_NEAR(m.successProbability({1.0, 0.0}), 0.984375, 1e-12);
    // + (0.625/1.25)^6 = 0.015625
    EXPECT_NEAR(m.successProbability({1.0, 0.625}), 0.96875, 1e-12);
    EXPECT_NEAR(m.successProbability({1.0, -0.625}), 0.96875, 1e-12);
    // (0.9)^6 + (0.24)^6 = 0.531441 + 0.000191103 -> 0.468368
    EXPECT_NEAR(m.successProbability({1.8, 0.3}), 1.0 - 0.531441 - std::pow(0.24, 6.0), 1e-12);
    EXPECT_DOUBLE_EQ(m.successProbability({2.0, 0.0}), 0.0);
    // tackle_back_dist 0: nothing behind the player (x <= 0) can be tackled.
    EXPECT_DOUBLE_EQ(m.successProbability({-0.3, 0.0}), 0.0);
    EXPECT_DOUBLE_EQ(m.successProbability({0.0, 0.1}), 0.0);
    // Foul tackle: exponent 10 -> (1/2)^10 = 0.0009765625
    EXPECT_NEAR(m.successProbability({1.0, 0.0}, true), 1.0 - 0.0009765625, 1e-12);
    // From positions: player facing 90 (+y), ball 1 m along +y.
    EXPECT_NEAR(m.successProbability({5.0, 5.0}, AngleDeg(90.0), {5.0, 6.0}), 0.984375, 1e-12);
    EXPECT_DOUBLE_EQ(m.successProbability(Vector2D::invalid()), 0.0);
}

TEST(TackleModel, Acceleration) {
    const TackleModel m;
    // dir 0, ball straight ahead: 100 * 0.027 = 2.7
    EXPECT_NEAR(m.effectivePower(0.0, {1.0, 0.0}), 2.7, 1e-12);
    // dir 90: (0 + 100 (1 - 0.5)) * 0.027 = 1.35
    EXPECT_NEAR(m.effectivePower(90.0, {1.0, 0.0}), 1.35, 1e-12);
    // ball at 30 degrees: 2.7 * (1 - 0.5 * 30/180) = 2.475
    EXPECT_NEAR(m.effectivePower(0.0, Vector2D::polar2vector(1.0, AngleDeg(30.0))), 2.475, 1e-12);
    const Vector2D a = m.accel(0.0, AngleDeg(90.0), {1.0, 0.0});
    EXPECT_NEAR(a.x, 0.0, 1e-12);
    EXPECT_NEAR(a.y, 2.7, 1e-12);
    // 0.1 * 2 * ((0.5 + 0.5 * 0.984375) + 0.5) = 0.2984375
    EXPECT_NEAR(m.noiseMax({1.0, 0.0}, 0.0), 0.2984375, 1e-12);
}

TEST(CatchModel, DefaultGoalie) {
    const CatchModel m;
    EXPECT_DOUBLE_EQ(m.reliableLength(), 1.2);
    EXPECT_DOUBLE_EQ(m.maxLength(), 1.2);
    EXPECT_DOUBLE_EQ(m.probability({1.0, 0.4}), 1.0);
    EXPECT_DOUBLE_EQ(m.probability({1.2, 0.5}), 1.0);  // edges included
    EXPECT_DOUBLE_EQ(m.probability({1.0, 0.6}), 0.0);
    EXPECT_DOUBLE_EQ(m.probability({1.3, 0.0}), 0.0);
    EXPECT_DOUBLE_EQ(m.probability({-0.1, 0.0}), 0.0);
    // Goalie facing 90, (catch -90) -> axis along +x.
    EXPECT_DOUBLE_EQ(m.probability({0.0, 0.0}, AngleDeg(90.0), -90.0, {1.0, 0.0}), 1.0);
    EXPECT_DOUBLE_EQ(m.normalizeDir(120.0), 90.0);
    EXPECT_NEAR(m.dirToward({0.0, 0.0}, AngleDeg(0.0), {0.0, 1.0}), 90.0, 1e-12);
    EXPECT_DOUBLE_EQ(m.dirToward({0.0, 0.0}, AngleDeg(0.0), {-1.0, 0.1}), 90.0);
}

TEST(CatchModel, StretchedGoalie) {
    ServerParam sp;
    PlayerType t = PlayerType::makeDefault(sp);
    t.catchable_area_l_stretch = 1.3;
    const CatchModel m(sp, t);
    // delta = 1.2 * 0.3 = 0.36: reliable 0.84, max 1.56
    EXPECT_NEAR(m.reliableLength(), 0.84, 1e-12);
    EXPECT_NEAR(m.maxLength(), 1.56, 1e-12);
    EXPECT_DOUBLE_EQ(m.probability({0.84, 0.0}), 1.0);
    // 1 - (1.2 - 0.84) / 0.72 = 0.5
    EXPECT_NEAR(m.probability({1.2, 0.0}), 0.5, 1e-12);
    EXPECT_NEAR(m.probability({1.56, 0.0}), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(m.probability({1.6, 0.0}), 0.0);
}

TEST(CatchModel, PunchedBall) {
    // Catch axis 180 (towards -x): the x component of the velocity flips.
    const Vector2D v = CatchModel::punchedVelocity({-1.0, 0.5}, AngleDeg(180.0));
    EXPECT_NEAR(v.x, 1.0, 1e-12);
    EXPECT_NEAR(v.y, 0.5, 1e-12);
}

}  // namespace
}  // namespace ss2d
