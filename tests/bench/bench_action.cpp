// Skills: building the kick table, one smart-kick decision, one intercept-table update (22
// players), one intercept plan for self, the goalie's cover point (a wide ball close in and a
// central one 16 m out, each from the guard point: the bisector and the grid in front of the
// goal).
#include <benchmark/benchmark.h>

#include <vector>

#include "action/intercept.h"
#include "action/kick_table.h"
#include "action/tackle_goalie.h"
#include "bench_params.h"
#include "world/intercept_table.h"

namespace {

using namespace ss2d;

using bench::sp;
using bench::type;

void BM_KickTableBuild(benchmark::State& state) {
    for (auto _ : state) {
        KickTable t(sp(), type());
        benchmark::DoNotOptimize(t.states().data());
    }
}
BENCHMARK(BM_KickTableBuild);

KickRequest shot(double dir) {
    KickRequest q;
    q.body = AngleDeg(0.0);
    q.ball_pos = Vector2D(0.6, 0.1);
    q.dir = AngleDeg(dir);
    q.speed = 3.0;
    Threat t;
    t.pos = Vector2D(1.5, 1.5);
    q.threats = {t};
    return q;
}

// One decision: full speed (needs 2-3 kicks) with an opponent next to us.
void BM_SmartKickDecision(benchmark::State& state) {
    const KickTable table(sp(), type());
    const KickRequest q = shot(static_cast<double>(state.range(0)));
    for (auto _ : state) {
        auto seq = table.search(q);
        benchmark::DoNotOptimize(seq);
    }
}
BENCHMARK(BM_SmartKickDecision)->Arg(0)->Arg(90)->Arg(180);

std::vector<Interceptor> players() {
    std::vector<Interceptor> v;
    for (int i = 0; i < 22; ++i) {
        Interceptor p;
        p.id = i - 1;
        p.pos = Vector2D(-45.0 + 4.0 * i, (i % 5 - 2) * 8.0);
        p.vel = Vector2D(0.1, 0.0);
        if (i % 3) p.body = 30.0 * i;
        p.type = &type();
        p.pos_count = i % 4;
        v.push_back(p);
    }
    return v;
}

void BM_InterceptTableUpdate(benchmark::State& state) {
    const auto who = players();
    InterceptTable table;
    for (auto _ : state) {
        table.compute(sp(), Vector2D(0.0, 0.0), Vector2D(1.8, 0.6), who);
        benchmark::DoNotOptimize(table.results().data());
    }
}
BENCHMARK(BM_InterceptTableUpdate);

void BM_InterceptPlanSelf(benchmark::State& state) {
    InterceptTable table;
    table.compute(sp(), Vector2D(0.0, 0.0), Vector2D(1.8, 0.6), players());
    std::vector<Vector2D> path;
    for (int k = 0; k <= InterceptTable::kHorizon; ++k) path.push_back(table.ballAt(k));
    const PlayerModel pm(sp(), type());
    PlayerState s;
    s.pos = Vector2D(12.0, -6.0);
    s.body = AngleDeg(120.0);
    for (auto _ : state) {
        auto p = Intercept().plan(pm, sp(), s, path, type().kickableArea(sp()));
        benchmark::DoNotOptimize(p);
    }
}
BENCHMARK(BM_InterceptPlanSelf);

void BM_GoalieCoverPoint(benchmark::State& state) {
    const GoalieMove::Reach r = GoalieMove::Reach::of(sp(), type());
    const Vector2D ball = state.range(0) ? Vector2D(-47.5, -9.7) : Vector2D(-36.5, 0.0);
    for (auto _ : state) {
        const Vector2D p = GoalieMove::coverPoint(ball, 4.0, r, GoalieMove::guardPoint(ball, 4.0));
        benchmark::DoNotOptimize(p);
    }
}
BENCHMARK(BM_GoalieCoverPoint)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_GoalieSave(benchmark::State& state) {
    // A shot wide of a goalie facing the shooter (Goalie.TurnsToRunAtAShotWideOfHim): every
    // dash, after no turn, a turn to the ball and a turn to each point of the path.
    PlayerState self;
    self.pos = {-49.0, 0.0};
    self.body = AngleDeg(0.0);
    self.stamina = sp().stamina_max;
    Vector2D v = Vector2D(-52.5, 6.0) - Vector2D(-35.0, 0.0);
    v.setLength(2.7);
    const ActionContext ctx(sp(), type(), self, BallState{{-35.0, 0.0}, v});
    const double reach = type().reliableCatchLength(sp());
    for (auto _ : state) {
        const auto p = GoalieSave::plan(ctx, reach);
        benchmark::DoNotOptimize(p);
    }
}
BENCHMARK(BM_GoalieSave)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
