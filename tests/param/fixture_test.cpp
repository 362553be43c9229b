// Applies the parameter messages recorded from a real rcssserver 19 (see data/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "param/param_table.h"
#include "param/player_param.h"
#include "param/player_type.h"
#include "param/player_types.h"
#include "param/server_param.h"

namespace ss2d {
namespace {

struct Message {
    std::string head;
    ParamList params;
};

// Minimal reader for "(head (name value)(name "quoted value")...)"; the real
// protocol parser lives elsewhere, this only has to read the fixture.
std::optional<Message> readMessage(const std::string& s) {
    std::size_t i = 0;
    auto skipBlanks = [&] {
        while (i < s.size() && s[i] == ' ') ++i;
    };
    if (s.empty() || s[i++] != '(') return std::nullopt;
    Message m;
    while (i < s.size() && s[i] != ' ' && s[i] != ')') m.head += s[i++];
    for (;;) {
        skipBlanks();
        if (i >= s.size()) return std::nullopt;
        if (s[i] == ')') return m;
        if (s[i++] != '(') return std::nullopt;
        std::string name;
        while (i < s.size() && s[i] != ' ') name += s[i++];
        skipBlanks();
        std::string value;
        if (i < s.size() && s[i] == '"') {
            value += s[i++];
            while (i < s.size() && s[i] != '"') value += s[i++];
            if (i >= s.size()) return std::nullopt;
            value += s[i++];
        } else {
            while (i < s.size() && s[i] != ')') value += s[i++];
        }
        if (i >= s.size() || s[i++] != ')') return std::nullopt;
        m.params.emplace_back(std::move(name), std::move(value));
    }
}

class RecordedParamsTest : public ::testing::Test {
  protected:
    void SetUp() override {
        std::ifstream in(SS2D_PARAM_TEST_DATA_DIR "/rcssserver19_init_v19.txt");
        ASSERT_TRUE(in) << "fixture missing";
        std::string line;
        while (std::getline(in, line)) {
            // The capture also holds the (init ...) reply, which is not ours to read.
            if (line.rfind("(server_param ", 0) != 0 && line.rfind("(player_param ", 0) != 0 &&
                line.rfind("(player_type ", 0) != 0) {
                continue;
            }
            auto m = readMessage(line);
            ASSERT_TRUE(m.has_value()) << "unreadable line: " << line.substr(0, 60);
            if (m->head == "server_param") server = m->params;
            if (m->head == "player_param") player = m->params;
            if (m->head == "player_type") types.push_back(m->params);
        }
    }

    ParamList server;
    ParamList player;
    std::vector<ParamList> types;
};

std::set<std::string> namesOf(const ParamList& list) {
    std::set<std::string> out;
    for (const auto& p : list) out.insert(p.first);
    return out;
}

template <class T>
std::set<std::string> tableNames() {
    std::set<std::string> out;
    for (auto n : T::names()) out.emplace(n);
    return out;
}

// The server prints doubles with 6 significant digits, so compare numerically.
void expectSameValue(const std::string& name, const std::string& ours,
                     const std::string& recorded) {
    double a = 0.0;
    double b = 0.0;
    if (param_detail::parseDouble(ours, a) && param_detail::parseDouble(recorded, b)) {
        EXPECT_NEAR(a, b, 1e-5 * std::max(1.0, std::fabs(b))) << name;
    } else {
        EXPECT_EQ(ours, recorded) << name;
    }
}

TEST_F(RecordedParamsTest, FixtureHasEveryMessage) {
    EXPECT_EQ(server.size(), 200u);
    EXPECT_EQ(player.size(), 29u);
    EXPECT_EQ(types.size(), 18u);
}

TEST_F(RecordedParamsTest, ServerParamNamesMatchExactly) {
    EXPECT_EQ(namesOf(server), tableNames<ServerParam>());
    ServerParam sp;
    EXPECT_TRUE(sp.apply(server).empty());
    EXPECT_EQ(sp.port, 17000);
    EXPECT_EQ(sp.olcoach_port, 17002);
    EXPECT_FALSE(sp.game_logging);
    EXPECT_EQ(sp.game_log_dir, "./");
    EXPECT_DOUBLE_EQ(sp.back_dash_rate, 0.7);
}

TEST_F(RecordedParamsTest, ServerDefaultsEqualWhatTheServerSends) {
    // These were changed on the command line for the capture.
    const std::set<std::string> overridden = {"port",         "coach_port",   "olcoach_port",
                                              "game_logging", "text_logging", "keepaway_logging"};
    const ServerParam defaults;
    for (const auto& [name, value] : server) {
        if (overridden.count(name)) continue;
        const auto ours = defaults.get(name);
        ASSERT_TRUE(ours.has_value()) << name;
        expectSameValue(name, *ours, value);
    }
}

TEST_F(RecordedParamsTest, PlayerParamMatches) {
    EXPECT_EQ(namesOf(player), tableNames<PlayerParam>());
    const PlayerParam defaults;
    for (const auto& [name, value] : player) {
        if (name == "random_seed") continue;  // chosen per run
        expectSameValue(name, *defaults.get(name), value);
    }
    PlayerParam pp;
    EXPECT_TRUE(pp.apply(player).empty());
    EXPECT_EQ(pp.random_seed, 1797164048);
}

TEST_F(RecordedParamsTest, PlayerTypesApplyCleanly) {
    const ServerParam sp;  // capture used default physics
    PlayerTypes all(sp);
    for (const auto& list : types) {
        EXPECT_EQ(namesOf(list), tableNames<PlayerType>());
        PlayerType t;
        EXPECT_TRUE(t.apply(list).empty());
        EXPECT_TRUE(all.set(t)) << "id " << t.id;
        // The server only keeps types whose terminal speed lies in
        // [player_speed_max_min, player_speed_max]; our physics must agree.
        EXPECT_GE(t.realSpeedMax(sp), sp.player_speed_max_min - 1e-4) << "id " << t.id;
        EXPECT_LE(t.realSpeedMax(sp), t.player_speed_max + 1e-9) << "id " << t.id;
    }
    for (int id = 0; id < 18; ++id) EXPECT_TRUE(all.received(id)) << id;

    const PlayerType* t1 = all.get(1);
    ASSERT_NE(t1, nullptr);
    EXPECT_DOUBLE_EQ(t1->player_decay, 0.357417);
    EXPECT_DOUBLE_EQ(t1->catchable_area_l_stretch, 1.14493);
    EXPECT_NEAR(t1->kickableArea(sp), 0.3 + 0.625226 + 0.085, 1e-12);
    // 100 * 0.00647148 * 0.808159 / (1 - 0.357417)
    EXPECT_NEAR(t1->realSpeedMax(sp), 0.8139002751893528, 1e-9);
}

TEST_F(RecordedParamsTest, TypeZeroIsTheDefaultType) {
    ASSERT_FALSE(types.empty());
    PlayerType recorded;
    ASSERT_TRUE(recorded.apply(types[0]).empty());
    EXPECT_EQ(recorded.id, 0);
    const PlayerType def = PlayerType::makeDefault(ServerParam{});
    def.forEach([&](std::string_view name, const std::string& value) {
        expectSameValue(std::string(name), value, *recorded.get(name));
    });
}

}  // namespace
}  // namespace ss2d
