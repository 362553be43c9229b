// Turn and go-to-point: hand-worked cycle counts, and the predicted count against the closed
// loop (the skill run every cycle, its commands applied by the effector, noise free).
#include "action/body_move.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "protocol/player_command.h"
#include "test_world.h"

namespace ss2d {
namespace {

using test::Scene;

// Runs GoToPoint until it reports arrival; returns the cycles used (-1 after `limit`).
int closedLoop(Scene s, const GoToPoint& go, int limit, Scene* end = nullptr) {
    for (int c = 0; c <= limit; ++c) {
        const WorldModel wm = test::makeWorld(s);
        CommandBuffer cb;
        const bool acted = go.execute(wm, cb);
        if (!acted && s.self_pos.dist(go.target()) <= go.options().tolerance) {
            if (end) *end = s;
            return c;
        }
        s = test::step(s, cb);
    }
    return -1;
}

GoPlan planFor(const Scene& s, const GoToPoint& go) {
    const WorldModel wm = test::makeWorld(s);
    const ActionContext ctx(wm);
    return go.plan(ctx.player(), ctx.sp(), ctx.self());
}

TEST(TurnToAngle, MomentAllowsForInertia) {
    Scene s;
    s.self_vel = Vector2D(0.5, 0.0);
    const WorldModel wm = test::makeWorld(s);
    CommandBuffer cb;
    ASSERT_TRUE((TurnToAngle{AngleDeg(20.0), 1.0}.execute(wm, cb)));
    // 20 * (1 + inertia_moment 5 * speed 0.5) = 70.
    EXPECT_EQ(cb.body(), "(turn 70)");
    CommandBuffer none;
    EXPECT_FALSE((TurnToAngle{AngleDeg(0.5), 1.0}.execute(wm, none)));
    EXPECT_TRUE(none.body().empty());
}

TEST(GoToPoint, StraightAheadTakesTheDashTableCycles) {
    // From rest facing the target 3 m ahead, tolerance 0.5: full dashes cover 0.6, 1.44, 2.376
    // (< 2.5); then inertia alone (velocity 0.3744) ends 0.25 m short: 4 cycles, as the
    // dash table says, and no fourth dash is spent.
    Scene s;
    const GoToPoint go({3.0, 0.0}, GoToOptions{});
    const GoPlan p = planFor(s, go);
    EXPECT_EQ(p.cycles, 4);
    EXPECT_EQ(p.strategy, GoStrategy::Forward);
    EXPECT_EQ(p.first.kind, MoveStep::Dash);
    EXPECT_NEAR(p.first.power, 100.0, 1e-9);
    EXPECT_EQ(PlayerType::makeDefault(ServerParam{}).cyclesToCover(2.5, ServerParam{}), 4);
    Scene end;
    EXPECT_EQ(closedLoop(s, go, 20, &end), 4);
    EXPECT_NEAR(end.self_pos.x, 2.376 + 0.3744, 1e-9);
}

TEST(GoToPoint, ShortDistanceBehindIsABackDashOrATurn) {
    // 1.5 m behind: back dashes (0.42 a cycle) 0.42, 1.008 -> 2 cycles; turning first costs
    // a cycle, then 0.6 -> 0.9 from the target, then 1.44 -> 2 dashes: 3 cycles.
    Scene s;
    const GoToPoint go({-1.5, 0.0}, GoToOptions{});
    const GoPlan p = planFor(s, go);
    EXPECT_EQ(p.strategy, GoStrategy::Back);
    EXPECT_EQ(p.cycles, 2);
    EXPECT_NEAR(std::fabs(p.first.dir), 180.0, 1e-9);
    EXPECT_EQ(closedLoop(s, go, 20), 2);
    GoToOptions no_back;
    no_back.back_dash = false;
    no_back.omni_dash = false;
    EXPECT_EQ(planFor(s, GoToPoint({-1.5, 0.0}, no_back)).cycles, 3);
}

TEST(GoToPoint, PowerCapAndStamina) {
    Scene s;
    GoToOptions capped;
    capped.max_power = 40.0;
    const GoPlan p = planFor(s, GoToPoint({10.0, 0.0}, capped));
    EXPECT_NEAR(p.first.power, 40.0, 1e-9);
    // Stamina near the recovery threshold (0.3 * 8000): only what recovery replaces (45).
    s.stamina = 2500.0;
    const GoPlan tired = planFor(s, GoToPoint({10.0, 0.0}, GoToOptions{}));
    EXPECT_NEAR(tired.first.power, 45.0, 1e-9);
}

TEST(GoToPoint, PredictedCyclesMatchTheClosedLoop) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int n = 0, equal = 0, total_cycles = 0;
    for (int i = 0; i < 200; ++i) {
        Scene s;
        s.self_pos = Vector2D(10.0 * u(rng), 10.0 * u(rng));
        s.self_vel = Vector2D(0.4 * u(rng), 0.4 * u(rng));
        s.body = 180.0 * u(rng);
        const double range = i % 2 ? 3.0 : 25.0;
        const Vector2D target = s.self_pos + Vector2D(range * u(rng), range * u(rng));
        GoToOptions o;
        o.tolerance = 0.3 + 0.7 * (u(rng) + 1.0) / 2.0;
        const GoToPoint go(target, o);
        const GoPlan p = planFor(s, go);
        ASSERT_GE(p.cycles, 0);
        const int c = closedLoop(s, go, 100);
        ++n;
        total_cycles += c;
        if (c == p.cycles) ++equal;
        // Re-planning every cycle can only find a way at least as fast.
        EXPECT_LE(c, p.cycles) << i;
        EXPECT_GE(c, p.cycles - 1) << i;
    }
    std::printf("go-to: %d cases, predicted == closed loop in %d, mean %.2f cycles\n", n, equal,
                double(total_cycles) / n);
    EXPECT_GE(equal, n * 95 / 100);
}

}  // namespace
}  // namespace ss2d
