// Messages parsed per second (items_per_second) over every received message of
// the recorded sessions. Sources, first non-empty wins: tests/data/*.log,
// tests/protocol/data/*.log, a built-in sample set.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "protocol/command.h"
#include "protocol/offline_log.h"
#include "protocol/parser.h"

namespace fs = std::filesystem;

namespace {

struct Corpus {
    std::vector<std::string> player;
    std::vector<std::string> coach;
    std::string source;
};

void loadDir(const std::string& dir, Corpus& c) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.is_regular_file() &&
            (e.path().extension() == ".log" || e.path().extension() == ".ocl"))
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        const bool coach = f.filename().string().find("coach") != std::string::npos;
        const auto events = ss2d::readOfflineLog(f.string(), nullptr);
        if (!events) continue;
        for (const auto& ev : *events) {
            if (ev.kind != 'r') continue;
            (coach ? c.coach : c.player).push_back(ev.text);
        }
    }
    if (!c.player.empty() || !c.coach.empty()) c.source = dir;
}

const Corpus& corpus() {
    static const Corpus c = [] {
        Corpus out;
        loadDir(SS2D_TEST_DATA_DIR, out);
        if (out.player.empty() && out.coach.empty()) loadDir(SS2D_PROTOCOL_SAMPLE_DIR, out);
        if (out.player.empty()) {
            out.source = "built-in";
            out.player = {
                "(sense_body 26 (view_mode high normal) (stamina 8000 0.972999 130450) (speed 0 "
                "10) (head_angle 0) (kick 0) (dash 2) (turn 0) (say 1) (turn_neck 0) (catch 0) "
                "(move 1) (change_view 0) (change_focus 1) (arm (movable 0) (expires 0) (target 0 "
                "0) (count 1)) (focus (target none) (count 2)) (tackle (expires 0) (count 0)) "
                "(collision none) (foul (charged 0) (card none)) (focus_point 5 10))",
                "(see 23 ((f c) 47 -32) ((f c b) 56.3 5) ((f r t) 105.6 -49) ((f r b) 104.6 -11) "
                "((g r) 99.5 -30) ((f p l b) 20.3 29 0 0) ((f t r 30) 87.4 -57) ((b) 2.7 17 0 0) "
                "((p \"Alpha\") 49.4 -33) ((p \"Beta\" 1) 9.7 6 -0 0 28 28 50 t) ((l b) 65.4 "
                "-28))",
                "(hear 5 -1 our 2 \"pass 3\")",
                "(hear 22 referee play_on)",
            };
            out.coach = {
                "(see_global 18 ((g r) 52.5 0) ((g l) -52.5 0) ((b) -45 5 0 0) ((p \"Alpha\" 1 "
                "goalie) -50 0 0 0 0 45) ((p \"Beta\" 1) 9.45001 0 0 0 28 0 48))",
            };
        }
        return out;
    }();
    return c;
}

void BM_ParsePlayerMessages(benchmark::State& state) {
    const auto& msgs = corpus().player;
    std::size_t bytes = 0;
    for (const auto& m : msgs) bytes += m.size();
    int64_t failures = 0;
    for (auto _ : state) {
        for (const auto& m : msgs) {
            auto r = ss2d::parsePlayerMessage(m);
            failures += r.ok() ? 0 : 1;
            benchmark::DoNotOptimize(r);
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(msgs.size()));
    state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(bytes));
    state.counters["messages"] = static_cast<double>(msgs.size());
    state.counters["failures"] = static_cast<double>(failures);
    state.SetLabel(corpus().source);
}
BENCHMARK(BM_ParsePlayerMessages);

void BM_ParseCoachMessages(benchmark::State& state) {
    const auto& msgs = corpus().coach;
    if (msgs.empty()) {
        state.SkipWithError("no coach messages");
        return;
    }
    for (auto _ : state) {
        for (const auto& m : msgs) {
            auto r = ss2d::parseCoachMessage(m);
            benchmark::DoNotOptimize(r);
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(msgs.size()));
    state.SetLabel(corpus().source);
}
BENCHMARK(BM_ParseCoachMessages);

// Only the messages of one kind, to see where time goes.
void BM_ParseByKind(benchmark::State& state, const char* kind) {
    std::vector<std::string> msgs;
    for (const auto& m : corpus().player)
        if (ss2d::messageKeyword(m) == kind) msgs.push_back(m);
    if (msgs.empty()) {
        state.SkipWithError("no messages of this kind");
        return;
    }
    for (auto _ : state) {
        for (const auto& m : msgs) {
            auto r = ss2d::parsePlayerMessage(m);
            benchmark::DoNotOptimize(r);
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(msgs.size()));
}
BENCHMARK_CAPTURE(BM_ParseByKind, see, "see");
BENCHMARK_CAPTURE(BM_ParseByKind, sense_body, "sense_body");
BENCHMARK_CAPTURE(BM_ParseByKind, fullstate, "fullstate");
BENCHMARK_CAPTURE(BM_ParseByKind, hear, "hear");

void BM_ComposeCycleCommands(benchmark::State& state) {
    double x = 0.0;
    for (auto _ : state) {
        std::string s = ss2d::command::dash(100.0, x) + ss2d::command::turnNeck(-x) +
                        ss2d::command::changeView(ss2d::ViewWidth::Normal);
        benchmark::DoNotOptimize(s);
        x += 0.37;
        if (x > 180.0) x = -180.0;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ComposeCycleCommands);

}  // namespace

BENCHMARK_MAIN();
