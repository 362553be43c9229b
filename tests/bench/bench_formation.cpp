// Formation lookup cost per cycle: position() for the 11 players (11 triangle lookups) and
// positions() (one lookup), over ball positions spread across and beyond the pitch.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "formation/formation.h"

namespace {

const ss2d::Formation& formation() {
    static const ss2d::Formation f = [] {
        std::string err;
        auto loaded = ss2d::Formation::readFile(
            std::string(SS2D_FORMATION_DIR) + "/normal-defense.conf", &err);
        if (!loaded) {
            fprintf(stderr, "%s\n", err.c_str());
            std::abort();
        }
        return std::move(*loaded);
    }();
    return f;
}

std::vector<ss2d::Vector2D> balls() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> ux(-55.0, 55.0);
    std::uniform_real_distribution<double> uy(-36.0, 36.0);
    std::vector<ss2d::Vector2D> out(1024);
    for (auto& b : out) b = {ux(rng), uy(rng)};
    return out;
}

void BM_Position11(benchmark::State& state) {
    const auto& f = formation();
    const auto bs = balls();
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& b = bs[i++ & 1023];
        for (int u = 1; u <= ss2d::kFormationPlayers; ++u)
            benchmark::DoNotOptimize(f.position(u, b));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Position11);

void BM_Positions(benchmark::State& state) {
    const auto& f = formation();
    const auto bs = balls();
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(f.positions(bs[i++ & 1023]));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Positions);

void BM_ReadFile(benchmark::State& state) {
    for (auto _ : state) {
        auto f = ss2d::Formation::readFile(std::string(SS2D_FORMATION_DIR) + "/normal-defense.conf",
                                           nullptr);
        benchmark::DoNotOptimize(f);
    }
}
BENCHMARK(BM_ReadFile);

}  // namespace

BENCHMARK_MAIN();
