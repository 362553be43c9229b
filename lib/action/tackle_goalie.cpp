#include "action/tackle_goalie.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "action/action_context.h"
#include "action/body_move.h"
#include "physics/ball_model.h"
#include "physics/catch_model.h"
#include "physics/player_model.h"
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

GoalieMove::Reach GoalieMove::Reach::of(const ServerParam& sp, const PlayerType& goalie) {
    Reach r;
    const BallModel bm(sp);
    const PlayerModel pm(sp, goalie);
    const double shot = 0.9 * sp.ball_speed_max;
    const double dir = pm.dashDirRate(180.0) < pm.dashDirRate(0.0) ? 180.0 : 0.0;  // the worse
    PlayerState s;
    s.stamina = sp.stamina_max;
    for (int k = 0; k <= kHorizon; ++k) {
        r.shot_travel.push_back(bm.distanceAfter(shot, k));
        r.moved.push_back(s.pos.r());
        s = pm.dash(s, sp.max_dash_power, dir);
    }
    r.catch_reach = goalie.reliableCatchLength(sp);
    r.goal_half_width = 0.5 * sp.goal_width;
    return r;
}

double GoalieMove::coverMargin(const Vector2D& ball, const Vector2D& g, const Reach& r,
                               double stop_below) {
    const double line = -ServerParam::PITCH_HALF_LENGTH;
    double worst = 1e9;
    for (double y = -r.goal_half_width + 0.3; y <= r.goal_half_width - 0.3 + 1e-9; y += 0.5) {
        const Vector2D to = Vector2D(line, y) - ball;
        if (to.r() < 1e-6) continue;
        const Vector2D u = to / to.r();
        // The ball k cycles after the kick against the goalie after k - 1 dashes (he sees the
        // shot a cycle after it is kicked).
        double best = -1e9;
        for (int k = 1; k <= Reach::kHorizon; ++k) {
            const Vector2D b = ball + u * r.shot_travel[static_cast<std::size_t>(k)];
            if (b.x < line) break;
            best = std::max(best,
                            r.catch_reach + r.moved[static_cast<std::size_t>(k - 1)] - b.dist(g));
        }
        worst = std::min(worst, best);
        if (worst < stop_below) return worst;
    }
    return worst;
}

Vector2D GoalieMove::coverPoint(const Vector2D& ball, double depth, const Reach& r,
                                const Vector2D& from) {
    const Vector2D deep = guardPoint(ball, depth, r.goal_half_width);
    // Out of the goal area's depth plus 3 m he leaves the goal to a pass across.
    const double max_x = -ServerParam::PITCH_HALF_LENGTH + ServerParam::GOAL_AREA_LENGTH + 3.0;
    const double y_max = r.goal_half_width + 1.5;
    Vector2D best = deep;
    double best_score = -1e9;
    // (The guard point itself is the answer when no point passes these limits.)
    auto tryPoint = [&](const Vector2D& p) {
        if (p.x < -ServerParam::PITCH_HALF_LENGTH + 0.5 || p.x > max_x || std::fabs(p.y) > y_max ||
            p.dist(ball) < 2.5) {
            return;
        }
        const double cost = kRunCost * p.dist(from) + kGuardPull * p.dist(deep);
        if (kEnoughMargin - cost <= best_score) return;  // cannot beat the best
        const double m = std::min(kEnoughMargin, coverMargin(ball, p, r, best_score + cost));
        if (m - cost > best_score) {
            best_score = m - cost;
            best = p;
        }
    };
    tryPoint(deep);
    const Vector2D to_ball = ball - deep;
    const double len = to_ball.r();
    if (len > 2.5) {
        // At most kMaxCoverShift out: further, a pass across leaves him stranded.
        const Vector2D u = to_ball / len;
        for (double t = 0.25; t <= std::min(len - 2.5, kMaxCoverShift); t += 0.25) {
            tryPoint(deep + u * t);
        }
    }
    // Off the bisector: a wide ball close in is covered from near the near post, where the
    // bisector's point (a circle round the goal centre) leaves the near corner out of reach.
    if (ball.dist(Vector2D(-ServerParam::PITCH_HALF_LENGTH, 0.0)) <= kGridRange) {
        for (double x = -ServerParam::PITCH_HALF_LENGTH + 0.5; x <= max_x + 1e-9; x += 0.5) {
            for (double y = -y_max; y <= y_max + 1e-9; y += 0.5) tryPoint(Vector2D(x, y));
        }
        const Vector2D coarse = best;
        for (double dx = -0.375; dx <= 0.375 + 1e-9; dx += 0.125) {
            for (double dy = -0.375; dy <= 0.375 + 1e-9; dy += 0.125) {
                tryPoint(coarse + Vector2D(dx, dy));
            }
        }
    }
    return best;
}

