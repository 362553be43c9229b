#include "param/player_type.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ss2d {
namespace {

constexpr double kEps = 1e-9;

TEST(PlayerTypeTest, DefaultsEqualServerValues) {
    const ServerParam sp;
    const PlayerType t = PlayerType::makeDefault(sp);
    EXPECT_EQ(t.id, 0);
    EXPECT_DOUBLE_EQ(t.player_speed_max, 1.05);
    EXPECT_DOUBLE_EQ(t.stamina_inc_max, 45.0);
    EXPECT_DOUBLE_EQ(t.player_decay, 0.4);
    EXPECT_DOUBLE_EQ(t.inertia_moment, 5.0);
    EXPECT_DOUBLE_EQ(t.dash_power_rate, 0.006);
    EXPECT_DOUBLE_EQ(t.player_size, 0.3);
    EXPECT_DOUBLE_EQ(t.kickable_margin, 0.7);
    EXPECT_DOUBLE_EQ(t.kick_rand, 0.1);
    EXPECT_DOUBLE_EQ(t.extra_stamina, 50.0);
    EXPECT_DOUBLE_EQ(t.effort_max, 1.0);
    EXPECT_DOUBLE_EQ(t.effort_min, 0.6);
    EXPECT_DOUBLE_EQ(t.kick_power_rate, 0.027);
    EXPECT_DOUBLE_EQ(t.foul_detect_probability, 0.5);
    EXPECT_DOUBLE_EQ(t.catchable_area_l_stretch, 1.0);
    EXPECT_DOUBLE_EQ(t.unum_far_length, 20.0);
    EXPECT_DOUBLE_EQ(t.unum_too_far_length, 40.0);
    EXPECT_NEAR(t.team_far_length, std::sqrt(105.0 * 105.0 + 68.0 * 68.0), 1e-12);
    EXPECT_NEAR(t.flag_max_observation_length, 125.096, 1e-3);
    EXPECT_DOUBLE_EQ(t.dist_noise_rate, 0.0125);
    EXPECT_DOUBLE_EQ(t.land_focus_dist_noise_rate, 0.00125);
    EXPECT_EQ(PlayerType::paramCount(), 30u);  // id + 29 values
}

TEST(PlayerTypeTest, MakeDefaultFollowsServerParam) {
    ServerParam sp;
    sp.player_decay = 0.5;
    sp.effort_init = 0.9;  // type 0's effort_max comes from effort_init
    sp.effort_min = 0.5;
    sp.kickable_margin = 0.8;
    sp.dist_noise_rate = 0.02;
    const PlayerType t = PlayerType::makeDefault(sp);
    EXPECT_DOUBLE_EQ(t.player_decay, 0.5);
    EXPECT_DOUBLE_EQ(t.effort_max, 0.9);
    EXPECT_DOUBLE_EQ(t.effort_min, 0.5);
    EXPECT_DOUBLE_EQ(t.kickable_margin, 0.8);
    EXPECT_DOUBLE_EQ(t.dist_noise_rate, 0.02);
}

TEST(PlayerTypeTest, SetAndApply) {
    PlayerType t;
    EXPECT_EQ(t.set("id", "5"), SetResult::Ok);
    EXPECT_EQ(t.id, 5);
    EXPECT_EQ(t.set("kickable_margin", "0.8"), SetResult::Ok);
    EXPECT_DOUBLE_EQ(t.kickable_margin, 0.8);
    EXPECT_EQ(t.set("player_decay", "fast"), SetResult::BadValue);
    EXPECT_DOUBLE_EQ(t.player_decay, 0.4);
    EXPECT_EQ(t.set("id", "1.0"), SetResult::BadValue);
    EXPECT_EQ(t.id, 5);
    EXPECT_EQ(t.set("speed", "1"), SetResult::UnknownName);
    const auto failed =
        t.apply({{"id", "7"}, {"player_decay", "0.45"}, {"effort_max", ""}, {"zzz", "0"}});
    ASSERT_EQ(failed.size(), 2u);
    EXPECT_EQ(failed[0], "effort_max");
    EXPECT_EQ(failed[1], "zzz");
    EXPECT_EQ(t.id, 7);
    EXPECT_DOUBLE_EQ(t.player_decay, 0.45);
    EXPECT_EQ(t.get("id"), "7");
    EXPECT_EQ(t.get("player_decay"), "0.45");
}

TEST(PlayerTypeTest, KickableArea) {
    const ServerParam sp;
    PlayerType t = PlayerType::makeDefault(sp);
    EXPECT_NEAR(t.kickableArea(sp), 1.085, kEps);  // 0.3 + 0.7 + 0.085
    t.kickable_margin = 0.8;
    EXPECT_NEAR(t.kickableArea(sp), 1.185, kEps);
}

TEST(PlayerTypeTest, KickRateFollowsKickModel) {
    const ServerParam sp;
    const PlayerType t = PlayerType::makeDefault(sp);
    const double touch = 0.3 + 0.085;  // centre distance with zero gap
    EXPECT_NEAR(t.kickRate(touch, 0.0, sp), 0.027, kEps);
    // Worst case: ball at the edge of the kickable area, behind: 50% left.
    EXPECT_NEAR(t.kickRate(touch + 0.7, 180.0, sp), 0.0135, kEps);
    // Half margin, 90 degrees: 1 - 0.125 - 0.125 = 0.75.
    EXPECT_NEAR(t.kickRate(touch + 0.35, 90.0, sp), 0.02025, kEps);
    EXPECT_NEAR(t.kickRate(touch + 0.35, -90.0, sp), 0.02025, kEps);
    // 270 degrees is 90 degrees the other way: 1 - 0.125.
    EXPECT_NEAR(t.kickRate(touch, 270.0, sp), 0.023625, kEps);
    // Overlapping ball counts as zero gap.
    EXPECT_NEAR(t.kickRate(0.1, 0.0, sp), 0.027, kEps);
    // Out of reach or bad input: no kick at all.
    EXPECT_DOUBLE_EQ(t.kickRate(1.09, 0.0, sp), 0.0);
    EXPECT_DOUBLE_EQ(t.kickRate(std::nan(""), 0.0, sp), 0.0);
}

TEST(PlayerTypeTest, CatchAreas) {
    ServerParam sp;
    PlayerType t = PlayerType::makeDefault(sp);
    EXPECT_NEAR(t.reliableCatchLength(sp), 1.2, kEps);
    EXPECT_NEAR(t.maxCatchLength(sp), 1.2, kEps);
    EXPECT_NEAR(t.maxCatchableArea(sp), 1.3, kEps);  // hypot(1.2, 0.5)
    EXPECT_DOUBLE_EQ(t.catchProbability(1.0, 0.0, sp), 1.0);
    EXPECT_DOUBLE_EQ(t.catchProbability(1.25, 0.0, sp), 0.0);
    EXPECT_DOUBLE_EQ(t.catchProbability(1.0, 0.55, sp), 0.0);
    EXPECT_DOUBLE_EQ(t.catchProbability(-0.1, 0.0, sp), 0.0);

    t.catchable_area_l_stretch = 1.3;  // delta = 1.2 * 0.3 = 0.36
    EXPECT_NEAR(t.reliableCatchLength(sp), 0.84, kEps);
    EXPECT_NEAR(t.maxCatchLength(sp), 1.56, kEps);
    EXPECT_NEAR(t.reliableCatchableArea(sp), std::hypot(0.84, 0.5), kEps);
    EXPECT_NEAR(t.maxCatchableArea(sp), 1.6381697103780182, kEps);
    EXPECT_DOUBLE_EQ(t.catchProbability(0.5, 0.4, sp), 1.0);
    EXPECT_NEAR(t.catchProbability(1.2, 0.0, sp), 0.5, kEps);  // midway through the band
    EXPECT_DOUBLE_EQ(t.catchProbability(1.6, 0.0, sp), 0.0);
    sp.catch_probability = 0.8;
    EXPECT_NEAR(t.catchProbability(1.2, 0.0, sp), 0.4, kEps);
}

TEST(PlayerTypeTest, RealSpeedMaxDefault) {
    const ServerParam sp;
    const PlayerType t = PlayerType::makeDefault(sp);
    // accel = 100 * 0.006 * 1.0 = 0.6; terminal 0.6 / (1 - 0.4) = 1.0 < 1.05.
    EXPECT_NEAR(t.dashAccelMax(sp), 0.6, kEps);
    EXPECT_NEAR(t.realSpeedMax(sp), 1.0, kEps);
}

TEST(PlayerTypeTest, RealSpeedMaxCapped) {
    const ServerParam sp;
    PlayerType t = PlayerType::makeDefault(sp);
    t.dash_power_rate = 0.008;  // accel 0.8, terminal 1.333 -> capped at 1.05
    EXPECT_NEAR(t.realSpeedMax(sp), 1.05, kEps);
    t.dash_power_rate = 0.02;  // edp 2.0 -> player_accel_max 1.0
    EXPECT_NEAR(t.dashAccelMax(sp), 1.0, kEps);
    EXPECT_NEAR(t.realSpeedMax(sp), 1.05, kEps);
    t.dash_power_rate = 0.006;
    t.effort_max = 0.8;  // accel 0.48, terminal 0.8
    EXPECT_NEAR(t.realSpeedMax(sp), 0.8, kEps);
    t.dash_power_rate = 0.0;
    EXPECT_DOUBLE_EQ(t.realSpeedMax(sp), 0.0);
    t.dash_power_rate = 0.006;
    t.effort_max = 1.0;
    t.player_decay = 1.0;  // no decay: only the cap limits speed
    EXPECT_NEAR(t.realSpeedMax(sp), 1.05, kEps);
}

TEST(PlayerTypeTest, CyclesToReachMaxSpeed) {
    const ServerParam sp;
    PlayerType t = PlayerType::makeDefault(sp);
    // Speeds 0.6, 0.84, 0.936, 0.9744, 0.98976, 0.995904 against 1.0.
    EXPECT_EQ(t.cyclesToReachMaxSpeed(sp, 0.01), 6);
    EXPECT_EQ(t.cyclesToReachMaxSpeed(sp, 0.05), 4);
    t.dash_power_rate = 0.008;  // 0.8, then min(0.32 + 0.8, 1.05) = 1.05
    EXPECT_EQ(t.cyclesToReachMaxSpeed(sp, 0.0), 2);
    t.dash_power_rate = 0.0;
    EXPECT_EQ(t.cyclesToReachMaxSpeed(sp), 0);
}

TEST(PlayerTypeTest, DashDistanceTableDefault) {
    const ServerParam sp;
    const PlayerType t = PlayerType::makeDefault(sp);
    const DashDistanceTable table = t.dashDistanceTable(sp);
    ASSERT_EQ(table.size(), 50);
    const auto& d = table.distances();
    EXPECT_DOUBLE_EQ(d[0], 0.0);
    EXPECT_NEAR(d[1], 0.6, kEps);
    EXPECT_NEAR(d[2], 1.44, kEps);     // + 0.84
    EXPECT_NEAR(d[3], 2.376, kEps);    // + 0.936
    EXPECT_NEAR(d[4], 3.3504, kEps);   // + 0.9744
    EXPECT_NEAR(d[5], 4.34016, kEps);  // + 0.98976
    // Uncapped closed form: sum of 1 - 0.4^k = n - (0.4 / 0.6) * (1 - 0.4^n).
    for (int n = 1; n <= 50; ++n) {
        const double expected = n - (0.4 / 0.6) * (1.0 - std::pow(0.4, n));
        EXPECT_NEAR(d[static_cast<std::size_t>(n)], expected, 1e-9) << "n = " << n;
        EXPECT_GT(d[static_cast<std::size_t>(n)], d[static_cast<std::size_t>(n - 1)]);
    }
    EXPECT_NEAR(table.cruiseSpeed(), 1.0, kEps);
    EXPECT_NEAR(table.distanceAfter(52), 49.333333333333336 + 2.0, 1e-9);
    EXPECT_DOUBLE_EQ(table.distanceAfter(-3), 0.0);
}

TEST(PlayerTypeTest, DashDistanceTableCapped) {
    const ServerParam sp;
    PlayerType t = PlayerType::makeDefault(sp);
    t.dash_power_rate = 0.008;
    const auto d = t.dashDistanceTable(sp, 4).distances();
    ASSERT_EQ(d.size(), 5u);
    EXPECT_NEAR(d[1], 0.8, kEps);
    EXPECT_NEAR(d[2], 1.85, kEps);  // speed capped at 1.05
    EXPECT_NEAR(d[3], 2.9, kEps);
    EXPECT_NEAR(d[4], 3.95, kEps);
}

TEST(PlayerTypeTest, CyclesToCover) {
    const ServerParam sp;
    PlayerType t = PlayerType::makeDefault(sp);
    const DashDistanceTable table = t.dashDistanceTable(sp);
    EXPECT_EQ(table.cyclesToCover(0.0), 0);
    EXPECT_EQ(table.cyclesToCover(-2.0), 0);
    EXPECT_EQ(table.cyclesToCover(0.6), 1);
    EXPECT_EQ(table.cyclesToCover(0.61), 2);
    EXPECT_EQ(table.cyclesToCover(1.44), 2);
    EXPECT_EQ(table.cyclesToCover(2.0), 3);
    EXPECT_EQ(table.cyclesToCover(49.0), 50);
    // Past the table: 49.3333 after 50 cycles, then 1.0 per cycle.
    EXPECT_EQ(table.cyclesToCover(49.333333333333336 + 2.5), 53);
    EXPECT_EQ(table.cyclesToCover(std::nan("")), DashDistanceTable::kNever);
    EXPECT_EQ(table.cyclesToCover(1e300), DashDistanceTable::kNever);
    EXPECT_EQ(t.cyclesToCover(2.0, sp), 3);

    t.dash_power_rate = 0.0;  // cannot move at all
    EXPECT_EQ(t.cyclesToCover(1.0, sp), DashDistanceTable::kNever);
    EXPECT_EQ(t.cyclesToCover(0.0, sp), 0);

    const DashDistanceTable empty;
    EXPECT_EQ(empty.size(), 0);
    EXPECT_EQ(empty.cyclesToCover(1.0), DashDistanceTable::kNever);
    EXPECT_DOUBLE_EQ(empty.distanceAfter(5), 0.0);
}

TEST(PlayerTypeTest, CoversAgreesWithCyclesToCover) {
    // covers(d, n) answers cyclesToCover(d) <= n without the search, in and past the table.
    const ServerParam sp;
    const DashDistanceTable table = PlayerType::makeDefault(sp).dashDistanceTable(sp);
    for (double d = -1.0; d <= 60.0; d += 0.137) {
        const int need = table.cyclesToCover(d);
        for (int n = -1; n <= 60; ++n) {
            EXPECT_EQ(table.covers(d, n), need <= n) << "d = " << d << ", n = " << n;
        }
    }
    EXPECT_FALSE(table.covers(std::nan(""), 10));
    EXPECT_FALSE(DashDistanceTable().covers(1.0, 10));
    EXPECT_TRUE(DashDistanceTable().covers(0.0, 0));
}

TEST(PlayerTypeTest, ADippingTableCountsTheDistanceCoveredWithin) {
    // Odd parameters could make a table dip; the lookups read it as the distance covered
    // within n cycles, the running maximum, and the binary search stays exact.
    const DashDistanceTable table({0.0, 1.0, 0.8, 2.0}, 1.0);
    EXPECT_DOUBLE_EQ(table.distanceAfter(2), 1.0);
    EXPECT_EQ(table.cyclesToCover(0.9), 1);
    EXPECT_EQ(table.cyclesToCover(1.5), 3);
    EXPECT_TRUE(table.covers(0.9, 2));
    EXPECT_FALSE(table.covers(1.5, 2));
}

TEST(PlayerTypeTest, StaminaAndPower) {
    const ServerParam sp;
    const PlayerType t = PlayerType::makeDefault(sp);
    EXPECT_DOUBLE_EQ(t.staminaPerCycleAtMaxDash(sp), 55.0);      // 100 - 45
    EXPECT_NEAR(t.dashPowerToKeepSpeed(1.0, 1.0), 100.0, 1e-9);  // 1.0 * 0.6 / 0.006
    EXPECT_NEAR(t.dashPowerToKeepSpeed(0.5, 0.5), 100.0, 1e-9);  // 0.5 * 0.6 / 0.003
    EXPECT_EQ(t.dashPowerToKeepSpeed(1.0, 0.0), std::numeric_limits<double>::infinity());
}

TEST(PlayerTypeTest, EffectiveTurn) {
    const PlayerType t;  // inertia_moment 5
    EXPECT_DOUBLE_EQ(t.effectiveTurn(180.0, 0.0), 180.0);
    EXPECT_NEAR(t.effectiveTurn(180.0, 0.5), 180.0 / 3.5, kEps);  // 51.43 degrees
    EXPECT_NEAR(t.effectiveTurn(-90.0, 1.0), -15.0, kEps);
    PlayerType agile;
    agile.inertia_moment = 2.5;
    EXPECT_NEAR(agile.effectiveTurn(180.0, 0.5), 80.0, kEps);  // 180 / 2.25
}

}  // namespace
}  // namespace ss2d
