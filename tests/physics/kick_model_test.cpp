// Kick model with v19 defaults: kick_power_rate 0.027, kickable_margin 0.7,
// player_size 0.3, ball_size 0.085, kick_rand 0.1, ball_accel_max 2.7, ball_speed_max 3.
#include "physics/kick_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ss2d {
namespace {

TEST(KickModel, KickableArea) {
    const KickModel m;
    EXPECT_NEAR(m.kickableArea(), 1.085, 1e-12);
    EXPECT_TRUE(m.isKickable({0.0, 0.0}, {1.085, 0.0}));
    EXPECT_FALSE(m.isKickable({0.0, 0.0}, {1.0, 0.6}));  // 1.166 away
}

TEST(KickModel, KickRateByDistanceAndDirection) {
    const KickModel m;
    // Touching (centre distance 0.385 = dist_ball 0), in front: the full 0.027.
    EXPECT_NEAR(m.kickRate(0.385, 0.0), 0.027, 1e-12);
    // Half the margin out, at 90 degrees: 0.027 (1 - 0.125 - 0.125) = 0.02025.
    EXPECT_NEAR(m.kickRate(0.385 + 0.35, 90.0), 0.02025, 1e-12);
    EXPECT_NEAR(m.kickRate(0.385 + 0.35, -90.0), 0.02025, 1e-12);
    // Edge of the area, behind: 0.027 * 0.5 (the manual's worst case 50 %).
    EXPECT_NEAR(m.kickRate(1.085, 180.0), 0.0135, 1e-12);
    EXPECT_DOUBLE_EQ(m.kickRate(1.0851, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(m.kickRate(std::nan(""), 0.0), 0.0);
    // From positions: body 90, ball 0.5 along +x -> dir_diff 90, dist_ball 0.115:
    // 0.027 (1 - 0.125 - 0.25 * 0.115 / 0.7) = 0.027 * 0.8339286 = 0.0225161
    EXPECT_NEAR(m.kickRate({0.0, 0.0}, AngleDeg(90.0), {0.5, 0.0}), 0.027 * (0.875 - 0.115 / 2.8),
                1e-12);
}

TEST(KickModel, AgreesWithPlayerTypeKickRateWhereTheBallDoesNotOverlap) {
    const ServerParam sp;
    const PlayerType t = PlayerType::makeDefault(sp);
    const KickModel m(sp, t);
    for (double d = 0.385; d <= 1.085; d += 0.05)
        for (double a = -180.0; a <= 180.0; a += 15.0)
            EXPECT_NEAR(m.kickRate(d, a), t.kickRate(d, a, sp), 1e-15) << d << " " << a;
    // An overlapping ball (dist_ball < 0): the server does not clamp, so the rate
    // exceeds kick_power_rate; PlayerType::kickRate clamps the gap at 0.
    // 0.027 (1 + 0.25 * 0.085 / 0.7) = 0.02782
    EXPECT_NEAR(m.kickRate(0.3, 0.0), 0.027 * (1.0 + 0.25 * 0.085 / 0.7), 1e-12);
    EXPECT_NEAR(t.kickRate(0.3, 0.0, sp), 0.027, 1e-12);
}

TEST(KickModel, AccelerationAndCaps) {
    const KickModel m;
    const Vector2D a = m.accel(100.0, 0.0, AngleDeg(0.0), 0.027);
    EXPECT_NEAR(a.x, 2.7, 1e-12);
    EXPECT_NEAR(a.y, 0.0, 1e-12);
    // body 90 + dir -90 = 0; power clamped to 100.
    EXPECT_NEAR(m.accel(150.0, -90.0, AngleDeg(90.0), 0.02).x, 2.0, 1e-12);
    EXPECT_NEAR(m.kickedVelocity({0.0, 0.0}, a).x, 2.7, 1e-12);
    EXPECT_NEAR(m.kickedVelocity({1.0, 0.0}, a).x, 3.0, 1e-12);  // 3.7 -> 3
    EXPECT_NEAR(m.maxAccel(0.0135), 1.35, 1e-12);
    EXPECT_NEAR(m.maxAccel(0.03), 2.7, 1e-12);  // 3 capped by ball_accel_max
    EXPECT_DOUBLE_EQ(m.maxAccel(0.0), 0.0);
}

TEST(KickModel, NoiseBound) {
    const KickModel m;
    // best case: power 100, touching, in front, ball at rest:
    // 0.1 * 1 * ((0.5 + 0) + (0.5 + 0)) = 0.1
    EXPECT_NEAR(m.noiseMax(100.0, 0.385, 0.0, 0.0), 0.1, 1e-12);
    // worst case: edge, behind, ball at 3 * 0.94: 0.1 * (1 + 1) = 0.2
    EXPECT_NEAR(m.noiseMax(100.0, 1.085, 180.0, 3.0 * 0.94), 0.2, 1e-12);
    // scales with |power| / maxpower
    EXPECT_NEAR(m.noiseMax(-50.0, 0.385, 0.0, 0.0), 0.05, 1e-12);
}

TEST(KickModel, InverseHandWorked) {
    const KickModel m;
    // Ball moving (0.5, 0), wanted (0, 2): accel (-0.5, 2), |a| = 2.0615528
    // power = 2.0615528 / 0.027 = 76.3538, dir = atan2(2, -0.5) = 104.0362 deg.
    const auto cmd = m.commandFor({0.5, 0.0}, {0.0, 2.0}, AngleDeg(0.0), 0.027);
    ASSERT_TRUE(cmd.has_value());
    EXPECT_NEAR(cmd->power, std::sqrt(4.25) / 0.027, 1e-9);
    EXPECT_NEAR(cmd->dir, 104.0362435, 1e-6);
    // Too fast, or beyond what this rate can give.
    EXPECT_FALSE(m.commandFor({0.0, 0.0}, {3.2, 0.0}, AngleDeg(0.0), 0.027).has_value());
    EXPECT_FALSE(m.commandFor({0.0, 0.0}, {2.0, 0.0}, AngleDeg(0.0), 0.0135).has_value());
    EXPECT_FALSE(m.commandFor({0.0, 0.0}, {1.0, 0.0}, AngleDeg(0.0), 0.0).has_value());
}

TEST(KickModel, InverseReproducesTheTarget) {
    const KickModel m;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int solved = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vector2D player(u(rng) * 10.0, u(rng) * 10.0);
        const AngleDeg body(u(rng) * 180.0);
        const Vector2D ball = player + Vector2D::polar2vector(0.4 + 0.68 * (u(rng) + 1.0) / 2.0,
                                                              AngleDeg(u(rng) * 180.0));
        const Vector2D ball_vel(u(rng), u(rng));
        const Vector2D target =
            Vector2D::polar2vector(1.5 * (u(rng) + 1.0), AngleDeg(u(rng) * 180.0));
        const double rate = m.kickRate(player, body, ball);
        const auto cmd = m.commandFor(ball_vel, target, body, rate);
        if (!cmd) {
            // Unreachable means the needed accel really exceeds what is possible.
            EXPECT_GT((target - ball_vel).r(), m.maxAccel(rate) - 1e-9);
            continue;
        }
        ++solved;
        EXPECT_GE(cmd->power, 0.0);
        EXPECT_LE(cmd->power, 100.0);
        const Vector2D got = m.kickedVelocity(ball_vel, m.accel(cmd->power, cmd->dir, body, rate));
        EXPECT_NEAR(got.x, target.x, 1e-9);
        EXPECT_NEAR(got.y, target.y, 1e-9);
    }
    EXPECT_GT(solved, 500);
}

TEST(KickModel, MaxSpeedToward) {
    const KickModel m;
    EXPECT_NEAR(*m.maxSpeedToward({0.0, 0.0}, AngleDeg(30.0), 0.027), 2.7, 1e-12);
    EXPECT_NEAR(*m.maxSpeedToward({1.0, 0.0}, AngleDeg(0.0), 0.027), 3.0, 1e-12);
    // Across component 1: sqrt(2.7^2 - 1) = sqrt(6.29) = 2.50799
    EXPECT_NEAR(*m.maxSpeedToward({0.0, 1.0}, AngleDeg(0.0), 0.027), std::sqrt(6.29), 1e-12);
    // Ball crossing at 3 with only 1.0 of accel: no way to send it along x.
    EXPECT_FALSE(m.maxSpeedToward({0.0, 3.0}, AngleDeg(0.0), 0.01).has_value());
}

}  // namespace
}  // namespace ss2d