Vector2D GoalieMove::coverBall(const WorldModel& world) {
    const InterceptResult* opp = world.fastestOpponent();
    if (!opp || opp->cycle > kCoverAhead || opp->cycle >= world.selfInterceptCycle()) {
        return world.ball().pos;
    }
    const InterceptResult* mate = world.fastestTeammate();
    return mate && mate->cycle <= opp->cycle ? world.ball().pos : opp->point;
}

bool GoalieMove::execute(const WorldModel& world, CommandBuffer& commands) const {
    if (!world.ball().known()) return false;
    const Reach r = Reach::of(world.game().server_param, selfPlayerType(world));
    const Vector2D target = coverPoint(coverBall(world), depth, r, world.self().pos);
    GoToOptions o;
    o.tolerance = tolerance;
    o.max_power = max_power;
    o.back_dash = true;
    if (GoToPoint(target, o).execute(world, commands)) return true;
    // In place: facing the ball. The catch reaches only body +-90 degrees (min/max_catch_angle),
    // so square to the ball's line (a full forward or back dash to either side) he could not
    // catch a shot past his back. Against helios-base it is about even: 4.05 goals a game
    // over 40 games facing the ball, 4.22 square on the same seeds (3.7 against 4.3 on the
    // first three, 5.1 against 3.9 on the fourth); shots from 10-20 m went in as often.
    const AngleDeg to_ball = (world.ball().pos - world.self().pos).th();
    return TurnToAngle{to_ball, 15.0}.execute(world, commands);
}

