// The skills against the recorded games (fullstate truth, default noise):
//  - the action effector's prediction of self and ball one cycle ahead, from the commands
//    actually sent, against the next cycle's truth;
//  - intercept reach cycles: whenever the recording player went for a free ball and got it
//    within its kickable area, the cycle predicted at earlier times (our intercept plan and
//    the world model's intercept table) against the cycle it really took.
// The world model trusts the fullstate here, so what is measured is the skills' physics,
// not the world model's estimates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "action/action_context.h"
#include "action/action_effector.h"
#include "action/intercept.h"
#include "protocol/offline_log.h"
#include "protocol/parser.h"
#include "protocol/player_command.h"

namespace ss2d {
namespace {

namespace fs = std::filesystem;

struct Stat {
    std::vector<double> v;
    void add(double x) { v.push_back(x); }
    double mean() const {
        double s = 0.0;
        for (double x : v) s += x;
        return v.empty() ? 0.0 : s / static_cast<double>(v.size());
    }
    double quantile(double q) const {
        if (v.empty()) return 0.0;
        std::vector<double> s = v;
        std::sort(s.begin(), s.end());
        return s[static_cast<std::size_t>(q * static_cast<double>(s.size() - 1))];
    }
};

struct CycleRecord {
    int time = 0;
    bool kickable = false;     // self, by truth
    bool other_touch = false;  // someone else within his kickable area, or the ball disturbed
    int plan = -1, table = -1;
    char body = '-';       // d dash, t turn, k kick, o other, - none
    bool chasing = false;  // the recorder's rule: no teammate reaches the ball sooner
    std::string state;     // for ACTION_DEBUG
};

struct Results {
    Stat self_pos, self_vel, body, ball_free, ball_kicked, ball_free_rel;
    int intercepts = 0;
    Stat plan_err, table_err;
    int plan_within1 = 0, table_within1 = 0, plan_exact = 0, table_exact = 0;
    // Reached within 10 cycles: how often the prediction is within one cycle.
    int near = 0, plan_near_within1 = 0, table_near_within1 = 0;
    // The prediction is no later than what happened (plus one): the model does not promise
    // less than a player can do.
    int plan_not_late = 0;
};

std::vector<std::string> playerLogs() {
    std::vector<std::string> logs;
    const fs::path dir(SS2D_TEST_DATA_DIR);
    if (!fs::exists(dir)) return logs;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (e.path().extension() == ".ocl" && name.find("coach") == std::string::npos) {
            logs.push_back(e.path().string());
        }
    }
    std::sort(logs.begin(), logs.end());
    return logs;
}

void analyse(const std::string& path, Results& r) {
    std::string error;
    auto events = readOfflineLog(path, &error);
    ASSERT_TRUE(events) << error;
    bool goalie = false;
    for (const auto& e : *events) {
        if (e.kind == 's' && e.text.rfind("(init ", 0) == 0) {
            goalie = e.text.find("(goalie)") != std::string::npos;
            break;
        }
    }
    WorldModel wm;
    wm.configure(offlineLogTeam(path), goalie, true);
    bool at_think = false;
    bool has_pending = false;
    EffectPrediction pending;
    bool pending_other_near = false;
    int pending_time = -1;
    std::vector<CycleRecord> cycles;
    std::optional<FullStateMessage> prev_truth;

    for (const auto& e : *events) {
        if (e.kind == 's') {
            const auto cmds = parsePlayerCommands(e.text);
            if (at_think && e.text != "(done)") {
                at_think = false;
                if (wm.game().mode == PlayMode::PlayOn && wm.ball().known()) {
                    pending = predictEffect(wm, cmds);
                    has_pending = true;
                    pending_time = wm.game().time.cycle;
                    pending_other_near = cycles.empty() || cycles.back().other_touch;
                    if (!cycles.empty() && cycles.back().time == pending_time) {
                        char k = 'o';
                        for (const auto& c : cmds) {
                            if (std::holds_alternative<DashCommand>(c)) k = 'd';
                            if (std::holds_alternative<TurnCommand>(c)) k = 't';
                            if (std::holds_alternative<KickCommand>(c)) k = 'k';
                        }
                        cycles.back().body = k;
                    }
                }
            }
            wm.onCommandsSent(cmds);
            continue;
        }
        if (e.kind != 'r') continue;
        auto parsed = parsePlayerMessage(e.text);
        if (!parsed.ok()) continue;
        const FullStateMessage* truth = std::get_if<FullStateMessage>(&*parsed.value);
        wm.handle(*parsed.value);
        if (truth) {
            const bool play_on = truth->mode && *truth->mode == PlayMode::PlayOn;
            if (has_pending && truth->time == pending_time + 1 && play_on) {
                for (const auto& p : truth->players) {
                    if (p.side != wm.self().side || p.unum != wm.self().unum) continue;
                    r.self_pos.add(pending.self.pos.dist(wm.toTeamFrame({p.x, p.y})));
                    r.self_vel.add(pending.self.vel.dist(wm.toTeamFrame({p.vx, p.vy})));
                    r.body.add(std::fabs(
                        (pending.self.body - AngleDeg(wm.toTeamFrameDir(p.body))).degree()));
                }
                const Vector2D ball = wm.toTeamFrame({truth->ball_x, truth->ball_y});
                bool other_near = pending_other_near;
                for (const auto& p : truth->players) {
                    if (p.side == wm.self().side && p.unum == wm.self().unum) continue;
                    if (wm.toTeamFrame({p.x, p.y}).dist(ball) < 1.3) other_near = true;
                }
                if (!other_near && !pending.collided) {
                    const double err = pending.ball.pos.dist(ball);
                    (pending.kicked ? r.ball_kicked : r.ball_free).add(err);
                    // Relative to the server's noise only for a fast ball: slower, the noise
                    // bound shrinks below the world model's own velocity error (~0.06, see
                    // world_accuracy_test) and the ratio measures that instead of the physics.
                    if (!pending.kicked && pending.ball.vel.r() >= 1.0) {
                        // In units of the server's noise, ball_rand * speed per axis.
                        const double bound = wm.game().server_param.ball_rand *
                                             pending.ball.vel.r() /
                                             wm.game().server_param.ball_decay;
                        r.ball_free_rel.add(err / std::max(0.02, bound));
                    }
                }
            }
            has_pending = false;
            prev_truth = *truth;
        }
        if (std::holds_alternative<ThinkMessage>(*parsed.value)) {
            at_think = true;
            if (wm.game().mode != PlayMode::PlayOn || !prev_truth ||
                prev_truth->time != wm.game().time.cycle) {
                CycleRecord gap;
                gap.time = wm.game().time.cycle;
                gap.other_touch = true;
                cycles.push_back(gap);
                continue;
            }
            CycleRecord c;
            c.time = wm.game().time.cycle;
            const double kickable = selfPlayerType(wm).kickableArea(wm.game().server_param);
            c.kickable = wm.self().pos.dist(wm.ball().pos) <= kickable;
            for (const PlayerObject& p : wm.players()) {
                if (p.pos.dist(wm.ball().pos) < 1.3) c.other_touch = true;
            }
            // The model's reach: no noise margin, no stamina reserve (the recorder dashes at
            // full power whatever its stamina).
            InterceptOptions model_reach;
            model_reach.margin = 0.0;
            model_reach.stamina_floor = 0.0;
            c.plan = Intercept(model_reach).plan(wm).cycle;
            c.table = wm.selfInterceptCycle() >= 1000 ? -1 : wm.selfInterceptCycle();
            const InterceptResult* mate = wm.fastestTeammate();
            c.chasing = c.table >= 0 && (!mate || c.table <= mate->cycle);
            if (std::getenv("ACTION_DEBUG")) {
                char buf[256];
                std::snprintf(buf, sizeof(buf),
                              "self (%.2f %.2f) v (%.2f %.2f) body %.1f st %.0f eff %.2f type %d "
                              "ball (%.2f %.2f) v (%.2f %.2f)",
                              wm.self().pos.x, wm.self().pos.y, wm.self().vel.x, wm.self().vel.y,
                              wm.self().body, wm.self().stamina, wm.self().effort, wm.self().type,
                              wm.ball().pos.x, wm.ball().pos.y, wm.ball().vel.x, wm.ball().vel.y);
                c.state = buf;
            }
            cycles.push_back(c);
        }
    }

    // Each time the player reaches a free ball after chasing it (dashes and turns only).
    for (std::size_t i = 0; i < cycles.size(); ++i) {
        if (!cycles[i].kickable || i == 0 || cycles[i - 1].kickable) continue;
        const int reach_time = cycles[i].time;
        for (std::size_t j = i; j-- > 0;) {
            const CycleRecord& c = cycles[j];
            if (c.kickable || c.other_touch || !c.chasing || (c.body != 'd' && c.body != 't'))
                break;
            if (reach_time - c.time > 30) break;
            if (c.time != reach_time - static_cast<int>(i - j)) break;  // a gap: stopped clock
            const int actual = reach_time - c.time;
            ++r.intercepts;
            if (actual <= 10) {
                ++r.near;
                if (c.plan > 0 && std::abs(c.plan - actual) <= 1) ++r.plan_near_within1;
                if (c.table > 0 && std::abs(c.table - actual) <= 1) ++r.table_near_within1;
            }
            if (c.plan > 0 && c.plan <= actual + 1) ++r.plan_not_late;
            if (c.plan > 0) {
                if (std::getenv("ACTION_DEBUG"))
                    std::printf("icpt actual %d plan %d table %d %s\n", actual, c.plan, c.table,
                                c.state.c_str());
                r.plan_err.add(c.plan - actual);
                if (std::abs(c.plan - actual) <= 1) ++r.plan_within1;
                if (c.plan == actual) ++r.plan_exact;
            }
            if (c.table > 0) {
                r.table_err.add(c.table - actual);
                if (std::abs(c.table - actual) <= 1) ++r.table_within1;
                if (c.table == actual) ++r.table_exact;
            }
        }
    }
}

TEST(ActionFixtures, EffectorAndInterceptAgainstTheRecordings) {
    const auto logs = playerLogs();
    if (logs.empty()) GTEST_SKIP() << "no recordings in " << SS2D_TEST_DATA_DIR;
    Results r;
    for (const auto& path : logs) {
        analyse(path, r);
        if (::testing::Test::HasFatalFailure()) return;
    }
    auto absStat = [](const Stat& s) {
        Stat a;
        for (double x : s.v) a.add(std::fabs(x));
        return a;
    };
    std::printf(
        "effector: %zu cycles, self pos err mean %.4f p95 %.4f, self vel err mean %.4f, "
        "body err mean %.3f deg; ball free err mean %.4f (n=%zu), after our kick mean "
        "%.4f p95 %.4f (n=%zu)\n",
        r.self_pos.v.size(), r.self_pos.mean(), r.self_pos.quantile(0.95), r.self_vel.mean(),
        r.body.mean(), r.ball_free.mean(), r.ball_free.v.size(), r.ball_kicked.mean(),
        r.ball_kicked.quantile(0.95), r.ball_kicked.v.size());
    std::printf(
        "intercept: %d samples; plan: n=%zu mean err %+.3f mean |err| %.3f exact %d "
        "within 1 %d; table: n=%zu mean err %+.3f mean |err| %.3f exact %d within 1 %d\n",
        r.intercepts, r.plan_err.v.size(), r.plan_err.mean(), absStat(r.plan_err).mean(),
        r.plan_exact, r.plan_within1, r.table_err.v.size(), r.table_err.mean(),
        absStat(r.table_err).mean(), r.table_exact, r.table_within1);

    ASSERT_GT(r.self_pos.v.size(), 10000u);
    // Movement noise is player_rand * |u| (<= 0.105 at full speed): the mean stays well below.
    EXPECT_LE(r.self_pos.mean(), 0.04);
    EXPECT_LE(r.body.mean(), 1.0);
    // A free ball: ball_rand 0.05 * speed, so the error in metres depends on how fast the
    // recorded game played the ball; against that bound (floored at 0.02 m, the ball
    // estimate's own error for a slow ball) it does not.
    std::printf("ball free err / noise bound: mean %.3f (n=%zu)\n", r.ball_free_rel.mean(),
                r.ball_free_rel.v.size());
    EXPECT_LE(r.ball_free.mean(), 0.07);
    EXPECT_LE(r.ball_free_rel.mean(), 1.0);
    ASSERT_GT(r.ball_kicked.v.size(), 50u);
    EXPECT_LE(r.ball_kicked.mean(), 0.15);

    std::printf(
        "intercept reached within 10 cycles: %d samples, plan within 1 cycle %.3f, "
        "table within 1 cycle %.3f; plan not later than actual+1: %.3f\n",
        r.near, double(r.plan_near_within1) / std::max(1, r.near),
        double(r.table_near_within1) / std::max(1, r.near),
        double(r.plan_not_late) / std::max<std::size_t>(1, r.plan_err.v.size()));
    ASSERT_GT(r.plan_err.v.size(), 200u);
    ASSERT_GT(r.near, 200);
    // Longer chases depend on how the recorder chased (its own, simpler go-to), so the
    // tight check is on the short ones; over all of them the model is rarely slower.
    EXPECT_GE(double(r.plan_near_within1) / r.near, 0.85);
    EXPECT_GE(double(r.plan_not_late) / static_cast<double>(r.plan_err.v.size()), 0.95);
}

}  // namespace
}  // namespace ss2d
