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
    {-50.0, 0.0},                                                   // 1 goalie
    {-36.0, -6.0}, {-36.0, 6.0}, {-34.0, -20.0}, {-34.0, 20.0},     // 2-5 backs
    {-20.0, -8.0}, {-20.0, 8.0}, {-18.0, -24.0}, {-18.0, 24.0},     // 6-9 halves
    {-1.0, -6.0}, {-6.0, 8.0},                                      // 10-11 forwards
}};

double clampAbs(double v, double limit) { return std::max(-limit, std::min(limit, v)); }

}  // namespace

Vector2D SamplePlayer::toGlobal(const Vector2D& own) const {
    return game().side == Side::Right ? Vector2D(-own.x, -own.y) : own;
}

Vector2D SamplePlayer::homePosition() const {
    const int unum = std::clamp(game().unum, 1, 11);
    Vector2D home = kHome[static_cast<std::size_t>(unum - 1)];
    if (world_.ballKnown() && unum != 1) {
        // Slide the shape with the ball: along x by half its offset, along y by a fifth.
        Vector2D ball = toGlobal(world_.ballPos());  // the mirror is its own inverse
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

void SamplePlayer::onMessage(const PlayerMessage& message) {
    if (const auto* body = std::get_if<SenseBodyMessage>(&message)) {
        world_.newCycle(body->time, last_turn_);
        last_turn_ = 0.0;
        world_.onSenseBody(*body);
    } else if (const auto* see = std::get_if<SeeMessage>(&message)) {
        world_.onSee(*see, config().team_name);
    }
}

void SamplePlayer::turn(double angle, CommandBuffer& commands) {
    // The body turns less when moving: ask for more (inertia_moment of the default type).
    const double inertia = game().player_types.get(0)->inertia_moment;
    const double moment = clampAbs(angle * (1.0 + inertia * world_.speed()), 180.0);
    commands.setBody(command::turn(moment));
    last_turn_ = moment / (1.0 + inertia * world_.speed());
}

void SamplePlayer::faceBall(CommandBuffer& commands) {
    // Unknown ball: turn to scan the field.
    turn(60.0, commands);
}

void SamplePlayer::goTo(const Vector2D& target, double tolerance, double power,
                        CommandBuffer& commands) {
    const Vector2D rel = target - world_.selfPos();
    if (rel.r() < tolerance) {
        if (world_.ballKnown()) {
            const double to_ball = ((world_.ballPos() - world_.selfPos()).th() -
                                    AngleDeg(world_.bodyDir())).degree();
            if (std::fabs(to_ball) > 20.0) turn(to_ball, commands);
        }
        return;
    }
    const double diff = (rel.th() - AngleDeg(world_.bodyDir())).degree();
    // Near the target a rough heading is enough: turning costs a whole cycle.
    const double allowed = std::max(15.0, AngleDeg::atan2_deg(tolerance, rel.r()));
    if (std::fabs(diff) > allowed) {
        // The body turns less when moving: ask for more (inertia_moment 5 of the default type).
        turn(diff, commands);
    } else {
        commands.setBody(command::dash(power));
    }
}

bool SamplePlayer::kickTowardGoal(CommandBuffer& commands) {
    const double kickable = game().player_types.get(0)->kickableArea(game().server_param);
    if (world_.ballAge() > 2 || world_.ballDist() > kickable) return false;
    if (restartLock()) return false;
    if (game().mode != PlayMode::PlayOn) set_play_kick_cycle_ = game().time.cycle;
    const Vector2D goal = toGlobal({52.5, 0.0});
    const Vector2D from = world_.ballPos();
    // Shoot from close, otherwise push the ball forward a little ahead of us.
    const double dist_goal = from.dist(goal);
    const Vector2D target = dist_goal < 25.0 ? goal : from + (goal - from).setLength(15.0);
    const double dir = ((target - from).th() - AngleDeg(world_.bodyDir())).degree();
    const double power = dist_goal < 25.0 ? 100.0 : 60.0;
    commands.setBody(command::kick(power, dir));
    return true;
}

bool SamplePlayer::restartLock() {
    // Whoever restarts play must not touch the ball again before another player has
    // (free_kick_fault). Someone else nearer the ball, or a new set play, lifts the lock.
    if (set_play_kick_cycle_ < 0) return false;
    const bool someone_nearer = world_.teammatesCloserToBall() > 0 ||
                                world_.nearestOpponentToBall() + 0.5 < world_.ballDist();
    const bool new_restart = game().mode != PlayMode::PlayOn && world_.ballDist() > 3.0;
    if (someone_nearer || new_restart || game().time.cycle - set_play_kick_cycle_ > 100) {
        set_play_kick_cycle_ = -1;
        return false;
    }
    return true;
}

void SamplePlayer::decide(CommandBuffer& commands) {
    const PlayMode mode = game().mode;
    const bool can_move = mode == PlayMode::BeforeKickOff || mode == PlayMode::GoalLeft ||
                          mode == PlayMode::GoalRight;
    if (can_move) {
        // Moving again the same cycle is pointless; once per cycle keeps the log readable.
        if (last_move_cycle_ != game().time.cycle) {
            Vector2D p = kHome[static_cast<std::size_t>(std::clamp(game().unum, 1, 11) - 1)];
            commands.setBody(command::move(p.x, p.y));
            last_move_cycle_ = game().time.cycle;
        }
        return;
    }
    debugLog().text(DebugLog::kWorld,
                    "self " + std::to_string(world_.selfPos().x) + " " +
                        std::to_string(world_.selfPos().y) + " body " +
                        std::to_string(world_.bodyDir()) + " ball " +
                        std::to_string(world_.ballPos().x) + " " +
                        std::to_string(world_.ballPos().y) + " age " +
                        std::to_string(world_.ballAge()));
    if (!world_.selfKnown()) {
        faceBall(commands);
        return;
    }
    // Keep the ball in sight: the neck follows it within the body's reach.
    if (world_.ballKnown()) {
        const double to_ball =
            ((world_.ballPos() - world_.selfPos()).th() - AngleDeg(world_.bodyDir())).degree();
        const double neck = clampAbs(to_ball, 90.0);
        commands.setNeck(command::turnNeck(clampAbs(neck - world_.headAngle(), 180.0)));
    }
    if (goalie()) {
        decideGoalie(commands);
    } else {
        decideFieldPlayer(commands);
    }
}

void SamplePlayer::decideGoalie(CommandBuffer& commands) {
    const ServerParam& sp = game().server_param;
    if (!world_.ballKnown() || world_.ballAge() > 5) {
        faceBall(commands);
        return;
    }
    const Vector2D own_goal = toGlobal({-52.5, 0.0});
    const Vector2D ball = world_.ballPos();
    const bool in_our_area = std::fabs(ball.y) < ServerParam::PENALTY_AREA_HALF_WIDTH &&
                             std::fabs(ball.x - own_goal.x) < ServerParam::PENALTY_AREA_LENGTH;
    const double catchable = game().player_types.get(0)->reliableCatchableArea(sp);
    if (game().mode == PlayMode::PlayOn && in_our_area && world_.ballAge() <= 1 &&
        world_.ballDist() < catchable) {
        commands.setBody(command::catchBall(world_.ballDirFromBody()));
        return;
    }
    if (ourSetPlay()) {
        // Our goal kick or free kick after a catch: clear it up the field.
        if (kickTowardGoal(commands)) return;
    }
    if (game().mode == PlayMode::PlayOn && in_our_area && world_.ballDist() < 8.0) {
        if (kickTowardGoal(commands)) return;
        goTo(ball, 0.5, 100.0, commands);
        return;
    }
    // Stand on the line from the goal centre to the ball, a few metres out.
    const Vector2D to_ball = ball - own_goal;
    const Vector2D guard = own_goal + to_ball * std::min(1.0, 4.0 / std::max(1.0, to_ball.r()));
    goTo(guard, 1.0, 80.0, commands);
}

void SamplePlayer::decideFieldPlayer(CommandBuffer& commands) {
    if (!world_.ballKnown() || world_.ballAge() > 8) {
        faceBall(commands);
        return;
    }
    if (kickTowardGoal(commands)) return;

    const Vector2D ball = world_.ballPos();
    const bool chaser = world_.teammatesCloserToBall() == 0 && !restartLock();
    if (theirSetPlay()) {
        // Keep the required distance at their set play.
        Vector2D home = toGlobal(homePosition());
        if (home.dist(ball) < 10.0) home = ball + (home - ball).setLength(10.0);
        goTo(home, 1.0, 60.0, commands);
        return;
    }
    if (chaser) {
        // Run to where the ball will be when we could get there (about 1 m per cycle).
        const int ahead = std::min(10, static_cast<int>(world_.ballDist()));
        Vector2D aim = ball;
        Vector2D vel = world_.ballVel();
        for (int i = 0; i < ahead; ++i) {
            aim += vel;
            vel *= game().server_param.ball_decay;
        }
        goTo(aim, 0.5, 100.0, commands);
        return;
    }
    const double power = world_.stamina() > 4000.0 ? 70.0 : 40.0;
    goTo(toGlobal(homePosition()), 2.0, power, commands);
}

}  // namespace ss2d