std::optional<GoalieSave::Plan> GoalieSave::plan(const ActionContext& ctx, double reach,
                                                 int horizon) {
    const PlayerModel& pm = ctx.player();
    const BallModel& bm = ctx.ballModel();
    const CatchModel cm(ctx.sp(), ctx.type());
    std::vector<Vector2D> path;  // ball at cycles 1..n, until it crosses the goal line
    BallState b = ctx.ball();
    for (int k = 1; k <= horizon; ++k) {
        b = bm.step(b);
        if (b.pos.x < -ServerParam::PITCH_HALF_LENGTH) break;
        path.push_back(b.pos);
    }
    if (path.empty()) return std::nullopt;
    // Within `r` and inside a catch rectangle the body allows (narrowed like the length).
    auto within = [&](const PlayerState& s, const Vector2D& ball, double r) {
        if (s.pos.dist(ball) > r) return false;
        const Vector2D rel = cm.catchFrame(s.pos, s.body, cm.dirToward(s.pos, s.body, ball), ball);
        return rel.x >= 0.0 && std::fabs(rel.y) <= 0.5 * cm.width() * (r / reach);
    };
    // The first cycle the ball is within `r`, from `start` (after `spent` cycles) on.
    auto firstWithin = [&](const PlayerState& start, int spent,
                           const std::function<PlayerState(const PlayerState&)>& step, double r) {
        PlayerState s = start;
        for (std::size_t k = static_cast<std::size_t>(spent); k < path.size(); ++k) {
            s = step(s);
            if (within(s, path[k], r)) return static_cast<int>(k) + 1;
        }
        return -1;
    };
    // Every 15 degrees, plus straight at each point of the path (rounded to the dash step).
    const double step = std::max(1.0, ctx.sp().dash_angle_step);
    auto dirsFrom = [&](const PlayerState& s) {
        std::vector<double> dirs;
        for (double d = -180.0; d < 180.0; d += 15.0) dirs.push_back(d);
        for (const Vector2D& p : path) {
            const double rel = ((p - s.pos).th() - s.body).degree();
            dirs.push_back(std::round(rel / step) * step);
        }
        return dirs;
    };
    // Turned to face the ball, one cycle spent (the turn's step of the path is not counted:
    // a ball within reach then cannot be caught by this plan anyway).
    auto momentToward = [&](const Vector2D& p) {
        return turnMomentFor(pm, ctx.self(),
                             ((p - ctx.self().pos).th() - ctx.self().body).degree());
    };
    const double turn_moment = momentToward(ctx.ball().pos);
    const PlayerState turned = pm.turn(ctx.self(), turn_moment);
    const std::vector<double> dirs = dirsFrom(ctx.self());
    const std::vector<double> turned_dirs = dirsFrom(turned);
    struct Facing {
        double moment;
        PlayerState state;
    };
    std::vector<Facing> facings;  // (the path's first point is about where the ball is now)
    for (std::size_t i = 1; i < path.size(); ++i) {
        const double m = momentToward(path[i]);
        facings.push_back({m, pm.turn(ctx.self(), m)});
    }
    // The ball well inside the reach first (the seen ball is off by a few decimetres: a plan
    // that gets it only at the edge fails half the time), then anywhere within it.
    for (double r : {kSolidShare * reach, reach}) {
        std::optional<Plan> best;
        auto consider = [&](const Plan& p) {
            // Sooner wins; level, no turn, then the smaller turn away from straight ahead.
            if (!best || p.cycle < best->cycle ||
                (p.cycle == best->cycle && !best->wait &&
                 (best->turn_moment.has_value() > p.turn_moment.has_value() ||
                  (best->turn_moment.has_value() == p.turn_moment.has_value() &&
                   (p.wait || std::fabs(p.dash_dir) < std::fabs(best->dash_dir)))))) {
                best = p;
            }
        };
        const auto idle = [&](const PlayerState& s) { return pm.idle(s); };
        const int wait = firstWithin(ctx.self(), 0, idle, r);
        if (wait > 0) best = Plan{0.0, true, wait, std::nullopt};
        for (double d : dirs) {
            const int k = firstWithin(
                ctx.self(), 0,
                [&](const PlayerState& s) { return pm.dash(s, ctx.sp().max_dash_power, d); }, r);
            if (k > 0) consider(Plan{d, false, k, std::nullopt});
        }
        for (double d : turned_dirs) {
            const int k = firstWithin(
                turned, 1,
                [&](const PlayerState& s) { return pm.dash(s, ctx.sp().max_dash_power, d); }, r);
            if (k > 0) consider(Plan{d, false, k, turn_moment});
        }
        // Turned toward a point of the path, then forward dashes at the full dash rate: facing
        // the ball the goalie has only side dashes (side_dash_rate) to a shot wide of him.
        for (const Facing& f : facings) {
            const int k = firstWithin(
                f.state, 1,
                [&](const PlayerState& s) { return pm.dash(s, ctx.sp().max_dash_power, 0.0); }, r);
            if (k > 0) consider(Plan{0.0, false, k, f.moment});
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
    if (p->turn_moment) {
        commands.setBody(command::turn(*p->turn_moment));
        return true;
    }
    commands.setBody(command::dash(world.game().server_param.max_dash_power, p->dash_dir));
    return true;
}

}  // namespace ss2d
