// Dash / turn / neck with hand-worked numbers (v19 defaults: dash_power_rate 0.006,
// side_dash_rate 0.4, back_dash_rate 0.7, player_decay 0.4, inertia_moment 5,
// player_accel_max 1, player_speed_max 1.05, player_size 0.3).
#include "physics/player_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ss2d {
namespace {

PlayerState atRest(AngleDeg body = AngleDeg(0.0)) {
    PlayerState s;
    s.body = body;
    return s;
}

TEST(PlayerModel, ForwardFullDash) {
    const PlayerModel m;
    // accel = effort 1 * 100 * dir_rate 1 * 0.006 = 0.6
    // u = 0.6 -> pos 0.6, vel 0.6 * 0.4 = 0.24
    // stamina 8000 - 100 = 7900, recovery +min(45, 100) = 7945; capacity 130600 - 45
    const PlayerState r = m.dash(atRest(), 100.0);
    EXPECT_NEAR(r.pos.x, 0.6, 1e-12);
    EXPECT_NEAR(r.vel.x, 0.24, 1e-12);
    EXPECT_NEAR(r.pos.y, 0.0, 1e-12);
    EXPECT_NEAR(r.stamina, 7945.0, 1e-9);
    EXPECT_NEAR(r.capacity, 130555.0, 1e-9);
    EXPECT_DOUBLE_EQ(r.body.degree(), 0.0);
}

TEST(PlayerModel, DirectionRates) {
    const PlayerModel m;
    // |dir| <= 90: 0.4 + 0.6 (1 - |dir|/90); |dir| > 90: 0.7 - 0.3 (1 - (|dir| - 90)/90)
    EXPECT_NEAR(m.dashDirRate(0.0), 1.0, 1e-12);
    EXPECT_NEAR(m.dashDirRate(45.0), 0.7, 1e-12);
    EXPECT_NEAR(m.dashDirRate(-90.0), 0.4, 1e-12);
    EXPECT_NEAR(m.dashDirRate(135.0), 0.55, 1e-12);
    EXPECT_NEAR(m.dashDirRate(180.0), 0.7, 1e-12);
    // dash 100 at 90: 100 * 0.006 * 0.4 = 0.24, to the right of the body (+y for body 0).
    const DashEffect side = m.dashEffect(atRest(), 100.0, 90.0);
    EXPECT_NEAR(side.accel.x, 0.0, 1e-12);
    EXPECT_NEAR(side.accel.y, 0.24, 1e-12);
    EXPECT_NEAR(side.consumed, 100.0, 1e-12);
    // dash 100 at 180 with body 90: 0.42 towards -y.
    const DashEffect back = m.dashEffect(atRest(AngleDeg(90.0)), 100.0, 180.0);
    EXPECT_NEAR(back.accel.x, 0.0, 1e-12);
    EXPECT_NEAR(back.accel.y, -0.42, 1e-12);
    EXPECT_NEAR(m.dashAccelMagnitude(100.0, 135.0, 1.0), 0.33, 1e-12);
    EXPECT_NEAR(m.dashAccelMagnitude(50.0, 0.0, 0.8), 0.24, 1e-12);  // 0.8 * 50 * 0.006
}

TEST(PlayerModel, DirectionIsRoundedToTheStep) {
    const PlayerModel m;  // dash_angle_step 1
    EXPECT_DOUBLE_EQ(m.normalizeDashDir(44.6), 45.0);
    EXPECT_DOUBLE_EQ(m.normalizeDashDir(-200.0), -180.0);
    ServerParam sp;
    sp.dash_angle_step = 45.0;
    const PlayerModel coarse(sp, PlayerType::makeDefault(sp));
    EXPECT_DOUBLE_EQ(coarse.normalizeDashDir(60.0), 45.0);  // rint(60/45) = 1
    EXPECT_DOUBLE_EQ(coarse.normalizeDashDir(70.0), 90.0);  // rint(1.56) = 2
}

TEST(PlayerModel, NegativePowerIsClampedToZeroInV19) {
    const PlayerModel m;  // min_dash_power 0
    const DashEffect e = m.dashEffect(atRest(), -50.0);
    EXPECT_FALSE(e.active);
    EXPECT_EQ(m.dash(atRest(), -50.0).pos, Vector2D(0.0, 0.0));
    // With the old range a backward dash costs twice and pushes backwards.
    ServerParam sp;
    sp.min_dash_power = -100.0;
    const PlayerModel old(sp, PlayerType::makeDefault(sp));
    const DashEffect b = old.dashEffect(atRest(), -50.0);
    EXPECT_TRUE(b.active);
    EXPECT_NEAR(b.consumed, 100.0, 1e-12);
    EXPECT_NEAR(b.accel.x, -0.3, 1e-12);  // 50 * 0.006, reversed
    EXPECT_NEAR(old.dashStaminaNeed(-50.0), 100.0, 1e-12);
}

TEST(PlayerModel, AccelAndSpeedCaps) {
    ServerParam sp;
    PlayerType t = PlayerType::makeDefault(sp);
    t.dash_power_rate = 0.012;  // 100 * 0.012 = 1.2 > player_accel_max 1
    const PlayerModel fast(sp, t);
    EXPECT_NEAR(fast.dash(atRest(), 100.0).pos.x, 1.0, 1e-12);
    // Moving at 1.0 plus 0.6 = 1.6 -> capped to player_speed_max 1.05.
    const PlayerModel m;
    PlayerState s = atRest();
    s.vel = {1.0, 0.0};
    const PlayerState r = m.dash(s, 100.0);
    EXPECT_NEAR(r.pos.x, 1.05, 1e-12);
    EXPECT_NEAR(r.vel.x, 1.05 * 0.4, 1e-12);
    // Without acceleration there is no speed cap (server quirk kept).
    s.vel = {1.2, 0.0};
    EXPECT_NEAR(m.idle(s).pos.x, 1.2, 1e-12);
}

TEST(PlayerModel, StaminaCappedDashTurnsLeft) {
    // stamina 0 + extra 50 < need 100: used 50. Split as the server does:
    // left = 50 * 50/100 = 25, right = 50 * 50/(25 + 50) = 33.33
    // leg powers 50 and 66.67 -> accels 0.3 and 0.4; body accel 0.35;
    // omega = (0.3 - 0.4) / (2 * 0.3) = -1/6 rad = -9.5493 deg.
    const PlayerModel m;
    PlayerState s = atRest();
    s.stamina = 0.0;
    const DashEffect e = m.dashEffect(s, 100.0);
    EXPECT_TRUE(e.active);
    EXPECT_NEAR(e.consumed, 50.0, 1e-12);
    EXPECT_NEAR(e.accel.x, 0.35, 1e-12);
    EXPECT_NEAR(e.turn, -AngleDeg::rad2deg(1.0 / 6.0), 1e-9);
    const PlayerState r = m.dash(s, 100.0);
    EXPECT_NEAR(r.body.degree(), -9.549296586, 1e-6);
    EXPECT_DOUBLE_EQ(r.effort, 0.995);  // stamina 0 <= 2400: effort_dec
}

TEST(PlayerModel, BipedalSingleLegs) {
    const PlayerModel m;
    // Left leg only: need 50, leg power 100 -> 0.6, mean with the idle leg 0.3;
    // the server turns the body (it checks only the left leg): 0.6 / 0.6 = 1 rad.
    const DashEffect l = m.legDashEffect(atRest(), LegDash{100.0, 0.0}, std::nullopt);
    EXPECT_NEAR(l.accel.x, 0.3, 1e-12);
    EXPECT_NEAR(l.consumed, 50.0, 1e-12);
    EXPECT_NEAR(l.turn, AngleDeg::rad2deg(1.0), 1e-9);
    // Right leg only: same acceleration, no rotation.
    const DashEffect r = m.legDashEffect(atRest(), std::nullopt, LegDash{100.0, 0.0});
    EXPECT_NEAR(r.accel.x, 0.3, 1e-12);
    EXPECT_DOUBLE_EQ(r.turn, 0.0);
    // Left forward, right backwards (dir 180, rate 0.7): vl.e = 0.6, vr.e = -0.42
    // accel = (0.6 - 0.42)/2 = 0.09; omega = 1.02 / 0.6 = 1.7 rad.
    const DashEffect spin = m.legDashEffect(atRest(), LegDash{100.0, 0.0}, LegDash{100.0, 180.0});
    EXPECT_NEAR(spin.accel.x, 0.09, 1e-12);
    EXPECT_NEAR(spin.turn, AngleDeg::rad2deg(1.7), 1e-9);
    EXPECT_NEAR(spin.consumed, 100.0, 1e-12);
    // Same command on both legs = the plain dash, no rotation.
    const DashEffect both = m.legDashEffect(atRest(), LegDash{70.0, 30.0}, LegDash{70.0, 30.0});
    const DashEffect plain = m.dashEffect(atRest(), 70.0, 30.0);
    EXPECT_DOUBLE_EQ(both.accel.x, plain.accel.x);
    EXPECT_DOUBLE_EQ(both.turn, 0.0);
    EXPECT_FALSE(m.legDashEffect(atRest(), std::nullopt, std::nullopt).active);
}

TEST(PlayerModel, SlownessOnTop) {
    ServerParam sp;
    sp.slowness_on_top_for_left_team = 0.8;
    const PlayerModel m(sp, PlayerType::makeDefault(sp), TeamSide::Left);
    PlayerState s = atRest();
    s.pos = {0.0, -1.0};
    // 0.6 / 0.8 = 0.75, within the scaled accel cap 1 * 0.8.
    EXPECT_NEAR(m.dash(s, 100.0).pos.x, 0.75, 1e-12);
    EXPECT_NEAR(m.maxSpeedAt(s.pos), 1.05 * 0.8, 1e-12);
    // The right team and the bottom half are unaffected.
    const PlayerModel right(sp, PlayerType::makeDefault(sp), TeamSide::Right);
    EXPECT_NEAR(right.dash(s, 100.0).pos.x, 0.6, 1e-12);
    s.pos = {0.0, 1.0};
    EXPECT_NEAR(m.dash(s, 100.0).pos.x, 0.6, 1e-12);
}

TEST(PlayerModel, DashPowerFor) {
    const PlayerModel m;
    // 0.3 / (1 * 1 * 0.006) = 50; 0.3 sideways needs 0.3 / 0.0024 = 125 > 100.
    EXPECT_NEAR(*m.dashPowerFor(0.3, 0.0, 1.0), 50.0, 1e-9);
    EXPECT_FALSE(m.dashPowerFor(0.3, 90.0, 1.0).has_value());
    EXPECT_FALSE(m.dashPowerFor(0.3, 0.0, 0.0).has_value());
}

TEST(PlayerModel, Turn) {
    const PlayerModel m;
    EXPECT_NEAR(m.effectiveTurn(90.0, 0.0), 90.0, 1e-12);
    // 90 / (1 + 5 * 0.5) = 25.714
    EXPECT_NEAR(m.effectiveTurn(90.0, 0.5), 90.0 / 3.5, 1e-12);
    EXPECT_NEAR(m.effectiveTurn(200.0, 0.0), 180.0, 1e-12);  // moment clamped
    // At 1.05 * 0.4 = 0.42 the largest turn is 180 / 3.1 = 58.06 (manual: about 60).
    EXPECT_NEAR(m.maxTurn(0.42), 180.0 / 3.1, 1e-9);
    EXPECT_NEAR(*m.momentForTurn(60.0, 0.2), 120.0, 1e-9);
    EXPECT_FALSE(m.momentForTurn(100.0, 0.5).has_value());  // needs 350
    PlayerState s = atRest(AngleDeg(170.0));
    s.vel = {0.2, 0.0};
    const PlayerState r = m.turn(s, 40.0);  // 40 / 2 = 20 -> 190 = -170
    EXPECT_NEAR(r.body.degree(), -170.0, 1e-9);
    EXPECT_NEAR(r.pos.x, 0.2, 1e-12);  // still drifts
    EXPECT_NEAR(r.vel.x, 0.08, 1e-12);
    EXPECT_NEAR(m.turnNoiseMax(20.0), 2.0, 1e-12);  // player_rand 0.1
}

TEST(PlayerModel, TurnNeck) {
    const PlayerModel m;
    EXPECT_DOUBLE_EQ(m.turnNeck(80.0, 30.0), 90.0);
    EXPECT_DOUBLE_EQ(m.turnNeck(0.0, -200.0), -90.0);
    EXPECT_DOUBLE_EQ(m.turnNeck(-10.0, 25.0), 15.0);
}

TEST(PlayerModel, BadInputIsHarmless) {
    const PlayerModel m;
    EXPECT_FALSE(m.dashEffect(atRest(), std::nan("")).active);
    EXPECT_DOUBLE_EQ(m.effectiveTurn(std::nan(""), 0.0), 0.0);
    EXPECT_FALSE(m.momentForTurn(std::nan(""), 0.0).has_value());
}

}  // namespace
}  // namespace ss2d
