#include "protocol/offline_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace ss2d;
namespace fs = std::filesystem;

namespace {

fs::path tempPath(const char* name) {
    return fs::temp_directory_path() /
           (std::string("ss2d_protocol_") + name + "_" + std::to_string(::getpid()) + ".log");
}

void writeFile(const fs::path& p, const std::string& content) {
    std::ofstream out(p, std::ios::binary);
    out << content;
}

}  // namespace

TEST(OfflineLog, WriteThenReadBack) {
    const auto path = tempPath("rw");
    {
        OfflineLogWriter w;
        ASSERT_TRUE(w.open(path.string(), "player Alpha 2"));
        w.received(0, std::string("(init l 2 before_kick_off)\0", 27));
        w.sent(0, "(move -10 0)");
        w.timeout(1);
        w.received(2, "(ok team_names (team l A) (team r B))\n");
        w.received(3, "(hear 3 self \"x\ny\")");
        w.sent(3, "(dash 100)(turn_neck 30)");
    }
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, "# ss2d offline log v1 player Alpha 2");

    std::string err;
    const auto ev = readOfflineLog(path.string(), &err);
    ASSERT_TRUE(ev.has_value()) << err;
    ASSERT_EQ(ev->size(), 6u);
    EXPECT_EQ((*ev)[0].cycle, 0);
    EXPECT_EQ((*ev)[0].kind, 'r');
    EXPECT_EQ((*ev)[0].text, "(init l 2 before_kick_off)");
    EXPECT_EQ((*ev)[1].kind, 's');
    EXPECT_EQ((*ev)[1].text, "(move -10 0)");
    EXPECT_EQ((*ev)[2].kind, 'w');
    EXPECT_EQ((*ev)[2].cycle, 1);
    EXPECT_TRUE((*ev)[2].text.empty());
    EXPECT_EQ((*ev)[3].text, "(ok team_names (team l A) (team r B))");
    EXPECT_EQ((*ev)[4].text, "(hear 3 self \"x y\")");  // embedded newline flattened
    EXPECT_EQ((*ev)[5].text, "(dash 100)(turn_neck 30)");
    fs::remove(path);
}

TEST(OfflineLog, RejectsBadFiles) {
    std::string err;
    EXPECT_FALSE(readOfflineLog("/nonexistent/dir/x.log", &err).has_value());
    EXPECT_NE(err.find("cannot open"), std::string::npos);

    const auto p = tempPath("bad");
    writeFile(p, "no header\n1 r (see 1)\n");
    EXPECT_FALSE(readOfflineLog(p.string(), &err).has_value());
    EXPECT_NE(err.find("header"), std::string::npos);

    writeFile(p, "# ss2d offline log v1\n1 r (see 1)\n2 x what\n");
    EXPECT_FALSE(readOfflineLog(p.string(), &err).has_value());
    EXPECT_NE(err.find(":3:"), std::string::npos) << err;

    writeFile(p, "# ss2d offline log v1\nabc r (see 1)\n");
    EXPECT_FALSE(readOfflineLog(p.string(), &err).has_value());

    writeFile(p, "# ss2d offline log v1\n5 w extra\n");
    EXPECT_FALSE(readOfflineLog(p.string(), &err).has_value());

    writeFile(p, "");
    EXPECT_FALSE(readOfflineLog(p.string(), nullptr).has_value());  // null error is fine
    fs::remove(p);
}

TEST(OfflineLog, CommentsBlankLinesAndCrlf) {
    const auto p = tempPath("crlf");
    writeFile(p, "# ss2d offline log v1 x\r\n\r\n# note\r\n7 r (see 7)\r\n8 w\r\n");
    std::string err;
    const auto ev = readOfflineLog(p.string(), &err);
    ASSERT_TRUE(ev.has_value()) << err;
    ASSERT_EQ(ev->size(), 2u);
    EXPECT_EQ((*ev)[0].text, "(see 7)");
    EXPECT_EQ((*ev)[1].kind, 'w');
    EXPECT_EQ((*ev)[1].cycle, 8);
    fs::remove(p);
}

TEST(OfflineLog, ParseLine) {
    std::string err;
    auto e = parseOfflineLine("-1 s (init A (version 19))", &err);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->cycle, -1);
    EXPECT_EQ(e->text, "(init A (version 19))");
    EXPECT_FALSE(parseOfflineLine("12 r", &err).has_value());
    EXPECT_FALSE(parseOfflineLine("12", &err).has_value());
}

TEST(OfflineLog, TheHeaderNamesTheTeam) {
    const auto path = tempPath("team");
    {
        OfflineLogWriter w;
        ASSERT_TRUE(w.open(path.string(), "sample_player team=ss2dA"));
    }
    EXPECT_EQ(offlineLogTeam(path.string()), "ss2dA");
    writeFile(path, "# ss2d offline log v1 sample_coach team=B2 extra\n0 w\n");
    EXPECT_EQ(offlineLogTeam(path.string()), "B2");
    writeFile(path, "# ss2d offline log v1 no key\n");
    EXPECT_EQ(offlineLogTeam(path.string()), "");
    fs::remove(path);
    EXPECT_EQ(offlineLogTeam(path.string()), "");  // no file
}
