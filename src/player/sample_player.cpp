#include "sample_player.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "geom/angle_deg.h"
#include "protocol/command.h"

namespace ss2d {

namespace {

// A 4-4-2 in our own frame (we defend x < 0): the kick-off and the base of the shape.
constexpr std::array<Vector2D, 11> kHome = {{
    {-50.0, 0.0},                                                // 1 goalie
    {-36.0, -6.0}, {-36.0, 6.0}, {-34.0, -20.0}, {-34.0, 20.0},  // 2-5 backs
    {-20.0, -8.0}, {-20.0, 8.0}, {-18.0, -24.0}, {-18.0, 24.0},  // 6-9 halves
    {-1.0, -6.0}, {-6.0, 8.0},                                   // 10-11 forwards
}};

double clampAbs(double v, double limit) { return std::max(-limit, std::min(limit, v)); }

}  // namespace

Vector2D SamplePlayer::homePosition() const {
    const int unum = std::clamp(game().unum, 1, 11);
    Vector2D home = kHome[static_cast<std::size_t>(unum - 1)];
    if (world().ball().known() && unum != 1) {
        // Slide the shape with the ball: along x by half its offset, along y by a fifth.
        const Vector2D ball = world().ball().pos;
        home.x = std::clamp(home.x + 0.5 * (ball.x + 10.0), -45.0, 45.0);
        home.y = std::clamp(home.y + 0.2 * ball.y, -32.0, 32.0);
    }
    return home;
}

bool SamplePlayer::ourSetPlay() const {
    const PlayMode m = game().mode;
    if (m == PlayMode::PlayOn || m == PlayMode::BeforeKickOff) return false;
    return playModeSide(m) == game().side;
}

bool SamplePlayer::theirSetPlay() const {
    const PlayMode m = game().mode;
    if (m == PlayMode::PlayOn || m == PlayMode::BeforeKickOff) return false;
    const Side s = playModeSide(m);
    return s != Side::Neutral && s != game().side;
}

int SamplePlayer::teammatesNearerToBall() const {
    const BallObject& ball = world().ball();
    int n = 0;
    for (const PlayerObject* p : world().teammates()) {
        if (p->pos_count < 5 && p->dist_from_ball + 0.5 < ball.dist_from_self) ++n;
    }
    return n;
}

double SamplePlayer::nearestOpponentToBall() const {
    double best = 1e3;
    for (const PlayerObject* p : world().opponents()) {
        if (p->pos_count < 5) best = std::min(best, p->dist_from_ball);
    }
    return best;
}

void SamplePlayer::turn(double angle, CommandBuffer& commands) {
    // The body turns less when moving: ask for more (inertia_moment of the default type).
    const double inertia = game().player_types.get(0)->inertia_moment;
    commands.setBody(command::turn(clampAbs(angle * (1.0 + inertia * world().self().speed), 180.0)));
}

void SamplePlayer::scan(CommandBuffer& commands) {
    // Ball lost: widest view, and turn to sweep the field.
    if (world().self().view_width != ViewWidth::Wide) {
        commands.setView(command::changeView(ViewWidth::Wide));
    }
    turn(60.0, commands);
}

void SamplePlayer::lookAtBall(CommandBuffer& commands) {
    const SelfObject& self = world().self();
    const BallObject& ball = world().ball();
    if (!ball.known()) return;
    // Look where the ball will be next cycle, within the neck's reach.
    const Vector2D next = ball.pos + ball.vel;
    const double to_ball = ((next - (self.pos + self.vel)).th() - AngleDeg(self.body)).degree();
    const double target_neck = clampAbs(to_ball, 90.0);
    commands.setNeck(command::turnNeck(clampAbs(target_neck - self.neck, 180.0)));
    // Near the ball a narrow view sees it every cycle; far away a wider one sees more.
    const ViewWidth want = ball.dist_from_self < 20.0 ? ViewWidth::Narrow : ViewWidth::Normal;
    if (want != self.view_width) commands.setView(command::changeView(want));
}

void SamplePlayer::goTo(const Vector2D& target, double tolerance, double power,
                        CommandBuffer& commands) {
    const SelfObject& self = world().self();
    const Vector2D rel = target - self.pos;
    if (rel.r() < tolerance) {
        // Arrived: face the ball only when the neck alone cannot keep it in view.
        if (world().ball().known()) {
            const double to_ball =
                ((world().ball().pos - self.pos).th() - AngleDeg(self.body)).degree();
            if (std::fabs(to_ball) > 100.0) turn(to_ball, commands);
        }
        return;
    }
    const double diff = (rel.th() - AngleDeg(self.body)).degree();
    // Near the target a rough heading is enough: turning costs a whole cycle.
    const double allowed = std::max(15.0, AngleDeg::atan2_deg(tolerance, rel.r()));
    if (std::fabs(diff) > allowed) {
        turn(diff, commands);
    } else {
        commands.setBody(command::dash(power));
    }
}

bool SamplePlayer::restartLock() {
    // Whoever restarts play must not touch the ball again before another player has
    // (free_kick_fault). Someone else nearer the ball, or a new set play, lifts the lock.
    if (set_play_kick_cycle_ < 0) return false;
    const double my_dist = world().ball().dist_from_self;
    const bool someone_nearer =
        teammatesNearerToBall() > 0 || nearestOpponentToBall() + 0.5 < my_dist;
    const bool new_restart = game().mode != PlayMode::PlayOn && my_dist > 3.0;
    if (someone_nearer || new_restart || game().time.cycle - set_play_kick_cycle_ > 100) {
        set_play_kick_cycle_ = -1;
        return false;
    }
    return true;
}

bool SamplePlayer::kickTowardGoal(CommandBuffer& commands) {
    if (!world().selfKickable() || world().ball().pos_count > 2) return false;
    if (restartLock()) return false;
    if (game().mode != PlayMode::PlayOn) set_play_kick_cycle_ = game().time.cycle;
    const Vector2D goal(52.5, 0.0);
    const Vector2D from = world().ball().pos;
    // Shoot from close, otherwise push the ball forward a little ahead of us.
    const double dist_goal = from.dist(goal);
    const Vector2D target = dist_goal < 25.0 ? goal : from + (goal - from).setLength(15.0);
    const double dir = ((target - from).th() - AngleDeg(world().self().body)).degree();
    commands.setBody(command::kick(dist_goal < 25.0 ? 100.0 : 60.0, dir));
    return true;
}

void SamplePlayer::decide(CommandBuffer& commands) {
    const PlayMode mode = game().mode;
    if (mode == PlayMode::BeforeKickOff || mode == PlayMode::GoalLeft ||
        mode == PlayMode::GoalRight) {
        const Vector2D p = kHome[static_cast<std::size_t>(std::clamp(game().unum, 1, 11) - 1)];
        if (world().self().pos.dist(p) > 0.5) commands.setBody(command::move(p.x, p.y));
        lookAtBall(commands);
        return;
    }
    if (world().self().pos_count > 10) {
        scan(commands);
        return;
    }
    const SelfObject& self = world().self();
    debugLog().text(DebugLog::kWorld,
                    "self " + std::to_string(self.pos.x) + " " + std::to_string(self.pos.y) +
                        " body " + std::to_string(self.body) + " ball " +
                        std::to_string(world().ball().pos.x) + " " +
                        std::to_string(world().ball().pos.y));
    if (!world().ball().known() || world().ball().pos_count > 5) {
        scan(commands);
        return;
    }
    lookAtBall(commands);
    if (goalie()) {
        decideGoalie(commands);
    } else {
        decideFieldPlayer(commands);
    }
}

void SamplePlayer::decideGoalie(CommandBuffer& commands) {
    const BallObject& ball = world().ball();
    const Vector2D own_goal(-52.5, 0.0);
    const bool in_our_area = std::fabs(ball.pos.y) < ServerParam::PENALTY_AREA_HALF_WIDTH &&
                             ball.pos.x < -ServerParam::PENALTY_AREA_X;
    if (game().mode == PlayMode::PlayOn && in_our_area && ball.pos_count <= 1 &&
        world().selfCatchable()) {
        const double dir =
            ((ball.pos - world().self().pos).th() - AngleDeg(world().self().body)).degree();
        commands.setBody(command::catchBall(dir));
        return;
    }
    if (ourSetPlay() && kickTowardGoal(commands)) return;
    if (game().mode == PlayMode::PlayOn && in_our_area && ball.dist_from_self < 8.0) {
        if (kickTowardGoal(commands)) return;
        goTo(ball.pos, 0.5, 100.0, commands);
        return;
    }
    // Stand on the line from the goal centre to the ball, a few metres out.
    const Vector2D to_ball = ball.pos - own_goal;
    const Vector2D guard = own_goal + to_ball * std::min(1.0, 4.0 / std::max(1.0, to_ball.r()));
    goTo(guard, 1.0, 80.0, commands);
}

void SamplePlayer::decideFieldPlayer(CommandBuffer& commands) {
    if (kickTowardGoal(commands)) return;
    const BallObject& ball = world().ball();
    if (theirSetPlay()) {
        // Keep the required distance at their set play.
        Vector2D home = homePosition();
        if (home.dist(ball.pos) < 10.0) home = ball.pos + (home - ball.pos).setLength(10.0);
        goTo(home, 1.0, 60.0, commands);
        return;
    }
    // Go for the ball when no teammate gets there sooner, to where we would meet it.
    const int mine = world().selfInterceptCycle();
    const InterceptResult* mate = world().fastestTeammate();
    if ((!mate || mine <= mate->cycle) && mine < InterceptTable::kHorizon && !restartLock()) {
        const auto* me = world().intercept().fastest([](int id) { return id == -1; });
        goTo(me ? me->point : ball.pos, 0.5, 100.0, commands);
        return;
    }
    const double power = world().self().stamina > 4000.0 ? 70.0 : 40.0;
    goTo(homePosition(), 3.0, power, commands);
}

}  // namespace ss2d
