// The player loop end to end: against a fake server on loopback (connect, learn the port the
// server answers from, skip bad messages, leave when the server goes silent), and through the
// offline replay (same commands reproduced, divergence detected).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <future>
#include <iterator>
#include <string>
#include <thread>

#include "agent/player_agent.h"
#include "protocol/command.h"

namespace ss2d {
namespace {

class TestPlayer final : public PlayerAgent {
  public:
    explicit TestPlayer(PlayerConfig c) : PlayerAgent(std::move(c)) {}
    int cycles_seen = 0;

  protected:
    void onMessage(const PlayerMessage& m) override {
        if (std::holds_alternative<SenseBodyMessage>(m)) ++cycles_seen;
    }
    void decide(CommandBuffer& commands) override { commands.setBody(command::dash(50.0)); }
};

// A UDP socket on 127.0.0.1 with an ephemeral port.
class FakeSocket {
  public:
    FakeSocket() {
        fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a));
        socklen_t len = sizeof(a);
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
        port_ = ntohs(a.sin_port);
    }
    ~FakeSocket() { ::close(fd_); }
    int port() const { return port_; }

    // Waits up to timeout_ms; remembers the sender as the peer.
    std::string receive(int timeout_ms) {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, timeout_ms) <= 0) return {};
        char buf[9000];
        socklen_t len = sizeof(peer_);
        const ssize_t n =
            ::recvfrom(fd_, buf, sizeof(buf), 0, reinterpret_cast<sockaddr*>(&peer_), &len);
        if (n <= 0) return {};
        std::string s(buf, static_cast<std::size_t>(n));
        while (!s.empty() && s.back() == '\0') s.pop_back();
        return s;
    }
    void sendTo(const sockaddr_in& to, const std::string& msg) {
        std::string d = msg;
        d.push_back('\0');
        ::sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof(to));
    }
    const sockaddr_in& peer() const { return peer_; }

  private:
    int fd_ = -1;
    int port_ = 0;
    sockaddr_in peer_{};
};

PlayerConfig localConfig(int port) {
    PlayerConfig c;
    c.host = "127.0.0.1";
    c.port = port;
    c.team_name = "Fake";
    c.server_wait_seconds = 0.5;
    c.log_dir = ::testing::TempDir();
    return c;
}

const char* kSenseBody =
    "(sense_body 1 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
    "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
    "(change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) "
    "(count 0)) (tackle (expires 0) (count 0)) (collision none) (foul  (charged 0) (card none)) "
    "(focus_point 0 0))";

TEST(AgentLoop, ConnectsLearnsThePortSkipsBadInputAndLeavesWhenTheServerDies) {
    FakeSocket welcome;    // the well-known port
    FakeSocket dedicated;  // the port the server answers from, as rcssserver does
    TestPlayer player(localConfig(welcome.port()));
    auto result = std::async(std::launch::async, [&] { return player.run(); });

    const std::string init = welcome.receive(2000);
    EXPECT_EQ(init, "(init Fake (version 19))");
    const sockaddr_in client = welcome.peer();
    dedicated.sendTo(client, "(init l 3 before_kick_off)");
    dedicated.sendTo(client, "(server_param (synch_mode 0))");
    dedicated.sendTo(client, "(sense_body 1 (view_mode high");  // truncated
    dedicated.sendTo(client, "(no_such_message 1 2 3)");        // unknown
    dedicated.sendTo(client, "(no_such_message 4 5 6)");        // same kind again
    dedicated.sendTo(client, std::string(9000, 'x'));           // oversized garbage
    dedicated.sendTo(client, kSenseBody);

    // No see has come yet, so the player waits --see-wait-ms, then decides; the command must
    // reach the port the server answered from, not the welcome port.
    std::string cmd = dedicated.receive(2000);
    EXPECT_EQ(cmd, "(dash 50)");
    EXPECT_TRUE(welcome.receive(50).empty());

    // Now the server goes silent: the player gives up by itself and says it lost the server.
    ASSERT_EQ(result.wait_for(std::chrono::seconds(5)), std::future_status::ready);
    EXPECT_EQ(result.get(), 3);
    EXPECT_EQ(player.health().parse_failures, 4);
    EXPECT_EQ(player.cycles_seen, 1);
}

TEST(AgentLoop, NoServerMeansAClearFailureNotAHang) {
    FakeSocket nobody;  // never answers
    PlayerConfig c = localConfig(nobody.port());
    c.server_wait_seconds = 0.3;
    TestPlayer player(c);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(player.run(), 1);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(3));
}

std::string writeLog(const std::string& name, const std::string& body) {
    const std::string path = ::testing::TempDir() + "/" + name;
    std::ofstream(path) << "# ss2d offline log v1 test\n" << body;
    return path;
}

const std::string kSynchSession =
    "0 s (init Fake (version 19))\n"
    "0 r (init l 2 before_kick_off)\n"
    "0 r (server_param (synch_mode 1))\n"
    "0 r (think)\n"
    "0 s (dash 50)\n"
    "0 s (done)\n"
    "0 r (hear 0 referee time_over)\n"
    "0 s (bye)\n";

TEST(AgentLoop, ReplayReproducesTheRecordedCommands) {
    PlayerConfig c = localConfig(6000);
    c.offline_client_mode = true;
    c.offline_log = writeLog("replay_same.ocl", kSynchSession);
    TestPlayer player(c);
    EXPECT_EQ(player.run(), 0);
    EXPECT_EQ(player.health().decisions, 1);
    // One decided cycle, one think-time entry, and it took some CPU time.
    ASSERT_EQ(player.thinkClock().perCycle().size(), 1u);
    EXPECT_GT(player.thinkClock().perCycle()[0], 0.0);
}

TEST(ThinkClock, SummaryOfHandWorkedTimes) {
    ThinkClock clock;
    for (int i = 1; i <= 100; ++i) {
        clock.add(static_cast<double>(i) / 10.0);  // 0.1 .. 10 ms
        clock.closeCycle(i);
    }
    const auto s = clock.summary();
    EXPECT_EQ(s.cycles, 100u);
    EXPECT_NEAR(s.mean, 5.05, 1e-9);
    EXPECT_NEAR(s.p99, 9.9, 1e-9);  // index floor(0.99 * 99) = 98 -> 9.9
    EXPECT_NEAR(s.max, 10.0, 1e-9);
}

TEST(ThinkClock, TheCsvSplitsOffTheDecision) {
    ThinkClock clock;
    clock.add(3.0);
    clock.addDecision(2.0);  // part of the 3 ms
    clock.closeCycle(7);
    clock.add(1.0);
    clock.closeCycle(8);
    const std::string path = ::testing::TempDir() + "think_split.csv";
    ASSERT_TRUE(clock.writeCsv(path));
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "cycle,think_ms,decide_ms\n7,3,2\n8,1,0\n");
}

TEST(AgentLoop, ReplayReportsADivergence) {
    std::string changed = kSynchSession;
    changed.replace(changed.find("(dash 50)"), 9, "(dash 60)");
    PlayerConfig c = localConfig(6000);
    c.offline_client_mode = true;
    c.offline_log = writeLog("replay_changed.ocl", changed);
    TestPlayer player(c);
    EXPECT_EQ(player.run(), 4);
}

TEST(AgentLoop, AMissingReplayLogIsASetupError) {
    PlayerConfig c = localConfig(6000);
    c.offline_client_mode = true;
    c.offline_log = "/nonexistent/session.ocl";
    TestPlayer player(c);
    EXPECT_EQ(player.run(), 1);
}

}  // namespace
}  // namespace ss2d
