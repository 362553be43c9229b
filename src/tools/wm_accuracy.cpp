// wm_accuracy: replays recorded fullstate sessions through the world model and measures it
// against the server's truth, at decision time ((think), synch mode) in play_on cycles.
//
//   wm_accuracy [LOG...]     default: every player recording under tests/data
//
// The last line is a summary of key=value pairs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "geom/angle_deg.h"
#include "protocol/offline_log.h"
#include "protocol/parser.h"
#include "protocol/player_command.h"
#include "world/world_model.h"

namespace fs = std::filesystem;
using namespace ss2d;

namespace {

struct Stat {
    std::vector<double> v;
    void add(double x) { v.push_back(x); }
    double mean() const {
        if (v.empty()) return 0.0;
        double s = 0.0;
        for (double x : v) s += x;
        return s / static_cast<double>(v.size());
    }
    double p95() const {
        if (v.empty()) return 0.0;
        std::vector<double> s = v;
        std::sort(s.begin(), s.end());
        return s[static_cast<std::size_t>(0.95 * static_cast<double>(s.size() - 1))];
    }
    void merge(const Stat& o) { v.insert(v.end(), o.v.begin(), o.v.end()); }
};

struct Report {
    Stat self_pos, body_dir, self_vel, ball_pos, ball_vel, players_pos, recovery;
    std::map<int, Stat> ball_by_age, players_by_age;
    long identified = 0, identity_total = 0;
    long cycles = 0;
    // Opponents on the ball (within kOnBall of it, the truth) by how far we are from the
    // ball (nearer than kNear, than kMid, or further), and how many of them the model had
    // nowhere near (within kMatch, seen in the last 3 cycles): what a player needs for
    // "whose ball" and cannot see from afar.
    static constexpr double kOnBall = 2.0, kMatch = 2.0, kNear = 10.0, kMid = 25.0;
    long on_ball[3] = {0, 0, 0}, on_ball_missed[3] = {0, 0, 0};
    void merge(const Report& o) {
        for (int i = 0; i < 3; ++i) {
            on_ball[i] += o.on_ball[i];
            on_ball_missed[i] += o.on_ball_missed[i];
        }
        self_pos.merge(o.self_pos);
        body_dir.merge(o.body_dir);
        self_vel.merge(o.self_vel);
        ball_pos.merge(o.ball_pos);
        ball_vel.merge(o.ball_vel);
        players_pos.merge(o.players_pos);
        recovery.merge(o.recovery);
        for (const auto& [k, s] : o.ball_by_age) ball_by_age[k].merge(s);
        for (const auto& [k, s] : o.players_by_age) players_by_age[k].merge(s);
        identified += o.identified;
        identity_total += o.identity_total;
        cycles += o.cycles;
    }
};

int ageBucket(int age) {
    return age <= 3 ? age : age <= 5 ? 5 : age <= 10 ? 10 : 99;
}

std::string bucketName(int b) {
    switch (b) {
        case 5:
            return "4-5";
        case 10:
            return "6-10";
        case 99:
            return ">10";
        default:
            return std::to_string(b);
    }
}

bool analyse(const std::string& path, Report& r, std::string* error) {
    auto events = readOfflineLog(path, error);
    if (!events) return false;
    const std::string team = offlineLogTeam(path);
    bool goalie = false;
    for (const auto& e : *events) {
        if (e.kind == 's' && e.text.rfind("(init ", 0) == 0) {
            goalie = e.text.find("(goalie)") != std::string::npos;
            break;
        }
    }
    WorldModel wm;
    wm.configure(team, goalie, false);
    std::optional<FullStateMessage> truth;
    std::vector<int> ball_seen_cycles;
    bool any_fullstate = false;
    for (const auto& e : *events) {
        if (e.kind == 's') {
            wm.onCommandsSent(parsePlayerCommands(e.text));
            continue;
        }
        if (e.kind != 'r') continue;
        auto parsed = parsePlayerMessage(e.text);
        if (!parsed.ok()) continue;
        if (auto* fs = std::get_if<FullStateMessage>(&*parsed.value)) {
            truth = *fs;
            any_fullstate = true;
        }
        wm.handle(*parsed.value);
        if (std::holds_alternative<SeeMessage>(*parsed.value) && wm.ball().seen_count == 0) {
            ball_seen_cycles.push_back(wm.game().time.cycle);
        }
        if (!std::holds_alternative<ThinkMessage>(*parsed.value)) continue;
        const GameState& g = wm.game();
        if (g.mode != PlayMode::PlayOn || !truth || truth->time != g.time.cycle) continue;

        // --- measure at decision time ---
        ++r.cycles;
        const SelfObject& self = wm.self();
        const FullStatePlayer* me = nullptr;
        for (const auto& p : truth->players) {
            if (p.side == self.side && p.unum == self.unum) me = &p;
        }
        if (!me) continue;
        const Vector2D true_self = wm.toTeamFrame({me->x, me->y});
        r.self_pos.add(self.pos.dist(true_self));
        r.body_dir.add(std::fabs(AngleDeg::normalize(self.body - wm.toTeamFrameDir(me->body))));
        if (std::getenv("WM_DEBUG")) {
            std::printf("dbg %d seen=%d body_err=%.2f pos_err=%.3f spread=%.3f bspread=%.2f\n",
                        g.time.cycle, self.pos_count,
                        AngleDeg::normalize(self.body - wm.toTeamFrameDir(me->body)),
                        self.pos.dist(true_self), self.pos_error, self.body_error);
        }
        r.self_vel.add(self.vel.dist(wm.toTeamFrame({me->vx, me->vy})));
        r.recovery.add(std::fabs(self.recovery - me->recovery));

        const Vector2D true_ball = wm.toTeamFrame({truth->ball_x, truth->ball_y});
        const Vector2D true_ball_vel = wm.toTeamFrame({truth->ball_vx, truth->ball_vy});
        const BallObject& b = wm.ball();
        if (b.known()) {
            const double err = b.pos.dist(true_ball);
            const int cycle = g.time.cycle;
            if (b.seen_count == 0 && true_ball.dist(true_self) <= 20.0) {
                r.ball_pos.add(err);
                const auto n = ball_seen_cycles.size();
                if (n >= 3 && ball_seen_cycles[n - 1] == cycle &&
                    ball_seen_cycles[n - 2] == cycle - 1 && ball_seen_cycles[n - 3] == cycle - 2) {
                    r.ball_vel.add(b.vel.dist(true_ball_vel));
                }
            }
            r.ball_by_age[ageBucket(b.seen_count)].add(err);
        }

        const double from_ball = true_self.dist(true_ball);
        const int band = from_ball < Report::kNear ? 0 : from_ball < Report::kMid ? 1 : 2;
        for (const auto& tp : truth->players) {
            if (tp.side == self.side) continue;
            const Vector2D at = wm.toTeamFrame({tp.x, tp.y});
            if (at.dist(true_ball) > Report::kOnBall) continue;
            ++r.on_ball[band];
            const auto opps = wm.opponents();
            const bool known = std::any_of(opps.begin(), opps.end(), [&](const PlayerObject* o) {
                return o->pos_count <= 3 && o->pos.dist(at) < Report::kMatch;
            });
            if (!known) ++r.on_ball_missed[band];
        }

        for (const PlayerObject& p : wm.players()) {
            // The true player nearest to the model's: did we name it right?
            const FullStatePlayer* nearest = nullptr;
            double nearest_d = 1e9;
            for (const auto& tp : truth->players) {
                if (&tp == me) continue;
                const double d = p.pos.dist(wm.toTeamFrame({tp.x, tp.y}));
                if (d < nearest_d) {
                    nearest_d = d;
                    nearest = &tp;
                }
            }
            if (p.unum != 0 && p.side != Side::Neutral) {
                const FullStatePlayer* named = nullptr;
                for (const auto& tp : truth->players) {
                    if (tp.side == p.side && tp.unum == p.unum) named = &tp;
                }
                if (!named) continue;
                const double err = p.pos.dist(wm.toTeamFrame({named->x, named->y}));
                if (p.pos_count == 0) {
                    if (std::getenv("WM_PDEBUG")) {
                        std::printf("pdbg d=%.1f err=%.2f ok=%d side=%d unum=%d\n",
                                    p.dist_from_self, err, nearest == named, p.side == self.side,
                                    p.unum);
                    }
                    r.players_pos.add(err);
                    ++r.identity_total;
                    if (nearest == named) ++r.identified;
                }
                r.players_by_age[ageBucket(p.pos_count)].add(err);
            }
        }
    }
    if (!any_fullstate) {
        if (error)
            *error = path + ": no fullstate messages (record with server::fullstate_l/r=true)";
        return false;
    }
    return true;
}

void print(const std::string& name, const Report& r) {
    std::printf(
        "%s: cycles=%ld self_pos_mean=%.4f self_pos_p95=%.4f body_dir_mean=%.3f "
        "self_vel_mean=%.4f ball_pos_mean=%.4f ball_vel_mean=%.4f players_pos_mean=%.4f "
        "identified=%.3f\n",
        name.c_str(), r.cycles, r.self_pos.mean(), r.self_pos.p95(), r.body_dir.mean(),
        r.self_vel.mean(), r.ball_pos.mean(), r.ball_vel.mean(), r.players_pos.mean(),
        r.identity_total ? double(r.identified) / double(r.identity_total) : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> logs;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::cout << "Usage: wm_accuracy [LOG...]\n"
                         "Replays fullstate recordings through the world model and reports its "
                         "error against the truth (default: the player recordings in "
                      << SS2D_TEST_DATA_DIR << ").\n";
            return 0;
        }
        logs.push_back(a);
    }
    if (logs.empty()) {
        for (const auto& e : fs::directory_iterator(SS2D_TEST_DATA_DIR)) {
            const std::string name = e.path().filename().string();
            if (e.path().extension() == ".ocl" && name.find("coach") == std::string::npos) {
                logs.push_back(e.path().string());
            }
        }
        std::sort(logs.begin(), logs.end());
    }
    if (logs.empty()) {
        std::cerr << "wm_accuracy: no logs\n";
        return 2;
    }
    Report total;
    int failures = 0;
    for (const auto& path : logs) {
        Report r;
        std::string error;
        if (!analyse(path, r, &error)) {
            std::cerr << "wm_accuracy: " << error << '\n';
            ++failures;
            continue;
        }
        print(fs::path(path).filename().string(), r);
        total.merge(r);
    }
    std::printf("ball_pos by cycles since seen:");
    for (const auto& [k, s] : total.ball_by_age)
        std::printf(" %s:%.3f(n=%zu)", bucketName(k).c_str(), s.mean(), s.v.size());
    std::printf("\nplayers_pos by cycles since seen:");
    for (const auto& [k, s] : total.players_by_age)
        std::printf(" %s:%.3f(n=%zu)", bucketName(k).c_str(), s.mean(), s.v.size());
    std::printf("\n");
    print("total", total);
    std::printf("opponents on the ball (within %.0f m) the model missed, by our distance from it:",
                Report::kOnBall);
    const char* band_names[3] = {"<10m", "10-25m", ">25m"};
    for (int i = 0; i < 3; ++i) {
        std::printf(
            " %s:%.3f(n=%ld)", band_names[i],
            total.on_ball[i] ? double(total.on_ball_missed[i]) / double(total.on_ball[i]) : 0.0,
            total.on_ball[i]);
    }
    std::printf("\n");
    std::printf(
        "self_pos_mean=%.4f self_pos_p95=%.4f body_dir_mean=%.3f self_vel_mean=%.4f "
        "ball_pos_mean=%.4f ball_vel_mean=%.4f players_pos_mean=%.4f identified=%.3f "
        "recovery_mean=%.4f cycles=%ld\n",
        total.self_pos.mean(), total.self_pos.p95(), total.body_dir.mean(), total.self_vel.mean(),
        total.ball_pos.mean(), total.ball_vel.mean(), total.players_pos.mean(),
        total.identity_total ? double(total.identified) / double(total.identity_total) : 0.0,
        total.recovery.mean(), total.cycles);
    return failures == 0 ? 0 : 1;
}
