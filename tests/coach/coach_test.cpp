#include <gtest/gtest.h>

#include <array>
#include <set>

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

TEST(SampleCoach, EveryFieldPlayerGetsTheFastestTypeLeftOncePerType) {
    const ServerParam sp;
    const PlayerParam pp;  // pt_max 1, and the default type counts towards it
    // Type 3 fastest (terminal speed 0.0070*100/0.6 = 1.1667), then 1 (1.0833), then the
    // default (1.0), which the goalie wears; types 4-17 at 0.9167, type 2 slowest (0.8333).
    std::vector<double> rates(17, 0.0055);
    rates[0] = 0.0065;
    rates[1] = 0.0050;
    rates[2] = 0.0070;
    const auto plan = SampleCoach::assignTypes(typesWithRates(sp, rates), sp, pp);
    EXPECT_EQ(plan[1], 0);   // the goalie keeps the default
    EXPECT_EQ(plan[11], 3);  // the first in SampleCoach::kPriority
    EXPECT_EQ(plan[2], 1);   // then a centre back
    std::set<int> worn{plan[1]};
    for (int unum = 2; unum <= 11; ++unum) {
        const int t = plan[static_cast<std::size_t>(unum)];
        EXPECT_TRUE(worn.insert(t).second) << "type " << t << " twice";
        EXPECT_NE(t, 2) << "the slowest type, with faster ones left";
    }
}

TEST(SampleCoach, TheDefaultTypeForAllWhenTheServerAllowsIt) {
    const ServerParam sp;
    PlayerParam pp;
    pp.allow_mult_default_type = true;
    std::vector<double> rates(17, 0.0055);
    rates[2] = 0.0070;
    const auto plan = SampleCoach::assignTypes(typesWithRates(sp, rates), sp, pp);
    EXPECT_EQ(plan[11], 3);
    for (int unum = 1; unum <= 10; ++unum)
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
    EXPECT_EQ(plan[2], 5);
    EXPECT_EQ(plan[3], 0);  // the default's second place (the goalie has the first)
    EXPECT_EQ(plan[10], 1);
}

TEST(SampleCoach, PlayersStillMissingAfterTheWaitKeepTheirTypesAndGetNoChange) {
    PlayerParam pp;  // pt_max 1
    // As the server hands them out: player u wears type u - 1; 9 and 10 never came.
    std::array<int, 12> current{};
    for (int u = 1; u <= 11; ++u) current[static_cast<std::size_t>(u)] = u - 1;
    current[9] = current[10] = 0;
    std::array<bool, 12> here{};
    here.fill(true);
    here[9] = here[10] = false;
    std::array<int, 12> plan = current;
    for (int u = 2; u <= 11; ++u) plan[static_cast<std::size_t>(u)] = u + 5;
    const auto kept = SampleCoach::keepAbsentTypes(plan, current, here);
    EXPECT_EQ(kept[9], 0);
    EXPECT_EQ(kept[10], 0);
    EXPECT_EQ(kept[11], 16);
    EXPECT_EQ(kept[2], 7);
    for (const auto& [unum, type] : SampleCoach::typeChanges(current, kept, 18, pp)) {
        EXPECT_NE(unum, 9);
        EXPECT_NE(unum, 10);
        EXPECT_EQ(type, kept[static_cast<std::size_t>(unum)]);
    }
}

TEST(SampleCoach, TypeChangesGoInAnOrderTheServerAccepts) {
    PlayerParam pp;  // pt_max 1
    // As the server hands them out: player u wears type u - 1.
    std::array<int, 12> current{};
    for (int u = 1; u <= 11; ++u) current[static_cast<std::size_t>(u)] = u - 1;
    std::array<int, 12> plan = current;
    plan[2] = 3;  // 2 and 4 want each other's types: a ring
    plan[4] = 1;
    plan[5] = 9;  // 5 wants 10's type, 10 a new one
    plan[10] = 15;
    plan[11] = 6;  // 11 wants 7's, 7 wants 11's: another ring
    plan[7] = 10;
    const auto changes = SampleCoach::typeChanges(current, plan, 18, pp);
    // Replayed under the server's rule: a type nobody else wears, each time.
    std::array<int, 12> now = current;
    for (const auto& [unum, type] : changes) {
        for (int u = 1; u <= 11; ++u) {
            if (u == unum) continue;
            EXPECT_NE(now[static_cast<std::size_t>(u)], type) << unum << "->" << type;
        }
        now[static_cast<std::size_t>(unum)] = type;
    }
    EXPECT_EQ(now, plan);
    EXPECT_LE(changes.size(), 8u);  // six changes and a parking for each ring
    EXPECT_TRUE(SampleCoach::typeChanges(plan, plan, 18, pp).empty());
}

}  // namespace
}  // namespace ss2d

#include "comm/say_codec.h"
#include "protocol/parser.h"
#include "team_graphic.h"

