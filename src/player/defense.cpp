#include "defense.h"

#include <algorithm>
#include <cmath>

#include "physics/ball_model.h"

namespace ss2d {

std::optional<BlockPlan> planBlock(const ServerParam& sp, const Vector2D& start, int start_cycle,
                                   const Vector2D& goal, const std::vector<Blocker>& blockers,
                                   int horizon, double dribble_speed) {
    const Vector2D to_goal = goal - start;
    if (to_goal.r() < 1e-6) return std::nullopt;
    const Vector2D dir = to_goal / to_goal.r();
    std::vector<DashDistanceTable> tables;
    tables.reserve(blockers.size());
    for (const Blocker& b : blockers) tables.push_back(b.type->dashDistanceTable(sp));
    for (int k = 0; k <= horizon; ++k) {
        const double along = std::min(to_goal.r(), dribble_speed * k);
        const Vector2D p = start + dir * along;
        const int arrival = start_cycle + k;
        std::optional<BlockPlan> best;
        for (std::size_t i = 0; i < blockers.size(); ++i) {
            const Blocker& b = blockers[i];
            const double dist = b.pos.dist(p) - b.type->kickableArea(sp);
            const int reach =
                dist <= 0.0 ? 0 : tables[i].cyclesToCover(dist) + (dist > 1.0 ? 1 : 0);
            // He must be there no later than the dribbler.
            if (reach > arrival) continue;
            if (!best || reach < best->cycle || (reach == best->cycle && b.unum < best->unum)) {
                best = BlockPlan{b.unum, p, reach};
            }
        }
        if (best) return best;
    }
    return std::nullopt;
}

std::vector<Blocker> fieldBlockers(const WorldModel& wm) {
    const GameState& g = wm.game();
    auto typeOf = [&](int id) {
        const PlayerType* t = g.player_types.get(id < 0 ? 0 : id);
        return t ? t : g.player_types.get(0);
    };
    std::vector<Blocker> out;
    if (!wm.self().goalie) out.push_back({wm.self().unum, wm.self().pos, typeOf(wm.self().type)});
    for (const PlayerObject* p : wm.teammates()) {
        if (p->goalie || p->unum == 0 || p->pos_count > 5) continue;
        out.push_back({p->unum, p->pos, typeOf(p->type)});
    }
    return out;
}

TackleChoice chooseTackleDirection(const ServerParam& sp, const Vector2D& ball,
                                   const Vector2D& ball_vel,
                                   const std::function<Vector2D(double)>& accel,
                                   const std::vector<Vector2D>& teammates,
                                   const std::vector<Vector2D>& opponents) {
    const BallModel bm(sp);
    // Cycles for a player to get within reach of p: a cycle to react, then ~1 m per cycle.
    auto reach = [](const Vector2D& from, const Vector2D& p) {
        return 1.0 + std::max(0.0, from.dist(p) - 1.0);
    };
    struct Outcome {
        int ours = -1, theirs = -1;  // first cycle one of ours, of theirs, gets it; -1: nobody
        Vector2D end;                // where the ball is when that happens, or goes out
        bool out = false;
    };
    auto follow = [&](const Vector2D& vel) {
        BallState b{ball, vel};
        Outcome o;
        o.end = b.pos;
        for (int k = 1; k <= kTackleLookahead; ++k) {
            b = bm.step(b);
            o.end = b.pos;
            if (!ServerParam::inPitch(b.pos.x, b.pos.y)) break;
            for (const Vector2D& m : teammates) {
                if (o.ours < 0 && reach(m, b.pos) <= k) o.ours = k;
            }
            for (const Vector2D& p : opponents) {
                if (o.theirs < 0 && reach(p, b.pos) - 1.0 <= k) o.theirs = k;  // a cycle of doubt
            }
            if (o.ours >= 0 || o.theirs >= 0) break;
        }
        o.out = !ServerParam::inPitch(o.end.x, o.end.y);
        return o;
    };
    // Over a touchline (or our goal line): theirs to restart. Past their goal line it is a
    // goal kick at worst.
    auto overOurLines = [](const Outcome& o) {
        return o.out && o.end.x <= ServerParam::PITCH_HALF_LENGTH;
    };
    TackleChoice best;
    double best_score = -1e9;
    for (int d = -180; d < 180; d += 10) {
        const Vector2D vel = bm.movedVelocity(ball_vel, accel(d));
        const Outcome o = follow(vel);
        const bool own_goal =
            o.end.x < -ServerParam::PITCH_HALF_LENGTH + 1.0 && std::fabs(o.end.y) < 10.0;
        const bool to_mate = !own_goal && o.ours >= 0 && (o.theirs < 0 || o.ours < o.theirs);
        double score;
        if (own_goal) {
            score = -1e6;
        } else if (o.out) {
            score = overOurLines(o) ? kTackleOutScore : 500.0;
        } else if (to_mate) {
            score = 1000.0 + o.end.x;
        } else {
            // Theirs either way: the later and the further from our goal, the better.
            score = (o.theirs < 0 ? kTackleLookahead : o.theirs) * 10.0 + 0.1 * o.end.x;
        }
        // The man we tackle kicks it as often as not in the same cycle, and the two kicks add
        // up: sent kTackleSpread off, would it go out over our lines? Then it is worth what
        // it is with that chance of an out.
        if (!o.out && !own_goal) {
            for (const double off : {-kTackleSpread, kTackleSpread}) {
                if (overOurLines(follow(vel.rotatedVector(AngleDeg(off))))) {
                    score = (1.0 - kTackleOutRisk) * score + kTackleOutRisk * kTackleOutScore;
                    break;
                }
            }
        }
        if (score > best_score) {
            best_score = score;
            best = TackleChoice{static_cast<double>(d), to_mate, o.end};
        }
    }
    return best;
}

std::vector<std::pair<int, int>> assignMarkers(const std::vector<MarkCandidate>& markers,
                                               const std::vector<Vector2D>& opponents) {
    const Vector2D goal(-ServerParam::PITCH_HALF_LENGTH, 0.0);
    std::vector<int> order(opponents.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return opponents[static_cast<std::size_t>(a)].dist(goal) <
               opponents[static_cast<std::size_t>(b)].dist(goal);
    });
    std::vector<bool> taken(markers.size(), false);
    std::vector<std::pair<int, int>> out;
    for (int oi : order) {
        const Vector2D& o = opponents[static_cast<std::size_t>(oi)];
        int best = -1;
        double best_d = 1e9;
        for (std::size_t m = 0; m < markers.size(); ++m) {
            const double d = markers[m].home.dist(o);
            if (taken[m] || d > markers[m].range || d >= best_d) continue;
            best = static_cast<int>(m);
            best_d = d;
        }
        if (best < 0) continue;
        taken[static_cast<std::size_t>(best)] = true;
        out.emplace_back(markers[static_cast<std::size_t>(best)].unum, oi);
    }
    return out;
}

Vector2D markPoint(const Vector2D& opp, const Vector2D& ball) {
    const Vector2D goal(-ServerParam::PITCH_HALF_LENGTH, 0.0);
    const Vector2D to_goal = goal - opp;
    const Vector2D to_ball = ball - opp;
    if (to_goal.r() < 1e-6) return opp;
    Vector2D dir = to_goal / to_goal.r() * 0.7;
    if (to_ball.r() > 1e-6) dir += to_ball / to_ball.r() * 0.3;
    if (dir.r() < 1e-6) dir = to_goal / to_goal.r();
    // Tight (1 m) when the ball is near and a pass to him is coming, looser (up to 3 m, still
    // first to a ball played behind him) when it is far.
    const double gap = std::clamp(0.1 * to_ball.r(), 1.0, 3.0);
    return opp + dir * (std::min(gap, 0.5 * to_goal.r()) / dir.r());
}

}  // namespace ss2d
