#include "action/tackle_goalie.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "action/action_context.h"
#include "action/body_move.h"
#include "physics/catch_model.h"
#include "physics/tackle_model.h"
#include "protocol/command.h"

namespace ss2d {

double TackleToward::probability(const WorldModel& world) {
    if (!world.ball().known() || world.self().tackle_expires > 0) return 0.0;
    const TackleModel tm(world.game().server_param, selfPlayerType(world));
    return tm.successProbability(world.self().pos, AngleDeg(world.self().body), world.ball().pos);
}

bool TackleToward::execute(const WorldModel& world, CommandBuffer& commands) const {
    if (probability(world) < min_probability) return false;
    const double rel = (dir - AngleDeg(world.self().body)).degree();
    commands.setBody(command::tackle(rel, foul ? std::optional<bool>(true) : std::nullopt));
    return true;
}

bool GoalieCatch::execute(const WorldModel& world, CommandBuffer& commands) const {
    const SelfObject& self = world.self();
    const BallObject& ball = world.ball();
    if (!self.goalie || self.catch_ban > 0 || !ball.known()) return false;
    if (world.game().mode != PlayMode::PlayOn) return false;
    if (!ServerParam::inOurPenaltyArea(ball.pos.x, ball.pos.y)) return false;
    const CatchModel cm(world.game().server_param, selfPlayerType(world));
    const AngleDeg body(self.body);
    const double dir = cm.dirToward(self.pos, body, ball.pos);
    if (cm.probability(self.pos, body, dir, ball.pos) < min_probability) return false;
    commands.setBody(command::catchBall(dir));
    return true;
}

Vector2D GoalieMove::guardPoint(const Vector2D& ball, double depth, double goal_half_width) {
    const Vector2D goal(-ServerParam::PITCH_HALF_LENGTH, 0.0);
    const Vector2D to_ball = ball - goal;
    const double d = to_ball.r();
    if (d < 1e-6) return goal + Vector2D(1.0, 0.0);
    // Closer to the line when the ball is near: the angle to cover is wide anyway.
    const double out = std::min(depth, 0.5 * d);
    // On the bisector of the angle the posts make at the ball (for a wide ball it lies nearer
    // the near post than the line to the goal centre does), `out` from the goal centre.
    const Vector2D p1 = goal + Vector2D(0.0, -goal_half_width);
    const Vector2D p2 = goal + Vector2D(0.0, goal_half_width);
    Vector2D u = (p1 - ball) / std::max(1e-9, (p1 - ball).r()) +
                 (p2 - ball) / std::max(1e-9, (p2 - ball).r());
    if (u.r() < 1e-9) u = goal - ball;
    u /= u.r();
    // |ball + t u - goal| = out: the entry point of the ray into that circle.
    const Vector2D f = ball - goal;
    const double bq = f.innerProduct(u), cq = f.r2() - out * out;
    const double disc = bq * bq - cq;
    Vector2D p = disc >= 0.0 ? ball + u * (-bq - std::sqrt(disc)) : goal + to_ball * (out / d);
    p.x = std::max(p.x, -ServerParam::PITCH_HALF_LENGTH + 0.5);
    return p;
}

bool GoalieMove::execute(const WorldModel& world, CommandBuffer& commands) const {
    if (!world.ball().known()) return false;
    const Vector2D target =
        guardPoint(world.ball().pos, depth, 0.5 * world.game().server_param.goal_width);
    GoToOptions o;
    o.tolerance = tolerance;
    o.max_power = max_power;
    o.back_dash = true;
    if (GoToPoint(target, o).execute(world, commands)) return true;
    // In place: the body square to the ball's line, so a shot either side is a full forward
    // or back dash away, not a side dash at side_dash_rate (the neck keeps the ball in view).
    const AngleDeg to_ball = (world.ball().pos - world.self().pos).th();
    const AngleDeg body(world.self().body);
    const AngleDeg a = to_ball + 90.0, b = to_ball - 90.0;
    const AngleDeg face = std::fabs((a - body).degree()) <= std::fabs((b - body).degree()) ? a : b;
    return TurnToAngle{face, 15.0}.execute(world, commands);
}

std::optional<GoalieSave::Plan> GoalieSave::plan(const ActionContext& ctx, double reach,
                                                 int horizon) {
    const PlayerModel& pm = ctx.player();
    const BallModel& bm = ctx.ballModel();
    std::vector<Vector2D> path;  // ball at cycles 1..n, until it crosses the goal line
    BallState b = ctx.ball();
    for (int k = 1; k <= horizon; ++k) {
        b = bm.step(b);
        if (b.pos.x < -ServerParam::PITCH_HALF_LENGTH) break;
        path.push_back(b.pos);
    }
    if (path.empty()) return std::nullopt;
    auto firstWithin = [&](const std::function<PlayerState(const PlayerState&)>& step, double r) {
        PlayerState s = ctx.self();
        for (std::size_t k = 0; k < path.size(); ++k) {
            s = step(s);
            if (s.pos.dist(path[k]) <= r) return static_cast<int>(k) + 1;
        }
        return -1;
    };
    // Every 15 degrees, plus straight at each point of the path (rounded to the dash step).
    std::vector<double> dirs;
    for (double d = -180.0; d < 180.0; d += 15.0) dirs.push_back(d);
    const double step = std::max(1.0, ctx.sp().dash_angle_step);
    for (const Vector2D& p : path) {
        const double rel = ((p - ctx.self().pos).th() - ctx.self().body).degree();
        dirs.push_back(std::round(rel / step) * step);
    }
    // The ball well inside the reach first (the seen ball is off by a few decimetres: a plan
    // that gets it only at the edge fails half the time), then anywhere within it.
    for (double r : {kSolidShare * reach, reach}) {
        std::optional<Plan> best;
        const int wait = firstWithin([&](const PlayerState& s) { return pm.idle(s); }, r);
        if (wait > 0) best = Plan{0.0, true, wait};
        for (double d : dirs) {
            const int k = firstWithin(
                [&](const PlayerState& s) { return pm.dash(s, ctx.sp().max_dash_power, d); }, r);
            if (k <= 0) continue;
            // Sooner wins; level, the smaller turn away from straight ahead (a forward dash).
            if (!best || k < best->cycle ||
                (k == best->cycle && !best->wait && std::fabs(d) < std::fabs(best->dash_dir))) {
                best = Plan{d, false, k};
            }
        }
        if (best) return best;
    }
    return std::nullopt;
}

bool GoalieSave::execute(const WorldModel& world, CommandBuffer& commands) const {
    if (!world.ball().known() || !world.self().goalie) return false;
    const ActionContext ctx(world);
    // The catch rectangle's reliable length: its far corners need the exact direction.
    const auto p = plan(ctx, selfPlayerType(world).reliableCatchLength(world.game().server_param));
    if (!p) return false;
    if (p->wait) return true;  // on its path already: no turn (it would cost the next dash)
    commands.setBody(command::dash(world.game().server_param.max_dash_power, p->dash_dir));
    return true;
}

}  // namespace ss2d
