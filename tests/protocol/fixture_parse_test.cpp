// Every message received in a recorded session must parse, and no session may
// contain a server (error ...) reply (that would mean we sent a bad command).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "protocol/offline_log.h"
#include "protocol/parser.h"

namespace fs = std::filesystem;
using namespace ss2d;

namespace {

bool isCoachLog(const fs::path& p) {
    return p.filename().string().find("coach") != std::string::npos;
}

std::vector<fs::path> logsIn(const std::string& dir) {
    std::vector<fs::path> out;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return out;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.is_regular_file() &&
            (e.path().extension() == ".log" || e.path().extension() == ".ocl"))
            out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

struct Tally {
    int parsed = 0;
    int failed = 0;
    int errors_received = 0;
    std::string first_failure;
};

void parseLog(const fs::path& path, Tally& t, bool expect_no_error_replies) {
    std::string err;
    const auto events = readOfflineLog(path.string(), &err);
    ASSERT_TRUE(events.has_value()) << err;
    const bool coach = isCoachLog(path);
    for (const auto& ev : *events) {
        if (ev.kind != 'r') continue;
        std::string reason;
        bool ok = false;
        bool is_error = false;
        if (coach) {
            const auto r = parseCoachMessage(ev.text);
            ok = r.ok();
            reason = r.error.reason;
            is_error = ok && std::holds_alternative<ErrorMessage>(*r.value);
        } else {
            const auto r = parsePlayerMessage(ev.text);
            ok = r.ok();
            reason = r.error.reason;
            is_error = ok && std::holds_alternative<ErrorMessage>(*r.value);
        }
        if (ok) {
            ++t.parsed;
        } else {
            ++t.failed;
            if (t.first_failure.empty())
                t.first_failure =
                    path.filename().string() + ": " + reason + " in: " + ev.text.substr(0, 200);
        }
        if (is_error && expect_no_error_replies) {
            ++t.errors_received;
            ADD_FAILURE() << path.filename() << " cycle " << ev.cycle << ": server replied "
                          << ev.text;
        }
    }
}

}  // namespace

TEST(FixtureParse, RecordedSessionsParseWithoutFailures) {
    const auto logs = logsIn(SS2D_TEST_DATA_DIR);
    if (logs.empty()) GTEST_SKIP() << "no fixtures in " << SS2D_TEST_DATA_DIR;
    Tally t;
    for (const auto& p : logs) parseLog(p, t, true);
    EXPECT_EQ(t.failed, 0) << t.first_failure;
    EXPECT_EQ(t.errors_received, 0);
    EXPECT_GT(t.parsed, 0);
}

// The protocol samples were captured with deliberately bad commands, so (error ...)
// replies are expected there; only parsing is checked.
TEST(FixtureParse, CapturedProtocolSamplesParse) {
    const auto logs = logsIn(SS2D_PROTOCOL_SAMPLE_DIR);
    ASSERT_FALSE(logs.empty()) << "samples missing in " << SS2D_PROTOCOL_SAMPLE_DIR;
    Tally t;
    for (const auto& p : logs) parseLog(p, t, false);
    EXPECT_EQ(t.failed, 0) << t.first_failure;
    EXPECT_GT(t.parsed, 200);
}

// The captured samples cover every message kind a v18/v19 player or online
// coach receives in a normal session, and their contents are self-consistent.
TEST(FixtureParse, CapturedSamplesCoverAllKindsAndAreConsistent) {
    std::set<std::string> player_kinds, coach_kinds;
    int see_flags = 0;
    int sense_bodies = 0;
    for (const auto& path : logsIn(SS2D_PROTOCOL_SAMPLE_DIR)) {
        const auto events = readOfflineLog(path.string(), nullptr);
        ASSERT_TRUE(events.has_value()) << path;
        const bool coach = isCoachLog(path);
        for (const auto& ev : *events) {
            if (ev.kind != 'r') continue;
            (coach ? coach_kinds : player_kinds).insert(std::string(messageKeyword(ev.text)));
            if (coach) continue;
            const auto r = parsePlayerMessage(ev.text);
            ASSERT_TRUE(r.ok()) << r.error.reason;
            if (const auto* see = std::get_if<SeeMessage>(&*r.value)) {
                EXPECT_EQ(see->time, ev.cycle);
                for (const auto& f : see->flags) {
                    ++see_flags;
                    // Every named flag of the real server resolves to a landmark.
                    if (!f.behind) {
                        EXPECT_GE(f.id, 0) << f.name;
                    }
                    EXPECT_TRUE(f.has_dist);
                    EXPECT_GE(f.dist, 0.0);
                    EXPECT_LE(std::abs(f.dir), 180.0);
                }
            } else if (const auto* sb = std::get_if<SenseBodyMessage>(&*r.value)) {
                ++sense_bodies;
                EXPECT_EQ(sb->time, ev.cycle);
                EXPECT_TRUE(sb->capacity.has_value());  // v13+
                if (path.filename().string().find("v18") == std::string::npos) {
                    EXPECT_TRUE(sb->change_focus_count.has_value());
                }
                EXPECT_TRUE(sb->focus_dist.has_value());  // v18+
                EXPECT_LE(sb->stamina, 8000.0);           // stamina_max default
            }
        }
    }
    for (const char* k :
         {"init", "server_param", "player_param", "player_type", "sense_body", "see", "hear",
          "fullstate", "change_player_type", "score", "ok", "error", "warning", "think"})
        EXPECT_TRUE(player_kinds.count(k)) << "no player sample of " << k;
    for (const char* k : {"init", "server_param", "player_param", "player_type", "see_global",
                          "hear", "change_player_type", "ok", "error", "think"})
        EXPECT_TRUE(coach_kinds.count(k)) << "no coach sample of " << k;
    EXPECT_GT(see_flags, 500);
    EXPECT_GT(sense_bodies, 50);
}
