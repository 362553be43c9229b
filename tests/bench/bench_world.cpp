// World-model update cost per cycle: a recorded session replayed through WorldModel, timing
// everything from a cycle's sense_body to its (think) (parsing excluded, the intercept table
// included, as a decision would use it). Reports the mean and the 99th percentile.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <vector>

#include "protocol/offline_log.h"
#include "protocol/parser.h"
#include "protocol/player_command.h"
#include "world/world_model.h"

namespace {

struct Item {
    bool sent = false;
    ss2d::PlayerMessage msg;
    std::vector<ss2d::PlayerCommand> commands;
};

std::vector<Item> load() {
    std::vector<Item> items;
    const std::filesystem::path dir = SS2D_TEST_DATA_DIR;
    std::filesystem::path pick;
    if (std::filesystem::exists(dir)) {
        for (const auto& e : std::filesystem::directory_iterator(dir)) {
            const auto name = e.path().filename().string();
            if (e.path().extension() == ".ocl" && name.find("coach") == std::string::npos &&
                (pick.empty() || e.path() < pick)) {
                pick = e.path();
            }
        }
    }
    if (pick.empty()) return items;
    std::string error;
    auto events = ss2d::readOfflineLog(pick.string(), &error);
    if (!events) return items;
    for (const auto& e : *events) {
        if (e.kind == 's') {
            items.push_back({true, ss2d::ThinkMessage{}, ss2d::parsePlayerCommands(e.text)});
        } else if (e.kind == 'r') {
            auto p = ss2d::parsePlayerMessage(e.text);
            if (p.ok()) items.push_back({false, *p.value, {}});
        }
    }
    return items;
}

void BM_WorldModelCycle(benchmark::State& state) {
    static const std::vector<Item> items = load();
    if (items.empty()) {
        state.SkipWithError("no recordings in " SS2D_TEST_DATA_DIR);
        return;
    }
    std::vector<double> cycle_us;
    for (auto _ : state) {
        ss2d::WorldModel wm;
        wm.configure("ss2dA", false, false);
        auto start = std::chrono::steady_clock::now();
        for (const Item& it : items) {
            if (it.sent) {
                wm.onCommandsSent(it.commands);
                continue;
            }
            if (std::holds_alternative<ss2d::SenseBodyMessage>(it.msg)) {
                start = std::chrono::steady_clock::now();
            }
            wm.handle(it.msg);
            if (std::holds_alternative<ss2d::ThinkMessage>(it.msg)) {
                benchmark::DoNotOptimize(wm.selfInterceptCycle());
                cycle_us.push_back(std::chrono::duration<double, std::micro>(
                                       std::chrono::steady_clock::now() - start)
                                       .count());
            }
        }
    }
    std::sort(cycle_us.begin(), cycle_us.end());
    double sum = 0.0;
    for (double v : cycle_us) sum += v;
    state.counters["cycles"] = static_cast<double>(cycle_us.size());
    state.counters["mean_us"] = sum / static_cast<double>(cycle_us.size());
    state.counters["p99_us"] = cycle_us[static_cast<std::size_t>(0.99 * (cycle_us.size() - 1))];
    state.counters["max_us"] = cycle_us.back();
}
BENCHMARK(BM_WorldModelCycle)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
