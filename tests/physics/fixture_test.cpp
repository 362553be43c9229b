// The physics model against the server's own numbers: tests/data/*.ocl are
// sessions recorded against rcssserver 19 with fullstate on, so every cycle
// carries the true positions, velocities, body/neck angles and stamina.
//
// Fullstate coordinates are the server's own for both teams (fullstatesender.cpp
// sends pos/vel/body unmirrored; only the score is swapped for the right side),
// so the right-side recorder needs no mirroring. Values are printed with six
// significant digits, hence the small print tolerances below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "param/player_types.h"
#include "param/server_param.h"
#include "physics/ball_model.h"
#include "physics/kick_model.h"
#include "physics/player_model.h"
#include "protocol/offline_log.h"
#include "protocol/parser.h"

namespace ss2d {
namespace {

// Six significant digits: positions up to 1e-4 per printed value, velocities
// and stamina fractions far less. Input and output are both rounded.
constexpr double kPosTol = 2e-4;
constexpr double kVelTol = 2e-5;
constexpr double kAngleTol = 2e-3;
constexpr double kStaminaTol = 0.02;
constexpr double kFractionTol = 2e-5;
constexpr double kCapacityTol = 1.5;
// Nobody within this distance of the ball: no kick, tackle or catch possible.
constexpr double kFreeBallClearance = 2.5;

struct Fixture {
    ServerParam sp;
    PlayerTypes types;
    Side side = Side::Neutral;
    int unum = 0;
    std::map<int, FullStateMessage> full;   // last fullstate of each cycle
    std::map<int, SenseBodyMessage> sense;  // keyed by the sense_body's own time
    std::map<int, std::string> sent;        // all commands sent in a cycle
    // Cycles in which the referee changed the play mode: the server may move players then
    // (e.g. out of the penalty area for a goalie's free kick), which is no physics.
    std::set<int> referee_cycles;
};

std::optional<Fixture> load(const std::string& name) {
    std::string error;
    const auto events = readOfflineLog(std::string(SS2D_TEST_DATA_DIR) + "/" + name, &error);
    if (!events) {
        ADD_FAILURE() << error;
        return std::nullopt;
    }
    Fixture f;
    for (const OfflineEvent& e : *events) {
        if (e.kind == 's') {
            f.sent[e.cycle] += e.text;
            continue;
        }
        if (e.kind != 'r') continue;
        auto parsed = parsePlayerMessage(e.text);
        if (!parsed.ok()) continue;
        PlayerMessage& m = *parsed.value;
        if (auto* init = std::get_if<InitMessage>(&m)) {
            f.side = init->side;
            f.unum = init->unum;
        } else if (auto* sp = std::get_if<ServerParamMessage>(&m)) {
            f.sp.apply(sp->values);
            f.types.reset(f.sp);
        } else if (auto* pt = std::get_if<PlayerTypeMessage>(&m)) {
            PlayerType t = PlayerType::makeDefault(f.sp);
            t.apply(pt->values);
            f.types.set(t);
        } else if (auto* fs = std::get_if<FullStateMessage>(&m)) {
            f.full[fs->time] = *fs;
        } else if (auto* sb = std::get_if<SenseBodyMessage>(&m)) {
            f.sense[sb->time] = *sb;
        } else if (auto* h = std::get_if<HearMessage>(&m)) {
            if (h->source == HearSource::Referee) f.referee_cycles.insert(h->time);
        }
    }
    return f;
}

const FullStatePlayer* findPlayer(const FullStateMessage& fs, Side side, int unum) {
    for (const FullStatePlayer& p : fs.players)
        if (p.side == side && p.unum == unum) return &p;
    return nullptr;
}

bool isPlayOn(const FullStateMessage& fs) {
    return fs.mode && *fs.mode == PlayMode::PlayOn;
}

// The body command of one cycle's sent text.
struct BodyCommand {
    enum Kind { None, Dash, Turn, Kick, Other } kind = None;
    double a = 0.0;
    double b = 0.0;
    std::optional<double> neck;
};

std::optional<double> numberAfter(const std::string& s, std::size_t pos) {
    const char* begin = s.c_str() + pos;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) return std::nullopt;
    return v;
}

BodyCommand parseCommands(const std::string& text) {
    BodyCommand c;
    auto args = [&](std::size_t at, BodyCommand::Kind k) {
        if (c.kind != BodyCommand::None) {
            c.kind = BodyCommand::Other;
            return;
        }
        const auto first = numberAfter(text, at);
        if (!first) {  // e.g. the bipedal (dash (l ...)) form
            c.kind = BodyCommand::Other;
            return;
        }
        c.kind = k;
        c.a = *first;
        const char* begin = text.c_str() + at;
        char* end = nullptr;
        std::strtod(begin, &end);
        const auto second = numberAfter(text, static_cast<std::size_t>(end - text.c_str()));
        c.b = second.value_or(0.0);
    };
    for (std::size_t i = text.find('('); i != std::string::npos; i = text.find('(', i + 1)) {
        const std::string rest = text.substr(i + 1, 12);
        if (rest.rfind("dash ", 0) == 0) {
            args(i + 6, BodyCommand::Dash);
        } else if (rest.rfind("turn ", 0) == 0) {
            args(i + 6, BodyCommand::Turn);
        } else if (rest.rfind("kick ", 0) == 0) {
            args(i + 6, BodyCommand::Kick);
        } else if (rest.rfind("turn_neck ", 0) == 0) {
            c.neck = numberAfter(text, i + 11);
        } else if (rest.rfind("move ", 0) == 0 || rest.rfind("tackle ", 0) == 0 ||
                   rest.rfind("catch ", 0) == 0) {
            c.kind = BodyCommand::Other;
        }
    }
    return c;
}

struct Stats {
    int n = 0;
    double sum = 0.0;
    double max = 0.0;
    void add(double v) {
        ++n;
        sum += v;
        max = std::max(max, v);
    }
    double mean() const { return n > 0 ? sum / n : 0.0; }
    std::string str() const {
        std::ostringstream os;
        os << std::setprecision(4) << "mean " << mean() << " max " << max << " (n " << n << ")";
        return os.str();
    }
};

PlayerState toState(const FullStatePlayer& p) {
    PlayerState s;
    s.pos = {p.x, p.y};
    s.vel = {p.vx, p.vy};
    s.body = AngleDeg(p.body);
    s.neck = p.neck;
    s.stamina = p.stamina;
    s.effort = p.effort;
    s.recovery = p.recovery;
    if (p.capacity) s.capacity = *p.capacity;
    return s;
}

double angleDiff(double a, double b) {
    return AngleDeg(a - b).abs();
}

int countAt(const FullStateMessage& fs, std::size_t i) {
    return i < fs.counts.size() ? fs.counts[i] : -1;
}

// Every recorded player session in tests/data (the coach's log has no player init).
const std::vector<std::string>& playerLogs() {
    static const std::vector<std::string> logs = [] {
        std::vector<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(SS2D_TEST_DATA_DIR)) {
            if (entry.path().extension() != ".ocl") continue;
            const std::string name = entry.path().filename().string();
            const auto f = load(name);
            if (f && f->side != Side::Neutral && !f->full.empty()) names.push_back(name);
        }
        std::sort(names.begin(), names.end());
        return names;
    }();
    return logs;
}

