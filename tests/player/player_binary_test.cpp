// The player binary refuses bad set-ups with a clear message and a non-zero exit.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

namespace {

struct Outcome {
    int code = -1;
    std::string out;
};

Outcome run(const std::string& args) {
    Outcome r;
    const std::string cmd = std::string(SS2D_BIN_DIR) + "/sample_player " + args + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    char buf[512];
    while (pipe && fgets(buf, sizeof(buf), pipe)) r.out += buf;
    const int status = pipe ? pclose(pipe) : -1;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

TEST(PlayerBinary, AMissingFormationDirectoryIsASetupError) {
    const Outcome r = run("--formation-dir /nonexistent/formations --server-wait 0.1");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.out.find("cannot load the formations"), std::string::npos) << r.out;
}

TEST(PlayerBinary, ABrokenFormationFileIsNamedWithItsLine) {
    const std::string dir = ::testing::TempDir() + "/broken-formations";
    std::system(("mkdir -p '" + dir + "'").c_str());
    std::ofstream(dir + "/normal-offense.conf") << "ss2d-formation 1\nname normal-offense\nbogus\n";
    const Outcome r = run("--formation-dir '" + dir + "' --server-wait 0.1");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.out.find("line"), std::string::npos) << r.out;
}

TEST(PlayerBinary, AWrongOptionExitsTwo) {
    const Outcome r = run("--no-such-option");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.out.find("no-such-option"), std::string::npos) << r.out;
}

}  // namespace
