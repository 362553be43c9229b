#include "strategy.h"

#include <gtest/gtest.h>

#include "../action/test_world.h"
#include "action/kick_skills.h"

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

TEST(AttackRun, MidfieldersAndForwardsBehindTheirPlacesRunWhenWeAttackUpfield) {
    const Vector2D ball(40.0, 22.0);  // our winger at their corner
    const Vector2D self(24.0, -3.0), target(47.0, -5.0);
    for (const char* role : {"OH", "SH", "SF", "CF"}) {
        EXPECT_TRUE(Strategy::runsIntoAttack(role, true, ball, self, target, 0.9)) << role;
    }
    // Not the back five, nor while the ball is theirs.
    for (const char* role : {"G", "CB", "SB", "DH"}) {
        EXPECT_FALSE(Strategy::runsIntoAttack(role, true, ball, self, target, 0.9)) << role;
    }
    EXPECT_FALSE(Strategy::runsIntoAttack("CF", false, ball, self, target, 0.9));
    // Nor with the ball short of kAttackRunFromX, nor nearly there, nor on half a tank.
    const Vector2D midfield(Strategy::kAttackRunFromX - 1.0, 0.0);
    EXPECT_FALSE(Strategy::runsIntoAttack("CF", true, midfield, self, target, 0.9));
    const Vector2D close(target.x - Strategy::kAttackRunBehind + 0.5, target.y);
    EXPECT_FALSE(Strategy::runsIntoAttack("CF", true, ball, close, target, 0.9));
    EXPECT_FALSE(Strategy::runsIntoAttack("CF", true, ball, self, target,
                                          Strategy::kAttackRunStamina - 0.01));
    EXPECT_TRUE(Strategy::runsIntoAttack("CF", true, ball, self, target,
                                         Strategy::kAttackRunStamina + 0.01));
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

TEST(GoalieRestart, WithoutASafePassTheBallIsClearedTowardItsTouchline) {
    const auto low = Strategy::goalieRestartClearDirs({-47.0, -9.16});
    EXPECT_DOUBLE_EQ(low.first, -ClearBall::kMaxDir);
    EXPECT_DOUBLE_EQ(low.second, -Strategy::kGoalieRestartWideFrom);
    const auto high = Strategy::goalieRestartClearDirs({-47.0, 9.16});
    EXPECT_DOUBLE_EQ(high.first, Strategy::kGoalieRestartWideFrom);
    EXPECT_DOUBLE_EQ(high.second, ClearBall::kMaxDir);
}

TEST(GoalieRestart, TheSpotIsAFrontCornerOfTheAreaOnTheEmptierSide) {
    // The goalie caught the ball in the middle of his goal; three of theirs wait at the
    // corner of the area on the y < 0 side, one on the other.
    test::Scene s;
    s.goalie = true;
    s.mode = PlayMode::FreeKickLeft;
    s.self_pos = {-50.0, -1.0};
    s.ball = {-49.6, -1.0};
    for (const Vector2D p : {Vector2D(-30.0, -14.0), Vector2D(-33.0, -8.0), Vector2D(-28.0, -18.0),
                             Vector2D(-25.0, 16.0)}) {
        s.opponents.push_back({p, {}, 0.0});
    }
    const Vector2D spot = Strategy::goalieRestartSpot(test::makeWorld(s));
    EXPECT_DOUBLE_EQ(spot.x, -ServerParam::PENALTY_AREA_X - Strategy::kGoalieSpotInside);
    EXPECT_DOUBLE_EQ(spot.y, Strategy::kGoalieSpotY);
    // Inside the area by more than the ball the goalie holds a body size in front of him,
    // whichever way he faces (outside, it would be a catch fault).
    EXPECT_TRUE(ServerParam::inOurPenaltyArea(spot.x, spot.y, -1.0));
    // The crowd on the other side: the other corner.
    for (auto& o : s.opponents) o.pos.y = -o.pos.y;
    EXPECT_DOUBLE_EQ(Strategy::goalieRestartSpot(test::makeWorld(s)).y, -Strategy::kGoalieSpotY);
    // Nobody of theirs near either: the side of the ball.
    s.opponents.clear();
    EXPECT_DOUBLE_EQ(Strategy::goalieRestartSpot(test::makeWorld(s)).y, -Strategy::kGoalieSpotY);
}

TEST(TeammateOnBall, TheNearerKeepsItTheLowerNumberOnATieAndNeverTheGoalie) {
    // Self (number 5) 0.5 m from the ball; teammate 6 beside it, nearer or not.
    test::Scene s;
    s.self_pos = {0.0, 0.0};
    s.ball = {0.5, 0.0};
    s.teammates.push_back({{0.8, 0.0}, {}, 0.0});  // 0.3 m from the ball
    EXPECT_TRUE(Strategy::teammateOnBall(test::makeWorld(s))) << "he is nearer: his ball";
    s.teammates[0].pos = {1.0, 0.0};  // 0.5 m: a tie, and 5 < 6
    EXPECT_FALSE(Strategy::teammateOnBall(test::makeWorld(s)));
    s.teammates[0].pos = {1.5, 0.0};  // 1.0 m: still within his reach, but further
    EXPECT_FALSE(Strategy::teammateOnBall(test::makeWorld(s)));
    s.teammates[0].pos = {2.5, 0.0};  // out of his reach
    EXPECT_FALSE(Strategy::teammateOnBall(test::makeWorld(s)));
    // The goalie nearer is no reason to leave it: he catches, or does not play it at all.
    s.teammates[0] = {{0.8, 0.0}, {}, 0.0, true};
    EXPECT_FALSE(Strategy::teammateOnBall(test::makeWorld(s)));
}

}  // namespace
}  // namespace ss2d
