// The chain-action search at its default budget on two hand-built scenes: a winger at their
// corner flag with eight defenders in the box (many opponents near every pass: the costly
// case) and a midfielder with the field spread out. Counters: states evaluated (nodes) and
// reach estimates (work) per search; the time is what a player spends deciding at the ball.
#include <benchmark/benchmark.h>

#include <utility>
#include <vector>

#include "bench_params.h"
#include "chain_action/chain_search.h"

namespace {

using namespace ss2d;
using namespace ss2d::chain;

using bench::sp;
using bench::type;

using Spots = std::vector<std::pair<double, double>>;

// Uniform numbers 1.. in order; the first of `theirs` is their goalie, our 1 is ours.
State scene(const Vector2D& ball, int holder, const Spots& ours, const Spots& theirs) {
    State s;
    s.ball = ball;
    s.holder = holder;
    auto add = [](std::vector<Player>& team, const Spots& spots) {
        for (std::size_t i = 0; i < spots.size(); ++i) {
            team.push_back({static_cast<int>(i) + 1,
                            {spots[i].first, spots[i].second},
                            &type(),
                            i == 0,
                            0,
                            std::nullopt,
                            {}});
        }
    };
    add(s.ours, ours);
    add(s.theirs, theirs);
    s.offside_x = 44.0;
    return s;
}

State cornerScene() {
    return scene({50.8, 19.3}, 10,
                 {{-45, 0},
                  {-5, -7},
                  {-5, 7},
                  {5, -20},
                  {5, 20},
                  {18, 0},
                  {30, 8},
                  {30, -8},
                  {44, -14},
                  {50.2, 20.1},
                  {40, 2}},
                 {{50, 3},
                  {46, 14},
                  {47, 8},
                  {45, 2},
                  {46, -5},
                  {44, -12},
                  {40, 10},
                  {38, 0},
                  {36, -8},
                  {30, 15},
                  {25, -3}});
}

State midfieldScene() {
    return scene({0.5, 5.0}, 7,
                 {{-48, 0},
                  {-20, -8},
                  {-20, 8},
                  {-15, -25},
                  {-15, 25},
                  {-8, 0},
                  {0, 5},
                  {2, -12},
                  {15, -22},
                  {15, 22},
                  {20, 0}},
                 {{48, 0},
                  {25, -8},
                  {25, 8},
                  {22, -22},
                  {22, 22},
                  {10, 0},
                  {5, 10},
                  {4, -6},
                  {-5, -15},
                  {-5, 15},
                  {-10, 2}});
}

void run(benchmark::State& state, const State& root) {
    const Context ctx(sp());
    const ChainSearch search;
    ChainSearch::Result r;
    for (auto _ : state) {
        r = search.search(root, ctx);
        benchmark::DoNotOptimize(r.value);
    }
    state.counters["nodes"] = r.nodes;
    state.counters["work"] = static_cast<double>(r.work);
    state.counters["depth"] = static_cast<double>(r.path.size());
}

void BM_ChainSearchCorner(benchmark::State& state) {
    run(state, cornerScene());
}
BENCHMARK(BM_ChainSearchCorner)->Unit(benchmark::kMillisecond);

void BM_ChainSearchMidfield(benchmark::State& state) {
    run(state, midfieldScene());
}
BENCHMARK(BM_ChainSearchMidfield)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
