// Ball movement: hand-worked numbers from the manual's movement model with
// the v19 defaults (ball_decay 0.94, ball_speed_max 3, ball_accel_max 2.7, ball_rand 0.05).
#include "physics/ball_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ss2d {
namespace {

TEST(BallModel, StepMovesThenDecays) {
    const BallModel m;
    // pos' = pos + vel = (2, 0); vel' = 0.94 * 2 = 1.88
    const BallState s = m.step({{0.0, 0.0}, {2.0, 0.0}});
    EXPECT_DOUBLE_EQ(s.pos.x, 2.0);
    EXPECT_DOUBLE_EQ(s.vel.x, 1.88);
    EXPECT_DOUBLE_EQ(s.vel.y, 0.0);
}

TEST(BallModel, AccelAndSpeedCaps) {
    const BallModel m;
    // |accel| 3 > 2.7 -> 2.7; moved speed 2.7.
    EXPECT_NEAR(m.movedVelocity({0.0, 0.0}, {3.0, 0.0}).x, 2.7, 1e-12);
    // 1 + 2.7 = 3.7 > 3 -> 3 along the same direction.
    const Vector2D u = m.movedVelocity({0.0, 1.0}, {0.0, 2.7});
    EXPECT_NEAR(u.y, 3.0, 1e-12);
    EXPECT_NEAR(u.x, 0.0, 1e-12);
    // The server only caps the speed when there is an acceleration.
    EXPECT_DOUBLE_EQ(m.movedVelocity({3.5, 0.0}, {0.0, 0.0}).x, 3.5);
    // Diagonal accel (3, 4): length 5 -> scaled by 2.7 / 5 = 0.54 -> (1.62, 2.16).
    const Vector2D a = m.capAccel({3.0, 4.0});
    EXPECT_NEAR(a.x, 1.62, 1e-12);
    EXPECT_NEAR(a.y, 2.16, 1e-12);
}

TEST(BallModel, TenCyclesFromSpeedTwo) {
    const BallModel m;
    // 0.94^10 = 0.5386151140948994
    // distance = 2 (1 - 0.94^10) / (1 - 0.94) = 2 * 0.4613848859 / 0.06 = 15.3794961968
    // speed    = 2 * 0.94^10 = 1.0772302282
    EXPECT_NEAR(m.distanceAfter(2.0, 10), 15.3794961968, 1e-9);
    EXPECT_NEAR(m.speedAfter(2.0, 10), 1.0772302282, 1e-9);
    const BallState s0{{-10.0, 5.0}, Vector2D::polar2vector(2.0, AngleDeg(30.0))};
    const BallState closed = m.stateAfter(s0, 10);
    BallState it = s0;
    for (int i = 0; i < 10; ++i) it = m.step(it);
    EXPECT_NEAR(closed.pos.x, it.pos.x, 1e-9);
    EXPECT_NEAR(closed.pos.y, it.pos.y, 1e-9);
    EXPECT_NEAR(closed.vel.x, it.vel.x, 1e-12);
    EXPECT_NEAR(closed.pos.dist(s0.pos), 15.3794961968, 1e-9);
    EXPECT_EQ(m.stateAfter(s0, 0).pos, s0.pos);
}

TEST(BallModel, StopPointAndDistance) {
    const BallModel m;
    // 3 / (1 - 0.94) = 50: the manual's "the ball covers a distance up to 50".
    EXPECT_NEAR(m.stopDistance(3.0), 50.0, 1e-9);
    const Vector2D p = m.stopPoint({1.0, 1.0}, {0.0, -0.6});
    EXPECT_NEAR(p.x, 1.0, 1e-12);
    EXPECT_NEAR(p.y, 1.0 - 10.0, 1e-9);  // 0.6 / 0.06 = 10
}

TEST(BallModel, CyclesToTravel) {
    const BallModel m;
    // 3 (1 - 0.94^18) / 0.06 = 33.5838 < 34 <= 3 (1 - 0.94^19) / 0.06 = 34.5688
    EXPECT_EQ(m.cyclesToTravel(3.0, 34.0), 19);
    EXPECT_EQ(m.cyclesToTravel(3.0, 33.5), 18);
    EXPECT_EQ(m.cyclesToTravel(3.0, 3.0), 1);  // exactly one step
    EXPECT_EQ(m.cyclesToTravel(3.0, 0.0), 0);
    // 1 / 0.06 = 16.67 m is all a speed-1 ball ever covers.
    EXPECT_EQ(m.cyclesToTravel(1.0, 17.0), BallModel::kNever);
    EXPECT_EQ(m.cyclesToTravel(0.0, 1.0), BallModel::kNever);
    EXPECT_EQ(m.cyclesToTravel(std::nan(""), 1.0), BallModel::kNever);
}

TEST(BallModel, FirstSpeedAndArrivalSpeed) {
    const BallModel m;
    // v0 = 20 * 0.06 / (1 - 0.94^10) = 1.2 / 0.4613848859 = 2.6008654307
    // arrival = v0 * 0.94^10 = 1.4008654307
    ASSERT_TRUE(m.firstSpeedFor(20.0, 10).has_value());
    EXPECT_NEAR(*m.firstSpeedFor(20.0, 10), 2.6008654307, 1e-9);
    EXPECT_NEAR(*m.arrivalSpeed(20.0, 10), 1.4008654307, 1e-9);
    EXPECT_EQ(m.cyclesToTravel(*m.firstSpeedFor(20.0, 10), 20.0), 10);
    // Round trip for a range of passes.
    for (int n = 1; n < 40; n += 3) {
        for (double d = 1.0; d < 30.0; d += 4.5) {
            const double v = *m.firstSpeedFor(d, n);
            EXPECT_NEAR(m.distanceAfter(v, n), d, 1e-9);
            EXPECT_EQ(m.cyclesToTravel(v, d), n) << d << " " << n;
        }
    }
    EXPECT_FALSE(m.firstSpeedFor(5.0, 0).has_value());
    EXPECT_FALSE(m.firstSpeedFor(-1.0, 3).has_value());
    EXPECT_FALSE(m.arrivalSpeed(std::nan(""), 3).has_value());
}

TEST(BallModel, NoiseBound) {
    const BallModel m;
    // Step 1: moved speed 2, noise <= 0.05 * 2 = 0.1 -> pos 0.1, vel 0.1 * 0.94 = 0.094.
    NoiseBound b = m.noiseBound(2.0, 1);
    EXPECT_NEAR(b.pos, 0.1, 1e-12);
    EXPECT_NEAR(b.vel, 0.094, 1e-12);
    // Step 2: nominal 1.88, moved error 0.094 + 0.05 (1.88 + 0.094) = 0.1927
    // -> pos 0.1 + 0.1927 = 0.2927.
    b = m.noiseBound(2.0, 2);
    EXPECT_NEAR(b.pos, 0.2927, 1e-12);
    EXPECT_NEAR(b.vel, 0.1927 * 0.94, 1e-12);
    EXPECT_DOUBLE_EQ(m.noiseBound(2.0, 0).pos, 0.0);
    EXPECT_NEAR(m.stepNoiseMax({0.0, 2.0}), 0.1, 1e-12);
}

}  // namespace
}  // namespace ss2d
