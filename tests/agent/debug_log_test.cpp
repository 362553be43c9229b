#include "debug/debug_log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace ss2d {
namespace {

std::string readAll(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST(DebugLog, WritesTheSoccerwindow2LineFormat) {
    const std::string dir = ::testing::TempDir();
    DebugLog log;
    std::string error;
    ASSERT_TRUE(log.open(dir, "Team", 7, DebugLog::kAll, &error)) << error;
    log.setTime({42, 3});
    log.text(DebugLog::kWorld, "hello\nworld");
    log.point(DebugLog::kPass, 1.5, -2.25, "red");
    log.line(DebugLog::kAction, 0, 0, 10, 5);
    log.circle(DebugLog::kKick, 1, 2, 0.5, "blue", true);
    log.rect(DebugLog::kTeam, -52.5, -34, 105, 68);
    log.sector(DebugLog::kBlock, 0, 0, 1, 5, -45, 90);
    log.triangle(DebugLog::kPlan, 0, 0, 1, 0, 0, 1, "", false);
    log.message(DebugLog::kRole, 3, 4, "CF", "green");
    log.close();
    const std::string expected =
        "42,3 4 M hello world\n"
        "42,3 256 p 1.500 -2.250 red\n"
        "42,3 8 l 0.000 0.000 10.000 5.000\n"
        "42,3 32 C 1.000 2.000 0.500 blue\n"
        "42,3 131072 r -52.500 -34.000 105.000 68.000\n"
        "42,3 4096 s 0.000 0.000 1.000 5.000 -45.000 90.000\n"
        "42,3 65536 t 0.000 0.000 1.000 0.000 0.000 1.000\n"
        "42,3 32768 m 3.000 4.000 (c green) CF\n";
    EXPECT_EQ(readAll(dir + "/Team-7.log"), expected);
}

TEST(DebugLog, LevelsFilterAndTheCoachFileName) {
    const std::string dir = ::testing::TempDir();
    DebugLog log;
    ASSERT_TRUE(log.open(dir, "Team", 12, DebugLog::kPass, nullptr));
    log.text(DebugLog::kWorld, "hidden");
    log.text(DebugLog::kPass, "shown");
    log.close();
    EXPECT_EQ(readAll(dir + "/Team-coach.log"), "0,0 256 M shown\n");
}

TEST(DebugLog, AnUnwritableDirectoryIsReportedAndDisablesTheLog) {
    DebugLog log;
    std::string error;
    EXPECT_FALSE(log.open("/nonexistent/dir", "Team", 1, DebugLog::kAll, &error));
    EXPECT_NE(error.find("/nonexistent/dir"), std::string::npos);
    EXPECT_FALSE(log.enabled(DebugLog::kWorld));
    log.text(DebugLog::kWorld, "nothing happens");
}

}  // namespace
}  // namespace ss2d
