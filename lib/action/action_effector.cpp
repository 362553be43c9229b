#include "action/action_effector.h"

#include <algorithm>
#include <cmath>

#include "action/action_context.h"
#include "physics/catch_model.h"
#include "physics/collision.h"
#include "physics/kick_model.h"
#include "physics/tackle_model.h"

namespace ss2d {

EffectPrediction predictEffect(const WorldModel& world,
                               const std::vector<PlayerCommand>& commands) {
    const ServerParam& sp = world.game().server_param;
    const PlayerType& type = selfPlayerType(world);
    const PlayerModel pm(sp, type);
    const KickModel km(sp, type);
    const BallModel& bm = km.ball();
    const PlayerState now = selfState(world);
    const BallState ball_now{world.ball().pos, world.ball().vel};
    const bool ball_known = world.ball().known();

    EffectPrediction out;
    out.self = pm.idle(now);
    Vector2D ball_accel;
    // The server runs one body command per cycle (the first counts), and none while a tackle
    // still freezes us (tackle_cycles; sense_body's tackle expires).
    bool body_done = world.self().tackle_expires > 0;
    double neck = now.neck;
    for (const PlayerCommand& c : commands) {
        if (const auto* tn = std::get_if<TurnNeckCommand>(&c)) {
            neck = pm.turnNeck(neck, tn->moment);
            continue;
        }
        if (body_done) continue;
        if (const auto* d = std::get_if<DashCommand>(&c)) {
            out.self = pm.dash(now, d->power, d->dir);
            body_done = true;
        } else if (const auto* t = std::get_if<TurnCommand>(&c)) {
            out.self = pm.turn(now, t->moment);
            out.turn = pm.effectiveTurn(t->moment, now.vel.r());
            body_done = true;
        } else if (const auto* k = std::get_if<KickCommand>(&c)) {
            body_done = true;
            if (ball_known && km.isKickable(now.pos, ball_now.pos)) {
                const double rate = km.kickRate(now.pos, now.body, ball_now.pos);
                ball_accel = km.accel(k->power, k->dir, now.body, rate);
                out.kicked = true;
            }
        } else if (const auto* tk = std::get_if<TackleCommand>(&c)) {
            body_done = true;
            const TackleModel tm(sp, type);
            const Vector2D rel = TackleModel::relativeBall(now.pos, now.body, ball_now.pos);
            if (ball_known && world.self().tackle_expires <= 0 &&
                tm.successProbability(rel) > 0.0) {
                ball_accel = tm.accel(tk->power_or_dir, now.body, rel);
                out.kicked = true;
            }
        } else if (const auto* ct = std::get_if<CatchCommand>(&c)) {
            body_done = true;
            const CatchModel cm(sp, type);
            if (ball_known && world.self().goalie && world.self().catch_ban <= 0 &&
                cm.inReliableArea(cm.catchFrame(now.pos, now.body, ct->dir, ball_now.pos))) {
                out.caught = true;
            }
        } else if (const auto* mv = std::get_if<MoveCommand>(&c)) {
            body_done = true;
            out.self = now;
            out.self.pos = Vector2D(mv->x, mv->y);
            out.self.vel = Vector2D();
        }
    }
    out.self.neck = neck;

    if (out.caught) {
        out.ball = {out.self.pos, Vector2D()};
        return out;
    }
    out.ball = ball_known ? bm.step(ball_now, ball_accel) : ball_now;
    if (ball_known && world.game().mode == PlayMode::PlayOn) {
        CollisionObject objs[2];
        objs[0] = {out.ball.pos, out.ball.vel, bm.size(), false};
        objs[1] = {out.self.pos, out.self.vel, pm.size(), false};
        resolveCollisions(objs, 2, true, true);
        if (objs[0].collided) {
            out.collided = true;
            out.ball = {objs[0].pos, objs[0].vel};
            out.self.pos = objs[1].pos;
            out.self.vel = objs[1].vel;
        }
    }
    return out;
}

EffectPrediction predictEffect(const WorldModel& world, const CommandBuffer& commands) {
    return predictEffect(world, parsePlayerCommands(commands.compose()));
}

EffectPrediction predictIdle(const WorldModel& world) {
    return predictEffect(world, std::vector<PlayerCommand>{});
}

}  // namespace ss2d
