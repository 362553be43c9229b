#include "action/kick_table.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

namespace {

constexpr double kReachEps = 1e-6;

// Margin of a ball position to every threat; `cycles` since now (his reach grows).
double threatMargin(const std::vector<Threat>& threats, const Vector2D& p, int cycles) {
    double m = 1e3;
    for (const Threat& t : threats) {
        m = std::min(m, p.dist(t.pos) - t.radius - t.step * std::max(0, cycles - 1));
    }
    return m;
}

bool inPitch(const Vector2D& p) {
    return ServerParam::inPitch(p.x, p.y);
}

}  // namespace

KickTable::KickTable(const ServerParam& sp, const PlayerType& type, Config config)
    : kick_(sp, type),
      ball_(sp),
      player_decay_(type.player_decay),
      type_id_(type.id),
      cfg_(config) {
    const double inner = type.player_size + sp.ball_size + cfg_.inner_margin;
    const double outer = type.kickableArea(sp) - cfg_.outer_margin;
    std::vector<double> rings;
    if (outer <= inner) {
        rings.push_back(0.5 * (inner + outer));
    } else {
        for (double r = inner; r < outer - 1e-9; r += cfg_.ring_step) rings.push_back(r);
        rings.push_back(outer);
    }
    const int n = std::max(4, cfg_.angle_steps);
    for (double r : rings) {
        for (int i = 0; i < n; ++i) {
            const AngleDeg a(-180.0 + 360.0 * i / n);
            KickGridState s;
            s.rel = Vector2D::polar2vector(r, a);
            s.dist = r;
            s.rate = kick_.kickRate(r, a.degree());
            s.accel_max = kick_.maxAccel(s.rate);
            states_.push_back(s);
        }
    }
}

bool KickTable::oneKickReaches(const Vector2D& self_pos, AngleDeg body, const Vector2D& ball_pos,
                               const Vector2D& ball_vel, const Vector2D& target_vel) const {
    if (!kick_.isKickable(self_pos, ball_pos)) return false;
    const double rate = kick_.kickRate(self_pos, body, ball_pos);
    return kick_.commandFor(ball_vel, target_vel, body, rate).has_value();
}