// The recordings may be re-made; these are only the least evidence a test
// needs to mean something.
constexpr int kMinSamples = 20;

// The recorder's own dash / turn / idle cycles: predicted t+1 from the fullstate at t.
TEST(PhysicsFixture, OwnPlayerOneStep) {
    Stats pos_err, vel_err, pos_budget, body_turn_err, body_turn_budget, body_other_err;
    Stats stamina_err, effort_err, neck_err;
    int dashes = 0, turns = 0, idles = 0, skipped = 0;
    ASSERT_FALSE(playerLogs().empty()) << "no player sessions in " << SS2D_TEST_DATA_DIR;
    for (const std::string& name : playerLogs()) {
        const auto f = load(name);
        ASSERT_TRUE(f.has_value()) << name;
        ASSERT_NE(f->side, Side::Neutral) << name;
        const TeamSide side = f->side == Side::Left ? TeamSide::Left : TeamSide::Right;
        for (const auto& [t, fs0] : f->full) {
            const auto next = f->full.find(t + 1);
            if (next == f->full.end()) continue;
            const FullStateMessage& fs1 = next->second;
            if (!isPlayOn(fs0) || !isPlayOn(fs1)) continue;
            if (f->referee_cycles.count(t) || f->referee_cycles.count(t + 1)) {
                ++skipped;
                continue;
            }
            const FullStatePlayer* me0 = findPlayer(fs0, f->side, f->unum);
            const FullStatePlayer* me1 = findPlayer(fs1, f->side, f->unum);
            const auto sb = f->sense.find(t + 1);
            if (!me0 || !me1 || sb == f->sense.end()) continue;
            if (sb->second.collision_ball || sb->second.collision_player ||
                sb->second.collision_post) {
                ++skipped;
                continue;
            }
            const auto sent = f->sent.find(t);
            const BodyCommand cmd = parseCommands(sent == f->sent.end() ? "" : sent->second);
            // The server's counters confirm which body command really ran.
            const int dkick = countAt(fs1, 0) - countAt(fs0, 0);
            const int ddash = countAt(fs1, 1) - countAt(fs0, 1);
            const int dturn = countAt(fs1, 2) - countAt(fs0, 2);
            const int dmove = countAt(fs1, 4) - countAt(fs0, 4);
            const bool is_dash = cmd.kind == BodyCommand::Dash && ddash == 1 && dturn == 0;
            const bool is_turn = cmd.kind == BodyCommand::Turn && dturn == 1 && ddash == 0;
            const bool is_idle = (cmd.kind == BodyCommand::None || cmd.kind == BodyCommand::Kick) &&
                                 ddash == 0 && dturn == 0 &&
                                 dkick == (cmd.kind == BodyCommand::Kick);
            if ((!is_dash && !is_turn && !is_idle) || dmove != 0) {
                ++skipped;
                continue;
            }
            const PlayerType* type = f->types.get(me0->type);
            ASSERT_NE(type, nullptr);
            const PlayerModel m(f->sp, *type, side);
            const PlayerState s = toState(*me0);
            PlayerState p;
            double rotation = 0.0;
            if (is_dash) {
                p = m.dash(s, cmd.a, cmd.b);
                ++dashes;
            } else if (is_turn) {
                rotation = m.effectiveTurn(cmd.a, s.vel.r());
                p = m.turn(s, cmd.a);
                ++turns;
            } else {
                p = m.idle(s);
                ++idles;
            }
            if (cmd.neck) p.neck = m.turnNeck(s.neck, *cmd.neck);

            const Vector2D u = p.pos - s.pos;  // noise-free moved velocity
            const double noise = m.moveNoiseMax(u);
            const double dp = p.pos.dist({me1->x, me1->y});
            const double dv = p.vel.dist({me1->vx, me1->vy});
            EXPECT_LE(dp, noise + kPosTol) << name << " cycle " << t;
            EXPECT_LE(dv, noise * m.decay() + kVelTol) << name << " cycle " << t;
            pos_err.add(dp);
            vel_err.add(dv);
            if (noise > 1e-3) pos_budget.add(dp / noise);

            const double db = angleDiff(p.body.degree(), me1->body);
            if (is_turn) {
                EXPECT_LE(db, m.turnNoiseMax(rotation) + kAngleTol) << name << " cycle " << t;
                body_turn_err.add(db);
                if (std::fabs(rotation) > 1.0) body_turn_budget.add(db / m.turnNoiseMax(rotation));
            } else if (is_dash) {
                // An exhausted dash turns the body (legs of unequal power), with turn noise.
                const double omega = m.dashEffect(s, cmd.a, cmd.b).turn;
                EXPECT_LE(db, m.turnNoiseMax(omega) + kAngleTol) << name << " cycle " << t;
                body_other_err.add(db);
            } else {
                EXPECT_LE(db, kAngleTol) << name << " cycle " << t;
                body_other_err.add(db);
            }
            const double dn = std::fabs(p.neck - me1->neck);
            EXPECT_LE(dn, kAngleTol) << name << " cycle " << t;
            neck_err.add(dn);

            // Stamina has no noise: it must match to the printed digits.
            EXPECT_NEAR(p.stamina, me1->stamina, kStaminaTol) << name << " cycle " << t;
            EXPECT_NEAR(p.effort, me1->effort, kFractionTol) << name << " cycle " << t;
            EXPECT_NEAR(p.recovery, me1->recovery, kFractionTol) << name << " cycle " << t;
            if (me1->capacity) {
                EXPECT_NEAR(p.capacity, *me1->capacity, kCapacityTol) << name << " cycle " << t;
            }
            stamina_err.add(std::fabs(p.stamina - me1->stamina));
            effort_err.add(std::fabs(p.effort - me1->effort));
        }
    }
    std::cout << "[physics fixture] own player: " << dashes << " dashes, " << turns << " turns, "
              << idles << " idle cycles checked, " << skipped << " skipped\n"
              << "  position error      " << pos_err.str() << " m\n"
              << "  velocity error      " << vel_err.str() << " m/cycle\n"
              << "  pos err / noise max " << pos_budget.str() << "\n"
              << "  body error (turns)  " << body_turn_err.str() << " deg\n"
              << "  turn err / noise max " << body_turn_budget.str() << "\n"
              << "  body error (others) " << body_other_err.str() << " deg\n"
              << "  neck error          " << neck_err.str() << " deg\n"
              << "  stamina error       " << stamina_err.str() << "\n"
              << "  effort error        " << effort_err.str() << "\n";
    RecordProperty("own_pos_err_mean", std::to_string(pos_err.mean()));
    RecordProperty("own_pos_err_max", std::to_string(pos_err.max));
    RecordProperty("own_vel_err_max", std::to_string(vel_err.max));
    RecordProperty("own_stamina_err_max", std::to_string(stamina_err.max));
    EXPECT_GE(dashes, kMinSamples);
    EXPECT_GE(turns, kMinSamples);
    EXPECT_GE(idles, kMinSamples);
    // The noise is uniform in the disc, so on average it uses well under the bound;
    // a systematic model error would push the mean towards or past 1.
    EXPECT_LT(pos_budget.mean(), 0.8);
}

