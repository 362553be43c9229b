#include "param/player_param.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

TEST(PlayerParamTest, DefaultsMatchRcssserver19) {
    const PlayerParam pp;
    EXPECT_EQ(pp.player_types, 18);
    EXPECT_EQ(pp.subs_max, 3);
    EXPECT_EQ(pp.pt_max, 1);
    EXPECT_EQ(pp.random_seed, -1);
    EXPECT_FALSE(pp.allow_mult_default_type);
    EXPECT_DOUBLE_EQ(pp.player_speed_max_delta_min, 0.0);
    EXPECT_DOUBLE_EQ(pp.player_speed_max_delta_max, 0.0);
    EXPECT_DOUBLE_EQ(pp.player_decay_delta_min, -0.1);
    EXPECT_DOUBLE_EQ(pp.player_decay_delta_max, 0.1);
    EXPECT_DOUBLE_EQ(pp.inertia_moment_delta_factor, 25.0);
    EXPECT_DOUBLE_EQ(pp.player_size_delta_factor, -100.0);
    EXPECT_DOUBLE_EQ(pp.kickable_margin_delta_min, -0.1);
    EXPECT_DOUBLE_EQ(pp.kickable_margin_delta_max, 0.1);
    EXPECT_DOUBLE_EQ(pp.kick_rand_delta_factor, 1.0);
    EXPECT_DOUBLE_EQ(pp.extra_stamina_delta_min, 0.0);
    EXPECT_DOUBLE_EQ(pp.extra_stamina_delta_max, 50.0);
    EXPECT_DOUBLE_EQ(pp.effort_max_delta_factor, -0.004);
    EXPECT_DOUBLE_EQ(pp.effort_min_delta_factor, -0.004);
    EXPECT_DOUBLE_EQ(pp.new_dash_power_rate_delta_min, -0.0012);
    EXPECT_DOUBLE_EQ(pp.new_dash_power_rate_delta_max, 0.0008);
    EXPECT_DOUBLE_EQ(pp.new_stamina_inc_max_delta_factor, -6000.0);
    EXPECT_DOUBLE_EQ(pp.catchable_area_l_stretch_min, 1.0);
    EXPECT_DOUBLE_EQ(pp.catchable_area_l_stretch_max, 1.3);
    EXPECT_EQ(PlayerParam::paramCount(), 29u);
}

TEST(PlayerParamTest, SetAndApply) {
    PlayerParam pp;
    EXPECT_EQ(pp.set("player_types", "24"), SetResult::Ok);
    EXPECT_EQ(pp.player_types, 24);
    EXPECT_EQ(pp.set("random_seed", "1797164048"), SetResult::Ok);
    EXPECT_EQ(pp.random_seed, 1797164048);
    EXPECT_EQ(pp.set("allow_mult_default_type", "1"), SetResult::Ok);
    EXPECT_TRUE(pp.allow_mult_default_type);
    EXPECT_EQ(pp.set("subs_max", "three"), SetResult::BadValue);
    EXPECT_EQ(pp.subs_max, 3);
    EXPECT_EQ(pp.set("subs_maximum", "4"), SetResult::UnknownName);

    const auto failed = pp.apply(
        {{"pt_max", "2"}, {"kick_rand_delta_factor", "0.5"}, {"player_types", "1.5"}, {"x", "1"}});
    ASSERT_EQ(failed.size(), 2u);
    EXPECT_EQ(failed[0], "player_types");
    EXPECT_EQ(failed[1], "x");
    EXPECT_EQ(pp.pt_max, 2);
    EXPECT_DOUBLE_EQ(pp.kick_rand_delta_factor, 0.5);
    EXPECT_EQ(pp.player_types, 24);
    EXPECT_EQ(pp.get("pt_max"), "2");
    EXPECT_EQ(pp.get("effort_max_delta_factor"), "-0.004");
}

}  // namespace
}  // namespace ss2d
