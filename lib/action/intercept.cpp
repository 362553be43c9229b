#include "action/intercept.h"

#include <cmath>

#include "action/action_context.h"
#include "protocol/command.h"

namespace ss2d {

std::vector<Vector2D> ballPath(const WorldModel& world) {
    const InterceptTable& table = world.intercept();
    std::vector<Vector2D> path;
    path.reserve(InterceptTable::kHorizon + 1);
    for (int k = 0; k <= InterceptTable::kHorizon; ++k) path.push_back(table.ballAt(k));
    return path;
}

InterceptPlan Intercept::plan(const PlayerModel& pm, const ServerParam& sp, const PlayerState& s,
                              const std::vector<Vector2D>& ball_path, double control) const {
    InterceptPlan out;
    if (ball_path.empty()) return out;
    const double reach = std::max(0.1, control - opt_.margin);
    if (s.pos.dist(ball_path[0]) <= control) {
        out.cycle = 0;
        out.point = ball_path[0];
        out.move.cycles = 0;
        return out;
    }
    GoToOptions go;
    go.tolerance = reach;
    go.max_power = opt_.max_power;
    go.stamina_floor = opt_.stamina_floor;
    for (std::size_t k = 1; k < ball_path.size(); ++k) {
        const Vector2D& b = ball_path[k];
        if (!ServerParam::inPitch(b.x, b.y, -3.0)) {
            break;
        }
        const int kk = static_cast<int>(k);
        // Quick bound: even running flat out from here we cannot be there in time.
        const double gap = s.pos.dist(b) - reach;
        if (gap > pm.speedMax() * kk + 1.0) continue;
        const GoToPoint go_to(b, go);
        const GoPlan p = go_to.plan(pm, sp, s, kk);
        if (p.cycles < 0 || p.cycles > kk) continue;
        out.cycle = kk;
        out.point = b;
        out.move = p;
        // Inertia alone takes us within reach of this point by cycle k: just wait for it.
        PlayerState idle = s;
        bool arrives = false;
        for (int c = 0; c < kk && !arrives; ++c) {
            idle = pm.idle(idle);
            arrives = idle.pos.dist(ball_path[static_cast<std::size_t>(c + 1)]) <= reach;
        }
        out.wait = arrives || p.first.kind == MoveStep::None || p.first.kind == MoveStep::Drift;
        return out;
    }
    return out;
}

InterceptPlan Intercept::plan(const WorldModel& world) const {
    const ActionContext ctx(world);
    double control = ctx.kickableArea();
    if (opt_.catch_area && world.self().goalie) {
        control = std::max(control, ctx.type().reliableCatchableArea(ctx.sp()));
    }
    return plan(ctx.player(), ctx.sp(), ctx.self(), ballPath(world), control);
}

bool Intercept::execute(const WorldModel& world, CommandBuffer& commands) const {
    if (!world.ball().known()) return false;
    const InterceptPlan p = plan(world);
    if (p.cycle <= 0) return false;
    if (p.wait) {
        // The ball comes to us: face it, so the next kick has a good rate and the view holds it.
        const Vector2D ball = world.ball().pos;
        if (!TurnToPoint{ball, 10.0}.execute(world, commands)) {
            commands.setBody(command::turn(0.0));
        }
        return true;
    }
    if (!sendMove(p.move.first, commands)) commands.setBody(command::turn(0.0));
    return true;
}

}  // namespace ss2d
