// Every recorded session under tests/data, replayed with --offline-client-mode through the real
// binaries, must reproduce the commands that were sent live, byte for byte. A failure after a
// change of behaviour means the fixtures need recording again: scripts/record_fixtures.sh.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "protocol/offline_log.h"

namespace fs = std::filesystem;

namespace {

struct Fixture {
    fs::path path;
    std::string team;
    bool coach = false;
    bool goalie = false;
};

// Team and role come from the recording itself: its header and the init it sent.
Fixture describe(const fs::path& path) {
    Fixture f{path, ss2d::offlineLogTeam(path.string()), false, false};
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("# ", 0) == 0) {
            f.coach = line.find("sample_coach") != std::string::npos;
            continue;
        }
        if (line.find(" s (init ") != std::string::npos) {
            f.goalie = line.find("(goalie)") != std::string::npos;
            break;
        }
    }
    return f;
}

std::vector<Fixture> fixtures() {
    std::vector<Fixture> out;
    const fs::path dir = SS2D_TEST_DATA_DIR;
    if (!fs::exists(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() == ".ocl") out.push_back(describe(e.path()));
    }
    std::sort(out.begin(), out.end(),
              [](const Fixture& a, const Fixture& b) { return a.path < b.path; });
    return out;
}

TEST(ReplayFixtures, EveryRecordingReplaysByteForByte) {
    const auto all = fixtures();
    if (all.empty()) GTEST_SKIP() << "no fixtures in " << SS2D_TEST_DATA_DIR;
    const std::string bin = SS2D_BIN_DIR;
    const std::string out_dir = ::testing::TempDir();
    for (const Fixture& f : all) {
        ASSERT_FALSE(f.team.empty()) << f.path << ": no team= in the header";
        std::string cmd = bin + (f.coach ? "/sample_coach" : "/sample_player") +
                          " --offline-client-mode --offline-log '" + f.path.string() + "' --team " +
                          f.team + " --log-dir '" + out_dir + "'" + (f.goalie ? " --goalie" : "") +
                          (f.coach ? "" : " --formation-dir '" SS2D_FORMATION_DIR "'") + " 2>&1";
        const int status = std::system(cmd.c_str());
        ASSERT_TRUE(WIFEXITED(status)) << cmd;
        EXPECT_EQ(WEXITSTATUS(status), 0)
            << f.path.filename() << " did not replay to the recorded commands (exit code 4 "
            << "means a divergence; re-record with scripts/record_fixtures.sh after a change of "
               "behaviour)";
    }
}

TEST(ReplayFixtures, TheyCoverAGoalieAFieldPlayerAndTheCoach) {
    const auto all = fixtures();
    if (all.empty()) GTEST_SKIP() << "no fixtures";
    int goalies = 0, field = 0, coaches = 0;
    for (const Fixture& f : all) (f.coach ? coaches : f.goalie ? goalies : field)++;
    EXPECT_GE(goalies, 1);
    EXPECT_GE(field, 1);
    EXPECT_GE(coaches, 1);
}

}  // namespace
