// The world model measured against the server's truth on the committed fullstate recordings
// (default noise), with the thresholds the project holds itself to, and replay determinism.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>

namespace {

std::string run(const std::string& cmd) {
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
    std::string out;
    char buf[4096];
    while (pipe && fgets(buf, sizeof(buf), pipe.get())) out += buf;
    return out;
}

std::map<std::string, double> summary(const std::string& out) {
    std::map<std::string, double> kv;
    const auto pos = out.rfind('\n', out.size() - 2);
    std::istringstream last(out.substr(pos == std::string::npos ? 0 : pos + 1));
    std::string item;
    while (last >> item) {
        const auto eq = item.find('=');
        if (eq != std::string::npos) kv[item.substr(0, eq)] = std::stod(item.substr(eq + 1));
    }
    return kv;
}

TEST(WorldModelAccuracy, MeetsTheTargetsOnTheRecordings) {
    const std::string out = run(std::string(SS2D_BIN_DIR) + "/wm_accuracy");
    std::cout << out;
    auto kv = summary(out);
    ASSERT_GT(kv["cycles"], 20000) << "tens of thousands of player-cycles expected";
    EXPECT_LE(kv["self_pos_mean"], 0.05);
    EXPECT_LE(kv["self_pos_p95"], 0.12);
    EXPECT_LE(kv["body_dir_mean"], 0.70);
    EXPECT_LE(kv["ball_pos_mean"], 0.30);
    EXPECT_GT(kv["ball_vel_mean"], 0.0) << "no ball velocity samples";
    EXPECT_LE(kv["ball_vel_mean"], 0.07);
    EXPECT_LE(kv["players_pos_mean"], 0.85);
    // Players 4-10 cycles after their last sight (2.01 m on these recordings, 2.13 on the
    // previous ones; 1.81 m on older ones, 2.21, when an unseen player kept a quarter less of his
    // step each cycle, which did not play better).
    EXPECT_GT(kv["players_unseen_mean"], 0.0) << "no unseen players measured";
    EXPECT_LE(kv["players_unseen_mean"], 2.4);
    EXPECT_GE(kv["identified"], 0.9);
    EXPECT_LE(kv["recovery_mean"], 0.05);
    // Kicks made with the body direction more than 2 degrees off (it is only seen, and a turn
    // carries noise): 11.6% of them before the see after a turn at the ball (ChangeView).
    EXPECT_GT(kv["kick_body_mean"], 0.0) << "no kicks measured";
    EXPECT_LE(kv["kick_body_off"], 0.02);
    // The opponents within 30 m of the ball that the planner's root state lacks when we have
    // the ball (1.78 a cycle of 8.7 on these recordings, 1.64 of them out of the view cone;
    // 1.62 of 7.8 on the previous ones; 4.79 on older ones with the root cut to players seen
    // within the last cycle), and the planned ones that are not there (0.39, 0.81 on the
    // previous ones: tracks up to 30 cycles old are planned on, and one seen over 5 cycles ago
    // more than 4.5 m from where he is counts; 0.19 on older recordings with tracks up to 10
    // cycles old).
    EXPECT_GT(kv["picture_missing"], 0.0) << "no planning cycles measured";
    EXPECT_LE(kv["picture_missing"], 2.2);
    EXPECT_LE(kv["picture_ghosts"], 1.0);
    // Of the plans from that picture that start with a pass, those a true opponent cuts out
    // (0.340 of 53 on these recordings, 0.343 of 70 on the previous ones; on older ones 0.270
    // of 89 planning on tracks up to 10 cycles old, 0.239 on all, 0.865 on the players seen
    // within the last cycle).
    EXPECT_GT(kv["plan_passes_cut"], 0.0) << "no planned pass measured";
    EXPECT_LE(kv["plan_passes_cut"], 0.45);
}

TEST(WorldModelAccuracy, ReplayIsDeterministic) {
    const std::string cmd = std::string(SS2D_BIN_DIR) + "/wm_accuracy";
    EXPECT_EQ(run(cmd), run(cmd));
}

}  // namespace