namespace ss2d {
namespace {

// Feeds a coach message through the parser into the world, as the agent does.
void feed(CoachWorld& w, const std::string& text) {
    auto r = parseCoachMessage(text);
    ASSERT_TRUE(r.ok()) << text;
    w.handle(*r.value);
}

std::string staminaSay(int time, int unum, double fraction, const std::string& team = "ss2d") {
    const auto encoded = comm::encode({comm::StaminaItem{fraction}}, 10);
    return "(hear " + std::to_string(time) + " (p \"" + team + "\" " + std::to_string(unum) +
           ") \"" + encoded.text + "\")";
}

struct SubFixture {
    CoachWorld w;
    std::array<int, 12> fresh{};
    std::array<int, 64> used{};
    SubFixture() { w.game().team_name = "ss2d"; }
};

TEST(SampleCoach, TheTypesWornAtKickOffCountAsUsedSoATiredPlayerGetsAnother) {
    // rcssserver counts every type on the field at the first kick-off as used
    // (Team::assignPlayerTypes): with pt_max 1 a substitution into a player's own type is
    // refused (no_left_of_that_type), and the coach picks a type nobody wears.
    SubFixture f;
    feed(f.w, staminaSay(4500, 9, 0.05));
    SampleCoach::countKickOffTypes(f.w, f.used);
    const int own = f.w.teammate(9).type;
    EXPECT_EQ(f.used[static_cast<std::size_t>(own)], 11);  // all eleven wear the default
    auto sub = SampleCoach::chooseSubstitute(f.w, f.fresh, f.used, 4510);
    EXPECT_TRUE(!sub || sub->type != own);
    // With allow_mult_default_type the default is never used up.
    f.w.game().player_param.allow_mult_default_type = true;
    sub = SampleCoach::chooseSubstitute(f.w, f.fresh, f.used, 4510);
    ASSERT_TRUE(sub);
    EXPECT_EQ(sub->type, 0);
}

TEST(SampleCoach, WithAllowMultDefaultTypeTheDefaultIsNeverFullOnTheField) {
    // His own type (3) is used up, and so is every other but the default, which ten of us
    // wear: over pt_max, yet the server lets anyone into it (OnlineCoach::change_player_type).
    SubFixture f;
    feed(f.w, "(change_player_type 9 3)");
    feed(f.w, staminaSay(4500, 9, 0.05));
    f.used.fill(1);
    f.used[0] = 10;
    ASSERT_GT(f.w.game().player_types.size(), 3);
    EXPECT_FALSE(SampleCoach::chooseSubstitute(f.w, f.fresh, f.used, 4510));
    f.w.game().player_param.allow_mult_default_type = true;
    const auto sub = SampleCoach::chooseSubstitute(f.w, f.fresh, f.used, 4510);
    ASSERT_TRUE(sub);
    EXPECT_EQ(sub->unum, 9);
    EXPECT_EQ(sub->type, 0);
}

TEST(SampleCoach, TheMostTiredPlayerWhoSaidSoIsSubstitutedWithHisOwnType) {
    SubFixture f;
    feed(f.w, staminaSay(4500, 7, 0.20));
    feed(f.w, staminaSay(4501, 9, 0.05));
    feed(f.w, staminaSay(4502, 4, 0.90));             // fresh: not a candidate
    feed(f.w, staminaSay(4502, 10, 0.01, "others"));  // not our team
    const auto sub = SampleCoach::chooseSubstitute(f.w, f.fresh, f.used, 4510);
    ASSERT_TRUE(sub);
    EXPECT_EQ(sub->unum, 9);
    EXPECT_EQ(sub->type, f.w.teammate(9).type);
}

TEST(SampleCoach, AUsedTypeGivesWayToAnotherAndStaleOrOldNewsIsIgnored) {
    SubFixture f;
    feed(f.w, staminaSay(4500, 9, 0.05));
    f.used[0] = 1;  // his type (the default) was already used for a substitution
    auto sub = SampleCoach::chooseSubstitute(f.w, f.fresh, f.used, 4510);
    ASSERT_TRUE(sub);
    EXPECT_EQ(sub->unum, 9);
    EXPECT_NE(sub->type, 0);
    // Heard too long ago.
    EXPECT_FALSE(SampleCoach::chooseSubstitute(f.w, f.fresh, f.used,
                                               4500 + SampleCoach::kStaminaFreshness + 1));
    // Said before his last substitution had reached him.
    f.fresh[9] = 4499;
    EXPECT_FALSE(SampleCoach::chooseSubstitute(f.w, f.fresh, f.used, 4510));
}

TEST(TeamGraphic, SixtyFourTilesOfEightByEightInTheServersForm) {
    const auto pixels = teamGraphicPixels();
    ASSERT_EQ(pixels.size(), 32u);
    bool white = false, orange = false;
    for (const auto& row : pixels) {
        ASSERT_EQ(row.size(), 128u);
        for (char c : row) {
            ASSERT_NE(std::string(".wko").find(c), std::string::npos);
            white = white || c == 'w';
            orange = orange || c == 'o';
        }
    }
    EXPECT_TRUE(white && orange);
    const auto cmds = teamGraphicCommands();
    ASSERT_EQ(cmds.size(), 64u);
    EXPECT_EQ(cmds.front().rfind("(team_graphic (0 0 \"8 8 4 1\"", 0), 0u);
    EXPECT_EQ(cmds.back().rfind("(team_graphic (15 3 ", 0), 0u);
    for (const auto& c : cmds) {
        // Header, four colours and eight rows: 13 quoted strings.
        EXPECT_EQ(std::count(c.begin(), c.end(), '"'), 26) << c;
    }
}

}  // namespace
}  // namespace ss2d
