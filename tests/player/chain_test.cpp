// The chain-action planner on hand-built states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../action/test_world.h"
#include "chain_action/chain_search.h"
#include "chain_action/field_evaluator.h"
#include "chain_action/generators.h"
#include "chain_action/state_builder.h"

namespace ss2d::chain {
namespace {

struct Fixture {
    ServerParam sp;
    PlayerType type = PlayerType::makeDefault(sp);
    Context ctx{sp};
    Player mate(int unum, double x, double y) {
        return {unum, {x, y}, &type, false, 0, std::nullopt, {}};
    }
    Player opp(int unum, double x, double y, bool goalie = false) {
        return {unum, {x, y}, &type, goalie, 0, std::nullopt, {}};
    }
    State holding(double x, double y) {
        State s;
        s.ball = {x + 0.5, y};
        s.holder = 7;
        s.ours.push_back(mate(7, x, y));
        return s;
    }
};

template <class G>
std::vector<Candidate> run(const State& s, const Context& ctx) {
    std::vector<Candidate> out;
    G().generate(s, ctx, out);
    return out;
}

TEST(PassGenerator, AnOpenTeammateGetsAPassThatArrivesInTime) {
    Fixture f;
    State s = f.holding(0.0, 0.0);
    s.ours.push_back(f.mate(9, 15.0, 0.0));
    const auto passes = run<PassGenerator>(s, f.ctx);
    const Candidate* direct = nullptr;
    for (const auto& c : passes) {
        if (c.action.kind == Kind::Pass && c.action.to == 9) direct = &c;
    }
    ASSERT_NE(direct, nullptr);
    // The ball model agrees: the first speed covers the distance in the planned cycles.
    const double dist = s.ball.dist({15.0, 0.0});
    const int n = direct->action.duration - 1;
    EXPECT_NEAR(f.ctx.ball().distanceAfter(direct->action.first_speed, n), dist, 1e-6);
    EXPECT_LE(direct->action.first_speed, 2.7);
    EXPECT_LE(direct->action.first_speed * f.ctx.ball().decayPow(n), 1.8 + 1e-9);
    EXPECT_EQ(direct->result.holder, 9);
}

TEST(PassGenerator, AnOpponentOnTheLineBlocksTheDirectPass) {
    Fixture f;
    State s = f.holding(0.0, 0.0);
    s.ours.push_back(f.mate(9, 15.0, 0.0));
    s.theirs.push_back(f.opp(4, 7.5, 0.3));
    for (const auto& c : run<PassGenerator>(s, f.ctx)) {
        EXPECT_FALSE(c.action.kind == Kind::Pass && c.action.to == 9)
            << "a pass through an opponent's feet";
    }
}

TEST(PassGenerator, APassFasterThanOneKickLeavesACycleLater) {
    Fixture f;
    auto direct = [&](double one_kick, double opp_y) -> std::optional<Candidate> {
        State s = f.holding(0.0, 0.0);
        s.ours.push_back(f.mate(9, 15.0, 0.0));
        if (opp_y > 0.0) s.theirs.push_back(f.opp(4, 7.5, opp_y));
        s.kick_speed_known = true;
        s.one_kick_speed.fill(one_kick);
        for (const auto& c : run<PassGenerator>(s, f.ctx)) {
            if (c.action.kind == Kind::Pass && c.action.to == 9) return c;
        }
        return std::nullopt;
    };
    const auto one = direct(3.0, 0.0);
    const auto two = direct(1.0, 0.0);
    ASSERT_TRUE(one && two);
    EXPECT_EQ(two->action.first_speed, one->action.first_speed);
    EXPECT_EQ(two->action.duration, one->action.duration + 1);
    EXPECT_EQ(two->result.time, one->result.time + 1);
    // The cycle lost lets a man beside the lane get to it: a pass from one kick is safe with
    // him nearer the line than one that needs two.
    auto nearestSafe = [&](double one_kick) {
        for (double y = 0.5; y < 15.0; y += 0.25) {
            if (direct(one_kick, y)) return y;
        }
        return 15.0;
    };
    EXPECT_LT(nearestSafe(3.0), nearestSafe(1.0));
}

TEST(Context, AnOpponentNotSeenLatelyIsPlannedWhereTheModelHasHim) {
    // Seen one or five cycles ago he is planned against where the model carried him, as if
    // just seen (kStaleCredit 0: a cycle of credit cost goals for against helios-base).
    Fixture f;
    State s = f.holding(0.0, 0.0);
    auto reach = [&](int pos_count) {
        s.theirs = {f.opp(4, 6.0, 5.0)};
        s.theirs[0].pos_count = pos_count;
        return f.ctx.opponentReach(s, s.ball, {15.0, 0.0}, 1.8, 12);
    };
    const int fresh = reach(0);
    ASSERT_LT(fresh, 12);  // he does reach the ball's path
    EXPECT_EQ(reach(1), fresh);
    EXPECT_EQ(reach(5), fresh);
    // A cycle of credit would have him there sooner.
    const Vector2D dir = (Vector2D(15.0, 0.0) - s.ball).normalized();
    const double len = s.ball.dist({15.0, 0.0});
    const auto path = f.ctx.ballPath(s.ball, dir, len, 1.8, 12);
    EXPECT_LT(f.ctx.pathReach(s.theirs[0], path, 1000, 0, 1),
              f.ctx.pathReach(s.theirs[0], path, 1000, 0, 0));
}

TEST(Context, BeyondOurThirdAPassGivesOpponentsACycleMore) {
    // The same pass with the same opponent beside its way, from midfield and from our third:
    // from midfield he is planned against a cycle early (a pass cut out there is their
    // counter); in our third the plan's first move has a margin of its own.
    Fixture f;
    auto reach = [&](double x0, int reaction) {
        State s = f.holding(x0, 0.0);
        s.theirs = {f.opp(4, x0 + 10.0, 5.0)};
        const Vector2D to(x0 + 15.0, 0.0);
        const Vector2D dir = (to - s.ball).normalized();
        const auto path = f.ctx.ballPath(s.ball, dir, s.ball.dist(to), 1.8, 12);
        return std::pair(f.ctx.opponentReach(s, s.ball, to, 1.8, 12),
                         f.ctx.pathReach(s.theirs[0], path, 1000, reaction, 0));
    };
    const auto [mid, mid_early] = reach(0.0, -1);
    const auto [own, own_now] = reach(-40.0, 0);
    ASSERT_LT(own, 12);  // he does get to the ball's way
    EXPECT_EQ(mid, mid_early);
    EXPECT_EQ(own, own_now);
    EXPECT_LT(mid, own);
}

TEST(Context, ReachesWithinAgreesWithReachCycles) {
    // The pass and shot checks ask "there within n cycles?" in constant time; the answer
    // must be the search's, for field players and for a goalie in his area (catch reach).
    Fixture f;
    for (const bool goalie : {false, true}) {
        const Player o = f.opp(1, 40.0, 3.0, goalie);
        for (double x = 30.0; x <= 55.0; x += 0.73) {
            for (double y = -10.0; y <= 15.0; y += 0.91) {
                const int need = f.ctx.reachCycles(o, {x, y});
                for (int n = -1; n <= 25; ++n) {
                    ASSERT_EQ(f.ctx.reachesWithin(o, {x, y}, n), need <= n)
                        << "goalie " << goalie << " at (" << x << ", " << y << "), n = " << n;
                }
            }
        }
    }
}

TEST(PassGenerator, TheReceiverIsThereBeforeTheBall) {
    Fixture f;
    State s = f.holding(0.0, 0.0);
    s.ours.push_back(f.mate(9, 15.0, 5.0));
    int lead = 0;
    for (const auto& c : run<PassGenerator>(s, f.ctx)) {
        const Player& r = *s.teammate(c.action.to);
        // duration counts the receiver's control: the ball is at the target a cycle before.
        const int ball = c.action.duration - 1;
        const int slack = c.action.kind == Kind::Pass ? 1 : 2;
        EXPECT_GE(ball, f.ctx.receiverCycles(r, c.action.target) + slack)
            << kindName(c.action.kind) << " to " << c.action.target.x << " " << c.action.target.y;
        lead += c.action.kind == Kind::LeadPass ? 1 : 0;
    }
    EXPECT_GT(lead, 0);
}

TEST(DribbleGenerator, ThreeMetresAnyWaySixOnlyStraightOn) {
    Fixture f;
    State s = f.holding(0.0, 0.0);
    s.ours[0].body = 0.0;  // facing the opponent goal
    int six = 0;
    for (const auto& c : run<DribbleGenerator>(s, f.ctx)) {
        const double len = s.ball.dist(c.action.target);
        const double dir = (c.action.target - s.ball).th().degree();
        EXPECT_LE(len, 6.0 + 1e-9);
        if (len > 4.0) {
            ++six;
            EXPECT_LE(std::fabs(dir), 12.0) << "a 6 m dribble that turns first";
        }
        // One that turns first costs the chain its turn; straight on costs nothing.
        EXPECT_EQ(c.action.cost > 0.0, std::fabs(dir) > 12.0) << dir;
    }
    EXPECT_EQ(six, 1);
}

TEST(FieldEvaluator, EachActionsCostIsTakenOffTheChain) {
    Fixture f;
    FieldEvaluator e;
    const State s = f.holding(0.0, 0.0);
    Action straight{Kind::Dribble, 7, 7, {3.5, 0.0}, 0.8, 4, 5};
    Action turning = straight;
    turning.cost = 2.0;
    EXPECT_DOUBLE_EQ(e.evaluate(s, {straight, turning}, f.ctx),
                     e.evaluate(s, {straight, straight}, f.ctx) - 2.0);
}

// A dribble is kept only when no opponent gets to the ball on its way; after it they stand
// where they stood (moved on toward its end, the ORE term found them at the ball a second
// time). A hold lets them close in.
TEST(DribbleGenerator, ADribbleNobodyReachesLeavesTheOpponentsWhereTheyAre) {
    Fixture f;
    State s = f.holding(0.0, 0.0);
    s.ours[0].body = 0.0;
    s.theirs.push_back(f.opp(4, 10.0, 2.0));
    const auto dribbles = run<DribbleGenerator>(s, f.ctx);
    ASSERT_FALSE(dribbles.empty());
    for (const auto& c : dribbles) {
        ASSERT_EQ(c.result.theirs.size(), 1u);
        EXPECT_EQ(c.result.theirs[0].pos, s.theirs[0].pos);
    }
    const auto hold = run<HoldGenerator>(s, f.ctx);
    ASSERT_EQ(hold.size(), 1u);
    EXPECT_LT(hold[0].result.theirs[0].pos.dist(s.ball), s.theirs[0].pos.dist(s.ball) - 0.5);
}

// Nor does a chain plan to be pressed later: with them left where they stand, an opponent
// 6-12 m off no longer closes in on a dribble he cannot reach, so no chain ends in a clear
// (whose value, 35 m on, beat carrying the ball: the search dribbled sideways to clear later).
TEST(ChainSearch, AnOpponentWhoCannotReachTheDribblesMakesNoPlanEndInAClear) {
    Fixture f;
    for (double ox : {6.0, 8.0, 10.0, 12.0}) {
        for (double oy : {0.0, 2.0, 4.0}) {
            State s = f.holding(0.0, 0.0);
            s.ours[0].body = 0.0;
            s.theirs.push_back(f.opp(4, ox, oy));
            const auto r = ChainSearch().search(s, f.ctx);
            ASSERT_FALSE(r.path.empty());
            EXPECT_EQ(r.path.front().kind, Kind::Dribble) << ox << " " << oy;
            for (const Action& a : r.path)
                EXPECT_NE(a.kind, Kind::Clear) << "opponent at " << ox << " " << oy;
        }
    }
}

// A clear only from our own third, and only pressed: beyond it a pressed holder holds (or
// passes, dribbles) instead of kicking the ball long to nobody.
TEST(ClearGenerator, OnlyPressedAndOnlyInOurOwnThird) {
    Fixture f;
    for (double x : {-40.0, -25.0, -10.0, 0.0, 20.0}) {
        State s = f.holding(x, 5.0);
        s.theirs.push_back(f.opp(4, x + 2.0, 5.5));
        const auto pressed = run<ClearGenerator>(s, f.ctx);
        EXPECT_EQ(pressed.empty(), s.ball.x > -ServerParam::PITCH_HALF_LENGTH / 3.0) << x;
        for (const auto& c : pressed) EXPECT_EQ(c.action.kind, Kind::Clear);
        s.theirs[0].pos = {x + 15.0, 5.0};
        EXPECT_TRUE(run<ClearGenerator>(s, f.ctx).empty()) << "not pressed at " << x;
    }
}

TEST(SelfPassGenerator, StraightOnIntoOpenSpaceAndNoOpponentGetsToTheBallFirst) {
    Fixture f;
    State s = f.holding(0.0, 0.0);
    s.ours[0].body = 20.0;
    const auto open = run<SelfPassGenerator>(s, f.ctx);
    ASSERT_EQ(open.size(), 9u);  // 10, 20 and 30 degrees; 8, 12 and 16 dashes
    for (const auto& c : open) {
        const double len = s.ball.dist(c.action.target);
        const double dir = (c.action.target - s.ball).th().degree();
        EXPECT_LE(std::fabs(dir - 20.0), 10.0 + 1e-9) << "a self pass that turns first";
        EXPECT_LE(c.action.first_speed, 2.7);
        // A cycle to kick, then the dashes of his run, the ball met just ahead of him.
        EXPECT_NEAR(f.ctx.ball().distanceAfter(c.action.first_speed, c.action.duration), len, 1e-6);
        EXPECT_NEAR(f.ctx.dashDistance(s.ours[0], c.action.duration - 1) + 0.6, len, 1e-6);
        EXPECT_EQ(c.result.holder, 7);
        EXPECT_EQ(c.result.ball, c.action.target);
    }
    // An opponent 14 m up the line of his run: only the shortest runs stay, on the side away.
    s.theirs.push_back(f.opp(4, 13.0, 5.0));
    const auto blocked = run<SelfPassGenerator>(s, f.ctx);
    EXPECT_LT(blocked.size(), open.size());
    for (const auto& c : blocked) EXPECT_GE(c.action.safety_margin, 2);
    // Facing sideways, or back: no self pass.
    s.theirs.clear();
    s.ours[0].body = 90.0;
    EXPECT_TRUE(run<SelfPassGenerator>(s, f.ctx).empty());
}

TEST(PassGenerator, NoLongPassDownALaneNobodyHasLookedAtLately) {
    // Against helios-base our kicks toward a man unseen for 6+ cycles were lost half the time:
    // a lane (+-15 degrees) not looked at for 6 cycles on average may hold a man we do not know.
    Fixture f;
    State s = f.holding(0.0, 0.0);
    s.ours.push_back(f.mate(9, 15.0, 0.0));   // down the +x lane, 14.5 m
    s.ours.push_back(f.mate(10, 0.0, 15.0));  // down the +y lane
    s.view_known = true;
    auto passesTo = [&](int unum) {
        int n = 0;
        for (const auto& c : run<PassGenerator>(s, f.ctx)) n += c.action.to == unum ? 1 : 0;
        return n;
    };
    ASSERT_GT(passesTo(9), 0);  // everything seen this cycle
    // Directions -40..40 degrees unseen for 8 cycles: no pass to 9 (nor lead passes round
    // him); 10's lane is open.
    for (int deg = -40; deg < 40; deg += 5) {
        s.dir_unseen[DirCounts::sector(deg)] = 8;
    }
    EXPECT_EQ(passesTo(9), 0);
    EXPECT_GT(passesTo(10), 0);
    // Only the root state (the holder's own sight) says so: deeper in a plan it is unknown.
    s.time = 3;
    EXPECT_GT(passesTo(9), 0);
    s.time = 0;
    s.view_known = false;
    EXPECT_GT(passesTo(9), 0);
}

double bestChance(const std::vector<Candidate>& shots, double min_abs_y, double max_abs_y) {
    double best = 0.0;
    for (const auto& c : shots) {
        const double y = std::fabs(c.action.target.y);
        if (y >= min_abs_y && y <= max_abs_y) best = std::max(best, c.action.success);
    }
    return best;
}

TEST(CrossGenerator, AMarkedForwardMeetsTheCrossBeforeHisMarkerButGetsNoPass) {
    Fixture f;
    // From the right byline, our forward near the penalty spot with his marker two metres
    // behind him (the far side from the ball): a pass that stops at his feet lets the marker
    // in (it is only a risky one), a firm cross is his first.
    State s = f.holding(48.0, 20.0);
    s.offside_x = 50.0;
    s.ours.push_back(f.mate(9, 42.0, 6.0));
    s.theirs.push_back(f.opp(4, 40.5, 4.5));
    s.theirs.push_back(f.opp(1, 51.0, 0.0, true));
    for (const auto& c : run<PassGenerator>(s, f.ctx)) {
        if (c.action.to == 9) {
            EXPECT_LT(c.action.success, 1.0) << "a pass with his marker as near to its end";
        }
    }
    const auto crosses = run<CrossGenerator>(s, f.ctx);
    ASSERT_FALSE(crosses.empty());
    for (const auto& c : crosses) {
        EXPECT_EQ(c.action.kind, Kind::Cross);
        EXPECT_EQ(c.result.holder, 9);
        // He meets it where he can be: the ball's point after the planned cycles, near him.
        const int k = c.action.duration - 1;
        const Vector2D dir = (c.action.target - s.ball) / c.action.target.dist(s.ball);
        const Vector2D at = s.ball + dir * f.ctx.ball().distanceAfter(c.action.first_speed, k);
        EXPECT_NEAR(at.dist(c.result.ball), 0.0, 1e-6);
        EXPECT_LT(c.result.ball.dist({42.0, 6.0}), 6.0);
        EXPECT_GE(c.action.safety_margin, 1);
    }
    // Nor from midfield, nor with the marker on the ball's way to him.
    State mid = s;
    mid.ball = {10.0, 20.0};
    EXPECT_TRUE(run<CrossGenerator>(mid, f.ctx).empty());
    State cut = s;
    cut.theirs[0].pos = (s.ball + Vector2D(42.0, 6.0)) * 0.5;
    EXPECT_TRUE(run<CrossGenerator>(cut, f.ctx).empty()) << "through his marker";
}

TEST(ShootGenerator, AnEmptyGoalIsAClearChanceAndAGoalieLowersTheShotsHeReaches) {
    Fixture f;
    State s = f.holding(38.0, 0.0);
    const auto open = run<ShootGenerator>(s, f.ctx);
    ASSERT_EQ(open.size(), 7u);  // every aim point along the mouth
    for (const auto& c : open) {
        EXPECT_DOUBLE_EQ(c.action.success, 0.85);
        EXPECT_DOUBLE_EQ(c.action.target.x, ServerParam::PITCH_HALF_LENGTH);  // on the line
    }
    s.theirs.push_back(f.opp(1, 51.5, 0.0, true));
    const auto guarded = run<ShootGenerator>(s, f.ctx);
    // Straight at him the chance is gone or small; the corners keep the best of it.
    EXPECT_LT(bestChance(guarded, 0.0, 1.0), 0.3);
    EXPECT_GT(bestChance(guarded, 3.0, 10.0), bestChance(guarded, 0.0, 1.0));
    // From the halfway line there is no shot.
    EXPECT_TRUE(run<ShootGenerator>(f.holding(0.0, 0.0), f.ctx).empty());
}

TEST(ShootGenerator, AGoalieSeenAFewCyclesAgoStillLeavesTheCorners) {
    // He reacts a cycle after the kick, and at most kStaleCredit cycles of staleness are
    // credited: from 10 m a shot into either corner beats a goalie on his line seen three
    // cycles ago.
    Fixture f;
    State s = f.holding(41.5, 0.0);
    Player keeper = f.opp(1, 51.5, 0.0, true);
    keeper.pos_count = 3;
    s.theirs.push_back(keeper);
    const auto shots = run<ShootGenerator>(s, f.ctx);
    ASSERT_FALSE(shots.empty());
    EXPECT_GE(bestChance(shots, 3.0, 10.0), 0.6);
    EXPECT_LT(bestChance(shots, 0.0, 1.0), bestChance(shots, 3.0, 10.0));
    // A defender on the line to a corner blocks that corner: no shot there at any chance.
    s.theirs.push_back(f.opp(4, 46.5, 3.0));
    for (const auto& c : run<ShootGenerator>(s, f.ctx)) EXPECT_LT(c.action.target.y, 3.0);
}

TEST(ShootGenerator, TheChanceFallsWithTheGoaliesLead) {
    EXPECT_DOUBLE_EQ(shotChance(5), 0.85);
    EXPECT_DOUBLE_EQ(shotChance(1), 0.85);
    EXPECT_GT(shotChance(1), shotChance(0));
    EXPECT_GT(shotChance(0), shotChance(-1));
    EXPECT_GT(shotChance(-1), shotChance(-2));
    EXPECT_GT(shotChance(-2), 0.0);
    EXPECT_DOUBLE_EQ(shotChance(-3), 0.0);  // two cycles early or more: no shot
}

TEST(FieldEvaluator, AShotIsWorthItsChance) {
    Fixture f;
    FieldEvaluator e;
    const State s = f.holding(40.0, 0.0);
    Action shot{Kind::Shoot, 7, 0, {52.5, 0.0}, 3.0, 5, 1};
    shot.success = 0.85;
    const double clear_chance = e.evaluate(s, {shot}, f.ctx);
    shot.success = 0.12;
    const double long_chance = e.evaluate(s, {shot}, f.ctx);
    EXPECT_GT(clear_chance, long_chance);
    // A clear chance beats the best place to have the ball without a shot (on the goal line,
    // unpressed); a long one does not beat a good position near their goal.
    State at_goal = f.holding(52.0, 0.0);
    EXPECT_GT(clear_chance, e.evaluate(at_goal, {}, f.ctx));
    EXPECT_LT(long_chance, e.evaluate(s, {}, f.ctx));
}

// Into their final zone a pass a marker may get to is kept with its chance; the same pass in
// midfield, where a ball cut out is their counter, is not.
TEST(PassGenerator, InTheirFinalZoneAContestedPassIsKeptWithItsChance) {
    Fixture f;
    auto toNine = [&](double dx) -> std::optional<Candidate> {
        State s = f.holding(40.0 + dx, -20.0);
        s.ours.push_back(f.mate(9, 44.0 + dx, -8.0));
        s.theirs.push_back(f.opp(4, 42.5 + dx, -10.0));
        for (const auto& c : run<PassGenerator>(s, f.ctx)) {
            if (c.action.to == 9) return c;
        }
        return std::nullopt;
    };
    const auto risky = toNine(0.0);
    ASSERT_TRUE(risky.has_value());
    EXPECT_LT(risky->action.success, 1.0);
    EXPECT_GE(risky->action.success, 0.4);
    EXPECT_GT(risky->action.target.x, 30.0);
    EXPECT_FALSE(toNine(-40.0).has_value()) << "in midfield the marker cuts it out";
    // With the marker gone the pass is a sure one.
    State open = f.holding(40.0, -20.0);
    open.ours.push_back(f.mate(9, 44.0, -8.0));
    bool sure = false;
    for (const auto& c : run<PassGenerator>(open, f.ctx)) {
        sure = sure || (c.action.to == 9 && c.action.success == 1.0);
    }
    EXPECT_TRUE(sure);
}

// A chain whose pass may fail is worth its chance of what follows, and, failed, their ball
// where the pass went.
TEST(FieldEvaluator, AChainThatMayFailIsWorthItsChance) {
    Fixture f;
    FieldEvaluator e;
    State s = f.holding(44.0, -8.0);
    Action pass{Kind::Pass, 5, 7, {44.0, -8.0}, 2.0, 8, 1};
    const double sure = e.evaluate(s, {pass}, f.ctx);
    EXPECT_DOUBLE_EQ(sure, e.evaluateSure(s, {pass}, f.ctx));
    pass.success = 0.4;
    const double lost = 44.0 - e.weights().lost_ball_penalty;
    EXPECT_NEAR(e.evaluate(s, {pass}, f.ctx), 0.4 * sure + 0.6 * lost, 1e-9);
    // Followed by a shot: the shot's own chance, times the pass's.
    Action shot{Kind::Shoot, 7, 0, {52.5, 0.0}, 3.0, 4, 1};
    shot.success = 0.6;
    const double shot_value = e.evaluateSure(s, {pass, shot}, f.ctx);
    EXPECT_NEAR(e.evaluate(s, {pass, shot}, f.ctx), 0.4 * shot_value + 0.6 * lost, 1e-9);
}

// The near-goal bonus counts in full where the goal mouth opens wide, and little by the byline
// wide of the goal: the ball by their corner flag is worth less than at the penalty spot.
TEST(FieldEvaluator, TheGoalBonusShrinksWideByTheirByline) {
    FieldEvaluator e;
    const double radius = e.weights().goal_bonus_radius;
    EXPECT_NEAR(e.goalBonus({41.5, 0.0}), radius - 11.0, 1e-9);  // the penalty spot, 65 degrees
    EXPECT_DOUBLE_EQ(e.goalBonus({0.0, 0.0}), 0.0);
    // (50, -22): 22.1 m out, the mouth seen at under 5 degrees.
    const double corner = e.goalBonus({50.0, -22.0});
    EXPECT_GT(corner, 0.0);
    EXPECT_LT(corner, 0.2 * (radius - std::hypot(2.5, 22.0)));
    // Coming in from there toward the goal is worth more with every step.
    EXPECT_LT(corner, e.goalBonus({47.0, -17.0}));
    EXPECT_LT(e.goalBonus({47.0, -17.0}), e.goalBonus({45.0, -12.0}));
}

TEST(FieldEvaluator, OffensiveRiskFallsWithTheOpponentsDistance) {
    Fixture f;
    FieldEvaluator e;
    State s = f.holding(0.0, 0.0);
    s.theirs.push_back(f.opp(4, 1.0, 0.0));  // already at the ball
    EXPECT_DOUBLE_EQ(e.offensiveRisk(s, f.ctx), e.weights().ore[0]);
    s.theirs[0].pos = {30.0, 0.0};
    EXPECT_DOUBLE_EQ(e.offensiveRisk(s, f.ctx), 0.0);
    // Same place, less risk: worth more.
    State pressed = f.holding(0.0, 0.0);
    pressed.theirs.push_back(f.opp(4, 2.0, 0.0));
    EXPECT_GT(e.evaluate(s, {}, f.ctx), e.evaluate(pressed, {}, f.ctx));
}

TEST(FieldEvaluator, HoldingAgainCostsTheHoldPenalty) {
    Fixture f;
    FieldEvaluator e;
    const State s = f.holding(0.0, 0.0);
    Action hold;  // Kind::Hold
    Action dribble;
    dribble.kind = Kind::Dribble;
    const double held = e.evaluate(s, {hold}, f.ctx);
    const double dribbled = e.evaluate(s, {dribble}, f.ctx);
    EXPECT_DOUBLE_EQ(held, dribbled);  // the same state: no penalty by default
    f.ctx.setHoldPenalty(6.0);
    EXPECT_DOUBLE_EQ(e.evaluate(s, {hold}, f.ctx), held - 6.0);
    EXPECT_DOUBLE_EQ(e.evaluate(s, {dribble}, f.ctx), dribbled);  // only chains that hold first
    EXPECT_DOUBLE_EQ(e.evaluate(s, {dribble, hold}, f.ctx),
                     e.evaluate(s, {dribble, dribble}, f.ctx));
}

// Our winger by their corner flag, unpressed, a forward in the area with a marker at his side:
// the pass in may fail, and scores below keeping the ball there until the shot after it is
// found. States in their area are expanded first, so the search finds it with the budget it
// has.
TEST(ChainSearch, FromTheirCornerThePassIntoTheAreaIsFollowedByTheShot) {
    Fixture f;
    State s = f.holding(50.0, -22.0);
    s.ours.push_back(f.mate(9, 45.5, -9.5));
    s.theirs.push_back(f.opp(3, 44.5, -11.0));       // his marker
    s.theirs.push_back(f.opp(1, 51.6, -6.0, true));  // at his near post
    s.theirs.push_back(f.opp(4, 42.0, -3.0));
    s.theirs.push_back(f.opp(5, 45.0, 3.0));
    s.offside_x = 45.0;
    ChainSearch search;
    const auto r = search.search(s, f.ctx);
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_EQ(r.path.front().to, 9) << kindName(r.path.front().kind);
    EXPECT_LT(r.path.front().success, 1.0);
    EXPECT_EQ(r.path[1].kind, Kind::Shoot);
}

TEST(ChainSearch, PressedInMidfieldItPassesToTheFreeForward) {
    Fixture f;
    State s = f.holding(-10.0, 0.0);
    s.theirs.push_back(f.opp(4, -8.0, 3.0));  // closing in on the holder
    s.theirs.push_back(f.opp(5, -8.0, -3.0));
    s.ours.push_back(f.mate(9, 12.0, 10.0));  // free, further up
    ChainSearch search;
    const auto r = search.search(s, f.ctx);
    ASSERT_FALSE(r.path.empty());
    EXPECT_TRUE(r.path.front().kind == Kind::Pass || r.path.front().kind == Kind::LeadPass ||
                r.path.front().kind == Kind::ThroughPass)
        << kindName(r.path.front().kind);
    EXPECT_EQ(r.path.front().to, 9);
    EXPECT_GT(r.nodes, 0);
}

TEST(ChainSearch, FromOurThirdTheFirstMoveHasTheMarginAsked) {
    // In our third the player risks no pass or dribble with under 2 cycles of margin: asked
    // for that margin, the search finds the best chain among the others, instead of a best
    // chain the player then throws away for a clear.
    Fixture f;
    State s = f.holding(-40.0, 0.0);
    s.theirs.push_back(f.opp(4, -35.5, 1.5));
    s.theirs.push_back(f.opp(5, -37.0, -4.0));
    s.ours.push_back(f.mate(6, -44.0, 8.0));
    s.ours.push_back(f.mate(2, -45.0, -12.0));
    ChainSearch search;
    EXPECT_EQ(f.ctx.firstMoveMargin(), 0);
    const auto any = search.search(s, f.ctx);
    ASSERT_FALSE(any.path.empty());
    EXPECT_EQ(any.path.front().kind, Kind::Dribble);
    EXPECT_LT(any.path.front().safety_margin, 2);
    Context strict(f.sp);
    strict.setFirstMoveMargin(2);
    const auto safe = search.search(s, strict);
    ASSERT_FALSE(safe.path.empty());
    const Kind k = safe.path.front().kind;
    EXPECT_TRUE(k != Kind::Hold && k != Kind::Clear && k != Kind::Shoot) << kindName(k);
    EXPECT_GE(safe.path.front().safety_margin, 2);
}

TEST(ChainSearch, NearTheGoalItShootsAndTheBudgetIsKept) {
    Fixture f;
    State s = f.holding(36.0, 5.0);
    s.ours.push_back(f.mate(9, 20.0, -10.0));
    ChainSearch::Options o;
    o.max_nodes = 50;
    ChainSearch search(defaultGenerators(), FieldEvaluator(), o);
    const auto r = search.search(s, f.ctx);
    ASSERT_FALSE(r.path.empty());
    EXPECT_EQ(r.path.back().kind, Kind::Shoot);
    EXPECT_LE(r.nodes, 50 + 60);  // the last expansion may overshoot by one node's children
}

}  // namespace
}  // namespace ss2d::chain

