#include "defense.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ss2d
