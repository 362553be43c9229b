#include "action/neck_view.h"

#include <algorithm>
#include <cmath>

#include "action/action_context.h"
#include "action/action_effector.h"
#include "protocol/command.h"

namespace ss2d {

namespace {

// How far along a direction the neck checks it crosses the pitch.
constexpr double kSectorProbe = 10.0;

// Body and position next cycle, with this cycle's body command but no neck command.
EffectPrediction bodyNext(const WorldModel& world, const CommandBuffer& commands) {
    CommandBuffer body_only;
    body_only.setBody(commands.body());
    return predictEffect(world, body_only);
}

// The width that will be in effect next cycle (a change_view in the buffer counts).
ViewWidth nextWidth(const WorldModel& world, const CommandBuffer& commands) {
    for (const PlayerCommand& c : parsePlayerCommands(commands.view())) {
        if (const auto* v = std::get_if<ChangeViewCommand>(&c)) return v->width;
    }
    return world.self().view_width;
}

void setNeckTo(const WorldModel& world, double target_neck, CommandBuffer& commands) {
    const ServerParam& sp = world.game().server_param;
    const double neck = std::clamp(target_neck, sp.minneckang, sp.maxneckang);
    commands.setNeck(command::turnNeck(neck - world.self().neck));
}

}  // namespace

bool NeckToPoint::execute(const WorldModel& world, CommandBuffer& commands) const {
    const ServerParam& sp = world.game().server_param;
    const EffectPrediction next = bodyNext(world, commands);
    const double rel = ((point - next.self.pos).th() - next.self.body).degree();
    const double neck = std::clamp(rel, sp.minneckang, sp.maxneckang);
    setNeckTo(world, neck, commands);
    return std::fabs(rel - neck) < visibleHalfAngle(nextWidth(world, commands));
}

bool NeckToBall::execute(const WorldModel& world, CommandBuffer& commands) const {
    if (!world.ball().known()) return false;
    const EffectPrediction next = predictEffect(world, commands);
    return NeckToPoint{next.ball.pos}.execute(world, commands);
}

bool NeckScan::execute(const WorldModel& world, CommandBuffer& commands) const {
    const ServerParam& sp = world.game().server_param;
    const double width = 2.0 * visibleHalfAngle(nextWidth(world, commands));
    const double neck = world.self().neck;
    // Move a view width on; at the end, start again from the other limit.
    double next = neck + width * 0.9;
    if (neck >= sp.maxneckang - 1.0) next = sp.minneckang;
    setNeckTo(world, next, commands);
    return true;
}

bool NeckBallAndPlayers::mayLookAway(const WorldModel& world, ViewWidth next_width) {
    // Only with a see every cycle (narrow, in synch mode): the ball is back in view next time.
    if (next_width != ViewWidth::Narrow) return false;
    const BallObject& ball = world.ball();
    if (ball.seen_count != 0 || ball.vel_count != 0) return false;
    // Nobody else can touch it before we look again: its path is the ball model's.
    const InterceptResult* mate = world.fastestTeammate();
    const InterceptResult* opp = world.fastestOpponent();
    constexpr int kSafe = 2;
    return (!mate || mate->cycle > kSafe) && (!opp || opp->cycle > kSafe);
}

bool NeckBallAndPlayers::execute(const WorldModel& world, CommandBuffer& commands) const {
    const BallObject& ball = world.ball();
    if (!ball.known()) return NeckScan{}.execute(world, commands);
    const ServerParam& sp = world.game().server_param;
    const EffectPrediction next = predictEffect(world, commands);
    const ViewWidth width = nextWidth(world, commands);
    const double half = visibleHalfAngle(width);
    const Vector2D me = next.self.pos;
    const AngleDeg body = next.self.body;
    const double ball_rel = ((next.ball.pos - me).th() - body).degree();
    const double ball_dist = next.ball.pos.dist(me);
    // A ball very near is felt anyway within visible_distance; a free ball just seen may be
    // left for a cycle to look around (every other cycle at most: then it is one cycle old).
    const bool ball_free =
        ball_dist <= sp.visible_distance || (look_away && mayLookAway(world, width));
    double best_score = -1.0;
    double best_neck = 0.0;
    bool found = false;
    for (double neck = sp.minneckang; neck <= sp.maxneckang + 1e-9; neck += 5.0) {
        if (!ball_free && std::fabs(AngleDeg::normalize(ball_rel - neck)) > half - ball_margin) {
            continue;
        }
        double score = 0.0;
        for (const PlayerObject& p : world.players()) {
            const double rel = ((p.pos - me).th() - body).degree();
            if (std::fabs(AngleDeg::normalize(rel - neck)) > half - 3.0) continue;
            const double d = p.pos.dist(me);
            if (d > 50.0) continue;
            const double stale = std::min(p.pos_count, 10);
            score += stale / (1.0 + p.dist_from_ball / 10.0) / (1.0 + d / 30.0);
        }
        // Directions not looked at for a while, where a player we never saw may be: those
        // that cross the pitch (a look out of the field finds nobody).
        for (double a = -half + WorldModel::kDirSectorDeg * 0.5; a < half && sector_weight > 0.0;
             a += WorldModel::kDirSectorDeg) {
            const AngleDeg dir = body + AngleDeg(neck + a);
            const Vector2D probe = me + Vector2D::polar2vector(kSectorProbe, dir);
            if (!ServerParam::inPitch(probe.x, probe.y)) {
                continue;
            }
            score += sector_weight * std::min(world.dirCount(dir.degree()), 10);
        }
        // Ties: keep the ball near the middle of the view.
        score -= 1e-3 * std::fabs(AngleDeg::normalize(ball_rel - neck));
        if (!found || score > best_score) {
            best_score = score;
            best_neck = neck;
            found = true;
        }
    }
    if (!found) return NeckToBall{}.execute(world, commands);
    setNeckTo(world, best_neck, commands);
    return true;
}

ViewWidth chooseViewWidth(const WorldModel& world) {
    const BallObject& ball = world.ball();
    if (!ball.known() || ball.seen_count > 5) return ViewWidth::Wide;
    // From the positions: dist_from_self lags a cycle behind a trusted fullstate.
    const double dist = ball.pos.dist(world.self().pos);
    if (world.game().mode != PlayMode::PlayOn) {
        return dist < 20.0 ? ViewWidth::Normal : ViewWidth::Wide;
    }
    const int mine = world.selfInterceptCycle();
    const InterceptResult* opp = world.fastestOpponent();
    // At the ball with time to spare, the decision is the pass and it needs the whole picture
    // (with the team's sight at that moment helios-base scored 3.75 a game, not 5.5): the
    // wide cone every third cycle, the ball felt at the feet meanwhile.
    const bool at_ball = dist < selfPlayerType(world).kickableArea(world.game().server_param);
    if (at_ball && (!opp || opp->cycle >= kCalmAtBallCycles)) return ViewWidth::Wide;
    const bool contested = mine <= 3 || (opp && opp->cycle <= 3 && dist < 25.0);
    if (dist < 15.0 || contested) return ViewWidth::Narrow;
    if (dist < 40.0) return ViewWidth::Normal;
    return ViewWidth::Wide;
}

bool bodySightDue(const WorldModel& world, const CommandBuffer& commands) {
    const ServerParam& sp = world.game().server_param;
    const EffectPrediction next = predictEffect(world, commands);
    if (next.ball.pos.dist(next.self.pos) > selfPlayerType(world).kickableArea(sp)) return false;
    // The server scales each turn by up to 1 +- player_rand: dead reckoning cannot know it.
    const double error = world.self().body_error + std::fabs(next.turn) * sp.player_rand;
    return error > kBodySightError;
}

bool ChangeView::execute(const WorldModel& world, CommandBuffer& commands) const {
    ViewWidth w = chooseViewWidth(world);
    if (w != ViewWidth::Narrow && bodySightDue(world, commands)) w = ViewWidth::Narrow;
    if (w == world.self().view_width) return false;
    commands.setView(command::changeView(w));
    return true;
}

}  // namespace ss2d
