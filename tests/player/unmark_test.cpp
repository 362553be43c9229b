// Unmarking on hand-built states: the spot a holder can pass to.
#include "unmark.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ss2d {
namespace {

struct Fixture {
    ServerParam sp;
    PlayerType type = PlayerType::makeDefault(sp);
    chain::Context ctx{sp};
    chain::Player player(int unum, double x, double y) {
        return {unum, {x, y}, &type, false, 0, std::nullopt, {}};
    }
    // Holder 7 at the origin with the ball; 9 (the one unmarking) at his home (15, 0).
    chain::State state() {
        chain::State s;
        s.ball = {0.5, 0.0};
        s.holder = 7;
        s.ours = {player(7, 0.0, 0.0), player(9, 15.0, 0.0)};
        return s;
    }
};

TEST(Unmark, WithNobodyAroundHomeIsTheSpot) {
    // Every spot is safe: the run away from the formation costs more than its few metres.
    Fixture f;
    const auto spot = unmarkSpot(f.state(), f.ctx, 9, {15.0, 0.0});
    ASSERT_TRUE(spot);
    EXPECT_NEAR(spot->pos.dist({15.0, 0.0}), 0.0, 1e-9);
    EXPECT_GE(spot->margin, 4);
}

TEST(Unmark, AnOpponentInTheLaneMovesTheSpotOutOfIt) {
    // In our own third, where a pass gives the opponents no cycle of caution (beyond it, with
    // an opponent anywhere in this lane every spot near home is cut).
    Fixture f;
    chain::State s = f.state();
    const double x0 = -35.0;
    s.ball.x += x0;
    for (chain::Player& p : s.ours) p.pos.x += x0;
    // One opponent on the line holder -> home, two more guarding the spots straight upfield.
    s.theirs = {f.player(4, x0 + 8.0, 0.0), f.player(5, x0 + 20.0, 0.0),
                f.player(6, x0 + 22.0, 0.0)};
    const auto spot = unmarkSpot(s, f.ctx, 9, {x0 + 15.0, 0.0});
    ASSERT_TRUE(spot);
    // Off the lane: the pass passes the opponent in it at a distance he cannot close.
    EXPECT_GE(std::fabs(spot->pos.y), 3.0);
    EXPECT_GE(spot->margin, 1);
    // The holder's own pass check agrees the spot is reachable by the ball first.
    EXPECT_GT(f.ctx.opponentReach(s, s.ball, spot->pos, 2.5, 1), 1);
}

TEST(Unmark, OffsideSpotsAndTheHolderHimselfAreNotChosen) {
    Fixture f;
    chain::State s = f.state();
    s.offside_x = 5.0;  // their line: every spot around (15, 0) is beyond it
    EXPECT_FALSE(unmarkSpot(s, f.ctx, 9, {15.0, 0.0}));
    EXPECT_FALSE(unmarkSpot(f.state(), f.ctx, 7, {0.0, 0.0}));
}

TEST(Unmark, LastCyclesSpotIsKeptAgainstANearlyEqualOne) {
    Fixture f;
    UnmarkOptions o;
    const auto first = unmarkSpot(f.state(), f.ctx, 9, {15.0, 0.0}, o);
    ASSERT_TRUE(first);
    // The spot mirrored across the holder's line scores the same but for the keep bonus.
    o.previous = Vector2D(first->pos.x, -first->pos.y + 0.0);
    if (std::fabs(first->pos.y) > 0.5) {
        const auto again = unmarkSpot(f.state(), f.ctx, 9, {15.0, 0.0}, o);
        ASSERT_TRUE(again);
        EXPECT_NEAR(again->pos.y, -first->pos.y, 1e-9);
    }
    o.previous = first->pos;
    const auto kept = unmarkSpot(f.state(), f.ctx, 9, {15.0, 0.0}, o);
    ASSERT_TRUE(kept);
    EXPECT_NEAR(kept->pos.dist(first->pos), 0.0, 1e-9);
}

}  // namespace
}  // namespace ss2d