namespace ss2d::chain {
namespace {

TEST(Context, AReceiverFacingAwayNeedsTurnsAndAReactionCycle) {
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    const Context ctx(sp);
    Player facing{9, {0.0, 0.0}, &type, false, 0, 0.0, {}};
    Player away = facing;
    away.body = 180.0;
    const Vector2D target(8.0, 0.0);
    const int f = ctx.receiverCycles(facing, target);
    const int a = ctx.receiverCycles(away, target);
    // Facing the target: a reaction cycle and the dashes, no turn.
    EXPECT_EQ(f, 1 + type.dashDistanceTable(sp).cyclesToCover(8.0 - type.kickableArea(sp) * 0.7));
    // Facing away at rest one turn of maxmoment (180) covers it.
    EXPECT_EQ(a, f + 1);
    // Already there: the reaction cycle only.
    EXPECT_EQ(ctx.receiverCycles(facing, {0.3, 0.0}), 1);
}

TEST(PassGenerator, ReportsWhyTheTeammatesUpfieldGotNoPass) {
    Fixture f;
    State s = f.holding(0.0, 0.0);
    s.offside_x = 20.0;
    s.ours.push_back(f.mate(9, 15.0, 0.0));    // open
    s.ours.push_back(f.mate(10, 15.0, 15.0));  // marked
    s.theirs.push_back(f.opp(4, 15.0, 14.0));
    s.ours.push_back(f.mate(11, 25.0, -10.0));  // offside
    Player unseen = f.mate(8, 15.0, -15.0);
    unseen.pos_count = 8;
    s.ours.push_back(unseen);
    s.ours.push_back(f.mate(2, -10.0, 0.0));  // behind
    std::vector<Candidate> out;
    PassGenerator().generate(s, f.ctx, out);
    const PassReport& r = f.ctx.passReport();
    EXPECT_EQ(r.ahead, 4);
    EXPECT_EQ(r.passes, 1);
    EXPECT_EQ(r.contested, 1);
    EXPECT_EQ(r.offside, 1);
    EXPECT_EQ(r.stale, 1);
    EXPECT_EQ(r.blind, 0);
    EXPECT_EQ(r.out_of_range, 0);
    bool to_ten = false;
    for (const Candidate& c : out) to_ten = to_ten || c.action.to == 10;
    EXPECT_FALSE(to_ten);
    // Lanes not looked at: the open man's pass is safe by what we know, but not kept.
    for (int deg = -40; deg < 40; deg += 5) s.dir_unseen[DirCounts::sector(deg)] = 8;
    s.view_known = true;
    const Context fresh(f.sp);
    PassGenerator().generate(s, fresh, out);
    EXPECT_EQ(fresh.passReport().blind, 1);
    EXPECT_EQ(fresh.passReport().passes, 0);
    // Only the root state is reported: deeper in a plan nothing is added.
    s.time = 3;
    PassGenerator().generate(s, fresh, out);
    EXPECT_EQ(fresh.passReport().ahead, 4);
}

TEST(PassGenerator, NoPassToATeammateInAnOffsidePosition) {
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    const Context ctx(sp);
    State s;
    s.ball = {0.5, 0.0};
    s.holder = 7;
    s.ours.push_back({7, {0.0, 0.0}, &type, false, 0, std::nullopt, {}});
    s.ours.push_back({9, {15.0, 0.0}, &type, false, 0, std::nullopt, {}});
    std::vector<Candidate> out;
    s.offside_x = 20.0;  // onside
    PassGenerator().generate(s, ctx, out);
    EXPECT_FALSE(out.empty());
    out.clear();
    s.offside_x = 12.0;  // he stands beyond their second-last player
    PassGenerator().generate(s, ctx, out);
    EXPECT_TRUE(out.empty());
}

TEST(PassGenerator, NoPassToOurGoalieNorIntoOurPenaltyArea) {
    Fixture f;
    // A defender outside our area, free teammates around: the goalie gets no pass, no pass
    // ends in the area or near it (the man inside it only ahead of it), the wide man gets his.
    State s = f.holding(-30.0, 10.0);
    Player goalie = f.mate(1, -50.0, 0.0);
    goalie.goalie = true;
    s.ours.push_back(goalie);
    s.ours.push_back(f.mate(2, -42.0, -5.0));  // in our area
    s.ours.push_back(f.mate(4, -30.0, -20.0));
    const auto passes = run<PassGenerator>(s, f.ctx);
    bool to_4 = false;
    for (const auto& c : passes) {
        EXPECT_NE(c.action.to, 1);
        EXPECT_FALSE(ServerParam::inOurPenaltyArea(c.action.target.x, c.action.target.y, 3.0));
        to_4 = to_4 || c.action.to == 4;
    }
    EXPECT_TRUE(to_4);
}

TEST(PassGenerator, NoPassAcrossOurGoalMouth) {
    Fixture f;
    // Out by our byline: the man on the far side is open, but the ball would roll past the
    // goal mouth to reach him; the man up the touchline gets his pass.
    State s = f.holding(-50.0, -20.0);
    s.ours.push_back(f.mate(3, -30.0, 12.0));   // across the mouth
    s.ours.push_back(f.mate(4, -32.0, -28.0));  // up the line
    const auto passes = run<PassGenerator>(s, f.ctx);
    bool to_4 = false;
    for (const auto& c : passes) {
        EXPECT_NE(c.action.to, 3) << c.action.target.x << " " << c.action.target.y;
        to_4 = to_4 || c.action.to == 4;
    }
    EXPECT_TRUE(to_4);
}

TEST(ChainSearch, TheWorkBudgetStopsTheSearchAtTheSamePointEveryTime) {
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    State s;
    s.ball = {0.5, 0.0};
    s.holder = 7;
    s.ours.push_back({7, {0.0, 0.0}, &type, false, 0, std::nullopt, {}});
    for (int i = 0; i < 6; ++i) {
        s.ours.push_back(
            {8 + i, {5.0 + 4.0 * i, -12.0 + 5.0 * i}, &type, false, 0, std::nullopt, {}});
        s.theirs.push_back(
            {2 + i, {8.0 + 4.0 * i, 10.0 - 4.0 * i}, &type, false, 0, std::nullopt, {}});
    }
    ChainSearch::Options o;
    o.max_nodes = 100000;
    o.max_work = 3000;
    o.max_ms = 80.0;
    const ChainSearch search(defaultGenerators(), FieldEvaluator(), o);
    const Context c1(sp), c2(sp);
    const auto a = search.search(s, c1);
    const auto b = search.search(s, c2);
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_EQ(a.work, b.work);
    EXPECT_DOUBLE_EQ(a.value, b.value);
    // It stopped on the work budget (one expansion may overrun it), not on the nodes.
    EXPECT_GT(a.work, o.max_work);
    EXPECT_LT(a.nodes, o.max_nodes);
}

TEST(Generators, TheRegistryBuildsByNameAndNamesTheUnknownOne) {
    std::string unknown;
    auto g = makeGenerators({"pass", "shoot"}, &unknown);
    ASSERT_TRUE(g);
    ASSERT_EQ(g->size(), 2u);
    EXPECT_STREQ((*g)[1]->name(), "shoot");
    EXPECT_FALSE(makeGenerators({"pass", "lob"}, &unknown));
    EXPECT_EQ(unknown, "lob");
    // The self pass and the cross are registered but asked for by name; the rest run by
    // default.
    const auto all = generatorNames();
    const auto defaults = defaultGeneratorNames();
    for (const char* by_name : {"self_pass", "cross"}) {
        EXPECT_EQ(std::count(all.begin(), all.end(), by_name), 1) << by_name;
        EXPECT_EQ(std::count(defaults.begin(), defaults.end(), by_name), 0) << by_name;
        ASSERT_TRUE(makeGenerators({by_name}, &unknown)) << by_name;
    }
    EXPECT_EQ(defaults.size(), all.size() - 2);
    EXPECT_EQ(defaultGenerators().size(), defaults.size());
}

TEST(RootState, APlayerOfUnknownTeamNearTheBallIsPlannedAgainst) {
    // Self at the ball; a player felt 1 m behind (no team, no number), another 30 m off.
    test::Scene sc;
    sc.self_pos = {0.0, 0.0};
    sc.ball = {0.5, 0.0};
    sc.unknown.push_back({{-1.0, 0.0}, {}, 0.0});
    sc.unknown.push_back({{30.0, 0.0}, {}, 0.0});
    const WorldModel wm = test::makeWorld(sc);
    EXPECT_TRUE(wm.opponents().empty()) << "neither is known to be theirs";
    const State s = rootState(wm);
    ASSERT_EQ(s.theirs.size(), 2u) << "him, and their goalie, unseen, where goalies stand";
    const auto felt =
        std::find_if(s.theirs.begin(), s.theirs.end(), [](const Player& o) { return !o.goalie; });
    ASSERT_NE(felt, s.theirs.end());
    EXPECT_DOUBLE_EQ(felt->pos.x, -1.0);
    EXPECT_EQ(felt->unum, 0);
    ASSERT_NE(felt->type, nullptr);
    EXPECT_TRUE(oneKickPressed(wm)) << "1.5 m from the ball: one kick only";
    EXPECT_TRUE(s.one_kick);
}

TEST(RootState, AnOpponentSeenLongAgoIsStillPlannedAgainst) {
    // Self at the ball, a teammate 10 m on and an opponent beside the way; then 20 cycles
    // with no sight: the model carries both, the plan keeps the opponent but not the receiver.
    test::Scene sc;
    sc.self_pos = {0.0, 0.0};
    sc.ball = {0.5, 0.0};
    sc.teammates.push_back({{10.0, 0.0}, {}, 0.0});
    sc.opponents.push_back({{6.0, 3.0}, {}, 180.0});
    WorldModel wm = test::makeWorld(sc);
    auto age = [&](int cycles) {
        for (int i = 0; i < cycles; ++i) {
            SenseBodyMessage sb;
            sb.time = wm.game().time.cycle + 1;
            sb.stamina = 8000.0;
            sb.effort = 1.0;
            wm.game().advanceClock(sb.time);
            wm.onSenseBody(sb);
        }
    };
    age(20);
    ASSERT_EQ(wm.opponents().size(), 1u);
    ASSERT_EQ(wm.opponents()[0]->pos_count, 20);
    const State s = rootState(wm);
    EXPECT_EQ(s.ours.size(), 1u) << "a receiver seen 20 cycles ago is no one to pass to";
    const auto him =
        std::find_if(s.theirs.begin(), s.theirs.end(), [](const Player& o) { return !o.goalie; });
    ASSERT_NE(him, s.theirs.end()) << "but the opponent there may still be in the way";
    EXPECT_NEAR(him->pos.dist({6.0, 3.0}), 0.0, 1e-6);
    EXPECT_EQ(him->pos_count, 20);
    // Once the model forgets him, so does the plan.
    age(11);
    EXPECT_TRUE(wm.opponents().empty());
    const State later = rootState(wm);
    EXPECT_TRUE(std::none_of(later.theirs.begin(), later.theirs.end(),
                             [](const Player& o) { return !o.goalie; }));
}

TEST(RootState, AnUnseenGoalieIsPlannedAgainstWhereGoaliesStand) {
    // By their byline, nobody of theirs seen: their goalie is put 6.5 m out on the line from
    // the goal centre to the ball.
    test::Scene sc;
    sc.self_pos = {47.5, -20.0};
    sc.ball = {48.0, -20.2};
    const WorldModel wm = test::makeWorld(sc);
    const State s = rootState(wm);
    ASSERT_EQ(s.theirs.size(), 1u);
    const Player& ghost = s.theirs[0];
    EXPECT_TRUE(ghost.goalie);
    ASSERT_NE(ghost.type, nullptr);
    const Vector2D goal(ServerParam::PITCH_HALF_LENGTH, 0.0);
    EXPECT_NEAR(ghost.pos.dist(goal), kUnseenGoalieOut, 1e-9);
    EXPECT_NEAR((ghost.pos - goal).th().degree(), (sc.ball - goal).th().degree(), 1e-6);
    EXPECT_NEAR(unseenGoaliePosition({51.5, 1.0}).dist(goal), 0.5 * std::hypot(1.0, 1.0), 1e-9);
    // From there a shot at an empty goal was a clear chance; with him in, there is none worth
    // much, and from the middle the corners are still open.
    const Context ctx(wm.game().server_param);
    State empty = s;
    empty.theirs.clear();
    EXPECT_DOUBLE_EQ(bestChance(run<ShootGenerator>(empty, ctx), 0.0, 10.0), 0.85);
    const double byline = bestChance(run<ShootGenerator>(s, ctx), 0.0, 10.0);
    EXPECT_LT(byline, 0.3);
    test::Scene mid = sc;
    mid.self_pos = {37.5, 0.0};
    mid.ball = {38.0, 0.0};
    const State m = rootState(test::makeWorld(mid));
    EXPECT_GT(bestChance(run<ShootGenerator>(m, ctx), 0.0, 10.0), byline);
    // A goalie we have seen is the one planned against: no second one.
    sc.opponents.push_back({{50.0, -3.0}, {}, 180.0, true});
    const State seen = rootState(test::makeWorld(sc));
    ASSERT_EQ(seen.theirs.size(), 1u);
    EXPECT_NEAR(seen.theirs[0].pos.dist({50.0, -3.0}), 0.0, 0.5);
}

TEST(RootState, ATeammateOnTheBallPlansWithoutOurKickLimits) {
    // Self 10 m from the ball, which a teammate holds with an opponent 2 m off: self's own
    // kick speeds there are 0, and the lanes we looked at are ours, not his.
    test::Scene sc;
    sc.self_pos = {-10.0, 0.0};
    sc.ball = {0.5, 0.0};
    sc.teammates.push_back({{0.0, 0.0}, {}, 0.0});   // number 6
    sc.teammates.push_back({{15.0, 5.0}, {}, 0.0});  // number 7
    sc.opponents.push_back({{-1.5, 0.0}, {}, 0.0});  // at his back
    sc.opponents.push_back({{30.0, -10.0}, {}, 180.0});
    sc.opponents.push_back({{50.0, 0.0}, {}, 180.0, true});
    const WorldModel wm = test::makeWorld(sc);
    ASSERT_TRUE(rootState(wm).one_kick);
    const State s = teammateRootState(wm, 6, {0.5, 0.0});
    EXPECT_EQ(s.holder, 6);
    EXPECT_FALSE(s.one_kick);
    EXPECT_FALSE(s.kick_speed_known);
    EXPECT_FALSE(s.view_known);
    // So he has a pass to the free man, which with self's limits he had not.
    int to7 = 0;
    std::vector<Candidate> out;
    PassGenerator().generate(s, Context(wm.game().server_param), out);
    for (const auto& c : out) to7 += c.action.to == 7 ? 1 : 0;
    EXPECT_GT(to7, 0);
    State with_ours = s;
    with_ours.one_kick = true;
    out.clear();
    PassGenerator().generate(with_ours, Context(wm.game().server_param), out);
    for (const auto& c : out) EXPECT_NE(c.action.to, 7);
}

TEST(ChainKind, EveryKindIsSentKeptOrNeither) {
    // The player commits to what it sends or keeps; a hold and a clear are decided afresh.
    const Kind all[] = {Kind::Pass,  Kind::LeadPass, Kind::ThroughPass,
                        Kind::Cross, Kind::Dribble,  Kind::SelfPass,
                        Kind::Shoot, Kind::Hold,     Kind::Clear};
    int sent = 0, kept = 0;
    for (Kind k : all) {
        EXPECT_FALSE(sendsBall(k) && keepsBall(k)) << kindName(k);
        sent += sendsBall(k) ? 1 : 0;
        kept += keepsBall(k) ? 1 : 0;
    }
    EXPECT_EQ(sent, 5);
    EXPECT_EQ(kept, 2);
    EXPECT_FALSE(sendsBall(Kind::Hold) || keepsBall(Kind::Hold));
    EXPECT_FALSE(sendsBall(Kind::Clear) || keepsBall(Kind::Clear));
}

}  // namespace
}  // namespace ss2d::chain
