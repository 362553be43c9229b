#include "action/dribble.h"

#include <algorithm>
#include <cmath>

#include "action/body_move.h"
#include "action/intercept.h"
#include "action/kick_skills.h"
#include "protocol/command.h"

namespace ss2d {

namespace {
// The ball at `ball_pos` t cycles from now stays in the field and no threat can have got to it.
bool ballFreeAt(const ActionContext& ctx, const Vector2D& ball_pos, int t) {
    if (!ServerParam::inPitch(ball_pos.x, ball_pos.y, 0.5)) return false;
    for (const Threat& th : ctx.threats()) {
        if (ball_pos.dist(th.pos) < th.radius + th.step * (t - 1)) return false;
    }
    return true;
}
}  // namespace

int Dribble::runAfter(const ActionContext& ctx, double collide) const {
    const PlayerModel& pm = ctx.player();
    const KickModel& km = ctx.kick();
    const BallModel& bm = ctx.ballModel();
    const PlayerState& s0 = ctx.self();
    const BallState& b0 = ctx.ball();
    // Only a ball already rolling our way, ahead of us: one we kicked for this run.
    const Vector2D body = Vector2D::polar2vector(1.0, s0.body);
    if (b0.vel.r() < kMinRollSpeed || b0.vel.innerProduct(body) < b0.vel.r() * 0.95) return 0;
    if ((b0.pos - s0.pos).innerProduct(body) <= 0.0) return 0;
    PlayerState s = s0;
    Vector2D ball_pos = b0.pos;
    Vector2D vel = b0.vel;
    for (int t = 1; t <= max_dashes; ++t) {
        const Vector2D self_before = s.pos;
        s = pm.dash(s, dash_power, 0.0);
        const Vector2D ball_step = vel;
        ball_pos += vel;
        vel *= bm.decay();
        if (ball_pos.dist(s.pos) < collide || !ballFreeAt(ctx, ball_pos, t)) return 0;
        // Met again still ahead of us, the ball no longer running away: the run is on.
        if (km.isKickable(s.pos, ball_pos) &&
            (ball_step - (s.pos - self_before)).innerProduct(body) <= 0.0 &&
            (ball_pos - s.pos).innerProduct(body) > pm.size()) {
            return t;
        }
    }
    return 0;
}

std::optional<DribblePlan> Dribble::plan(const ActionContext& ctx) const {
    if (!ctx.kickable()) return std::nullopt;
    const PlayerModel& pm = ctx.player();
    const KickModel& km = ctx.kick();
    const BallModel& bm = ctx.ballModel();
    const PlayerState& s0 = ctx.self();
    const BallState& b0 = ctx.ball();
    const Vector2D self1 = s0.pos + s0.vel;
    const double to_target = ((target - self1).th() - s0.body).degree();

    if (std::fabs(to_target) > dir_tolerance) {
        // Turn with the ball when it stays within reach of where we will be.
        const Vector2D ball1 = b0.pos + b0.vel;
        const double d1 = ball1.dist(self1);
        double margin = 1e3;
        for (const Threat& t : ctx.threats())
            margin = std::min(margin, ball1.dist(t.pos) - t.radius);
        if (d1 < ctx.kickableArea() - 0.15 && d1 > pm.size() + bm.size() && margin > 0.0) {
            DribblePlan p;
            p.kind = DribblePlan::Turn;
            p.moment = turnMomentFor(pm, s0, to_target);
            return p;
        }
        DribblePlan p;
        p.kind = DribblePlan::Hold;
        return p;
    }

    const double collide = pm.size() + bm.size() + 0.05;
    if (const int n = runAfter(ctx, collide); n > 0) {
        DribblePlan p;
        p.kind = DribblePlan::Dash;
        p.dashes = n;
        return p;
    }
    const double rate = ctx.kickRate();
    const double dist_target = self1.dist(target);
    for (int n = max_dashes; n >= 1; --n) {
        // Self: the kick cycle (no dash), then n dashes.
        std::vector<Vector2D> self_path{s0.pos};
        PlayerState s = pm.idle(s0);
        self_path.push_back(s.pos);
        for (int i = 0; i < n; ++i) {
            s = pm.dash(s, dash_power, 0.0);
            self_path.push_back(s.pos);
        }
        // Do not push the ball past the target.
        if (n > 1 && s.pos.dist(s0.pos) > dist_target + 1.0) continue;
        const Vector2D meet = s.pos + Vector2D::polar2vector(front, s.body);
        const double factor = bm.travelFactor(n + 1);
        const Vector2D u = (meet - b0.pos) / factor;
        const auto cmd = km.commandFor(b0.vel, u, s0.body, rate);
        if (!cmd) continue;
        // Along the way: no collision with self, nobody else gets it first.
        bool ok = true;
        Vector2D ball_pos = b0.pos;
        Vector2D vel = u;
        for (int t = 1; t <= n + 1 && ok; ++t) {
            ball_pos += vel;
            vel *= bm.decay();
            if (t <= n && ball_pos.dist(self_path[static_cast<std::size_t>(t)]) < collide)
                ok = false;
            if (!ballFreeAt(ctx, ball_pos, t)) ok = false;
        }
        // Met a few cycles late (a slow first dash, a noisy kick) it must still be in play: a
        // dribble toward the touchline had put it out, a kick-in for them (15 in 10 games from
        // midfield alone against helios-base).
        for (int t = 0; t < kLateCycles && ok; ++t) {
            ball_pos += vel;
            vel *= bm.decay();
            ok = ServerParam::inPitch(ball_pos.x, ball_pos.y);
        }
        if (!ok) continue;
        DribblePlan p;
        p.kind = DribblePlan::Kick;
        p.kick = *cmd;
        p.dashes = n;
        p.meet = meet;
        return p;
    }
    DribblePlan p;
    p.kind = DribblePlan::Hold;
    return p;
}

bool Dribble::execute(const WorldModel& world, CommandBuffer& commands) const {
    if (!world.ball().known()) return false;
    const ActionContext ctx(world);
    if (!ctx.kickable()) {
        InterceptOptions o;
        o.max_power = dash_power;
        return Intercept(o).execute(world, commands);
    }
    const auto p = plan(ctx);
    if (!p) return false;
    switch (p->kind) {
        case DribblePlan::Kick:
            sendKick(p->kick, commands);
            return true;
        case DribblePlan::Turn:
            commands.setBody(command::turn(p->moment));
            return true;
        case DribblePlan::Dash:
            commands.setBody(command::dash(dash_power));
            return true;
        case DribblePlan::Hold: {
            HoldBall hold;
            hold.table = table;
            hold.face = target;
            return hold.execute(world, commands);
        }
    }
    return false;
}

}  // namespace ss2d
