#include "param/server_param.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace ss2d {
namespace {

TEST(ServerParamTest, DefaultsMatchRcssserver19) {
    const ServerParam sp;
    EXPECT_DOUBLE_EQ(sp.ball_decay, 0.94);
    EXPECT_DOUBLE_EQ(sp.ball_size, 0.085);
    EXPECT_DOUBLE_EQ(sp.ball_speed_max, 3.0);
    EXPECT_DOUBLE_EQ(sp.player_speed_max, 1.05);
    EXPECT_DOUBLE_EQ(sp.player_decay, 0.4);
    EXPECT_DOUBLE_EQ(sp.player_accel_max, 1.0);
    EXPECT_DOUBLE_EQ(sp.dash_power_rate, 0.006);
    EXPECT_DOUBLE_EQ(sp.kick_power_rate, 0.027);
    EXPECT_DOUBLE_EQ(sp.stamina_max, 8000.0);
    EXPECT_DOUBLE_EQ(sp.stamina_inc_max, 45.0);
    EXPECT_DOUBLE_EQ(sp.stamina_capacity, 130600.0);
    EXPECT_DOUBLE_EQ(sp.extra_stamina, 50.0);
    EXPECT_DOUBLE_EQ(sp.back_dash_rate, 0.7);
    EXPECT_DOUBLE_EQ(sp.side_dash_rate, 0.4);
    EXPECT_DOUBLE_EQ(sp.dash_angle_step, 1.0);
    EXPECT_DOUBLE_EQ(sp.max_dash_power, 100.0);
    EXPECT_DOUBLE_EQ(sp.min_dash_power, 0.0);
    EXPECT_DOUBLE_EQ(sp.catchable_area_l, 1.2);
    EXPECT_DOUBLE_EQ(sp.catchable_area_w, 1.0);
    EXPECT_DOUBLE_EQ(sp.goal_width, 14.02);
    EXPECT_DOUBLE_EQ(sp.tackle_width, 1.25);
    EXPECT_DOUBLE_EQ(sp.max_catch_angle, 90.0);
    EXPECT_DOUBLE_EQ(sp.dist_noise_rate, 0.0125);
    EXPECT_DOUBLE_EQ(sp.land_dist_noise_rate, 0.00125);
    EXPECT_EQ(sp.half_time, 300);
    EXPECT_EQ(sp.extra_half_time, 100);
    EXPECT_EQ(sp.simulator_step, 100);
    EXPECT_EQ(sp.send_step, 150);
    EXPECT_EQ(sp.port, 6000);
    EXPECT_EQ(sp.catch_ban_cycle, 5);
    EXPECT_EQ(sp.illegal_defense_number, 0);
    EXPECT_TRUE(sp.use_offside);
    EXPECT_FALSE(sp.synch_mode);
    EXPECT_FALSE(sp.golden_goal);
    EXPECT_TRUE(sp.text_logging);
    EXPECT_EQ(sp.landmark_file, "~/.rcssserver-landmark.xml");
    EXPECT_EQ(sp.log_date_format, "%Y%m%d%H%M%S-");
    EXPECT_EQ(sp.team_l_start, "");
}

TEST(ServerParamTest, TableCoversEveryV19Parameter) {
    // rcssserver 19 sends 200 entries in (server_param ...) to a v19 player.
    EXPECT_EQ(ServerParam::paramCount(), 200u);
    const auto names = ServerParam::names();
    const std::set<std::string_view> unique(names.begin(), names.end());
    EXPECT_EQ(unique.size(), names.size());
    EXPECT_TRUE(ServerParam::has("ball_decay"));
    EXPECT_TRUE(ServerParam::has("land_focus_dist_noise_rate"));
    EXPECT_FALSE(ServerParam::has("no_such_param"));
    EXPECT_FALSE(ServerParam::has(""));
}

TEST(ServerParamTest, SetGoodValues) {
    ServerParam sp;
    EXPECT_EQ(sp.set("ball_decay", "0.9"), SetResult::Ok);
    EXPECT_DOUBLE_EQ(sp.ball_decay, 0.9);
    EXPECT_EQ(sp.set("ball_speed_max", "3"), SetResult::Ok);  // integer text for a double
    EXPECT_DOUBLE_EQ(sp.ball_speed_max, 3.0);
    EXPECT_EQ(sp.set("player_rand", "1e-2"), SetResult::Ok);
    EXPECT_DOUBLE_EQ(sp.player_rand, 0.01);
    EXPECT_EQ(sp.set("min_dash_power", "-100"), SetResult::Ok);
    EXPECT_DOUBLE_EQ(sp.min_dash_power, -100.0);
    EXPECT_EQ(sp.set("half_time", " 600 "), SetResult::Ok);  // surrounding blanks ignored
    EXPECT_EQ(sp.half_time, 600);
    EXPECT_EQ(sp.set("keepaway_start", "-1"), SetResult::Ok);
    EXPECT_EQ(sp.keepaway_start, -1);
    EXPECT_EQ(sp.set("use_offside", "0"), SetResult::Ok);
    EXPECT_FALSE(sp.use_offside);
    EXPECT_EQ(sp.set("use_offside", "true"), SetResult::Ok);
    EXPECT_TRUE(sp.use_offside);
    EXPECT_EQ(sp.set("synch_mode", "on"), SetResult::Ok);
    EXPECT_TRUE(sp.synch_mode);
    EXPECT_EQ(sp.set("team_l_start", "\"./start.sh\""), SetResult::Ok);
    EXPECT_EQ(sp.team_l_start, "./start.sh");
    EXPECT_EQ(sp.set("fixed_teamname_l", "\"\""), SetResult::Ok);
    EXPECT_EQ(sp.fixed_teamname_l, "");
    EXPECT_EQ(sp.set("fixed_teamname_r", "HELIOS"), SetResult::Ok);  // unquoted also accepted
    EXPECT_EQ(sp.fixed_teamname_r, "HELIOS");
}

TEST(ServerParamTest, BadValuesLeaveFieldUnchanged) {
    ServerParam sp;
    EXPECT_EQ(sp.set("ball_decay", "abc"), SetResult::BadValue);
    EXPECT_EQ(sp.set("ball_decay", ""), SetResult::BadValue);
    EXPECT_EQ(sp.set("ball_decay", "0.9x"), SetResult::BadValue);
    EXPECT_EQ(sp.set("ball_decay", "nan"), SetResult::BadValue);
    EXPECT_EQ(sp.set("ball_decay", "inf"), SetResult::BadValue);
    EXPECT_DOUBLE_EQ(sp.ball_decay, 0.94);
    EXPECT_EQ(sp.set("half_time", "300.5"), SetResult::BadValue);
    EXPECT_EQ(sp.set("half_time", "99999999999"), SetResult::BadValue);  // overflows int
    EXPECT_EQ(sp.half_time, 300);
    EXPECT_EQ(sp.set("use_offside", "2"), SetResult::BadValue);
    EXPECT_EQ(sp.set("use_offside", "yes please"), SetResult::BadValue);
    EXPECT_TRUE(sp.use_offside);
    EXPECT_EQ(sp.set("landmark_file", "\"unterminated"), SetResult::BadValue);
    EXPECT_EQ(sp.set("landmark_file", "\""), SetResult::BadValue);
    EXPECT_EQ(sp.landmark_file, "~/.rcssserver-landmark.xml");
}

TEST(ServerParamTest, UnknownNameChangesNothing) {
    ServerParam sp;
    EXPECT_EQ(sp.set("ball_decayy", "0.5"), SetResult::UnknownName);
    EXPECT_EQ(sp.set("", "0.5"), SetResult::UnknownName);
    EXPECT_EQ(sp.set("BALL_DECAY", "0.5"), SetResult::UnknownName);  // names are case-sensitive
    EXPECT_DOUBLE_EQ(sp.ball_decay, 0.94);
    EXPECT_STREQ(toString(SetResult::UnknownName), "unknown name");
    EXPECT_STREQ(toString(SetResult::BadValue), "bad value");
    EXPECT_STREQ(toString(SetResult::Ok), "ok");
}

TEST(ServerParamTest, ApplyReportsOnlyFailures) {
    ServerParam sp;
    const ParamList list = {
        {"ball_decay", "0.95"},   {"half_time", "200"},      {"bogus", "1"},
        {"stamina_max", "x"},     {"team_r_start", "\"a\""}, {"golden_goal", "1"},
        {"player_decay", "0.45"},
    };
    const auto failed = sp.apply(list);
    ASSERT_EQ(failed.size(), 2u);
    EXPECT_EQ(failed[0], "bogus");
    EXPECT_EQ(failed[1], "stamina_max");
    EXPECT_DOUBLE_EQ(sp.ball_decay, 0.95);
    EXPECT_EQ(sp.half_time, 200);
    EXPECT_DOUBLE_EQ(sp.stamina_max, 8000.0);
    EXPECT_EQ(sp.team_r_start, "a");
    EXPECT_TRUE(sp.golden_goal);
    EXPECT_DOUBLE_EQ(sp.player_decay, 0.45);
    EXPECT_TRUE(sp.apply({}).empty());
}

TEST(ServerParamTest, GetRendersLikeTheServer) {
    ServerParam sp;
    EXPECT_EQ(sp.get("ball_decay"), "0.94");
    EXPECT_EQ(sp.get("half_time"), "300");
    EXPECT_EQ(sp.get("use_offside"), "1");
    EXPECT_EQ(sp.get("golden_goal"), "0");
    EXPECT_EQ(sp.get("log_date_format"), "\"%Y%m%d%H%M%S-\"");
    EXPECT_FALSE(sp.get("nope").has_value());
}

TEST(ServerParamTest, ForEachRoundTripsThroughSet) {
    ServerParam a;
    a.ball_decay = 0.123456789;
    a.half_time = 42;
    a.team_l_start = "x y";
    a.synch_mode = true;
    ServerParam b;
    std::size_t visited = 0;
    a.forEach([&](std::string_view name, const std::string& value) {
        ++visited;
        EXPECT_EQ(b.set(name, value), SetResult::Ok) << name << " = " << value;
    });
    EXPECT_EQ(visited, ServerParam::paramCount());
    EXPECT_DOUBLE_EQ(b.ball_decay, 0.123456789);
    EXPECT_EQ(b.half_time, 42);
    EXPECT_EQ(b.team_l_start, "x y");
    EXPECT_TRUE(b.synch_mode);
}

TEST(ServerParamTest, FieldConstants) {
    EXPECT_DOUBLE_EQ(ServerParam::PITCH_LENGTH, 105.0);
    EXPECT_DOUBLE_EQ(ServerParam::PITCH_WIDTH, 68.0);
    EXPECT_DOUBLE_EQ(ServerParam::PITCH_HALF_LENGTH, 52.5);
    EXPECT_DOUBLE_EQ(ServerParam::PITCH_HALF_WIDTH, 34.0);
    EXPECT_DOUBLE_EQ(ServerParam::PENALTY_AREA_LENGTH, 16.5);
    EXPECT_DOUBLE_EQ(ServerParam::PENALTY_AREA_WIDTH, 40.32);
    EXPECT_DOUBLE_EQ(ServerParam::PENALTY_AREA_X, 36.0);  // 52.5 - 16.5
    EXPECT_DOUBLE_EQ(ServerParam::PENALTY_AREA_HALF_WIDTH, 20.16);
    EXPECT_DOUBLE_EQ(ServerParam::GOAL_AREA_X, 47.0);  // 52.5 - 5.5
    EXPECT_DOUBLE_EQ(ServerParam::GOAL_AREA_HALF_WIDTH, 9.16);
    EXPECT_DOUBLE_EQ(ServerParam::DEFAULT_GOAL_WIDTH, 14.02);
    EXPECT_DOUBLE_EQ(ServerParam::CENTER_CIRCLE_R, 9.15);
    EXPECT_DOUBLE_EQ(ServerParam::GOAL_POST_RADIUS, 0.06);
}

TEST(ServerParamTest, DerivedValues) {
    ServerParam sp;
    EXPECT_NEAR(sp.kickableArea(), 0.3 + 0.7 + 0.085, 1e-12);
    EXPECT_NEAR(sp.kickableArea(), 1.085, 1e-12);
    EXPECT_NEAR(sp.controlRadiusWidth(), 1.7, 1e-12);
    EXPECT_DOUBLE_EQ(sp.goalHalfWidth(), 7.01);
    EXPECT_NEAR(sp.catchableArea(), 1.3, 1e-12);  // hypot(1.2, 0.5)
    EXPECT_EQ(sp.halfTimeCycles(), 3000);         // 300 s at 100 ms per cycle
    EXPECT_EQ(sp.extraHalfTimeCycles(), 1000);
    sp.simulator_step = 50;
    EXPECT_EQ(sp.halfTimeCycles(), 6000);
    sp.simulator_step = 0;  // nonsense step must not divide by zero
    EXPECT_EQ(sp.halfTimeCycles(), 300);
    sp.simulator_step = 100;
    sp.goal_width = 20.0;
    EXPECT_DOUBLE_EQ(sp.goalHalfWidth(), 10.0);
}

TEST(ServerParamTest, OurPenaltyAreaIsTheManualsBox) {
    // 16.5 m deep from our goal line (x = -52.5), 40.32 m wide: the line at x = -36, |y| < 20.16.
    EXPECT_TRUE(ServerParam::inOurPenaltyArea(-40.0, 20.0));
    EXPECT_FALSE(ServerParam::inOurPenaltyArea(-40.0, -20.3));
    EXPECT_FALSE(ServerParam::inOurPenaltyArea(-35.9, 0.0));
    EXPECT_FALSE(ServerParam::inOurPenaltyArea(40.0, 0.0));  // their area
    // Grown by a margin on its open sides.
    EXPECT_TRUE(ServerParam::inOurPenaltyArea(-35.5, -20.9, 1.0));
    EXPECT_FALSE(ServerParam::inOurPenaltyArea(-34.9, 0.0, 1.0));
}

}  // namespace
}  // namespace ss2d