// Stamina over long stretches: only the state at the start is taken from the
// server; each cycle then applies the dash need the counters confirm.
TEST(PhysicsFixture, StaminaOverTwentyCycles) {
    constexpr int kWindow = 20;
    Stats stamina_err, capacity_err;
    int windows = 0;
    for (const std::string& name : playerLogs()) {
        const auto f = load(name);
        ASSERT_TRUE(f.has_value()) << name;
        for (const auto& [t0, first] : f->full) {
            const FullStatePlayer* me0 = findPlayer(first, f->side, f->unum);
            if (!me0 || !isPlayOn(first) || t0 % kWindow != 0) continue;
            const PlayerType* type = f->types.get(me0->type);
            ASSERT_NE(type, nullptr);
            const PlayerModel m(f->sp, *type);
            StaminaState s = toState(*me0);
            bool ok = true;
            double worst = 0.0, worst_cap = 0.0;
            for (int k = 0; k < kWindow && ok; ++k) {
                const auto a = f->full.find(t0 + k);
                const auto b = f->full.find(t0 + k + 1);
                if (a == f->full.end() || b == f->full.end() || !isPlayOn(b->second)) {
                    ok = false;
                    break;
                }
                const FullStatePlayer* me1 = findPlayer(b->second, f->side, f->unum);
                const auto sent = f->sent.find(t0 + k);
                const BodyCommand cmd = parseCommands(sent == f->sent.end() ? "" : sent->second);
                const int ddash = countAt(b->second, 1) - countAt(a->second, 1);
                if (!me1 || (ddash == 1) != (cmd.kind == BodyCommand::Dash)) {
                    ok = false;
                    break;
                }
                s = m.stamina().afterCycle(s, ddash == 1 ? m.dashStaminaNeed(cmd.a) : 0.0);
                worst = std::max(worst, std::fabs(s.stamina - me1->stamina));
                if (me1->capacity)
                    worst_cap = std::max(worst_cap, std::fabs(s.capacity - *me1->capacity));
                EXPECT_NEAR(s.stamina, me1->stamina, kStaminaTol) << name << " cycle " << t0 + k;
                EXPECT_NEAR(s.effort, me1->effort, kFractionTol) << name << " cycle " << t0 + k;
                EXPECT_NEAR(s.recovery, me1->recovery, kFractionTol) << name << " cycle " << t0 + k;
            }
            if (!ok) continue;
            ++windows;
            stamina_err.add(worst);
            capacity_err.add(worst_cap);
        }
    }
    std::cout << "[physics fixture] stamina over " << kWindow << " cycles: " << windows
              << " windows\n"
              << "  stamina error   " << stamina_err.str() << "\n"
              << "  capacity error  " << capacity_err.str() << "\n";
    RecordProperty("stamina_20_err_max", std::to_string(stamina_err.max));
    EXPECT_GE(windows, 5);
}

