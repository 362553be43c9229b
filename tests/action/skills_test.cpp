// Skills in closed loop on the noise-free physics (commands applied by the action effector)
// and single decisions against hand-worked expectations.
#include <gtest/gtest.h>

#include <cmath>

#include "../common/world_feed.h"
#include "action/action.h"
#include "physics/catch_model.h"
#include "protocol/command.h"
#include "protocol/player_command.h"
#include "test_world.h"

namespace ss2d {
namespace {

using test::Scene;
using test::ScenePlayer;

const KickTable& table() {
    static const KickTable t(ServerParam{}, PlayerType::makeDefault(ServerParam{}));
    return t;
}

double kickable() {
    return PlayerType::makeDefault(ServerParam{}).kickableArea(ServerParam{});
}

// ---------------------------------------------------------------- effector

TEST(ActionEffector, DashTurnKickAndNeckHandWorked) {
    Scene s;
    s.ball = {0.0, 5.0};
    const WorldModel wm = test::makeWorld(s);
    CommandBuffer dash;
    dash.setBody("(dash 100)");
    dash.setNeck("(turn_neck 30)");
    const EffectPrediction d = predictEffect(wm, dash);
    EXPECT_NEAR(d.self.pos.x, 0.6, 1e-9);  // 100 * 0.006
    EXPECT_NEAR(d.self.vel.x, 0.24, 1e-9);
    EXPECT_NEAR(d.self.neck, 30.0, 1e-9);
    EXPECT_NEAR(d.self.stamina, 8000.0 - 100.0 + 45.0 > 8000.0 ? 8000.0 : 7945.0, 1e-9);
    s.ball = {0.6, 0.0};
    const WorldModel wk = test::makeWorld(s);
    CommandBuffer kick;
    kick.setBody("(kick 50 0)");
    const EffectPrediction k = predictEffect(wk, kick);
    ASSERT_TRUE(k.kicked);
    // rate 0.0249268 * 50 = 1.24634 m/s.
    const double rate = 0.027 * (1.0 - 0.25 * 0.215 / 0.7);
    EXPECT_NEAR(k.ball.pos.x, 0.6 + 50.0 * rate, 1e-9);
    EXPECT_NEAR(k.ball.vel.x, 50.0 * rate * 0.94, 1e-9);
    CommandBuffer turn;
    turn.setBody("(turn 60)");
    EXPECT_NEAR(predictEffect(wm, turn).self.body.degree(), 60.0, 1e-9);
}

TEST(ActionEffector, AKickOutOfReachDoesNothing) {
    Scene s;
    s.ball = {3.0, 0.0};
    s.ball_vel = {0.5, 0.0};
    const WorldModel wm = test::makeWorld(s);
    CommandBuffer kick;
    kick.setBody("(kick 100 0)");
    const EffectPrediction k = predictEffect(wm, kick);
    EXPECT_FALSE(k.kicked);
    EXPECT_NEAR(k.ball.pos.x, 3.5, 1e-9);
    EXPECT_NEAR(k.ball.vel.x, 0.47, 1e-9);
}

// ---------------------------------------------------------------- intercept

TEST(Intercept, ReachesTheBallInThePredictedCycles) {
    struct Case {
        Vector2D self, ball, vel;
        double body;
    } cases[] = {
        {{0, 0}, {10, 5}, {-1.0, 0.3}, 0.0},   {{0, 0}, {5, -8}, {0.5, 1.2}, 90.0},
        {{0, 0}, {-6, 2}, {0.0, 0.0}, 0.0},    {{0, 0}, {15, 0}, {1.5, 0.0}, 0.0},
        {{0, 0}, {2, 2}, {-0.8, -0.8}, 180.0}, {{0, 0}, {20, -10}, {-2.0, 0.5}, -45.0},
    };
    for (const Case& c : cases) {
        Scene s;
        s.self_pos = c.self;
        s.body = c.body;
        s.ball = c.ball;
        s.ball_vel = c.vel;
        const InterceptPlan p = Intercept().plan(test::makeWorld(s));
        ASSERT_GT(p.cycle, 0);
        int got = -1;
        for (int t = 0; t <= 60; ++t) {
            if (s.self_pos.dist(s.ball) <= kickable()) {
                got = t;
                break;
            }
            CommandBuffer cb;
            ASSERT_TRUE(Intercept().execute(test::makeWorld(s), cb)) << t;
            s = test::step(s, cb);
        }
        // The plan keeps a 0.15 m noise margin: the ball may come within reach a cycle early.
        EXPECT_LE(got, p.cycle) << c.ball;
        EXPECT_GE(got, p.cycle - 1) << c.ball;
    }
}

TEST(Intercept, NotApplicableWhenKickable) {
    Scene s;
    s.ball = {0.5, 0.0};
    CommandBuffer cb;
    EXPECT_FALSE(Intercept().execute(test::makeWorld(s), cb));
    EXPECT_TRUE(cb.body().empty());
}

// ---------------------------------------------------------------- dribble

struct DribbleRun {
    int cycles = -1;
    double max_ball_dist = 0.0;
    double min_opp_dist = 1e3;
    int kicks = 0;
};

DribbleRun dribble(Scene s, const Vector2D& target, int limit) {
    DribbleRun r;
    Dribble d;
    d.table = &table();
    d.target = target;
    for (int t = 0; t < limit; ++t) {
        if (s.self_pos.dist(target) < 1.5 && s.self_pos.dist(s.ball) <= kickable()) {
            r.cycles = t;
            return r;
        }
        CommandBuffer cb;
        if (!d.execute(test::makeWorld(s), cb)) return r;
        if (cb.body().rfind("(kick", 0) == 0) ++r.kicks;
        s = test::step(s, cb);
        r.max_ball_dist = std::max(r.max_ball_dist, s.self_pos.dist(s.ball));
        for (const ScenePlayer& o : s.opponents)
            r.min_opp_dist = std::min(r.min_opp_dist, o.pos.dist(s.ball));
    }
    return r;
}

TEST(Dribble, CarriesTheBallToTheTargetAtSpeed) {
    Scene s;
    s.ball = {0.5, 0.0};
    const DribbleRun r = dribble(s, {30.0, 0.0}, 120);
    std::printf("dribble 30 m: %d cycles, %d kicks, ball at most %.2f m away\n", r.cycles, r.kicks,
                r.max_ball_dist);
    ASSERT_GT(r.cycles, 0);
    // Running flat out takes about 30 cycles for 30 m; dribbling costs the kick cycles.
    EXPECT_LT(r.cycles, 45);
    EXPECT_LT(r.max_ball_dist, 4.0);
}

// The ball kicked for a short dribble is still kickable the next cycle, a metre ahead and
// rolling: the dribbler runs after it, as planned, instead of kicking it again (a second kick
// from a standing start only slows it down).
TEST(Dribble, AShortDribbleIsOneKickAndTheRunAfterIt) {
    for (const Vector2D ball : {Vector2D(0.5, 0.0), Vector2D(0.0, 0.5), Vector2D(-0.4, -0.4)}) {
        Scene s;
        s.ball = ball;
        const DribbleRun r = dribble(s, {3.0 + ball.x, 0.0}, 30);
        std::printf("dribble 3 m from (%.1f, %.1f): %d cycles, %d kicks\n", ball.x, ball.y,
                    r.cycles, r.kicks);
        ASSERT_GT(r.cycles, 0);
        EXPECT_EQ(r.kicks, 1);
        EXPECT_LE(r.cycles, 6);
    }
}

TEST(Dribble, TurnsTowardATargetBehindAndKeepsTheBall) {
    Scene s;
    s.ball = {0.5, 0.2};
    const DribbleRun r = dribble(s, {-20.0, 5.0}, 120);
    ASSERT_GT(r.cycles, 0);
    EXPECT_LT(r.max_ball_dist, 4.0);
}

TEST(Dribble, KeepsTheBallAwayFromAPassiveOpponentNearThePath) {
    Scene s;
    s.ball = {0.5, 0.0};
    s.opponents.push_back({{15.0, 1.5}, {0.0, 0.0}, 180.0});
    const DribbleRun r = dribble(s, {30.0, 0.0}, 150);
    std::printf("dribble past an opponent: %d cycles, ball never nearer than %.2f m to him\n",
                r.cycles, r.min_opp_dist);
    ASSERT_GT(r.cycles, 0);
    EXPECT_GT(r.min_opp_dist, kickable());
}

// Toward the touchline the kick must leave the ball in play even if he meets it
// kLateCycles late: against helios-base a dribble at the line from 5 m in put it out, and
// the kick-in was theirs.
TEST(Dribble, TowardTheTouchlineTheBallStaysInWhenMetLate) {
    for (const double from_line : {3.0, 4.0, 5.0, 6.0}) {
        Scene s;
        const double y = -ServerParam::PITCH_HALF_WIDTH + from_line;
        s.self_pos = {0.0, y};
        s.body = -90.0;
        s.ball = {0.0, y - 0.5};
        Dribble d;
        d.table = &table();
        d.target = {0.0, -ServerParam::PITCH_HALF_WIDTH + 1.5};  // the chain's nearest target
        const WorldModel w = test::makeWorld(s);
        const auto plan = d.plan(ActionContext(w));
        ASSERT_TRUE(plan.has_value());
        if (plan->kind != DribblePlan::Kick) continue;
        CommandBuffer cb;
        ASSERT_TRUE(d.execute(w, cb));
        const Scene after = test::step(s, cb);
        // Nobody meets it: the ball rolls on alone.
        const BallModel bm{ServerParam{}};
        BallState b{after.ball, after.ball_vel};
        for (int t = 0; t < plan->dashes + Dribble::kLateCycles; ++t) b = bm.step(b);
        std::printf("%.0f m from the line: %d dashes, ball %.2f m from it %d cycles late\n",
                    from_line, plan->dashes, ServerParam::PITCH_HALF_WIDTH + b.pos.y,
                    Dribble::kLateCycles);
        EXPECT_TRUE(ServerParam::inPitch(b.pos.x, b.pos.y)) << from_line << " m from the line";
    }
}

// ---------------------------------------------------------------- kick skills

TEST(SmartKick, ShootsAtTheRequestedSpeedThroughTheTable) {
    Scene s;
    s.ball = {0.6, 0.0};
    SmartKick k;
    k.table = &table();
    k.target = {52.5, 0.0};
    k.speed = 3.0;
    int kicks = 0;
    for (int t = 0; t < 4; ++t) {
        CommandBuffer cb;
        const WorldModel wm = test::makeWorld(s);
        if (!ActionContext(wm).kickable()) break;
        ASSERT_TRUE(k.execute(wm, cb));
        ++kicks;
        s = test::step(s, cb);
        if (s.ball_vel.r() / 0.94 > 2.99) break;
    }
    EXPECT_EQ(kicks, 3);  // see KickTable.FullSpeedNeedsMoreThanOneKick...
    EXPECT_NEAR(s.ball_vel.x / 0.94, 3.0, 1e-6);
    EXPECT_NEAR(s.ball_vel.y, 0.0, 1e-6);
}

TEST(HoldBall, MovesTheBallAwayFromTheOpponent) {
    Scene s;
    s.ball = {0.6, 0.0};
    s.opponents.push_back({{1.8, 0.0}, {0.0, 0.0}, 180.0});
    HoldBall h;
    h.table = &table();
    const auto p = h.plan(ActionContext(test::makeWorld(s)));
    ASSERT_TRUE(p);
    // Now 1.2 m from him (inside his reach next cycle): moved well out of it.
    EXPECT_GT(p->first.dist({1.8, 0.0}), 1.085 + 0.5);
    EXPECT_LT(p->first.r(), kickable());
}

TEST(StopBall, StopsASlowBallDead) {
    Scene s;
    s.ball = {0.6, 0.0};
    s.ball_vel = {0.5, 0.2};
    CommandBuffer cb;
    ASSERT_TRUE(StopBall().execute(test::makeWorld(s), cb));
    const Scene n = test::step(s, cb);
    EXPECT_NEAR(n.ball_vel.r(), 0.0, 1e-6);
    EXPECT_NEAR(n.ball.x, 0.6, 1e-6);
}

TEST(ClearBall, KicksHardAwayFromTheOpponentsLine) {
    Scene s;
    s.self_pos = {-40.0, 0.0};
    s.ball = {-39.4, 0.0};
    s.opponents.push_back({{-30.0, 0.0}, {0.0, 0.0}, 180.0});
    const auto p = ClearBall::plan(ActionContext(test::makeWorld(s)));
    ASSERT_TRUE(p);
    EXPECT_GT(std::fabs(p->first.degree()), 15.0);  // not straight at him
    EXPECT_LT(std::fabs(p->first.degree()), 90.0);  // and still away from our goal
    EXPECT_GT(p->second.power, 90.0);
}

TEST(ClearBall, KeepsToTheDirectionsAsked) {
    // A goal kick with nobody near: the hardest kick is about straight upfield; asked for
    // the directions toward the near touchline only, it goes there.
    Scene s;
    s.self_pos = {-47.6, -9.16};
    s.ball = {-47.0, -9.16};
    const ActionContext ctx(test::makeWorld(s));
    const auto any = ClearBall::plan(ctx);
    ASSERT_TRUE(any);
    EXPECT_LT(std::fabs(any->first.degree()), 40.0);
    const auto wide = ClearBall::plan(ctx, -ClearBall::kMaxDir, -40.0);
    ASSERT_TRUE(wide);
    EXPECT_GE(wide->first.degree(), -ClearBall::kMaxDir - 1e-9);
    EXPECT_LE(wide->first.degree(), -40.0 + 1e-9);
    EXPECT_FALSE(ClearBall::plan(ctx, 10.0, 5.0));  // no direction left
}

TEST(ClearBall, AvoidsADirectionNotLookedAtLately) {
    // Nobody seen: the hardest kick, about straight ahead. With the directions round it not
    // looked at for 10 cycles (where an unknown man may stand) it goes elsewhere.
    Scene s;
    s.self_pos = {-40.0, 0.0};
    s.ball = {-39.4, 0.0};
    ActionContext ctx(test::makeWorld(s));
    const auto open = ClearBall::plan(ctx);
    ASSERT_TRUE(open);
    const double straight = open->first.degree();
    DirCounts counts;
    for (int i = 0; i < DirCounts::kSectors; ++i) {
        if (std::fabs(AngleDeg::normalize(DirCounts::sectorCentre(i) - straight)) < 30.0) {
            counts[i] = 10;
        }
    }
    ctx.setDirCounts(counts);
    const auto blind = ClearBall::plan(ctx);
    ASSERT_TRUE(blind);
    EXPECT_GE(std::fabs(AngleDeg::normalize(blind->first.degree() - straight)), 30.0);
    EXPECT_EQ(ctx.dirCount(straight), 10);
    EXPECT_EQ(ctx.dirCount(straight + 90.0), 0);
}

TEST(ClearBall, NeverAlongOurGoalLineFromTheByline) {
    // A game's scene: by our byline, the ball rolling out behind him, them in front. The old
    // clear went at 86 degrees, along the goal line past the mouth, and they scored from it.
    Scene s;
    s.self_pos = {-49.3, -16.3};
    s.body = -160.0;
    s.ball = {-50.06, -16.62};
    s.ball_vel = {-0.52, 0.06};
    for (const Vector2D& o : {Vector2D(-45.3, -21.4), Vector2D(-43.6, -9.3), Vector2D(-34.5, -15.3),
                              Vector2D(-38.4, -1.5)}) {
        s.opponents.push_back({o, {0.0, 0.0}, 180.0});
    }
    const auto p = ClearBall::plan(ActionContext(test::makeWorld(s)));
    ASSERT_TRUE(p);
    const Vector2D goal(-52.5, 0.0);
    const double start = s.ball.dist(goal);
    for (double t = 2.0; t <= 30.0; t += 1.0) {
        const Vector2D q = s.ball + Vector2D::polar2vector(t, p->first);
        EXPECT_FALSE(q.dist(goal) < 20.0 && q.dist(goal) < start - 1.0) << p->first.degree();
    }
    EXPECT_TRUE(ClearBall::crossesOurGoalMouth(s.ball, AngleDeg(85.0)));
    EXPECT_FALSE(ClearBall::crossesOurGoalMouth(s.ball, AngleDeg(-60.0)));
    EXPECT_FALSE(ClearBall::crossesOurGoalMouth({-30.0, 0.0}, AngleDeg(80.0)));
}

TEST(ClearBall, LeavesOverTouchlineWhereThePathMeetsIt) {
    // From (-30, 30) at 60 degrees the path meets y = 34 after 4 / sin 60 = 4.62 m, at
    // x = -30 + 4.62 cos 60 = -27.7.
    EXPECT_TRUE(ClearBall::leavesOverTouchline({-30.0, 30.0}, AngleDeg(60.0), 45.0));
    EXPECT_FALSE(ClearBall::leavesOverTouchline({-30.0, 30.0}, AngleDeg(60.0), 4.5));
    // Along the touchline it never gets there; away from it, the far one is 64 m off.
    EXPECT_FALSE(ClearBall::leavesOverTouchline({-30.0, 30.0}, AngleDeg(0.0), 45.0));
    EXPECT_FALSE(ClearBall::leavesOverTouchline({-30.0, 30.0}, AngleDeg(-60.0), 45.0));
    // From upfield too: a kick-in in their half is the ball given away all the same.
    EXPECT_TRUE(ClearBall::leavesOverTouchline({10.0, 30.0}, AngleDeg(60.0), 45.0));
    // Over their goal line it is a goal kick, not a kick-in: that path meets y = 34 beyond
    // x = 52.5.
    EXPECT_FALSE(ClearBall::leavesOverTouchline({45.0, 30.0}, AngleDeg(20.0), 45.0));
    // A kick-in on the line at y = -34: along it, or 5 degrees in, the kick's noise puts it
    // out at once; 15 degrees in it stays.
    EXPECT_TRUE(ClearBall::leavesOverTouchline({-29.0, -34.0}, AngleDeg(0.0), 45.0));
    EXPECT_TRUE(ClearBall::leavesOverTouchline({-29.0, -34.0}, AngleDeg(5.0), 45.0));
    EXPECT_TRUE(ClearBall::leavesOverTouchline({-29.0, -34.0}, AngleDeg(-20.0), 45.0));
    EXPECT_FALSE(ClearBall::leavesOverTouchline({-29.0, -34.0}, AngleDeg(15.0), 45.0));
    EXPECT_FALSE(ClearBall::leavesOverTouchline({-29.0, 34.0}, AngleDeg(-15.0), 45.0));
    EXPECT_TRUE(ClearBall::leavesOverTouchline({20.0, -34.0}, AngleDeg(0.0), 45.0));
}

TEST(ClearBall, AKickInOnOurHalfsLineGoesIntoTheField) {
    // Nobody near, the ball on the touchline: the clear goes in by kMinInward or more.
    Scene s;
    s.self_pos = {-29.6, -33.7};
    s.ball = {-29.0, -33.95};
    const auto p = ClearBall::plan(ActionContext(test::makeWorld(s)));
    ASSERT_TRUE(p);
    EXPECT_GE(p->first.degree(), ClearBall::kMinInward - 1e-9);
}

TEST(ClearBall, StaysInPlayByATouchline) {
    // By the touchline, facing it, with opponents in front and inside him: the fastest free
    // direction is out over the touchline next to him, their kick-in there; in our half and
    // in theirs alike (from midfield we gave helios-base 6.5 kick-ins a game).
    for (const double x : {-30.0, 10.0}) {
        Scene s;
        s.self_pos = {x, 31.0};
        s.body = 60.0;
        s.ball = {x + 0.4, 31.6};
        for (const Vector2D& o :
             {Vector2D(x + 8.0, 30.0), Vector2D(x + 6.0, 24.0), Vector2D(x, 22.0)}) {
            s.opponents.push_back({o, {0.0, 0.0}, 180.0});
        }
        const auto p = ClearBall::plan(ActionContext(test::makeWorld(s)));
        ASSERT_TRUE(p);
        const ServerParam sp;
        EXPECT_FALSE(ClearBall::leavesOverTouchline(s.ball, p->first, 2.7 / (1.0 - sp.ball_decay)))
            << "from x " << x << ": " << p->first.degree();
    }
}

// ---------------------------------------------------------------- tackle, goalie

TEST(TackleToward, TacklesOnlyWithAGoodChance) {
    Scene s;
    s.ball = {1.0, 0.0};  // in front: fail (1/2)^6 (tackle_dist 2, exponent 6)
    CommandBuffer cb;
    ASSERT_TRUE((TackleToward{AngleDeg(30.0), 0.8, false}.execute(test::makeWorld(s), cb)));
    EXPECT_EQ(cb.body(), "(tackle 30)");
    EXPECT_NEAR(TackleToward::probability(test::makeWorld(s)), 1.0 - std::pow(0.5, 6), 1e-9);
    s.ball = {-0.5, 0.0};  // behind: tackle_back_dist 0
    CommandBuffer none;
    EXPECT_FALSE((TackleToward{AngleDeg(0.0), 0.8, false}.execute(test::makeWorld(s), none)));
}

TEST(Goalie, CatchesInThePenaltyAreaOnlyAndGuardsTheLine) {
    Scene s;
    s.goalie = true;
    s.self_pos = {-50.0, 0.0};
    s.ball = {-49.3, 0.5};
    CommandBuffer cb;
    ASSERT_TRUE(GoalieCatch().execute(test::makeWorld(s), cb));
    EXPECT_EQ(cb.body().rfind("(catch ", 0), 0u);
    s.self_pos = {-30.0, 0.0};
    s.ball = {-29.3, 0.0};
    CommandBuffer outside;
    EXPECT_FALSE(GoalieCatch().execute(test::makeWorld(s), outside));
    const Vector2D b(-30.0, 10.0);
    const Vector2D g = GoalieMove::guardPoint(b, 4.0, 7.01);
    EXPECT_NEAR(g.dist({-52.5, 0.0}), 4.0, 1e-9);
    // On the bisector: the posts are equally far round from the line ball -> goalie.
    const double to_g = (g - b).th().degree();
    const double to_near = (Vector2D(-52.5, 7.01) - b).th().degree();
    const double to_far = (Vector2D(-52.5, -7.01) - b).th().degree();
    EXPECT_NEAR(std::fabs(to_near - to_g), std::fabs(to_g - to_far), 1e-6);
    // A ball straight in front: the bisector is the line to the goal centre.
    const Vector2D c = GoalieMove::guardPoint({-30.0, 0.0}, 4.0, 7.01);
    EXPECT_NEAR(c.x, -48.5, 1e-9);
    EXPECT_NEAR(c.y, 0.0, 1e-9);
}

TEST(Goalie, SavesAShotWithoutTurningWhenSquareToTheBall) {
    // A shot from (-36, 4.3) at (-2.9, 0.24) crosses the line near y = 5.5 in 7 cycles. A goalie
    // at (-48.5, 0.5) square to it (body +90, toward the far post side) gets it with forward
    // dashes: at cycle 5 he is at y ~ 4.8, 0.6 m from the ball.
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    PlayerState self;
    self.pos = {-48.5, 0.5};
    self.body = AngleDeg(90.0);
    self.stamina = sp.stamina_max;
    const BallState ball{{-36.0, 4.3}, {-2.9, 0.24}};
    const double reach = type.reliableCatchLength(sp);  // what GoalieSave::execute uses
    const auto square = GoalieSave::plan(ActionContext(sp, type, self, ball), reach);
    ASSERT_TRUE(square);
    EXPECT_FALSE(square->wait);
    EXPECT_LT(std::fabs(square->dash_dir), 20.0);
    EXPECT_LE(square->cycle, 5);
    // Facing the ball the same goalie has only side dashes (side_dash_rate 0.4): later or never.
    self.body = AngleDeg(0.0);
    const auto facing = GoalieSave::plan(ActionContext(sp, type, self, ball), reach);
    EXPECT_TRUE(!facing || facing->cycle > square->cycle);
    // A ball reaching him next cycle: no dash needed (a dash could not be sooner).
    self.pos = {-39.5, 4.6};
    const auto wait = GoalieSave::plan(ActionContext(sp, type, self, ball), reach);
    ASSERT_TRUE(wait);
    EXPECT_TRUE(wait->wait);
    EXPECT_EQ(wait->cycle, 1);
    // Far out of reach (the other post, 10 m away): nothing to do.
    self.pos = {-51.5, -6.0};
    EXPECT_FALSE(GoalieSave::plan(ActionContext(sp, type, self, ball), reach));
}

// Where the goalie settles for a ball that stays put: he follows the cover point from the
// guard point until it no longer moves.
Vector2D settledCoverPoint(const Vector2D& ball, const GoalieMove::Reach& r) {
    Vector2D p = GoalieMove::guardPoint(ball, 4.0);
    for (int i = 0; i < 20; ++i) p = GoalieMove::coverPoint(ball, 4.0, r, p);
    return p;
}

TEST(Goalie, InPlaceFacesTheBallSoBothSidesAreCatchable) {
    // At his cover point and square to the ball's line, the goalie turns to face the ball: the
    // catch reaches only body +-90 degrees, and square a shot past his back is out of it.
    const ServerParam sp;
    const GoalieMove::Reach r = GoalieMove::Reach::of(sp, PlayerType::makeDefault(sp));
    test::Scene s;
    s.goalie = true;
    s.ball = {-38.0, 6.0};
    s.self_pos = settledCoverPoint(s.ball, r);
    const double to_ball = (s.ball - s.self_pos).th().degree();
    s.body = to_ball + 90.0;
    CommandBuffer cb;
    ASSERT_TRUE(GoalieMove().execute(test::makeWorld(s), cb));
    const test::Scene next = test::step(s, cb);
    EXPECT_LT(next.self_pos.dist(s.self_pos), 0.5);  // he stays there
    EXPECT_LT(std::fabs((AngleDeg(next.body) - AngleDeg(to_ball)).degree()), 15.0);
    // Facing it already: nothing more to do but stand.
    s.body = to_ball;
    CommandBuffer again;
    GoalieMove().execute(test::makeWorld(s), again);
    EXPECT_EQ(again.body().rfind("(turn", 0), std::string::npos);
}

// A save plan played out with the physics models: the goalie and the ball at its cycle.
std::pair<PlayerState, BallState> playOutSave(const ServerParam& sp, const PlayerType& type,
                                              PlayerState s, BallState b,
                                              const GoalieSave::Plan& p) {
    const PlayerModel pm(sp, type);
    const BallModel bm(sp);
    for (int k = 1; k <= p.cycle; ++k) {
        if (k == 1 && p.turn_moment) {
            s = pm.turn(s, *p.turn_moment);
        } else if (p.wait) {
            s = pm.idle(s);
        } else {
            s = pm.dash(s, sp.max_dash_power, p.dash_dir);
        }
        b = bm.step(b);
    }
    return {s, b};
}

TEST(Goalie, TurnsToRunAtAShotWideOfHim) {
    // A goalie at (-49, 0) facing the shooter, a shot from (-35, 0) at 2.7 toward (-52.5, 6):
    // side dashes (side_dash_rate 0.4) never get him there, nor do dashes after turning to the
    // ball (he faces it already). Turned toward the ball's path, his forward dashes do, and the
    // ball then lies in a catch rectangle his body allows.
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    PlayerState self;
    self.pos = {-49.0, 0.0};
    self.body = AngleDeg(0.0);
    self.stamina = sp.stamina_max;
    const Vector2D from(-35.0, 0.0);
    Vector2D v = Vector2D(-52.5, 6.0) - from;
    v.setLength(2.7);
    const BallState ball{from, v};
    const auto p =
        GoalieSave::plan(ActionContext(sp, type, self, ball), type.reliableCatchLength(sp));
    ASSERT_TRUE(p);
    ASSERT_TRUE(p->turn_moment);
    EXPECT_GT(*p->turn_moment, 45.0);  // toward the shot's side (+y)
    EXPECT_NEAR(p->dash_dir, 0.0, 1e-9);
    const auto [g, b] = playOutSave(sp, type, self, ball, *p);
    const CatchModel cm(sp, type);
    EXPECT_TRUE(
        cm.inReliableArea(cm.catchFrame(g.pos, g.body, cm.dirToward(g.pos, g.body, b.pos), b.pos)))
        << "goalie " << g.pos.x << " " << g.pos.y << " ball " << b.pos.x << " " << b.pos.y;
}

TEST(Goalie, EverySavePlanEndsWithTheBallInACatchRectangle) {
    // Catch directions span body +-90 degrees (min/max_catch_angle): a ball within reach behind
    // his body is no catch. Goalies on and beside the shot's path, every 15 degrees of body:
    // each plan, played out with the physics model, has the ball inside a catch rectangle at
    // its cycle; some need the turn first.
    const ServerParam sp;
    const PlayerType type = PlayerType::makeDefault(sp);
    const CatchModel cm(sp, type);
    const BallState ball{{-36.0, 4.3}, {-2.9, 0.24}};
    const double reach = type.reliableCatchLength(sp);
    int plans = 0, turns = 0, outside = 0;
    for (double x = -47.0; x <= -39.0; x += 1.0) {
        for (double off = -1.5; off <= 1.5; off += 0.5) {
            for (double body = -180.0; body < 180.0; body += 15.0) {
                PlayerState self;
                self.pos = {x, 4.3 + 0.06 * (x + 36.0) * -1.0 + off};
                self.body = AngleDeg(body);
                self.stamina = sp.stamina_max;
                const auto p = GoalieSave::plan(ActionContext(sp, type, self, ball), reach);
                if (!p) continue;
                ++plans;
                const auto [s, b] = playOutSave(sp, type, self, ball, *p);
                const double dir = cm.dirToward(s.pos, s.body, b.pos);
                if (cm.probability(s.pos, s.body, dir, b.pos) <= 0.0) ++outside;
                if (p->turn_moment) ++turns;
            }
        }
    }
    EXPECT_GT(plans, 100);
    EXPECT_EQ(outside, 0);
    EXPECT_GT(turns, 0);
}

// ---------------------------------------------------------------- neck, view

TEST(Neck, LooksAtTheBallFromWhereTheBodyWillFace) {
    Scene s;
    s.ball = {0.0, 10.0};  // 90 degrees to the right (y down)
    const WorldModel wm = test::makeWorld(s);
    CommandBuffer cb;
    cb.setBody("(turn 40)");  // the body will face 40: the neck needs 50 more
    ASSERT_TRUE(NeckToBall().execute(wm, cb));
    const auto cmds = parsePlayerCommands(cb.neck());
    ASSERT_EQ(cmds.size(), 1u);
    EXPECT_NEAR(std::get<TurnNeckCommand>(cmds[0]).moment, 50.0, 1e-3);
    // Straight behind is beyond the neck's reach: it turns as far as it can.
    Scene b;
    b.ball = {-10.0, 0.0};
    CommandBuffer back;
    EXPECT_FALSE(NeckToBall().execute(test::makeWorld(b), back));
    EXPECT_NEAR(std::fabs(std::get<TurnNeckCommand>(parsePlayerCommands(back.neck())[0]).moment),
                90.0, 1e-9);
}

TEST(Neck, KeepsTheBallInViewWhileLookingAtStalePlayers) {
    Scene s;
    s.ball = {10.0, 0.0};
    const WorldModel wm = test::makeWorld(s);
    CommandBuffer cb;
    ASSERT_TRUE(NeckBallAndPlayers().execute(wm, cb));
    const double moment = std::get<TurnNeckCommand>(parsePlayerCommands(cb.neck())[0]).moment;
    // The normal view is 120 wide: the ball (straight ahead) stays within 60 - 8 degrees.
    EXPECT_LE(std::fabs(moment), 52.0 + 1e-9);
}

// A narrow view with the ball seen this cycle straight ahead, 10 m away, rolling slowly.
WorldModel narrowViewOfAFreeBall(const std::string& extra) {
    WorldModel w;
    w.configure("Ours", false, false);
    test::feed(w, "(init l 5 before_kick_off)");
    test::feed(w, "(hear 0 referee play_on)");
    std::string sb = test::senseBody(1);
    sb.replace(sb.find("high normal"), 11, "high narrow");
    test::feed(w, sb);
    test::feed(w, "(see 1 ((b) 10 0 -0.2 0)" + extra + ")");
    return w;
}

double neckMoment(const WorldModel& w, bool look_away) {
    CommandBuffer cb;
    NeckBallAndPlayers neck;
    neck.look_away = look_away;
    neck.sector_weight = 0.03;  // no players to look at: where it has not looked decides
    EXPECT_TRUE(neck.execute(w, cb));
    return std::get<TurnNeckCommand>(parsePlayerCommands(cb.neck())[0]).moment;
}

TEST(Neck, LeavesAFreeBallForACycleToLookWhereItHasNotLooked) {
    const WorldModel w = narrowViewOfAFreeBall("");
    ASSERT_TRUE(NeckBallAndPlayers::mayLookAway(w, ViewWidth::Narrow));
    // Narrow is 60 wide; it has seen -30..30. Looking away, it covers none of that again.
    EXPECT_GE(std::fabs(neckMoment(w, true)), 55.0);
    // Kept on the ball: within 30 - 8 degrees of it.
    EXPECT_LE(std::fabs(neckMoment(w, false)), 22.0 + 1e-9);
    // Not with a normal view (the next see is two cycles away).
    EXPECT_FALSE(NeckBallAndPlayers::mayLookAway(w, ViewWidth::Normal));
}

TEST(Neck, KeepsTheBallInViewWhenAnotherPlayerIsAboutToPlayIt) {
    // An opponent beside the ball can kick it now: it may change course.
    const WorldModel w = narrowViewOfAFreeBall(" ((p \"Theirs\" 9) 10 4)");
    ASSERT_TRUE(w.fastestOpponent());
    ASSERT_LE(w.fastestOpponent()->cycle, 1);
    EXPECT_FALSE(NeckBallAndPlayers::mayLookAway(w, ViewWidth::Narrow));
    EXPECT_LE(std::fabs(neckMoment(w, true)), 22.0 + 1e-9);
}

TEST(View, NarrowNearTheBallWideWhenLost) {
    Scene s;
    s.ball = {5.0, 0.0};
    EXPECT_EQ(chooseViewWidth(test::makeWorld(s)), ViewWidth::Narrow);
    s.ball = {30.0, 0.0};
    s.opponents.push_back({{45.0, 10.0}, {0.0, 0.0}, 0.0});
    EXPECT_EQ(chooseViewWidth(test::makeWorld(s)), ViewWidth::Normal);
    s.ball = {50.0, 30.0};
    EXPECT_EQ(chooseViewWidth(test::makeWorld(s)), ViewWidth::Wide);
}

TEST(View, WideAtTheBallWithTimeNarrowWhenPressed) {
    Scene s;
    s.ball = {0.5, 0.0};  // at our feet
    s.opponents.push_back({{15.0, 0.0}, {0.0, 0.0}, 0.0});
    WorldModel w = test::makeWorld(s);
    ASSERT_GE(w.fastestOpponent()->cycle, kCalmAtBallCycles);
    EXPECT_EQ(chooseViewWidth(w), ViewWidth::Wide);
    s.opponents[0].pos = {2.0, 0.0};
    w = test::makeWorld(s);
    ASSERT_LT(w.fastestOpponent()->cycle, kCalmAtBallCycles);
    EXPECT_EQ(chooseViewWidth(w), ViewWidth::Narrow);
}

// The width ChangeView put in the buffer, if any.
std::optional<ViewWidth> viewChange(const CommandBuffer& commands) {
    for (const PlayerCommand& c : parsePlayerCommands(commands.view())) {
        if (const auto* v = std::get_if<ChangeViewCommand>(&c)) return v->width;
    }
    return std::nullopt;
}

TEST(View, ATurnWithTheBallAtOurFeetAsksForTheNextSee) {
    // Calm at the ball the cone is wide (a see every third cycle); a 60 degree turn leaves the
    // body up to 6 degrees off until the next see, and the kick that follows goes that far off.
    Scene s;
    s.ball = {0.5, 0.0};
    s.opponents.push_back({{15.0, 0.0}, {0.0, 0.0}, 0.0});
    const WorldModel w = test::makeWorld(s);
    ASSERT_EQ(chooseViewWidth(w), ViewWidth::Wide);
    CommandBuffer idle;
    EXPECT_FALSE(bodySightDue(w, idle));
    ChangeView().execute(w, idle);
    EXPECT_EQ(viewChange(idle), ViewWidth::Wide);

    CommandBuffer turning;
    turning.setBody(command::turn(60.0));
    EXPECT_TRUE(bodySightDue(w, turning));
    ChangeView().execute(w, turning);
    EXPECT_EQ(viewChange(turning), ViewWidth::Narrow);

    // A small turn leaves the body within kBodySightError: the wide picture stays.
    CommandBuffer small;
    small.setBody(command::turn(10.0));
    EXPECT_FALSE(bodySightDue(w, small));

    // The ball away from us next cycle: no kick to spoil, the width is the play's.
    s.ball = {8.0, 0.0};
    const WorldModel far = test::makeWorld(s);
    CommandBuffer turning_far;
    turning_far.setBody(command::turn(60.0));
    EXPECT_FALSE(bodySightDue(far, turning_far));
}

TEST(Goalie, CoverPointGainsReachTowardTheNearPost) {
    const ServerParam sp;
    const GoalieMove::Reach r = GoalieMove::Reach::of(sp, PlayerType::makeDefault(sp));
    // A ball straight in front and far: the depth rule's point already covers the mouth.
    const Vector2D far(-30.0, 0.0);
    const Vector2D far_guard = GoalieMove::guardPoint(far, 4.0);
    EXPECT_GE(GoalieMove::coverMargin(far, far_guard, r), GoalieMove::kEnoughMargin);
    EXPECT_NEAR(GoalieMove::coverPoint(far, 4.0, r, far_guard).dist(far_guard), 0.0, 1e-9);
    // Wide and close, where most goals against us were scored: the depth rule's point (1.2 m
    // off the line, 3 m from the near post) lets shots into the near corner past him; the
    // cover point, toward the near post, leaves at most 0.4 m of shortfall, less than there.
    const double max_x = -ServerParam::PITCH_HALF_LENGTH + ServerParam::GOAL_AREA_LENGTH + 3.0;
    for (const Vector2D& b :
         {Vector2D(-46.0, 11.0), Vector2D(-44.8, 11.7), Vector2D(-45.0, -12.0),
          Vector2D(-48.4, -12.6), Vector2D(-50.4, -12.8), Vector2D(-47.5, -9.7)}) {
        const Vector2D deep = GoalieMove::guardPoint(b, 4.0);
        const Vector2D cover = GoalieMove::coverPoint(b, 4.0, r, deep);
        const double deep_margin = GoalieMove::coverMargin(b, deep, r);
        EXPECT_LT(deep_margin, 0.0) << b.x << " " << b.y;
        EXPECT_GT(GoalieMove::coverMargin(b, cover, r), deep_margin) << b.x << " " << b.y;
        EXPECT_GE(GoalieMove::coverMargin(b, cover, r), -0.4) << b.x << " " << b.y;
        EXPECT_GT(cover.dist(b), 2.5);
        EXPECT_LE(cover.x, max_x + 1e-9);
        EXPECT_GT(cover.y * b.y, 0.0);  // the near post's side
        EXPECT_GT(std::fabs(cover.y), std::fabs(deep.y));
    }
    // A central ball 16 m out: no point covers the corners; coming out gains little and leaves
    // the goal to a pass or a dribble round him (about the guard point).
    const Vector2D centre(-36.5, 0.0);
    EXPECT_LT(settledCoverPoint(centre, r).dist(GoalieMove::guardPoint(centre, 4.0)), 0.5);
}

TEST(Goalie, CoverPointMovesWithTheBallWithoutJumps) {
    // A pass across the front of the area, 0.7 m a step: the cover point, taken each step from
    // the last, moves at most a metre a step. (The margins are often level within decimetres
    // metres apart: the best of them alone jumped 5 m for a ball 1.5 m on.)
    const ServerParam sp;
    const GoalieMove::Reach r = GoalieMove::Reach::of(sp, PlayerType::makeDefault(sp));
    const Vector2D from(-33.0, -1.0), to(-43.0, 9.0);
    Vector2D prev = settledCoverPoint(from, r);
    for (int i = 1; i <= 20; ++i) {
        const Vector2D ball = from + (to - from) * (i / 20.0);
        const Vector2D c = GoalieMove::coverPoint(ball, 4.0, r, prev);
        EXPECT_LT(c.dist(prev), 1.0) << ball.x << " " << ball.y;
        prev = c;
    }
    // And it gets there: at the pass's end toward the near post, where fewer shots pass him
    // than at the guard point.
    EXPECT_GT(prev.y, 3.0);
    EXPECT_GT(GoalieMove::coverMargin(to, prev, r),
              GoalieMove::coverMargin(to, GoalieMove::guardPoint(to, 4.0), r));
}

TEST(Goalie, CoversTheBallWhereTheyWillHaveIt) {
    // A pass across the box to an opponent 10 m from the ball, nobody of ours near him: the
    // goalie covers the receiver's ball, not the ball now.
    test::Scene s;
    s.goalie = true;
    s.self_pos = {-48.5, 0.0};
    s.ball = {-36.0, -6.0};
    s.ball_vel = {0.0, 2.0};
    s.opponents.push_back({{-36.0, 5.0}, {}, -90.0});
    const WorldModel w = test::makeWorld(s);
    const InterceptResult* opp = w.fastestOpponent();
    ASSERT_TRUE(opp);
    ASSERT_LE(opp->cycle, GoalieMove::kCoverAhead);
    EXPECT_LT(GoalieMove::coverBall(w).dist(opp->point), 1e-9);
    EXPECT_GT(GoalieMove::coverBall(w).y, s.ball.y + 5.0);  // he meets it on its way
    // A teammate of ours on the ball's way gets there first: the ball now.
    s.teammates.push_back({{-36.0, -2.5}, {}, 90.0});
    const WorldModel ours = test::makeWorld(s);
    EXPECT_LT(GoalieMove::coverBall(ours).dist(s.ball), 1e-9);
    // The ball at rest by the opponent: the ball (where he has it).
    s.teammates.clear();
    s.ball = {-36.0, 4.5};
    s.ball_vel = {};
    EXPECT_LT(GoalieMove::coverBall(test::makeWorld(s)).dist(s.ball), 0.1);
}

}  // namespace
}  // namespace ss2d
