// wm_accuracy: replays recorded fullstate sessions through the world model and measures it
// against the server's truth, at decision time ((think), synch mode) in play_on cycles.
//
//   wm_accuracy [LOG...]     default: every player recording under tests/data
//
// Besides the errors of self, ball and players, it reports what the decisions read: the
// intercept table (our fastest, their fastest, whose ball) against one computed from the
// truth, by the player's distance from the ball, and for our kicks that an opponent reached
// first whether the kicker knew that opponent when he kicked.
//
// And the planner's picture while we have the ball: the opponents chain::rootState gives it
// against the true ones near the ball (which it lacks, in view or behind; which are not there),
// and the first pass it plans from there against the true opponents (would they cut it out?).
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
#include <utility>
#include <vector>

#include "chain_action/chain_search.h"
#include "chain_action/state_builder.h"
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
    double absMean() const {
        if (v.empty()) return 0.0;
        double s = 0.0;
        for (double x : v) s += std::fabs(x);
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

// Cycles since seen, in buckets: 0, 1, 2, 3, 4-5 (5), 6-10 (10), more (99).
int ageBucket(int age) {
    return age <= 3 ? age : age <= 5 ? 5 : age <= 10 ? 10 : 99;
}

struct Report {
    Stat self_pos, body_dir, self_vel, ball_pos, ball_vel, players_pos, recovery;
    std::map<int, Stat> ball_by_age, players_by_age;  // by ageBucket()
    // Named players last seen 4-10 cycles ago (the 4-5 and 6-10 buckets): how well the tracker
    // carries them on (seen within the last few cycles is the sight's noise; longer, guesswork).
    Stat playersUnseen() const {
        Stat s;
        for (int bucket : {ageBucket(4), ageBucket(10)}) {
            if (const auto it = players_by_age.find(bucket); it != players_by_age.end()) {
                s.merge(it->second);
            }
        }
        return s;
    }
    // The body direction's error at each of our kicks in play_on, degrees: a kick's direction
    // is relative to the body, so the ball goes off by as much. Off: more than kKickBodyOff.
    static constexpr double kKickBodyOff = 2.0;
    Stat kick_body;
    long identified = 0, identity_total = 0;
    long cycles = 0;
    // Our kicks in play_on that the next player to reach the ball (someone else) took for
    // them: did the kicker know that opponent when he kicked? Known: a model opponent seen
    // in the last kFreshCycles within kMatch of him; stale: there, but older; missing: no
    // model opponent within kNearby. By the interceptor's distance from the ball then.
    static constexpr int kFreshCycles = 3;
    static constexpr double kNearby = 5.0;
    long kicks_kept = 0, kicks_lost = 0;
    long lost_known[3] = {0, 0, 0}, lost_stale[3] = {0, 0, 0}, lost_missing[3] = {0, 0, 0};
    // The same kicks by where they went: toward a direction (from the kicker to the player
    // who got the ball) in his view within the last kLookedCycles, or not looked at for longer
    // (against helios-base, one game: 12% of the first lost, 57% of the second).
    static constexpr int kLookedCycles = 5;
    long looked_kept = 0, looked_lost = 0, blind_kept = 0, blind_lost = 0;
    // Opponents on the ball (within kOnBall of it, the truth) by how far we are from the
    // ball (nearer than kNear, than kMid, or further), and how many of them the model had
    // nowhere near (within kMatch, seen in the last 3 cycles): what a player needs for
    // "whose ball" and cannot see from afar.
    static constexpr double kOnBall = 2.0, kMatch = 2.0, kNear = 10.0, kMid = 25.0;
    long on_ball[3] = {0, 0, 0}, on_ball_missed[3] = {0, 0, 0};
    // Which of the three distance bands `d` metres from the ball falls in.
    static int band(double d) { return d < kNear ? 0 : d < kMid ? 1 : 2; }
    long mate_on_ball[3] = {0, 0, 0}, mate_on_ball_missed[3] = {0, 0, 0};
    // The intercept table against one computed from the truth, by the same bands: the
    // decisions read "our fastest" (self or a teammate), "their fastest" and the lead between
    // them. Whose ball: ours with a lead of kLead or more, theirs with -kLead or less.
    static constexpr int kLead = 2;
    struct InterceptStats {
        Stat ours_err, theirs_err, lead_err;  // model minus truth, in cycles
        long n = 0, whose_agree = 0, ours_but_theirs = 0, theirs_but_ours = 0;
        long self_fastest_wrong = 0;  // the model's "I am our fastest" differs from the truth
        void merge(const InterceptStats& o) {
            ours_err.merge(o.ours_err);
            theirs_err.merge(o.theirs_err);
            lead_err.merge(o.lead_err);
            n += o.n;
            whose_agree += o.whose_agree;
            ours_but_theirs += o.ours_but_theirs;
            theirs_but_ours += o.theirs_but_ours;
            self_fastest_wrong += o.self_fastest_wrong;
        }
    } icpt[3];
    // The planner's picture whenever the model has the ball kickable for us (the cycles a
    // plan is made): chain::rootState's opponents against the true opponents within
    // kPictureRadius of the ball. Missing: no planned opponent within kMatch of him, plus
    // kPictureDrift a cycle since that one was seen (up to kDriftCycles); split by whether he
    // is in our view cone then. Ghost: a planned opponent (but the guessed goalie) with no
    // true one that near.
    static constexpr double kPictureRadius = 30.0, kPictureDrift = 0.5;
    static constexpr int kDriftCycles = 5;
    long picture_cycles = 0, picture_true = 0, picture_missing_in_view = 0, picture_missing_out = 0,
         picture_ghosts = 0;
    // The default search from that picture (no own-third margin, no hold penalty): the plans
    // that start with a pass, and those a true opponent gets to the ball's way first in (the
    // same reach model, its cycle of caution beyond our third included, every true opponent
    // fresh and of the type the planner assumes).
    long plan_passes = 0, plan_passes_cut = 0;
    double planCutShare() const {
        return plan_passes ? double(plan_passes_cut) / double(plan_passes) : 0.0;
    }
    long pictureMissing() const { return picture_missing_in_view + picture_missing_out; }
    double perPicture(long n) const {
        return picture_cycles ? double(n) / double(picture_cycles) : 0.0;
    }
    double kickBodyOffShare() const {
        if (kick_body.v.empty()) return 0.0;
        const auto off = std::count_if(kick_body.v.begin(), kick_body.v.end(),
                                       [](double e) { return e > kKickBodyOff; });
        return static_cast<double>(off) / static_cast<double>(kick_body.v.size());
    }
    void merge(const Report& o) {
        for (int i = 0; i < 3; ++i) {
            on_ball[i] += o.on_ball[i];
            on_ball_missed[i] += o.on_ball_missed[i];
            mate_on_ball[i] += o.mate_on_ball[i];
            mate_on_ball_missed[i] += o.mate_on_ball_missed[i];
            icpt[i].merge(o.icpt[i]);
            lost_known[i] += o.lost_known[i];
            lost_stale[i] += o.lost_stale[i];
            lost_missing[i] += o.lost_missing[i];
        }
        picture_cycles += o.picture_cycles;
        picture_true += o.picture_true;
        picture_missing_in_view += o.picture_missing_in_view;
        picture_missing_out += o.picture_missing_out;
        picture_ghosts += o.picture_ghosts;
        plan_passes += o.plan_passes;
        plan_passes_cut += o.plan_passes_cut;
        kicks_kept += o.kicks_kept;
        looked_kept += o.looked_kept;
        looked_lost += o.looked_lost;
        blind_kept += o.blind_kept;
        blind_lost += o.blind_lost;
        kicks_lost += o.kicks_lost;
        self_pos.merge(o.self_pos);
        kick_body.merge(o.kick_body);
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

// Self in the truth, or nullptr.
const FullStatePlayer* trueSelf(const WorldModel& wm, const FullStateMessage& truth) {
    for (const auto& p : truth.players) {
        if (p.side == wm.self().side && p.unum == wm.self().unum) return &p;
    }
    return nullptr;
}

// The model's body direction against the truth's, degrees.
double bodyError(const WorldModel& wm, const FullStatePlayer& me) {
    return std::fabs(AngleDeg::normalize(wm.self().body - wm.toTeamFrameDir(me.body)));
}

// A true player's type (the default when the server has not sent it).
const PlayerType& typeOf(const GameState& g, const FullStatePlayer& p) {
    const PlayerType* t = g.player_types.get(p.type);
    return t ? *t : *g.player_types.get(0);
}

// The truth's intercept table: every player exact (type and body included), the true ball.
// Returns our fastest (self or a teammate), their fastest and whether self is our fastest.
struct Fastest {
    int ours = 1000, theirs = 1000;
    bool self_first = false;
};

Fastest trueFastest(const WorldModel& wm, const FullStateMessage& truth, const FullStatePlayer& me,
                    InterceptTable& table) {
    const GameState& g = wm.game();
    std::vector<Interceptor> who;
    for (std::size_t i = 0; i < truth.players.size(); ++i) {
        const FullStatePlayer& tp = truth.players[i];
        Interceptor x;
        x.id = &tp == &me ? -1 : static_cast<int>(i);
        x.pos = wm.toTeamFrame({tp.x, tp.y});
        x.vel = wm.toTeamFrame({tp.vx, tp.vy});
        x.body = wm.toTeamFrameDir(tp.body);
        x.type = &typeOf(g, tp);
        x.control_radius = x.type->kickableArea(g.server_param);
        who.push_back(x);
    }
    table.compute(g.server_param, wm.toTeamFrame({truth.ball_x, truth.ball_y}),
                  wm.toTeamFrame({truth.ball_vx, truth.ball_vy}), who);
    const Side side = me.side;
    const auto* self = table.fastest([](int id) { return id == -1; });
    const auto* ours = table.fastest([&](int id) {
        return id == -1 || truth.players[static_cast<std::size_t>(id)].side == side;
    });
    const auto* theirs = table.fastest([&](int id) {
        return id >= 0 && truth.players[static_cast<std::size_t>(id)].side != side;
    });
    Fastest f;
    if (ours) f.ours = ours->cycle;
    if (theirs) f.theirs = theirs->cycle;
    f.self_first = self && ours && self->cycle <= ours->cycle;
    return f;
}

int whose(int ours, int theirs) {
    const int lead = theirs - ours;
    return lead >= Report::kLead ? 1 : lead <= -Report::kLead ? -1 : 0;
}

void measureIntercept(const WorldModel& wm, const FullStateMessage& truth,
                      const FullStatePlayer& me, Report::InterceptStats& st) {
    static InterceptTable table;
    const Fastest t = trueFastest(wm, truth, me, table);
    Fastest m;
    m.ours = wm.selfInterceptCycle();
    if (const auto* mate = wm.fastestTeammate()) m.ours = std::min(m.ours, mate->cycle);
    if (const auto* opp = wm.fastestOpponent()) m.theirs = opp->cycle;
    m.self_first = wm.selfInterceptCycle() <= m.ours;
    ++st.n;
    // Cap at the horizon so "nobody within it" compares as a number.
    const auto cap = [](int c) { return std::min(c, InterceptTable::kHorizon); };
    st.ours_err.add(cap(m.ours) - cap(t.ours));
    st.theirs_err.add(cap(m.theirs) - cap(t.theirs));
    st.lead_err.add((cap(m.theirs) - cap(m.ours)) - (cap(t.theirs) - cap(t.ours)));
    const int mw = whose(m.ours, m.theirs), tw = whose(t.ours, t.theirs);
    if (mw == tw) ++st.whose_agree;
    if (mw == 1 && tw == -1) ++st.ours_but_theirs;
    if (mw == -1 && tw == 1) ++st.theirs_but_ours;
    if (m.self_first != t.self_first) ++st.self_fastest_wrong;
}

// One of our kicks waiting for the next player to reach the ball.
struct PendingKick {
    int cycle = 0;
    std::vector<std::pair<Vector2D, int>> model_opponents;  // position, pos_count
    std::map<int, Vector2D> true_opponents;                 // by unum, team frame
    Vector2D ball;                                          // true, team frame
    Vector2D kicker;                                        // the model's self
    DirCounts dir_count;                                    // the kicker's, at the kick
    // Whether the direction from the kicker toward `to` was looked at lately.
    bool looked(const Vector2D& to) const {
        return dir_count.at((to - kicker).th().degree()) <= Report::kLookedCycles;
    }
};

// The next player other than the kicker within his kickable area of the true ball decides
// the kick. Returns true while it is still undecided.
bool settleKick(const WorldModel& wm, const FullStateMessage& truth, const PendingKick& k,
                Report& r) {
    if (truth.time > k.cycle + 60 || (truth.mode && *truth.mode != PlayMode::PlayOn)) {
        return false;  // out of play, or nobody for long: not a pass to judge
    }
    const GameState& g = wm.game();
    const Vector2D ball = wm.toTeamFrame({truth.ball_x, truth.ball_y});
    for (const auto& tp : truth.players) {
        if (wm.toTeamFrame({tp.x, tp.y}).dist(ball) > typeOf(g, tp).kickableArea(g.server_param)) {
            continue;
        }
        const bool looked = k.looked(wm.toTeamFrame({tp.x, tp.y}));
        if (tp.side == wm.self().side) {
            if (tp.unum != wm.self().unum) {
                ++r.kicks_kept;
                ++(looked ? r.looked_kept : r.blind_kept);
            }
            return false;  // a teammate's, or ours again (a dribble: not judged)
        }
        ++r.kicks_lost;
        ++(looked ? r.looked_lost : r.blind_lost);
        const auto it = k.true_opponents.find(tp.unum);
        if (it == k.true_opponents.end()) return false;
        const Vector2D then = it->second;
        double nearest = 1e9;
        int count = 1000;
        for (const auto& [pos, pc] : k.model_opponents) {
            const double d = pos.dist(then);
            if (d < nearest) {
                nearest = d;
                count = pc;
            }
        }
        const double from_ball = then.dist(k.ball);
        const int band = Report::band(from_ball);
        if (nearest > Report::kNearby) {
            ++r.lost_missing[band];
        } else if (nearest <= Report::kMatch && count <= Report::kFreshCycles) {
            ++r.lost_known[band];
        } else {
            ++r.lost_stale[band];
        }
        return false;
    }
    return true;
}

// The planner's opponents (chain::rootState) against the truth, at a cycle we plan.
void measurePicture(const WorldModel& wm, const FullStateMessage& truth, const Vector2D& true_ball,
                    Report& r) {
    const chain::State s = chain::rootState(wm);
    const auto near = [](const chain::Player& o, const Vector2D& at) {
        return o.pos.dist(at) <
               Report::kMatch + Report::kPictureDrift * std::min(o.pos_count, Report::kDriftCycles);
    };
    const auto guessed = [](const chain::Player& o) { return o.unum == 0 && o.goalie; };
    // The true opponents as the planner would take them: fresh, of the type it assumes.
    const PlayerType* assumed = chain::unknownOpponentType(wm.game());
    std::vector<chain::Player> opponents;
    for (const auto& tp : truth.players) {
        if (tp.side == wm.self().side) continue;
        const Vector2D at = wm.toTeamFrame({tp.x, tp.y});
        opponents.push_back({tp.unum, at, assumed, tp.goalie, 0, std::nullopt, {}});
        if (at.dist(true_ball) > Report::kPictureRadius) continue;
        ++r.picture_true;
        const bool planned = std::any_of(s.theirs.begin(), s.theirs.end(),
                                         [&](const auto& o) { return !guessed(o) && near(o, at); });
        if (planned) continue;
        ++(wm.inViewCone(at, 0.0) ? r.picture_missing_in_view : r.picture_missing_out);
    }
    for (const chain::Player& o : s.theirs) {
        if (guessed(o)) continue;
        if (std::none_of(opponents.begin(), opponents.end(),
                         [&](const chain::Player& t) { return near(o, t.pos); })) {
            ++r.picture_ghosts;
        }
    }
    ++r.picture_cycles;

    static const chain::ChainSearch search;
    const chain::Context ctx(wm.game().server_param);
    const auto plan = search.search(s, ctx);
    if (plan.path.empty()) return;
    const chain::Action& first = plan.path.front();
    if (!chain::sendsBall(first.kind) || first.kind == chain::Kind::Shoot) return;
    chain::State t = s;
    t.theirs = std::move(opponents);
    ++r.plan_passes;
    if (ctx.opponentReach(t, t.ball, first.target, first.first_speed, first.duration) <
        first.duration) {
        ++r.plan_passes_cut;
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
    std::optional<PendingKick> pending;
    std::vector<int> ball_seen_cycles;
    bool any_fullstate = false;
    for (const auto& e : *events) {
        if (e.kind == 's') {
            const auto commands = parsePlayerCommands(e.text);
            const bool kicked = std::any_of(commands.begin(), commands.end(), [](const auto& c) {
                return std::holds_alternative<KickCommand>(c);
            });
            if (kicked && truth && truth->time == wm.game().time.cycle &&
                wm.game().mode == PlayMode::PlayOn) {
                if (const FullStatePlayer* me = trueSelf(wm, *truth)) {
                    r.kick_body.add(bodyError(wm, *me));
                }
                PendingKick k;
                k.cycle = truth->time;
                k.ball = wm.toTeamFrame({truth->ball_x, truth->ball_y});
                k.kicker = wm.self().pos;
                k.dir_count = wm.dirCounts();
                for (const PlayerObject* o : wm.opponents()) {
                    k.model_opponents.emplace_back(o->pos, o->pos_count);
                }
                for (const auto& tp : truth->players) {
                    if (tp.side != wm.self().side) {
                        k.true_opponents[tp.unum] = wm.toTeamFrame({tp.x, tp.y});
                    }
                }
                pending = k;  // a later kick of ours replaces an undecided one
            }
            wm.onCommandsSent(commands);
            continue;
        }
        if (e.kind != 'r') continue;
        auto parsed = parsePlayerMessage(e.text);
        if (!parsed.ok()) continue;
        if (auto* fs = std::get_if<FullStateMessage>(&*parsed.value)) {
            truth = *fs;
            any_fullstate = true;
            if (pending && fs->time > pending->cycle && !settleKick(wm, *fs, *pending, r)) {
                pending.reset();
            }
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
        const FullStatePlayer* me = trueSelf(wm, *truth);
        if (!me) continue;
        const Vector2D true_self = wm.toTeamFrame({me->x, me->y});
        r.self_pos.add(self.pos.dist(true_self));
        r.body_dir.add(bodyError(wm, *me));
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
        const int band = Report::band(from_ball);
        for (const auto& tp : truth->players) {
            if (&tp == me) continue;
            const Vector2D at = wm.toTeamFrame({tp.x, tp.y});
            if (at.dist(true_ball) > Report::kOnBall) continue;
            const bool mate = tp.side == self.side;
            ++(mate ? r.mate_on_ball : r.on_ball)[band];
            const auto those = mate ? wm.teammates() : wm.opponents();
            const bool known = std::any_of(those.begin(), those.end(), [&](const PlayerObject* o) {
                return o->pos_count <= 3 && o->pos.dist(at) < Report::kMatch;
            });
            if (!known) ++(mate ? r.mate_on_ball_missed : r.on_ball_missed)[band];
        }
        measureIntercept(wm, *truth, *me, r.icpt[band]);
        if (wm.selfKickable()) measurePicture(wm, *truth, true_ball, r);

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
    std::printf("\nteammates on the ball the model missed, by our distance from it:");
    for (int i = 0; i < 3; ++i) {
        std::printf(" %s:%.3f(n=%ld)", band_names[i],
                    total.mate_on_ball[i]
                        ? double(total.mate_on_ball_missed[i]) / double(total.mate_on_ball[i])
                        : 0.0,
                    total.mate_on_ball[i]);
    }
    std::printf(
        "\nour kicks: %ld reached a teammate first, %ld an opponent; the opponent, by "
        "his distance from the ball at the kick, was to the kicker:",
        total.kicks_kept, total.kicks_lost);
    for (int i = 0; i < 3; ++i) {
        std::printf(" %s: known %ld stale %ld missing %ld;", band_names[i], total.lost_known[i],
                    total.lost_stale[i], total.lost_missing[i]);
    }
    std::printf(
        "\nthe same kicks by the direction the ball went (kicker to the player who got it): "
        "looked at within the last %d cycle(s): kept %ld lost %ld; not: kept %ld lost %ld",
        Report::kLookedCycles, total.looked_kept, total.looked_lost, total.blind_kept,
        total.blind_lost);
    std::printf(
        "\nthe planner's opponents while we have the ball (%ld cycles kickable): true "
        "ones within %.0f m of the ball %.2f a cycle, missing %.2f (%.2f in the view cone, %.2f "
        "outside it), ghosts %.2f; its plans that start with a pass %ld, cut out by a true "
        "opponent %.3f",
        total.picture_cycles, Report::kPictureRadius, total.perPicture(total.picture_true),
        total.perPicture(total.pictureMissing()), total.perPicture(total.picture_missing_in_view),
        total.perPicture(total.picture_missing_out), total.perPicture(total.picture_ghosts),
        total.plan_passes, total.planCutShare());
    std::printf(
        "\nintercept table against the truth's (cycles, model minus truth; whose ball at "
        "a lead of %d):\n",
        Report::kLead);
    for (int i = 0; i < 3; ++i) {
        const auto& st = total.icpt[i];
        if (st.n == 0) continue;
        const auto share = [&](long k) { return double(k) / double(st.n); };
        std::printf(
            "  %-6s n=%ld ours_err=%+.2f(|%.2f|) theirs_err=%+.2f(|%.2f|) lead_err=%+.2f "
            "whose_agree=%.3f ours_but_theirs=%.3f theirs_but_ours=%.3f self_first_wrong=%.3f\n",
            band_names[i], st.n, st.ours_err.mean(), st.ours_err.absMean(), st.theirs_err.mean(),
            st.theirs_err.absMean(), st.lead_err.mean(), share(st.whose_agree),
            share(st.ours_but_theirs), share(st.theirs_but_ours), share(st.self_fastest_wrong));
    }
    std::printf(
        "self_pos_mean=%.4f self_pos_p95=%.4f body_dir_mean=%.3f self_vel_mean=%.4f "
        "ball_pos_mean=%.4f ball_vel_mean=%.4f players_pos_mean=%.4f players_unseen_mean=%.4f "
        "identified=%.3f recovery_mean=%.4f whose_agree_near=%.3f theirs_err_near=%.2f "
        "kicks_kept=%ld kicks_lost=%ld kicks_lost_unseen=%ld kicks_blind_lost=%ld "
        "kicks_blind_kept=%ld kick_body_mean=%.3f kick_body_off=%.3f picture_missing=%.3f "
        "picture_missing_out=%.3f picture_ghosts=%.3f plan_passes_cut=%.3f cycles=%ld\n",
        total.self_pos.mean(), total.self_pos.p95(), total.body_dir.mean(), total.self_vel.mean(),
        total.ball_pos.mean(), total.ball_vel.mean(), total.players_pos.mean(),
        total.playersUnseen().mean(),
        total.identity_total ? double(total.identified) / double(total.identity_total) : 0.0,
        total.recovery.mean(),
        total.icpt[0].n ? double(total.icpt[0].whose_agree) / double(total.icpt[0].n) : 0.0,
        total.icpt[0].theirs_err.mean(), total.kicks_kept, total.kicks_lost,
        total.lost_missing[0] + total.lost_missing[1] + total.lost_missing[2] +
            total.lost_stale[0] + total.lost_stale[1] + total.lost_stale[2],
        total.blind_lost, total.blind_kept, total.kick_body.mean(), total.kickBodyOffShare(),
        total.perPicture(total.pictureMissing()), total.perPicture(total.picture_missing_out),
        total.perPicture(total.picture_ghosts), total.planCutShare(), total.cycles);
    return failures == 0 ? 0 : 1;
}