bool ballIsFree(const FullStateMessage& fs) {
    const Vector2D ball(fs.ball_x, fs.ball_y);
    if (std::fabs(ball.x) > 50.0 || std::fabs(ball.y) > 32.0) return false;  // posts, lines
    for (const FullStatePlayer& p : fs.players)
        if (ball.dist({p.x, p.y}) < kFreeBallClearance) return false;
    return true;
}

// The free ball, one step and ten steps, against the server.
TEST(PhysicsFixture, FreeBall) {
    ASSERT_FALSE(playerLogs().empty());
    // All recorders played the same game: one log has the whole ball history.
    const auto f = load(playerLogs().front());
    ASSERT_TRUE(f.has_value());
    const BallModel m(f->sp);
    Stats step_pos, step_vel, step_budget, win_pos, win_vel, win_budget, naive;
    for (const auto& [t, fs0] : f->full) {
        const auto next = f->full.find(t + 1);
        if (next == f->full.end()) continue;
        if (!isPlayOn(fs0) || !isPlayOn(next->second)) continue;
        if (!ballIsFree(fs0) || !ballIsFree(next->second)) continue;
        const BallState s{{fs0.ball_x, fs0.ball_y}, {fs0.ball_vx, fs0.ball_vy}};
        const BallState p = m.step(s);
        const FullStateMessage& fs1 = next->second;
        const double noise = m.stepNoiseMax(s.vel);
        const double dp = p.pos.dist({fs1.ball_x, fs1.ball_y});
        const double dv = p.vel.dist({fs1.ball_vx, fs1.ball_vy});
        EXPECT_LE(dp, noise + kPosTol) << "cycle " << t;
        EXPECT_LE(dv, noise * m.decay() + kVelTol) << "cycle " << t;
        step_pos.add(dp);
        step_vel.add(dv);
        if (noise > 1e-3) step_budget.add(dp / noise);

        // Ten cycles with nobody near the ball all the way.
        constexpr int kWindow = 10;
        bool free = true;
        for (int k = 0; k <= kWindow && free; ++k) {
            const auto it = f->full.find(t + k);
            free = it != f->full.end() && isPlayOn(it->second) && ballIsFree(it->second);
        }
        if (!free) continue;
        const FullStateMessage& fs10 = f->full.at(t + kWindow);
        const BallState q = m.stateAfter(s, kWindow);
        const NoiseBound b = m.noiseBound(s.vel.r(), kWindow);
        const double ep = q.pos.dist({fs10.ball_x, fs10.ball_y});
        const double ev = q.vel.dist({fs10.ball_vx, fs10.ball_vy});
        EXPECT_LE(ep, b.pos + kPosTol * kWindow) << "window from " << t;
        EXPECT_LE(ev, b.vel + kVelTol * kWindow) << "window from " << t;
        win_pos.add(ep);
        win_vel.add(ev);
        if (b.pos > 1e-3) win_budget.add(ep / b.pos);
        // For scale: ignoring the decay would be this far off.
        naive.add((s.pos + s.vel * kWindow).dist({fs10.ball_x, fs10.ball_y}));
    }
    std::cout << "[physics fixture] free ball\n"
              << "  1 step position error   " << step_pos.str() << " m\n"
              << "  1 step velocity error   " << step_vel.str() << " m/cycle\n"
              << "  1 step err / noise max  " << step_budget.str() << "\n"
              << "  10 steps position error " << win_pos.str() << " m\n"
              << "  10 steps velocity error " << win_vel.str() << " m/cycle\n"
              << "  10 steps err / bound    " << win_budget.str() << "\n"
              << "  (no-decay guess error   " << naive.str() << " m)\n";
    RecordProperty("ball_step_pos_err_max", std::to_string(step_pos.max));
    RecordProperty("ball_10_pos_err_mean", std::to_string(win_pos.mean()));
    RecordProperty("ball_10_pos_err_max", std::to_string(win_pos.max));
    EXPECT_GE(step_pos.n, kMinSamples);
    EXPECT_GE(win_pos.n, 3);
    EXPECT_LT(step_budget.mean(), 0.8);
}

