#include "chain_action/generators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "action/kick_skills.h"
#include "geom/angle_deg.h"

namespace ss2d::chain {

namespace {

constexpr int kNever = 1000;
constexpr double kMaxKickSpeed = 2.7;     // one strong kick, a little under ball_speed_max
constexpr double kMaxArrivalSpeed = 1.8;  // faster than this is hard to control
constexpr double kOneKickShare = 0.95;    // of one kick's best speed, what a plan counts on
constexpr double kDribbleSpeed = 0.8;     // m per cycle with the ball, kick and dashes
// Taken off a chain whose dribble turns first (Action::cost). Replanned at every touch, near
// ties between directions that each need a turn had the holder turning to and fro with the
// ball: a winger at their corner flag turned for 30 cycles and never kicked it.
constexpr double kDribbleTurnCost = 2.0;
// The ball reaches a lead or through pass's target this many cycles after the receiver could
// (a direct pass's: kDirectPassSlack). On time to the cycle, a receiver a cycle late sees the
// ball go past at 1.7 m/cycle and chases it from behind: in a game against helios-base his
// own estimate right after the kick was often 20-40 cycles against the 6-11 planned.
constexpr int kLeadPassSlack = 2;
constexpr int kDirectPassSlack = 1;
constexpr double kOwnAreaPassMargin = 3.0;  // no pass is received this close to our area
// Beyond our own third (from kPassCautionFromX up) every opponent is given kPassCaution cycles
// more to reach a pass's way: there a pass cut out is their counter. Against helios-base (40
// games) 1.1 goals against a game (1.54 before), their shots 2.4 (3.2) on seeds 41-44; with a
// cycle less instead, 4.0. In our third the first move has a margin of its own
// (firstMoveMargin()).
constexpr int kPassCaution = 1;
constexpr double kPassCautionFromX = -17.5;
// A pass received beyond kRiskyPassFromX that fails the rule above is still planned when no
// opponent gets to its way more than 2 cycles before the ball (his dash table, a turn first),
// at the chance of kRiskyPassChance[lead + 1], lead being how many cycles before it the
// earliest does (-1: a cycle after). The chances are what passes with that lead came to in
// 10 games of helios-base against itself and 20 of ours (true positions from the .rcg): lead
// -1 83%, 0 74%, 1 42%, 2 42% of helios-base's from beyond x = 30; into the area 57%, 62%,
// 40%, 35%. Into their area helios-base made 3.2 passes a game; we made 0.25 under the rule
// alone.
constexpr double kRiskyPassFromX = 30.0;
constexpr std::array<double, 4> kRiskyPassChance = {0.85, 0.7, 0.45, 0.4};
// A clear is planned only behind this x (the edge of our third).
constexpr double kClearMaxX = -ServerParam::PITCH_HALF_LENGTH / 3.0;
constexpr double kShotRange = 30.0;  // metres from the goal centre
constexpr int kShotReaction = 1;     // cycles before anyone reacts to a shot
// A shot's chance by the goalie's lead at its path (shotChance()): beyond 1 cycle late he
// is beaten kShotChanceClear of the time; 2 cycles early or more, no shot.
constexpr int kShotMinGoalieLead = -2;
constexpr double kShotChanceClear = 0.85;
constexpr std::array<double, 3> kShotChanceByLead = {0.12, 0.3, 0.6};  // lead -2, -1, 0
// A pass lane (+-15 degrees) from the holder not looked at for this many cycles on average
// (capped at 10 a direction): no pass longer than kBlindLaneMaxPass, and a shorter one (beyond
// kBlindLaneMinPass) is planned with kBlindLanePenalty cycles less margin.
constexpr double kBlindLaneCycles = 6.0;
constexpr double kBlindLaneMinPass = 6.0;
constexpr double kBlindLaneMaxPass = 10.0;
constexpr int kBlindLanePenalty = 2;
constexpr double kReportAheadX = 5.0;  // PassReport's "upfield of the ball"
// Self passes: the holder's dashes after the kick (the run's length), how far ahead of him
// the ball is met (the dribble skill's), and the cycles every opponent must be later.
constexpr std::array<int, 3> kSelfPassDashes = {8, 12, 16};
constexpr double kSelfPassFront = 0.6;
constexpr int kSelfPassMargin = 2;
constexpr double kSelfPassMaxAngle = 60.0;  // from straight upfield
// Crosses: from this far up, to a teammate within kCrossReceiverRange of their goal, aimed at
// him or kCrossStep from him, at these first speeds (fastest first); its way checked
// kCrossOverrun beyond the aim for up to kCrossMaxCycles; he gets there kCrossMargin cycles
// before any opponent.
constexpr double kCrossFromX = 30.0;
constexpr double kCrossReceiverRange = 25.0;
constexpr double kCrossStep = 3.0;
constexpr double kCrossMinLength = 5.0;
constexpr std::array<double, 3> kCrossSpeeds = {2.7, 2.3, 1.9};
constexpr double kCrossOverrun = 5.0;
constexpr int kCrossMaxCycles = 15;
constexpr int kCrossMargin = 1;

bool inField(const Vector2D& p, double margin = 1.0) {
    return ServerParam::inPitch(p.x, p.y, margin);
}

// Opponents close in on the ball while the holder keeps it (a hold). A pass, dribble, self
// pass or cross is kept only when no opponent gets to the ball anywhere on its way; its result
// leaves them where they are. Moving them on toward its end as well counted that danger twice
// (the ORE term then found them at the ball): against helios-base the planner held or went
// sideways, 18% of midfield dribbles went forward, the ball was in their third 8.9% of the
// time (20.7% with them left where they are; 20 games each).
std::vector<Player> advanceOpponents(const std::vector<Player>& theirs, const Vector2D& ball,
                                     int cycles) {
    std::vector<Player> out = theirs;
    for (Player& o : out) {
        const Vector2D to = ball - o.pos;
        const double step = std::min(0.6 * cycles, std::max(0.0, to.r() - 1.0));
        if (to.r() > 1e-6) o.pos += to * (step / to.r());
    }
    return out;
}

// Faster than what one kick from here gives (as far as the state knows it): a first kick
// must ready the ball, and pressed (one kick only) it cannot be played at all.
bool needsTwoKicks(const State& s, double v0, const Vector2D& to) {
    return (s.one_kick || s.kick_speed_known) && v0 > kOneKickShare * s.oneKickSpeedToward(to);
}

}  // namespace

double riskyPassChance(const State& s, const Context& ctx, const Vector2D& dir, double len,
                       const std::vector<Vector2D>& path, int delay) {
    const int caution = s.ball.x > kPassCautionFromX ? kPassCaution : 0;
    const int cycles = static_cast<int>(path.size());
    for (std::size_t i = 0; i < kRiskyPassChance.size(); ++i) {
        // opponentReach() with every opponent given i + caution cycles fewer: lead i - 1.
        const int lead = static_cast<int>(i);
        if (ctx.opponentReach(s, s.ball, dir, len, path, delay - lead - caution) > cycles) {
            return kRiskyPassChance[i];
        }
    }
    return 0.0;
}

std::string kindName(Kind k) {
    switch (k) {
        case Kind::Pass:
            return "pass";
        case Kind::LeadPass:
            return "lead_pass";
        case Kind::ThroughPass:
            return "through_pass";
        case Kind::Cross:
            return "cross";
        case Kind::Dribble:
            return "dribble";
        case Kind::SelfPass:
            return "self_pass";
        case Kind::Shoot:
            return "shoot";
        case Kind::Hold:
            return "hold";
        case Kind::Clear:
            return "clear";
    }
    return "?";
}

Context::Context(const ServerParam& sp) : sp_(sp), ball_(sp) {}

const DashDistanceTable& Context::dashTable(const PlayerType& type) const {
    // Built once per type and thread: the search asks thousands of times a cycle.
    // Consecutive asks are mostly for the same player: remember the last one.
    static thread_local std::map<const PlayerType*, DashDistanceTable> tables;
    static thread_local const PlayerType* last_type = nullptr;
    static thread_local const DashDistanceTable* last_table = nullptr;
    if (&type == last_type) return *last_table;
    auto it = tables.find(&type);
    if (it == tables.end()) it = tables.emplace(&type, type.dashDistanceTable(sp_)).first;
    last_type = &type;
    last_table = &it->second;
    return it->second;
}

double Context::reachRadius(const Player& p) const {
    double reach = p.type->kickableArea(sp_);
    // A goalie in his own penalty area can catch a little further.
    if (p.goalie && p.pos.x > ServerParam::PENALTY_AREA_X &&
        std::fabs(p.pos.y) < ServerParam::PENALTY_AREA_HALF_WIDTH) {
        reach = std::max(reach, p.type->reliableCatchableArea(sp_));
    }
    return reach;
}

int Context::reachCycles(const Player& p, const Vector2D& target) const {
    ++work_;
    if (!p.type) return kNever;
    const double dist = p.pos.dist(target) - reachRadius(p);
    if (dist <= 0.0) return 0;
    const int dashes = dashTable(*p.type).cyclesToCover(dist);
    if (dashes == DashDistanceTable::kNever) return kNever;
    return dashes + (dist > 1.0 ? 1 : 0);  // most of the time one turn first
}

double Context::dashDistance(const Player& p, int dashes) const {
    return p.type ? dashTable(*p.type).distanceAfter(dashes) : 0.0;
}

bool Context::reachesWithin(const Player& p, const Vector2D& target, int cycles) const {
    ++work_;
    if (!p.type || cycles < 0) return false;
    const double dist = p.pos.dist(target) - reachRadius(p);
    if (dist <= 0.0) return true;
    return dashTable(*p.type).covers(dist, cycles - (dist > 1.0 ? 1 : 0));
}

int Context::receiverCycles(const Player& p, const Vector2D& target) const {
    ++work_;
    const PlayerType* type = p.type;
    if (!type) return kNever;
    const Vector2D next = p.pos + p.vel;
    const double dist = next.dist(target) - type->kickableArea(sp_) * 0.7;
    if (dist <= 0.0) return 1;
    int turns = dist > 1.0 ? 1 : 0;
    if (p.body) {
        const double angle = std::fabs(((target - next).th() - AngleDeg(*p.body)).degree());
        const double speed = p.vel.r();
        const double first = type->effectiveTurn(sp_.maxmoment, speed);
        const double second = type->effectiveTurn(sp_.maxmoment, speed * type->player_decay);
        turns = angle <= 15.0 ? 0 : angle <= first ? 1 : angle <= first + second ? 2 : 3;
    }
    const int dashes = dashTable(*type).cyclesToCover(dist);
    if (dashes == DashDistanceTable::kNever) return kNever;
    return 1 + turns + dashes;
}

int Context::opponentReach(const State& s, const Vector2D& from, const Vector2D& to,
                           double first_speed, int steps, int delay) const {
    const Vector2D dir = (to - from).r() > 1e-9 ? (to - from) / (to - from).r() : Vector2D(1, 0);
    const double len = from.dist(to);
    return opponentReach(s, from, dir, len, ballPath(from, dir, len, first_speed, steps), delay);
}

int Context::opponentReach(const State& s, const Vector2D& from, const Vector2D& dir, double len,
                           const std::vector<Vector2D>& path, int delay) const {
    const int steps = static_cast<int>(path.size());
    const int reaction = -delay - (from.x > kPassCautionFromX ? kPassCaution : 0);
    int first = kNever;
    for (const Player& o : s.theirs) {
        // Far from the whole path: skip early (a player covers about 1 m per cycle).
        const Vector2D rel = o.pos - from;
        const double along = std::clamp(rel.innerProduct(dir), 0.0, len);
        const double off = (from + dir * along).dist(o.pos);
        if (off > (steps + delay) * 1.05 + 3.0) continue;
        first = pathReach(o, path, first, reaction, o.staleCredit());
    }
    return first;
}

std::vector<Vector2D> Context::ballPath(const Vector2D& from, const Vector2D& dir, double len,
                                        double first_speed, int steps) const {
    std::vector<Vector2D> path;
    path.reserve(static_cast<std::size_t>(std::max(steps, 0)));
    for (int k = 1; k <= steps; ++k) {
        path.push_back(from + dir * std::min(len, ball_.distanceAfter(first_speed, k)));
    }
    return path;
}

int Context::pathReach(const Player& o, const std::vector<Vector2D>& path, int limit, int reaction,
                       int credit) const {
    const int steps = static_cast<int>(path.size());
    for (int k = 1; k <= steps && k < limit; ++k) {
        if (reachesWithin(o, path[static_cast<std::size_t>(k - 1)], k - reaction + credit)) {
            return k;
        }
    }
    return limit;
}

void PassGenerator::generate(const State& s, const Context& ctx,
                             std::vector<Candidate>& out) const {
    const BallModel& ball = ctx.ball();
    PassReport& report = ctx.passTally();
    for (const Player& r : s.ours) {
        const bool ahead =
            s.time == 0 && r.unum != s.holder && !r.goalie && r.pos.x >= s.ball.x + kReportAheadX;
        report.ahead += ahead ? 1 : 0;
        // Never to our goalie: he may not catch it (back pass), and a ball he misses is a goal.
        if (r.unum == s.holder || r.goalie) continue;
        if (r.pos_count > 5) {
            report.stale += ahead ? 1 : 0;
            continue;
        }
        if (r.pos.x > s.offside_x && r.pos.x > s.ball.x) {  // offside
            report.offside += ahead ? 1 : 0;
            continue;
        }
        bool kept = false;
        bool tried = false;
        bool blind = false;
        struct Point {
            Vector2D pos;
            Kind kind;
        };
        std::vector<Point> points{{r.pos, Kind::Pass}};
        for (double ang : {-45.0, 0.0, 45.0}) {
            for (double d : {3.0, 6.0}) {
                points.push_back(
                    {r.pos + Vector2D::polar2vector(d, AngleDeg(ang)), Kind::LeadPass});
            }
        }
        points.push_back({r.pos + Vector2D(12.0, 0.0), Kind::ThroughPass});
        for (const Point& pt : points) {
            if (!inField(pt.pos, 2.0)) continue;
            // Nor in front of our goal: a ball lost there is a shot against us.
            if (ServerParam::inOurPenaltyArea(pt.pos.x, pt.pos.y, kOwnAreaPassMargin)) continue;
            const double dist = s.ball.dist(pt.pos);
            if (dist < 3.0 || dist > 40.0) continue;
            // Nor across our goal mouth: cut out there, it is a shot against us.
            if (ClearBall::crossesOurGoalMouth(s.ball, (pt.pos - s.ball).th(), dist)) continue;
            const int receiver = ctx.receiverCycles(r, pt.pos);
            // The fastest pass first: no sooner than the kick allows or the receiver arrives.
            const int fastest = ball.cyclesToTravel(kMaxKickSpeed, dist);
            if (fastest == BallModel::kNever) continue;
            const int slack = pt.kind == Kind::Pass ? kDirectPassSlack : kLeadPassSlack;
            const int first_n = std::max({receiver + slack, fastest, 1});
            for (int n = first_n; n <= first_n + 6; ++n) {
                const auto v0 = ball.firstSpeedFor(dist, n);
                if (!v0 || *v0 > kMaxKickSpeed) continue;
                // Faster than one kick gives: pressed, out of the question; else a first kick
                // readies the ball, a cycle lost.
                const bool two_kicks = needsTwoKicks(s, *v0, pt.pos);
                if (s.one_kick && two_kicks) continue;
                if (*v0 * ball.decayPow(n) > kMaxArrivalSpeed) continue;
                const int delay = two_kicks ? 1 : 0;
                // The ball's way, built once for the rule and for a risky pass's chance.
                const Vector2D dir = (pt.pos - s.ball) / dist;
                const std::vector<Vector2D> path = ctx.ballPath(s.ball, dir, dist, *v0, n);
                int opp = ctx.opponentReach(s, s.ball, dir, dist, path, delay);
                tried = true;
                const bool safe_as_seen = opp > n;
                bool lane_blind = false;
                if (s.time == 0 && s.view_known && dist > kBlindLaneMinPass &&
                    s.dir_unseen.meanAround((pt.pos - s.ball).th().degree(), 15.0) >=
                        kBlindLaneCycles) {
                    // Down a lane nobody has looked at lately stands, as often as not, a man
                    // we do not know: no long pass, a short one with less margin.
                    opp = dist > kBlindLaneMaxPass ? 0 : opp - kBlindLanePenalty;
                    lane_blind = true;
                }
                // Into their final zone a pass one of them may get to is still worth its
                // chance: lost there, it is far from our goal.
                double success = 1.0;
                if (opp <= n) {
                    success = !lane_blind && pt.pos.x > kRiskyPassFromX
                                  ? riskyPassChance(s, ctx, dir, dist, path, delay)
                                  : 0.0;
                    if (success <= 0.0) {
                        blind = blind || safe_as_seen;
                        break;  // slower passes only get worse
                    }
                    opp = n;  // contested: a margin of 0
                }
                kept = true;
                Candidate c;
                c.action = {pt.kind, s.holder, r.unum, pt.pos, *v0, n + 1 + delay, opp - n};
                c.action.success = success;
                c.result = s;
                c.result.ball = pt.pos;
                c.result.holder = r.unum;
                c.result.time = s.time + n + 1 + delay;
                c.result.offside_x = std::max(s.offside_x, pt.pos.x);
                for (Player& p : c.result.ours) {
                    if (p.unum == r.unum) p.pos = pt.pos;
                }
                out.push_back(std::move(c));
                break;
            }
        }
        if (ahead) {
            report.passes += kept ? 1 : 0;
            report.blind += !kept && blind ? 1 : 0;
            report.contested += tried && !kept && !blind ? 1 : 0;
            report.out_of_range += tried ? 0 : 1;
        }
    }
}

void DribbleGenerator::generate(const State& s, const Context& ctx,
                                std::vector<Candidate>& out) const {
    const Player* me = s.teammate(s.holder);
    if (!me) return;
    for (double ang = -120.0; ang <= 120.0; ang += 30.0) {
        // Facing away the dribble turns first (the skill keeps the ball meanwhile).
        const int turn =
            me->body && std::fabs((AngleDeg(ang) - AngleDeg(*me->body)).degree()) > 12.0 ? 1 : 0;
        // 3 m, or 6 m straight on. A longer dribble, or one that turns first, is planned
        // again between its kicks and seldom happens: against helios-base 1 in 30 of the 10 m
        // ones got to the target, and a quarter of them lost the ball.
        for (double len : {3.0, 6.0}) {
            if (len > 4.0 && turn) continue;
            const Vector2D target = s.ball + Vector2D::polar2vector(len, AngleDeg(ang));
            if (!inField(target, 1.5)) continue;
            const int n = turn + static_cast<int>(std::ceil(len / kDribbleSpeed));
            // The ball stays near the dribbler: an opponent who gets to a point of the way no
            // later than the dribbler takes it (the ball runs a little ahead of him).
            bool safe = true;
            int margin = kNever;
            for (int k = 1; k <= n && safe; ++k) {
                const double along = std::min(len, kDribbleSpeed * std::max(0, k - turn) + 1.0);
                const Vector2D b = s.ball + Vector2D::polar2vector(along, AngleDeg(ang));
                for (const Player& o : s.theirs) {
                    const int reach = ctx.reachCycles(o, b) - o.staleCredit();
                    if (reach <= k) {
                        safe = false;
                        break;
                    }
                    margin = std::min(margin, reach - k);
                }
            }
            if (!safe) continue;
            Candidate c;
            c.action = {Kind::Dribble, s.holder, s.holder, target, kDribbleSpeed, n, margin};
            c.action.cost = turn * kDribbleTurnCost;
            c.result = s;
            c.result.ball = target;
            c.result.time = s.time + n;
            for (Player& p : c.result.ours) {
                if (p.unum == s.holder) {
                    p.pos = target;
                    p.body = ang;
                    p.vel = Vector2D(0.0, 0.0);
                }
            }
            out.push_back(std::move(c));
        }
    }
}

void SelfPassGenerator::generate(const State& s, const Context& ctx,
                                 std::vector<Candidate>& out) const {
    const Player* me = s.teammate(s.holder);
    if (!me || !me->type || !me->body) return;
    const BallModel& ball = ctx.ball();
    // Straight on only: a turn first costs the cycles a run needs (one just received faces
    // the ball, and turning round takes two or three cycles, the ball stopped meanwhile).
    for (double diff : {-10.0, 0.0, 10.0}) {
        const double ang = AngleDeg::normalize(*me->body + diff);
        if (std::fabs(ang) > kSelfPassMaxAngle) continue;
        // Down a lane nobody has looked at lately stands, as often as not, a man we do not know.
        if (s.time == 0 && s.view_known && s.dir_unseen.meanAround(ang, 15.0) >= kBlindLaneCycles)
            continue;
        const Vector2D dir = Vector2D::polar2vector(1.0, AngleDeg(ang));
        for (int dashes : kSelfPassDashes) {
            // The kick cycle, then the dashes: the ball travels dashes + 1 cycles to meet him.
            const int travel = dashes + 1;
            const double len = ctx.dashDistance(*me, dashes) + kSelfPassFront;
            const Vector2D target = s.ball + dir * len;
            if (!inField(target, 3.0)) break;  // longer runs only get further out
            const auto v0 = ball.firstSpeedFor(len, travel);
            if (!v0 || *v0 > kMaxKickSpeed) continue;
            if (needsTwoKicks(s, *v0, target)) {
                continue;  // one kick must do it: a second would leave him standing
            }
            // Every opponent later than the ball at every point of its way, by the margin:
            // opponentReach() giving them kSelfPassMargin - 1 cycles more finds none.
            if (ctx.opponentReach(s, s.ball, target, *v0, travel, kSelfPassMargin - 1) <= travel)
                continue;
            Candidate c;
            // The margin is at least kSelfPassMargin; the search needs no more.
            c.action = {Kind::SelfPass, s.holder, s.holder, target, *v0, travel, kSelfPassMargin};
            c.result = s;
            c.result.ball = target;
            c.result.time = s.time + travel;
            for (Player& p : c.result.ours) {
                if (p.unum == s.holder) {
                    p.pos = target - dir * kSelfPassFront;
                    p.body = ang;
                    p.vel = Vector2D(0.0, 0.0);
                }
            }
            out.push_back(std::move(c));
        }
    }
}

void CrossGenerator::generate(const State& s, const Context& ctx,
                              std::vector<Candidate>& out) const {
    if (s.ball.x < kCrossFromX) return;
    const BallModel& ball = ctx.ball();
    const Vector2D goal(ServerParam::PITCH_HALF_LENGTH, 0.0);
    for (const Player& r : s.ours) {
        if (r.unum == s.holder || r.goalie || r.pos_count > 5) continue;
        if (r.pos.x > s.offside_x && r.pos.x > s.ball.x) continue;  // offside
        if (r.pos.dist(goal) > kCrossReceiverRange) continue;
        // At him, or a step toward the goal or back toward the ball.
        const Vector2D to_goal = (goal - r.pos).setLength(kCrossStep);
        const Vector2D to_ball = (s.ball - r.pos).setLength(kCrossStep);
        for (const Vector2D& aim : {r.pos, r.pos + to_goal, r.pos + to_ball}) {
            if (!inField(aim, 1.0)) continue;
            const double dist = s.ball.dist(aim);
            if (dist < kCrossMinLength) continue;
            const Vector2D dir = (aim - s.ball) / dist;
            for (double v0 : kCrossSpeeds) {
                const bool two_kicks = needsTwoKicks(s, v0, aim);
                if (s.one_kick && two_kicks) continue;
                const int delay = two_kicks ? 1 : 0;
                // Its way runs on past the aim: he may meet it a little beyond.
                const double len = dist + kCrossOverrun;
                const int steps = std::min(kCrossMaxCycles, ball.cyclesToTravel(v0, len));
                if (steps <= 0) continue;
                const std::vector<Vector2D> path = ctx.ballPath(s.ball, dir, len, v0, steps);
                const int opp = ctx.opponentReach(s, s.ball, dir, len, path, delay);
                const int recv = ctx.pathReach(r, path, std::min(opp, steps + 1), 1 - delay, 0);
                if (recv > steps || recv + kCrossMargin > opp) continue;
                const Vector2D meet = path[static_cast<std::size_t>(recv - 1)];
                if (!inField(meet, 1.0)) continue;
                const int cycles = recv + 1 + delay;
                Candidate c;
                c.action = {Kind::Cross, s.holder, r.unum, meet, v0, cycles, opp - recv};
                c.result = s;
                c.result.ball = meet;
                c.result.holder = r.unum;
                c.result.time = s.time + cycles;
                c.result.offside_x = std::max(s.offside_x, meet.x);
                for (Player& p : c.result.ours) {
                    if (p.unum == r.unum) {
                        p.pos = meet;
                        p.vel = Vector2D(0.0, 0.0);
                    }
                }
                out.push_back(std::move(c));
                break;  // the fastest cross that works
            }
        }
    }
}

double shotChance(int goalie_lead) {
    if (goalie_lead < kShotMinGoalieLead) return 0.0;
    if (goalie_lead > 0) return kShotChanceClear;
    return kShotChanceByLead[static_cast<std::size_t>(goalie_lead - kShotMinGoalieLead)];
}

void ShootGenerator::generate(const State& s, const Context& ctx,
                              std::vector<Candidate>& out) const {
    const Vector2D goal(ServerParam::PITCH_HALF_LENGTH, 0.0);
    if (s.ball.dist(goal) > kShotRange) return;
    const double half = ctx.sp().goal_width * 0.5 - 0.7;
    const BallModel& ball = ctx.ball();
    for (double y = -half; y <= half + 1e-9; y += half / 3.0) {
        // On the line: a point behind it, from near the byline, is reached across the line
        // outside the posts.
        const Vector2D target(ServerParam::PITCH_HALF_LENGTH, y);
        const double dist = s.ball.dist(target);
        // Pressed, the shot is what one kick gives.
        const double speed =
            s.one_kick ? std::min(kMaxKickSpeed + 0.3, kOneKickShare * s.oneKickSpeedToward(target))
                       : kMaxKickSpeed + 0.3;
        const int n = ball.cyclesToTravel(speed, dist);
        if (n == BallModel::kNever) continue;
        // Not opponentReach()'s pass rule: they see a shot a cycle after the kick at the
        // earliest (kShotReaction). Without that cycle no shot was found beyond 14 m.
        // A field player who gets to the ball's path blocks the shot; the goalie's lead (the
        // cycles he is late at the point of the path he gets to soonest, < 0: early) gives
        // its chance.
        const std::vector<Vector2D> path =
            ctx.ballPath(s.ball, (target - s.ball) / dist, dist, speed, n);
        int field = kNever;
        int goalie_lead = kNever;
        for (const Player& o : s.theirs) {
            if (!o.goalie) {
                field = ctx.pathReach(o, path, field, kShotReaction, o.staleCredit());
                continue;
            }
            for (int k = 1; k <= n; ++k) {
                const int late = ctx.reachCycles(o, path[static_cast<std::size_t>(k - 1)]) +
                                 kShotReaction - o.staleCredit() - k;
                goalie_lead = std::min(goalie_lead, late);
            }
        }
        const double chance = shotChance(goalie_lead);
        if (field <= n || chance <= 0.0) continue;
        Candidate c;
        c.action = {Kind::Shoot, s.holder, 0, target, speed, n, std::min(field - n, goalie_lead)};
        c.action.success = chance;
        c.result = s;
        c.result.ball = target;
        c.result.holder = 0;
        c.result.time = s.time + n;
        out.push_back(std::move(c));
    }
}

void HoldGenerator::generate(const State& s, const Context&, std::vector<Candidate>& out) const {
    Candidate c;
    c.action = {Kind::Hold, s.holder, s.holder, s.ball, 0.0, 1, 0};
    c.result = s;
    c.result.time = s.time + 1;
    c.result.theirs = advanceOpponents(s.theirs, s.ball, 1);
    out.push_back(std::move(c));
}

void ClearGenerator::generate(const State& s, const Context& ctx,
                              std::vector<Candidate>& out) const {
    // Only from our own third, and only under pressure (an opponent gets to the ball within
    // two cycles). Beyond it the clear (a loose ball 35 m on) outscored a hold whenever no
    // pass was safe, and against helios-base it lost the ball two times in three: a clear
    // decided in midfield was followed by a goal against 3.8% of the time, a midfield pass
    // or dribble 1%. Without those clears (60 games, seeds 41-52) 0.67 goals for and 1.15
    // against a game, with them 0.60 and 1.30 (within the noise); balls lost 70.5 a game
    // (74.4), forward passes completed 41.7 (36.5).
    if (s.ball.x > kClearMaxX) return;
    bool pressed = false;
    for (const Player& o : s.theirs) pressed = pressed || ctx.reachCycles(o, s.ball) <= 2;
    if (!pressed) return;
    for (double ang : {-50.0, -25.0, 0.0, 25.0, 50.0}) {
        Vector2D target = s.ball + Vector2D::polar2vector(35.0, AngleDeg(ang));
        target.x = std::clamp(target.x, -50.0, 50.0);
        target.y = std::clamp(target.y, -32.0, 32.0);
        Candidate c;
        c.action = {Kind::Clear, s.holder, 0, target, kMaxKickSpeed, 20, 0};
        c.result = s;
        c.result.ball = target;
        c.result.holder = 0;
        c.result.time = s.time + 20;
        out.push_back(std::move(c));
    }
}

namespace {
// The registry: add a generator here to make it selectable by name (--chain-generators).
std::unique_ptr<Generator> makeGenerator(const std::string& name) {
    if (name == "pass") return std::make_unique<PassGenerator>();
    if (name == "dribble") return std::make_unique<DribbleGenerator>();
    if (name == "self_pass") return std::make_unique<SelfPassGenerator>();
    if (name == "cross") return std::make_unique<CrossGenerator>();
    if (name == "shoot") return std::make_unique<ShootGenerator>();
    if (name == "hold") return std::make_unique<HoldGenerator>();
    if (name == "clear") return std::make_unique<ClearGenerator>();
    return nullptr;
}
}  // namespace

std::vector<std::string> generatorNames() {
    return {"pass", "dribble", "self_pass", "cross", "shoot", "hold", "clear"};
}

std::vector<std::string> defaultGeneratorNames() {
    // Not the self pass: against helios-base it changed nothing (19 games, 1.84 goals against
    // a game, 1.80 without), and it is chosen about a dozen times a game. Nor the cross: we
    // seldom get the ball past x = 30 (8% of the play is in their third), so it is chosen a
    // few times a game; with it 0.1 goals for and 2.1 against a game over 10 games, 0 and
    // 1.6 without (seeds 41, 42).
    return {"pass", "dribble", "shoot", "hold", "clear"};
}

std::optional<std::vector<std::unique_ptr<Generator>>> makeGenerators(
    const std::vector<std::string>& names, std::string* unknown) {
    std::vector<std::unique_ptr<Generator>> out;
    for (const std::string& n : names) {
        auto g = makeGenerator(n);
        if (!g) {
            if (unknown) *unknown = n;
            return std::nullopt;
        }
        out.push_back(std::move(g));
    }
    return out;
}

std::vector<std::unique_ptr<Generator>> defaultGenerators() {
    return std::move(*makeGenerators(defaultGeneratorNames(), nullptr));
}

}  // namespace ss2d::chain