std::optional<KickSequence> KickTable::search(const KickRequest& q) const {
    if (!kick_.isKickable(q.self_pos, q.ball_pos) || !q.ball_vel.isValid()) return std::nullopt;
    const double speed = std::clamp(q.speed, 0.0, ball_.speedMax());
    const Vector2D target = Vector2D::polar2vector(speed, q.dir);
    const double rate0 = kick_.kickRate(q.self_pos, q.body, q.ball_pos);
    const double amax0 = kick_.maxAccel(rate0);
    const double smax = ball_.speedMax();
    const double bdecay = ball_.decay();

    auto reachable = [&](const Vector2D& vel, const Vector2D& u, double amax) {
        return u.r2() <= (smax + kReachEps) * (smax + kReachEps) &&
               (u - vel).r2() <= (amax + kReachEps) * (amax + kReachEps);
    };
    auto noise = [&](double power, double dist, const Vector2D& rel_dir_src, double ball_speed) {
        return kick_.noiseMax(power, dist, rel_dir_src.th().degree(), ball_speed);
    };
    auto solution = [&](const Vector2D& u) {
        return kick_.commandFor(q.ball_vel, u, q.body, rate0).value_or(KickSolution{});
    };

    // Fallback bookkeeping: the fastest sequence toward dir per number of kicks.
    struct Best {
        double speed = -1.0;
        double cost = 1e9;
        Vector2D u1;
        std::vector<Vector2D> via;
        double safety = 1e3;
    };
    Best best_speed[4];

    // ---- One kick. ----
    if (reachable(q.ball_vel, target, amax0)) {
        KickSequence s;
        s.kicks = 1;
        s.reached = true;
        s.speed = speed;
        s.first = solution(target);
        return s;
    }
    if (const auto s1 = kick_.maxSpeedToward(q.ball_vel, q.dir, rate0)) {
        best_speed[1].speed = *s1;
        best_speed[1].u1 = Vector2D::polar2vector(std::max(0.0, *s1 - 1e-6), q.dir);
    }
    if (q.max_kicks < 2) {
        if (best_speed[1].speed < 0.0) return std::nullopt;
        KickSequence s;
        s.kicks = 1;
        s.speed = best_speed[1].speed;
        s.first = solution(best_speed[1].u1);
        return s;
    }

    // ---- Positions reachable by the first kick (around self next cycle). ----
    const Vector2D self1 = q.self_pos + q.self_vel;
    const Vector2D self2 = self1 + q.self_vel * player_decay_;
    struct First {
        std::size_t state;
        Vector2D pos, u1, vel;  // ball position next cycle, first moved velocity, reported vel
        double margin;
        double cost;  // noise of the first kick
    };
    // The grid turned with the body, once per search.
    std::vector<Vector2D> offsets(states_.size());
    const double c = q.body.cos(), sn = q.body.sin();
    for (std::size_t i = 0; i < states_.size(); ++i) {
        const Vector2D& r = states_[i].rel;
        offsets[i] = Vector2D(r.x * c - r.y * sn, r.x * sn + r.y * c);
    }
    std::vector<First> firsts;
    firsts.reserve(states_.size());
    for (std::size_t i = 0; i < states_.size(); ++i) {
        const Vector2D p = self1 + offsets[i];
        const Vector2D u1 = p - q.ball_pos;
        if (!reachable(q.ball_vel, u1, amax0) || !inPitch(p)) continue;
        const double margin = threatMargin(q.threats, p, 1);
        if (margin <= 0.0) continue;
        const double power = std::min(kick_.maxPower(), (u1 - q.ball_vel).r() / rate0);
        const Vector2D rel0 = (q.ball_pos - q.self_pos).rotatedVector(-q.body);
        firsts.push_back(
            {i, p, u1, u1 * bdecay, margin, noise(power, rel0.r(), rel0, q.ball_vel.r())});
    }

    // ---- Two kicks. ----
    {
        double best_cost = 1e9;
        const First* pick = nullptr;
        for (const First& f : firsts) {
            const KickGridState& g = states_[f.state];
            const double amax = g.accel_max;
            if (reachable(f.vel, target, amax)) {
                const double power = std::min(kick_.maxPower(), (target - f.vel).r() / g.rate);
                const double cost = f.cost + noise(power, g.dist, g.rel, f.vel.r()) -
                                    0.05 * std::min(f.margin, 3.0);
                if (cost < best_cost) {
                    best_cost = cost;
                    pick = &f;
                }
            } else if (const auto sp = kick_.maxSpeedToward(f.vel, q.dir, g.rate)) {
                if (*sp > best_speed[2].speed + 1e-9) {
                    best_speed[2] = {*sp, f.cost, f.u1, {f.pos}, f.margin};
                }
            }
        }
        if (pick) {
            KickSequence s;
            s.kicks = 2;
            s.reached = true;
            s.speed = speed;
            s.first = solution(pick->u1);
            s.via = {pick->pos};
            s.safety = pick->margin;
            return s;
        }
    }

    // ---- Three kicks. ----
    if (q.max_kicks >= 3) {
        double best_cost = 1e9;
        KickSequence pick;
        for (const First& f : firsts) {
            const double amax1 = states_[f.state].accel_max;
            for (std::size_t m = 0; m < states_.size(); ++m) {
                const KickGridState& g = states_[m];
                const Vector2D p2 = self2 + offsets[m];
                const Vector2D u2 = p2 - f.pos;
                if (!reachable(f.vel, u2, amax1)) continue;
                const Vector2D v2 = u2 * bdecay;
                const double amax2 = g.accel_max;
                const bool ok = reachable(v2, target, amax2);
                // Unreached: only a candidate if it could beat the fastest so far.
                if (!ok && (best_speed[3].speed >= speed ||
                            std::sqrt(v2.r2()) + amax2 <= best_speed[3].speed)) {
                    continue;
                }
                if (!inPitch(p2)) continue;
                const double margin = std::min(f.margin, threatMargin(q.threats, p2, 2));
                if (margin <= 0.0) continue;
                if (ok) {
                    const double power = std::min(kick_.maxPower(), (target - v2).r() / g.rate);
                    const double cost =
                        f.cost + noise(power, g.dist, g.rel, v2.r()) - 0.05 * std::min(margin, 3.0);
                    if (cost < best_cost) {
                        best_cost = cost;
                        pick.kicks = 3;
                        pick.reached = true;
                        pick.speed = speed;
                        pick.first = solution(f.u1);
                        pick.via = {f.pos, p2};
                        pick.safety = margin;
                    }
                } else if (const auto sp = kick_.maxSpeedToward(v2, q.dir, g.rate)) {
                    if (*sp > best_speed[3].speed + 1e-9) {
                        best_speed[3] = {*sp, f.cost, f.u1, {f.pos, p2}, margin};
                    }
                }
            }
        }
        if (pick.kicks == 3) return pick;
    }

    // ---- Nothing reaches it: the fastest, preferring fewer kicks. ----
    int n_best = 0;
    for (int n = 1; n <= std::min(3, q.max_kicks); ++n) {
        if (best_speed[n].speed < 0.0) continue;
        if (n_best == 0 || best_speed[n].speed > best_speed[n_best].speed + cfg_.extra_kick_gain) {
            n_best = n;
        }
    }
    if (n_best == 0) return std::nullopt;
    KickSequence s;
    s.kicks = n_best;
    s.speed = best_speed[n_best].speed;
    s.first = solution(best_speed[n_best].u1);
    s.via = best_speed[n_best].via;
    s.safety = best_speed[n_best].safety;
    return s;
}

KickRequest makeKickRequest(const ActionContext& ctx, AngleDeg dir, double speed, int max_kicks) {
    KickRequest q;
    q.self_pos = ctx.self().pos;
    q.self_vel = ctx.self().vel;
    q.body = ctx.self().body;
    q.ball_pos = ctx.ball().pos;
    q.ball_vel = ctx.ball().vel;
    q.dir = dir;
    q.speed = speed;
    q.max_kicks = max_kicks;
    q.threats = ctx.threats();
    return q;
}

}  // namespace ss2d