// Kicks: the ball's velocity at t+1 from the fullstate at t. Everybody who
// kicked (or tackled) at t carries a "k" ("t") flag in the fullstate of t+1, so
// a cycle is usable when all of them are recorders whose commands we know. The
// recorded games include cycles where two recorders kick the ball together.
TEST(PhysicsFixture, Kicks) {
    struct Recorder {
        Fixture f;
        TeamSide side;
    };
    std::vector<Recorder> recs;
    for (const std::string& name : playerLogs()) {
        auto f = load(name);
        ASSERT_TRUE(f.has_value()) << name;
        const TeamSide side = f->side == Side::Left ? TeamSide::Left : TeamSide::Right;
        recs.push_back({std::move(*f), side});
    }
    auto recorderOf = [&](const FullStatePlayer& p) -> const Recorder* {
        for (const Recorder& r : recs)
            if (r.f.side == p.side && r.f.unum == p.unum) return &r;
        return nullptr;
    };
    std::map<int, int> kick_cycles;  // cycle -> number of recorders that sent a kick
    for (const Recorder& r : recs)
        for (const auto& [t, text] : r.f.sent)
            if (parseCommands(text).kind == BodyCommand::Kick) ++kick_cycles[t];

    Stats vel_err, pos_err, budget;
    int kicks = 0, shared = 0, faults = 0, skipped = 0;
    for (const auto& [t, senders] : kick_cycles) {
        // Any recorder's fullstate pair describes the whole field.
        const FullStateMessage* fs0 = nullptr;
        const FullStateMessage* fs1 = nullptr;
        for (const Recorder& r : recs) {
            const auto a = r.f.full.find(t);
            const auto b = r.f.full.find(t + 1);
            if (a != r.f.full.end() && b != r.f.full.end()) {
                fs0 = &a->second;
                fs1 = &b->second;
                break;
            }
        }
        if (!fs0 || !fs0->mode ||
            !(*fs0->mode == PlayMode::PlayOn || *fs0->mode == PlayMode::KickOffLeft ||
              *fs0->mode == PlayMode::KickOffRight)) {
            ++skipped;
            continue;
        }
        const Vector2D ball(fs0->ball_x, fs0->ball_y);
        const Vector2D ball_vel(fs0->ball_vx, fs0->ball_vy);
        const Vector2D ball1(fs1->ball_x, fs1->ball_y);
        bool usable = true;
        for (const auto& rec : recs) {
            // A set play began: the referee may have placed the ball.
            if (rec.f.referee_cycles.count(t) || rec.f.referee_cycles.count(t + 1)) usable = false;
        }
        // A goal post may have bounced the ball back (the kick model knows no posts).
        for (double px : {-ServerParam::PITCH_HALF_LENGTH, ServerParam::PITCH_HALF_LENGTH}) {
            for (double py :
                 {-ServerParam::DEFAULT_GOAL_WIDTH / 2, ServerParam::DEFAULT_GOAL_WIDTH / 2}) {
                if (ball1.dist({px, py}) < 2.0 || ball.dist({px, py}) < 2.0) usable = false;
            }
        }
        for (const FullStatePlayer& p : fs1->players) {
            if (ball1.dist({p.x, p.y}) < 0.4) usable = false;  // ball collision after the kick
            if (!(p.kicking || p.tackling)) continue;
            // Somebody we cannot model touched the ball?
            const Recorder* r = recorderOf(p);
            if (!r) {
                usable = false;
                continue;
            }
            const auto sent = r->f.sent.find(t);
            if (sent == r->f.sent.end() || parseCommands(sent->second).kind != BodyCommand::Kick)
                usable = false;
        }
        if (!usable) {
            ++skipped;
            continue;
        }
        Vector2D accel;
        double kick_noise = 0.0;
        int touching = 0;
        // The last (with one kicker: the only) kicker, for the inverse check.
        std::optional<KickModel> kicker;
        AngleDeg kicker_body;
        double kicker_rate = 0.0;
        for (const FullStatePlayer& p0 : fs0->players) {
            const Recorder* r = recorderOf(p0);
            if (!r) continue;
            const auto sent = r->f.sent.find(t);
            if (sent == r->f.sent.end()) continue;
            const BodyCommand cmd = parseCommands(sent->second);
            if (cmd.kind != BodyCommand::Kick) continue;
            // Frozen by his own tackle (tackle_cycles) the server ignores the kick.
            if (p0.tackling) continue;
            const PlayerType* type = r->f.types.get(p0.type);
            ASSERT_NE(type, nullptr);
            const KickModel k(r->f.sp, *type, r->side);
            const Vector2D pos(p0.x, p0.y);
            const AngleDeg body(p0.body);
            // The server counts only kicks that reached the ball: our kickable
            // area must agree with its counter.
            const auto own0 = r->f.full.find(t);
            const auto own1 = r->f.full.find(t + 1);
            if (own0 != r->f.full.end() && own1 != r->f.full.end()) {
                EXPECT_EQ(countAt(own1->second, 0) - countAt(own0->second, 0),
                          k.isKickable(pos, ball) ? 1 : 0)
                    << "cycle " << t << " kicker " << p0.unum << " at " << pos.dist(ball)
                    << " m, area " << k.kickableArea();
            }
            if (!k.isKickable(pos, ball)) {
                ++faults;  // the server answers with a kick fault, the ball is untouched
                continue;
            }
            const double rate = k.kickRate(pos, body, ball);
            accel += k.accel(cmd.a, cmd.b, body, rate);
            kick_noise += k.noiseMax(cmd.a, pos, body, ball, ball_vel);
            ++touching;
            kicker = k;
            kicker_body = body;
            kicker_rate = rate;
        }
        if (touching == 0) continue;
        const BallModel ball_model(recs.front().f.sp);
        const Vector2D u = ball_model.movedVelocity(ball_vel, accel);
        const double bound = kick_noise + ball_model.rand() * (u.r() + kick_noise);
        const double dv = (u * ball_model.decay()).dist({fs1->ball_vx, fs1->ball_vy});
        const double dp = (ball + u).dist(ball1);
        EXPECT_LE(dv, bound * ball_model.decay() + kVelTol) << "cycle " << t;
        EXPECT_LE(dp, bound + kPosTol) << "cycle " << t;
        vel_err.add(dv);
        pos_err.add(dp);
        budget.add(dp / bound);
        kicks += touching;
        if (touching > 1) ++shared;
        if (touching == 1) {
            // The inverse gives back a command that reproduces the kick.
            const auto back = kicker->commandFor(ball_vel, u, kicker_body, kicker_rate);
            ASSERT_TRUE(back.has_value()) << "cycle " << t;
            const Vector2D again = kicker->kickedVelocity(
                ball_vel, kicker->accel(back->power, back->dir, kicker_body, kicker_rate));
            EXPECT_NEAR(again.x, u.x, 1e-9);
            EXPECT_NEAR(again.y, u.y, 1e-9);
        }
    }
    std::cout << "[physics fixture] kicks: " << kicks << " kicks checked (" << shared
              << " cycles with two kickers), " << faults << " kick faults, " << skipped
              << " cycles skipped\n"
              << "  ball velocity error  " << vel_err.str() << " m/cycle\n"
              << "  ball position error  " << pos_err.str() << " m\n"
              << "  err / noise bound    " << budget.str() << "\n";
    RecordProperty("kick_vel_err_max", std::to_string(vel_err.max));
    EXPECT_GE(kicks, 2);
}

}  // namespace
}  // namespace ss2d
