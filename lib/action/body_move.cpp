#include "action/body_move.h"

#include <algorithm>
#include <cmath>

#include "protocol/command.h"

namespace ss2d {

namespace {
constexpr double kStaminaMargin = 200.0;
}  // namespace

double turnMomentFor(const PlayerModel& pm, const PlayerState& s, double angle) {
    const double a = AngleDeg::normalize(angle);
    return pm.normalizeMoment(a * (1.0 + pm.inertiaMoment() * s.vel.r()));
}

bool TurnToAngle::execute(const WorldModel& world, CommandBuffer& commands) const {
    const ActionContext ctx(world);
    const double diff = (target - ctx.self().body).degree();
    if (std::fabs(diff) <= tolerance) return false;
    commands.setBody(command::turn(turnMomentFor(ctx.player(), ctx.self(), diff)));
    return true;
}

bool TurnToPoint::execute(const WorldModel& world, CommandBuffer& commands) const {
    const PlayerState s = selfState(world);
    const Vector2D from = s.pos + s.vel;
    if (from.dist2(point) < 1e-8) return false;
    return TurnToAngle{(point - from).th(), tolerance}.execute(world, commands);
}

PlayerState applyMove(const PlayerModel& pm, const PlayerState& s, const MoveStep& m) {
    switch (m.kind) {
        case MoveStep::Turn:
            return pm.turn(s, m.moment);
        case MoveStep::Dash:
            return pm.dash(s, m.power, m.dir);
        default:
            return pm.idle(s);
    }
}

bool sendMove(const MoveStep& m, CommandBuffer& commands) {
    switch (m.kind) {
        case MoveStep::Turn:
            commands.setBody(command::turn(m.moment));
            return true;
        case MoveStep::Dash:
            commands.setBody(command::dash(m.power, m.dir));
            return true;
        default:
            return false;
    }
}

double GoToPoint::powerCap(const PlayerModel& pm, const ServerParam& sp,
                           const PlayerState& s) const {
    const double floor = opt_.stamina_floor >= 0.0
                             ? opt_.stamina_floor
                             : sp.recover_dec_thr * sp.stamina_max + kStaminaMargin;
    double cap = opt_.max_power;
    // With the half's stamina capacity spent nothing comes back: the floor protected the
    // recovery, which no longer matters, so what is left is there to be used.
    const bool capacity_spent = sp.stamina_capacity >= 0.0 && s.capacity < sp.stamina_inc_max;
    if (floor > 0.0 && !capacity_spent && s.stamina - cap < floor) {
        // Spend no more than the recovery gives back each cycle.
        cap = std::min(cap, std::max(0.0, pm.stamina().sustainableNeed(s)));
    }
    return cap;
}

MoveStep GoToPoint::step(const PlayerModel& pm, const ServerParam& sp, const PlayerState& s,
                         GoStrategy strategy) const {
    MoveStep m;
    if (s.pos.dist(target_) <= opt_.tolerance) return m;
    const Vector2D rel = target_ - (s.pos + s.vel);
    const double dist = rel.r();
    if (dist <= opt_.tolerance) {
        m.kind = MoveStep::Drift;
        return m;
    }
    const double to_target = (rel.th() - s.body).degree();
    double dir = 0.0;
    if (strategy == GoStrategy::Omni) {
        dir = to_target;
    } else {
        const double facing = strategy == GoStrategy::Back ? 180.0 : 0.0;
        const double diff = AngleDeg::normalize(to_target - facing);
        if (std::fabs(diff) > kDashDirLimit) {
            m.kind = MoveStep::Turn;
            m.moment = turnMomentFor(pm, s, diff);
            return m;
        }
        dir = AngleDeg::normalize(facing + diff);
    }
    dir = pm.normalizeDashDir(dir);
    const Vector2D unit = Vector2D::polar2vector(1.0, s.body + AngleDeg(dir));
    const double along = rel.innerProduct(unit);
    if (along <= 0.0) {
        // Moving past it already: let the speed decay.
        m.kind = MoveStep::Drift;
        return m;
    }
    const double cap = powerCap(pm, sp, s);
    double power = cap;
    if (const auto p = pm.dashPowerFor(along, dir, s.effort)) power = std::min(*p, cap);
    if (power <= 0.0) {
        m.kind = MoveStep::Drift;
        return m;
    }
    m.kind = MoveStep::Dash;
    m.power = power;
    m.dir = dir;
    return m;
}

int GoToPoint::simulate(const PlayerModel& pm, const ServerParam& sp, const PlayerState& s0,
                        GoStrategy strategy, int max_cycles) const {
    PlayerState s = s0;
    int drifts = 0;
    for (int c = 0; c <= max_cycles; ++c) {
        const MoveStep m = step(pm, sp, s, strategy);
        if (m.kind == MoveStep::None) return c;
        // Drifting without end (no stamina, or nothing useful left to do) never arrives.
        if (m.kind == MoveStep::Drift && ++drifts > 3) return -1;
        s = applyMove(pm, s, m);
    }
    return -1;
}

GoPlan GoToPoint::plan(const PlayerModel& pm, const ServerParam& sp, const PlayerState& s,
                       int max_cycles) const {
    GoPlan best;
    best.first = step(pm, sp, s, GoStrategy::Forward);
    if (best.first.kind == MoveStep::None) {
        best.cycles = 0;
        return best;
    }
    const double dist = s.pos.dist(target_);
    const GoStrategy order[] = {GoStrategy::Forward, GoStrategy::Back, GoStrategy::Omni};
    for (GoStrategy g : order) {
        if (g == GoStrategy::Back && !opt_.back_dash) continue;
        if (g == GoStrategy::Omni && (!opt_.omni_dash || dist > opt_.omni_max_dist)) continue;
        const int limit = best.cycles >= 0 ? best.cycles - 1 : max_cycles;
        if (limit < 0) break;
        const int n = simulate(pm, sp, s, g, limit);
        if (n >= 0 && (best.cycles < 0 || n < best.cycles)) {
            best.cycles = n;
            best.strategy = g;
            best.first = step(pm, sp, s, g);
        }
    }
    return best;
}

bool GoToPoint::execute(const WorldModel& world, CommandBuffer& commands) const {
    const ActionContext ctx(world);
    const GoPlan p = plan(ctx.player(), ctx.sp(), ctx.self());
    return sendMove(p.first, commands);
}

}  // namespace ss2d
