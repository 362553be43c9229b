#include "strategy.h"

#include <gtest/gtest.h>

#include "../action/test_world.h"

namespace ss2d {
namespace {

TEST(CompactDefence, MidfieldersAndForwardsStayWithinReachOfTheBallInOurHalf) {
    const Vector2D ball(-30.0, 12.0);
    // A forward the formation leaves at x = -5 as an outlet comes back to 8 m upfield of the
    // ball; his y stays the formation's.
    const Vector2D cf = Strategy::compactDefence("CF", {-5.0, 3.0}, ball);
    EXPECT_DOUBLE_EQ(cf.x, ball.x + Strategy::kCompactAhead);
    EXPECT_DOUBLE_EQ(cf.y, 3.0);
    for (const char* role : {"OH", "SH", "SF"}) {
        EXPECT_DOUBLE_EQ(Strategy::compactDefence(role, {-10.0, 0.0}, ball).x, -22.0) << role;
    }
    // Already closer (or goal-side of the ball): where the formation puts him.
    EXPECT_EQ(Strategy::compactDefence("OH", {-25.0, 8.0}, ball), Vector2D(-25.0, 8.0));
    EXPECT_EQ(Strategy::compactDefence("SF", {-35.0, 8.0}, ball), Vector2D(-35.0, 8.0));
}

TEST(CompactDefence, TheBackFiveAndABallInTheirHalfAreLeftToTheFormation) {
    for (const char* role : {"G", "CB", "SB", "DH"}) {
        EXPECT_EQ(Strategy::compactDefence(role, {-20.0, 5.0}, {-40.0, 0.0}), Vector2D(-20.0, 5.0))
            << role;
    }
    EXPECT_EQ(Strategy::compactDefence("CF", {20.0, 0.0}, {0.0, 0.0}), Vector2D(20.0, 0.0));
    EXPECT_EQ(Strategy::compactDefence("CF", {20.0, 0.0}, {5.0, 0.0}), Vector2D(20.0, 0.0));
}

TEST(Situation, OurFreeKickInOurAreaTakesTheGoalieCatchFormation) {
    const Strategy strategy;
    test::Scene s;
    s.mode = PlayMode::FreeKickLeft;  // ours: we are left
    s.self_pos = {-40.0, 0.0};
    s.ball = {-47.0, 3.0};
    EXPECT_EQ(strategy.situationName(test::makeWorld(s)), formation_situation::kGoalieCatchOur);
    s.ball = {-20.0, 3.0};
    EXPECT_EQ(strategy.situationName(test::makeWorld(s)), formation_situation::kFreeKickOur);
    s.mode = PlayMode::FreeKickRight;
    s.ball = {-47.0, 3.0};
    EXPECT_EQ(strategy.situationName(test::makeWorld(s)), formation_situation::kFreeKickOpp);
}

}  // namespace
}  // namespace ss2d
