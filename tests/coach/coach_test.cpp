#include <gtest/gtest.h>

#include "sample_coach.h"

namespace ss2d {
namespace {

// Types 1..17 with speeds set by hand: type id k runs realSpeedMax via dash_power_rate.
PlayerTypes typesWithRates(const ServerParam& sp, const std::vector<double>& rates) {
    PlayerTypes types(sp);
    for (std::size_t i = 0; i < rates.size(); ++i) {
        PlayerType t = PlayerType::makeDefault(sp);
        t.id = static_cast<int>(i + 1);
        t.dash_power_rate = rates[i];
        t.player_speed_max = 1.2;
        types.set(t);
    }
    return types;
}

TEST(SampleCoach, FastestTypesGoToTheForwardsOncePerType) {
    const ServerParam sp;
    const PlayerParam pp;  // pt_max 1
    // Type 3 fastest (terminal speed 0.0070*100/0.6 = 1.1667), then 1 (1.0833); type 2 is
    // slower than the default (1.0) and must not be used.
    std::vector<double> rates(17, 0.0055);
    rates[0] = 0.0065;
    rates[1] = 0.0050;
    rates[2] = 0.0070;
    for (std::size_t i = 3; i < rates.size(); ++i) rates[i] = 0.0055;  // slower than default
    const PlayerTypes types = typesWithRates(sp, rates);
    const auto plan = SampleCoach::assignTypes(types, sp, pp);
    EXPECT_EQ(plan[11], 3);
    EXPECT_EQ(plan[10], 1);
    EXPECT_EQ(plan[1], 0);  // the goalie keeps the default
    for (int unum = 2; unum <= 9; ++unum)
        EXPECT_EQ(plan[static_cast<std::size_t>(unum)], 0) << unum;
}

TEST(SampleCoach, PtMaxAllowsATypeTwice) {
    const ServerParam sp;
    PlayerParam pp;
    pp.pt_max = 2;
    std::vector<double> rates(17, 0.0055);
    rates[4] = 0.0068;  // only type 5 beats the default
    const auto plan = SampleCoach::assignTypes(typesWithRates(sp, rates), sp, pp);
    EXPECT_EQ(plan[11], 5);
    EXPECT_EQ(plan[10], 5);
    EXPECT_EQ(plan[9], 0);
}

}  // namespace
}  // namespace ss2d
