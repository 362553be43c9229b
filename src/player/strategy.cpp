#include "strategy.h"

#include <algorithm>

#include "action/kick_skills.h"

namespace ss2d {

namespace fs = formation_situation;

bool Strategy::load(const std::string& dir, std::string* error) {
    auto set = FormationSet::load(dir, error);
    if (!set) return false;
    for (const char* need :
         {fs::kBeforeKickOff, fs::kNormalOffense, fs::kNormalDefense, fs::kKickInOur,
          fs::kKickInOpp, fs::kCornerOur, fs::kCornerOpp, fs::kFreeKickOur, fs::kFreeKickOpp,
          fs::kIndirectFreeKickOur, fs::kIndirectFreeKickOpp, fs::kGoalKickOur, fs::kGoalKickOpp,
          fs::kGoalieCatchOur}) {
        if (!set->find(need)) {
            if (error) *error = dir + ": no formation '" + need + "' (" + need + ".conf)";
            return false;
        }
    }
    set_ = std::move(*set);
    return true;
}

bool Strategy::ourBall(const WorldModel& wm) {
    const InterceptResult* mate = wm.fastestTeammate();
    const InterceptResult* opp = wm.fastestOpponent();
    int ours = wm.selfInterceptCycle();
    if (mate) ours = std::min(ours, mate->cycle);
    const int theirs = opp ? opp->cycle : 1000;
    return ours + 1 < theirs || wm.selfKickable();
}

std::string Strategy::situationName(const WorldModel& wm) const {
    const PlayMode m = wm.game().mode;
    const Side side = playModeSide(m);
    const bool ours = side == wm.self().side;
    switch (m) {
        case PlayMode::BeforeKickOff:
        case PlayMode::GoalLeft:
        case PlayMode::GoalRight:
        case PlayMode::KickOffLeft:
        case PlayMode::KickOffRight:
            return fs::kBeforeKickOff;
        case PlayMode::KickInLeft:
        case PlayMode::KickInRight:
            return ours ? fs::kKickInOur : fs::kKickInOpp;
        case PlayMode::CornerKickLeft:
        case PlayMode::CornerKickRight:
            return ours ? fs::kCornerOur : fs::kCornerOpp;
        case PlayMode::GoalKickLeft:
        case PlayMode::GoalKickRight:
            return ours ? fs::kGoalKickOur : fs::kGoalKickOpp;
        case PlayMode::GoalieCatchBallLeft:
        case PlayMode::GoalieCatchBallRight:
            return ours ? fs::kGoalieCatchOur : fs::kFreeKickOpp;
        case PlayMode::IndirectFreeKickLeft:
        case PlayMode::IndirectFreeKickRight:
        case PlayMode::BackPassLeft:
        case PlayMode::BackPassRight:
        case PlayMode::FreeKickFaultLeft:
        case PlayMode::FreeKickFaultRight:
        case PlayMode::CatchFaultLeft:
        case PlayMode::CatchFaultRight:
            // These modes name the offender; the other team restarts.
            if (m == PlayMode::IndirectFreeKickLeft || m == PlayMode::IndirectFreeKickRight) {
                return ours ? fs::kIndirectFreeKickOur : fs::kIndirectFreeKickOpp;
            }
            return ours ? fs::kIndirectFreeKickOpp : fs::kIndirectFreeKickOur;
        case PlayMode::PlayOn:
            return ourBall(wm) ? fs::kNormalOffense : fs::kNormalDefense;
        default:
            if (side == Side::Neutral) return ourBall(wm) ? fs::kNormalOffense : fs::kNormalDefense;
            // Free kicks, fouls and offsides: a free kick for one side.
            {
                const bool offender_named =
                    m == PlayMode::OffsideLeft || m == PlayMode::OffsideRight ||
                    m == PlayMode::FoulChargeLeft || m == PlayMode::FoulChargeRight ||
                    m == PlayMode::FoulPushLeft || m == PlayMode::FoulPushRight;
                const bool ours_kick = offender_named ? !ours : ours;
                // Our free kick in our penalty area is the goalie's, after a catch (the
                // server's catch mode lasts a cycle): the spread of the goalie-catch
                // formation gives him someone to find, not a pressed defender at the area.
                if (ours_kick && !offender_named && wm.ball().known() &&
                    ServerParam::inOurPenaltyArea(wm.ball().pos.x, wm.ball().pos.y)) {
                    return fs::kGoalieCatchOur;
                }
                return ours_kick ? fs::kFreeKickOur : fs::kFreeKickOpp;
            }
    }
}

Vector2D Strategy::homePosition(const WorldModel& wm, int unum) const {
    const std::string name = situationName(wm);
    const Formation* f = set_.find(name);
    if (!f) f = set_.find(fs::kNormalDefense);
    const Vector2D ball =
        name == fs::kBeforeKickOff || !wm.ball().known() ? Vector2D(0.0, 0.0) : wm.ball().pos;
    const Vector2D home = f->position(unum, ball);
    return name == fs::kNormalDefense ? compactDefence(role(unum), home, ball) : home;
}

bool Strategy::isDefenderRole(const std::string& role) {
    return role == "CB" || role == "SB" || role == "DH";
}

bool Strategy::isUpfieldRole(const std::string& role) {
    // The reader accepts only the eight roles: the rest are midfielders and forwards.
    return role != "G" && !isDefenderRole(role);
}

Vector2D Strategy::compactDefence(const std::string& role, const Vector2D& home,
                                  const Vector2D& ball) {
    if (!isUpfieldRole(role) || ball.x >= 0.0) return home;
    return Vector2D(std::min(home.x, ball.x + kCompactAhead), home.y);
}

bool Strategy::runsIntoAttack(const std::string& role, bool our_ball, const Vector2D& ball,
                              const Vector2D& self, const Vector2D& target, double stamina_share) {
    if (!our_ball || !isUpfieldRole(role)) return false;
    return ball.x > kAttackRunFromX && target.x > self.x + kAttackRunBehind &&
           stamina_share > kAttackRunStamina;
}

bool Strategy::teammateOnBall(const WorldModel& wm) {
    const double mine = wm.self().pos.dist(wm.ball().pos);
    for (const PlayerObject* p : wm.teammates()) {
        // Not the goalie (outside his area he does not play it; inside it he catches), nor a
        // teammate frozen by his tackle, nor one not seen this cycle or last.
        if (p->goalie || p->tackling || p->pos_count > 1 || !wm.kickableBy(*p)) continue;
        const double d = p->pos.dist(wm.ball().pos);
        const bool tie_won = p->unum > 0 && p->unum < wm.self().unum;
        if (d < mine - kOnBallTie || (d <= mine + kOnBallTie && tie_won)) return true;
    }
    return false;
}

Vector2D Strategy::goalieRestartSpot(const WorldModel& wm) {
    // A corner of the penalty area's front line, inside it by enough that the ball the goalie
    // holds (a body size in front of him) stays in (outside, it is a catch fault), on the
    // side their players leave emptier.
    const double x = -ServerParam::PENALTY_AREA_X - kGoalieSpotInside;
    // How crowded a spot is: each opponent within the radius counts by how far inside it.
    auto crowd = [&](const Vector2D& spot) {
        double c = 0.0;
        for (const PlayerObject* o : wm.opponents()) {
            if (o->pos_count <= 20) c += std::max(0.0, kGoalieSpotCrowdRadius - o->pos.dist(spot));
        }
        return c;
    };
    const double low = crowd({x, -kGoalieSpotY}), high = crowd({x, kGoalieSpotY});
    const double ball_y = wm.ball().known() ? wm.ball().pos.y : 0.0;
    const bool positive_y = high < low || (high == low && ball_y >= 0.0);
    return Vector2D(x, positive_y ? kGoalieSpotY : -kGoalieSpotY);
}

std::pair<double, double> Strategy::goalieRestartClearDirs(const Vector2D& ball) {
    if (ball.y < 0.0) return {-ClearBall::kMaxDir, -kGoalieRestartWideFrom};
    return {kGoalieRestartWideFrom, ClearBall::kMaxDir};
}

const std::string& Strategy::role(int unum) const {
    return set_.find(fs::kNormalOffense)->role(unum);
}

}  // namespace ss2d
