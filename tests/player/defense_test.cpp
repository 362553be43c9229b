#include "defense.h"

#include <gtest/gtest.h>

#include "physics/ball_model.h"

namespace ss2d {
namespace {

TEST(PlanBlock, TheDefenderAheadOfTheDribblerBlocksAndTheOneBehindDoesNot) {
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    // The dribbler gets the ball at (0, 0) in 2 cycles and heads for our goal at (-52.5, 0).
    const std::vector<Blocker> blockers = {
        {4, {-10.0, 0.5}, &type},  // on the path, ahead of him
        {6, {5.0, 0.0}, &type},    // behind him: never in time
    };
    const auto plan = planBlock(sp, {0.0, 0.0}, 2, {-52.5, 0.0}, blockers);
    ASSERT_TRUE(plan);
    EXPECT_EQ(plan->unum, 4);
    // He meets the dribbler where the dribbler's 0.7 m a cycle and his own dashes cross:
    // on the line to the goal, no later than the dribbler.
    EXPECT_NEAR(plan->point.y, 0.0, 1e-9);
    EXPECT_LT(plan->point.x, 0.0);
    EXPECT_GT(plan->point.x, -10.0);
    const int dribbler_at = 2 + static_cast<int>(std::round(-plan->point.x / 0.7));
    EXPECT_LE(plan->cycle, dribbler_at);
}

TEST(PlanBlock, NobodyFastEnoughMeansNoPlan) {
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    const std::vector<Blocker> behind = {{6, {20.0, 0.0}, &type}};
    EXPECT_FALSE(planBlock(sp, {0.0, 0.0}, 0, {-52.5, 0.0}, behind, 10));
}

// A tackle of 2.0 toward any absolute direction (the body faces +x, no angle loss).
Vector2D flatTackle(double d) {
    return Vector2D::polar2vector(2.0, AngleDeg(d));
}

TEST(TackleDirection, TheBallGoesToTheTeammateWhoGetsItFirst) {
    const ServerParam sp;
    // A teammate 15 m ahead, opponents off to one side and behind. Straight ahead he meets
    // the ball at x = 10.3 (it covers 10.3 m in 6 cycles, he needs 1 + 3.7); the rule takes
    // the pickup furthest upfield, which lies on the side away from the opponent at (0, 8):
    // toward +50 degrees that opponent gets there first (cycle 5, the ball at (5.7, 6.8)).
    const auto c = chooseTackleDirection(sp, {0.0, 0.0}, {0.0, 0.0}, flatTackle, {{15.0, 0.0}},
                                         {{0.0, 8.0}, {-5.0, -5.0}});
    EXPECT_TRUE(c.to_teammate);
    EXPECT_GE(c.end.x, 10.3);
    EXPECT_LE(c.dir, 0.0);
}

TEST(TackleDirection, WithNobodyOfOursAroundItIsKeptAwayFromThem) {
    const ServerParam sp;
    // One opponent 8 m ahead: straight at him is the worst choice.
    const auto c = chooseTackleDirection(sp, {0.0, 0.0}, {0.0, 0.0}, flatTackle, {}, {{8.0, 0.0}});
    EXPECT_FALSE(c.to_teammate);
    EXPECT_GT(std::fabs(c.dir), 45.0);
    // Near our own goal the ball is never sent into it.
    const auto g = chooseTackleDirection(sp, {-48.0, 0.0}, {0.0, 0.0}, flatTackle, {},
                                         {{-40.0, 0.0}, {-48.0, 6.0}, {-48.0, -6.0}});
    EXPECT_FALSE(g.end.x < -ServerParam::PITCH_HALF_LENGTH + 1.0 && std::fabs(g.end.y) < 10.0);
}

TEST(TackleDirection, ByTheTouchlineItGoesInWideOfTheLine) {
    const ServerParam sp;
    // 1.3 m from the touchline, the dribbler on the ball from behind, two of theirs inside.
    // Along the line nobody gets it, but with the dribbler's kick in the same cycle the ball
    // goes up to kTackleSpread off, and then out: their kick-in.
    const Vector2D ball(-15.5, -32.7);
    const auto c = chooseTackleDirection(sp, ball, {0.0, 0.0}, flatTackle, {},
                                         {{-16.3, -32.9}, {-2.0, -22.0}, {-14.0, -20.0}});
    const BallModel bm(sp);
    for (const double off : {-kTackleSpread, 0.0, kTackleSpread}) {
        BallState b{ball, flatTackle(c.dir + off)};
        bool out = false;
        for (int k = 0; k < kTackleLookahead; ++k) {
            b = bm.step(b);
            out = out || !ServerParam::inPitch(b.pos.x, b.pos.y);
        }
        EXPECT_FALSE(out) << "tackled toward " << c.dir << ", sent " << off << " off";
    }
}

TEST(AssignMarkers, TheMostDangerousOpponentGetsTheNearestMarkerAndNobodyIsDoubled) {
    // Two attackers: A near the penalty spot, B out wide. Marker 2's home is nearest both; A is
    // nearer our goal, so 2 takes A and B goes to 4 (in his range); 6 is too far from either.
    const std::vector<MarkCandidate> markers = {
        {2, {-44.0, -4.0}, 15.0}, {4, {-44.0, -16.0}, 15.0}, {6, {-20.0, 0.0}, 10.0}};
    const std::vector<Vector2D> opps = {{-40.0, -12.0}, {-41.0, -1.0}};
    const auto a = assignMarkers(markers, opps);
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0], std::make_pair(2, 1));
    EXPECT_EQ(a[1], std::make_pair(4, 0));
}

TEST(AssignMarkers, AnOpponentOutOfEveryRangeIsLeftAlone) {
    const std::vector<MarkCandidate> markers = {{2, {-40.0, 0.0}, 10.0}};
    EXPECT_TRUE(assignMarkers(markers, {{-10.0, 0.0}}).empty());
    EXPECT_TRUE(assignMarkers({}, {{-40.0, 0.0}}).empty());
}

TEST(MarkPoint, BetweenTheAttackerAndTheGoalCentreNotOnTheGoalLine) {
    // An attacker on the byline (x = -50, y = -16): his marker stands inside, toward the goal
    // centre, not behind him at a smaller x.
    const Vector2D opp(-50.0, -16.0);
    const Vector2D ball(-48.0, -28.0);
    const Vector2D m = markPoint(opp, ball);
    EXPECT_GT(m.y, opp.y);  // toward y = 0
    EXPECT_LT(m.dist(Vector2D(-52.5, 0.0)), opp.dist(Vector2D(-52.5, 0.0)));
    EXPECT_NEAR(m.dist(opp), 0.1 * opp.dist(ball), 1e-9);  // 0.1 x the ball distance
    // A far ball: looser, at most 3 m; a near one: 1 m.
    EXPECT_NEAR(markPoint({-30.0, 0.0}, {10.0, 0.0}).dist({-30.0, 0.0}), 3.0, 1e-9);
    EXPECT_NEAR(markPoint({-30.0, 0.0}, {-28.0, 0.0}).dist({-30.0, 0.0}), 1.0, 1e-9);
}

}  // namespace
}  // namespace ss2d
