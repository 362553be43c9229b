#include "action/kick_skills.h"

#include <algorithm>
#include <cmath>

#include "protocol/command.h"

namespace ss2d {

void sendKick(const KickSolution& k, CommandBuffer& commands) {
    commands.setBody(command::kick(k.power, k.dir));
}

std::optional<KickSequence> SmartKick::plan(const ActionContext& ctx) const {
    if (!table || !ctx.kickable()) return std::nullopt;
    const Vector2D from = ctx.ball().pos;
    if (from.dist2(target) < 1e-8) return std::nullopt;
    auto seq = table->search(makeKickRequest(ctx, (target - from).th(), speed, max_kicks));
    if (!seq || seq->speed + 1e-9 < std::min(min_speed, ctx.ballModel().speedMax())) {
        return std::nullopt;
    }
    return seq;
}

bool SmartKick::execute(const WorldModel& world, CommandBuffer& commands) const {
    const ActionContext ctx(world);
    const auto seq = plan(ctx);
    if (!seq) return false;
    sendKick(seq->first, commands);
    return true;
}

std::optional<std::pair<Vector2D, KickSolution>> HoldBall::plan(const ActionContext& ctx) const {
    if (!table || !ctx.kickable()) return std::nullopt;
    const KickModel& km = table->model();
    const PlayerState& self = ctx.self();
    const BallState& ball = ctx.ball();
    const double rate = ctx.kickRate();
    const double amax = km.maxAccel(rate);
    const double bdecay = ctx.ballModel().decay();
    const Vector2D self1 = self.pos + self.vel;
    const Vector2D self2 = self1 + self.vel * ctx.player().decay();
    const AngleDeg face_dir =
        face ? (*face - self1).th() : AngleDeg(0.0);  // team frame: we attack +x
    double best = -1e9;
    std::optional<std::pair<Vector2D, KickSolution>> out;
    for (const KickGridState& g : table->states()) {
        const Vector2D p = self1 + g.rel.rotatedVector(self.body);
        const Vector2D u = p - ball.pos;
        if ((u - ball.vel).r() > amax || u.r() > ctx.ballModel().speedMax()) continue;
        if (!ServerParam::inPitch(p.x, p.y, 0.2)) {
            continue;
        }
        double margin = 1e3;
        for (const Threat& t : ctx.threats()) margin = std::min(margin, p.dist(t.pos) - t.radius);
        // Still within reach the cycle after, if we do not kick again.
        const Vector2D p2 = p + u * bdecay;
        const bool stays = p2.dist(self2) < km.kickableArea() - 0.15 &&
                           p2.dist(self2) > ctx.player().size() + ctx.ballModel().size() + 0.05;
        const double toward = std::cos(((p - self1).th() - face_dir).radian());
        const double score = 1.5 * std::min(margin, 3.0) + (stays ? 0.6 : 0.0) -
                             0.5 * u.r() * bdecay + 0.15 * toward + 0.1 * g.rate / 0.027;
        if (score > best) {
            if (auto cmd = km.commandFor(ball.vel, u, self.body, rate)) {
                best = score;
                out = std::make_pair(p, *cmd);
            }
        }
    }
    return out;
}

bool HoldBall::execute(const WorldModel& world, CommandBuffer& commands) const {
    const ActionContext ctx(world);
    const auto p = plan(ctx);
    if (!p) return false;
    sendKick(p->second, commands);
    return true;
}

std::optional<KickSolution> StopBall::plan(const ActionContext& ctx) {
    if (!ctx.kickable()) return std::nullopt;
    const KickModel& km = ctx.kick();
    const double rate = ctx.kickRate();
    const Vector2D v = ctx.ball().vel;
    if (auto k = km.commandFor(v, Vector2D(), ctx.self().body, rate)) return k;
    // Too fast to stop at once: push against it as hard as we can.
    KickSolution k;
    k.power = km.maxPower();
    k.dir = ((-v).th() - ctx.self().body).degree();
    return k;
}

bool StopBall::execute(const WorldModel& world, CommandBuffer& commands) const {
    const ActionContext ctx(world);
    const auto k = plan(ctx);
    if (!k) return false;
    sendKick(*k, commands);
    return true;
}

bool ClearBall::crossesOurGoalMouth(const Vector2D& from, const AngleDeg& dir, double length) {
    // From the byline a clear "away from our goal" at a steep angle runs along the goal line,
    // past the goal mouth: a gift to whoever waits there. Any point of the first `length`
    // metres that is nearer our goal than the ball was, and within 20 m of it, rules the
    // direction out.
    const Vector2D goal(-ServerParam::PITCH_HALF_LENGTH, 0.0);
    const double start = from.dist(goal);
    // No point of the path is nearer the goal than start - length: from far out (most of the
    // chain's passes, a hot path) nothing to walk.
    if (start - length >= 20.0) return false;
    const Vector2D u = Vector2D::polar2vector(1.0, dir);
    for (double t = 2.0; t <= length; t += 2.0) {
        const double d = (from + u * t).dist(goal);
        if (d < 20.0 && d < start - 1.0) return true;
    }
    return false;
}

bool ClearBall::leavesOverTouchline(const Vector2D& from, const AngleDeg& dir, double roll) {
    const Vector2D u = Vector2D::polar2vector(1.0, dir);
    // On the line (a kick-in): along it, or off it by less than the kick's noise, it goes out
    // at once. Against helios-base 23 of our 73 kick-ins in our third did (40 games).
    const double inward = from.y > 0.0 ? -u.y : u.y;  // toward the field, per metre
    if (std::fabs(from.y) > ServerParam::PITCH_HALF_WIDTH - kOnLineMargin &&
        inward < AngleDeg(kMinInward).sin()) {
        return true;
    }
    if (std::fabs(u.y) < 1e-6) return false;
    const double line = u.y > 0.0 ? ServerParam::PITCH_HALF_WIDTH : -ServerParam::PITCH_HALF_WIDTH;
    const double t = (line - from.y) / u.y;  // along the path to that touchline
    if (t < 0.0 || t > roll) return false;
    return std::fabs(from.x + u.x * t) < ServerParam::PITCH_HALF_LENGTH;
}

std::optional<std::pair<AngleDeg, KickSolution>> ClearBall::plan(const ActionContext& ctx,
                                                                 double min_dir, double max_dir) {
    if (!ctx.kickable()) return std::nullopt;
    const KickModel& km = ctx.kick();
    const double rate = ctx.kickRate();
    const Vector2D from = ctx.ball().pos;
    double best = -1e9;
    std::optional<std::pair<AngleDeg, KickSolution>> out;
    for (double d = -kMaxDir; d <= kMaxDir; d += 5.0) {
        if (d < min_dir - 1e-9 || d > max_dir + 1e-9) continue;
        const AngleDeg dir(d);
        if (crossesOurGoalMouth(from, dir)) continue;
        const auto s = km.maxSpeedToward(ctx.ball().vel, dir, rate);
        if (!s || *s < 0.3) continue;
        // Opponents near the line are likely to win it back.
        double block = 0.0;
        for (const Threat& t : ctx.threats()) {
            const Vector2D rel = t.pos - from;
            const double dist = rel.r();
            if (dist > 35.0) continue;
            const double off = std::fabs((rel.th() - dir).degree());
            if (off < 25.0) block = std::max(block, (1.0 - off / 25.0) * (1.0 - dist / 35.0));
        }
        const double unseen = ctx.dirCounts().meanAround(d, 10.0);
        // Independent of the men we know of: an unseen lane with one is worse than without.
        const double blind = kUnseenBlock * std::clamp((unseen - kUnseenFrom) / 5.0, 0.0, 1.0);
        block = 1.0 - (1.0 - block) * (1.0 - blind);
        // Toward a touchline is as good as forward, so long as the ball stays in: over it is
        // their kick-in, so only as a last resort. In our half alone (until stop 26) we still
        // gave helios-base 8.5 kick-ins a game, 6.5 of them from midfield; it gave us 3.5.
        double score = *s * (1.0 - block) + 0.3 * std::cos(dir.radian());
        if (leavesOverTouchline(from, dir, ctx.ballModel().rollDistance(*s))) {
            score -= kOverTouchlinePenalty;
        }
        if (score > best) {
            const Vector2D u = Vector2D::polar2vector(std::max(0.0, *s - 1e-6), dir);
            if (auto k = km.commandFor(ctx.ball().vel, u, ctx.self().body, rate)) {
                best = score;
                out = std::make_pair(dir, *k);
            }
        }
    }
    return out;
}

bool ClearBall::execute(const WorldModel& world, CommandBuffer& commands) const {
    const ActionContext ctx(world);
    const auto p = plan(ctx);
    if (!p) return false;
    sendKick(p->second, commands);
    return true;
}

}  // namespace ss2d
