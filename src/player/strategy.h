#pragma once

#include <optional>
#include <string>
#include <utility>

#include "formation/formation_set.h"
#include "world/world_model.h"

namespace ss2d {

// The team's shape: which formation applies in the current situation, and so where each
// uniform number belongs for the ball's position, with his role. One formation file per
// situation in the formation directory (see formations-dt/README.md); change the files, or
// the mapping in situationName(), to change how the team stands.
class Strategy {
  public:
    // Loads every formation the team needs; fails (with the file and line in *error) on a
    // broken file or a missing situation.
    bool load(const std::string& dir, std::string* error);

    // The situation's formation name for the world as it is (play mode, and who has the ball).
    std::string situationName(const WorldModel& wm) const;
    // Where `unum` should stand now; the ball position is the world's, or the kick-off spot.
    Vector2D homePosition(const WorldModel& wm, int unum) const;
    // The role of `unum` in the normal formation ("G", "CB", "SB", "DH", "OH", "SH", "SF", "CF").
    const std::string& role(int unum) const;

    // Back line and holding midfield (CB, SB, DH): they keep goal-side of the attackers.
    static bool isDefenderRole(const std::string& role);
    // A midfielder or forward: neither the goalie nor a defender.
    static bool isUpfieldRole(const std::string& role);

    // Defending in our half, a midfielder or forward (roles OH, SH, SF, CF) stands no more than
    // kCompactAhead metres upfield of the ball, whatever the formation says: the balls our
    // clears and tackles send into midfield are then ours to win back, not theirs. Against
    // helios-base it conceded 7.9 goals a game over 30 games (7.7 over 60 with three close
    // variants), 8.9 over 20 without: a small gain, in the noise of a 10-game run.
    static constexpr double kCompactAhead = 8.0;
    static Vector2D compactDefence(const std::string& role, const Vector2D& home,
                                   const Vector2D& ball);

    // Our attack upfield (the ball ours and beyond kAttackRunFromX): a midfielder or forward
    // more than kAttackRunBehind metres short of his place runs to it at full power while his
    // tank is above kAttackRunStamina. At a jog (the dash his recovery gives back) they were
    // 15-25 m behind a winger at their corner, who held the ball or shot from the byline with
    // 1.4-1.8 of us in their area (helios-base had 7 there); running, 2.6-2.8.
    static constexpr double kAttackRunFromX = 15.0;
    static constexpr double kAttackRunBehind = 3.0;
    static constexpr double kAttackRunStamina = 0.5;  // share of stamina_max
    static bool runsIntoAttack(const std::string& role, bool our_ball, const Vector2D& ball,
                               const Vector2D& self, const Vector2D& target, double stamina_share);

    // Whose ball: ours if one of us gets there first (the intercept table), with a cycle of
    // doubt going to them.
    static bool ourBall(const WorldModel& wm);
    // A teammate has the ball within his reach and is nearer it than we are (the lower
    // number on a tie, within kOnBallTie metres): his to play. Two of us kicking in the same
    // cycle send the ball where neither meant (the server adds the kicks up); against
    // helios-base that happened 10-25 times a game, often cycle after cycle by the touchline.
    static bool teammateOnBall(const WorldModel& wm);
    static constexpr double kOnBallTie = 0.1;
    // Where our goalie takes the free kick after a catch (team frame): a front corner of our
    // penalty area, kGoalieSpotInside inside its line, the one with fewer opponents near it.
    static Vector2D goalieRestartSpot(const WorldModel& wm);
    static constexpr double kGoalieSpotInside = 2.0;
    static constexpr double kGoalieSpotY = 13.0;
    static constexpr double kGoalieSpotCrowdRadius = 20.0;
    // Our goalie's restarts (a goal kick, the free kick after a catch) with no pass the
    // planner finds safe: the ball is cleared toward the ball's touchline, kGoalieRestartWideFrom
    // to ClearBall::kMaxDir degrees from straight upfield, never up the middle. helios-base
    // presses the men in front of our area at a goal kick: cleared the usual way (about
    // straight on) 23 of our 37 goal kicks in 40 games were won by them 15-25 m out, 8 of
    // them followed by a goal. Wide, 26 of 31 were ours over 20 games (seeds 41-44), 9 of 24
    // before on the same seeds; goals against stayed 1.6 a game (they cost about 0.2).
    static constexpr double kGoalieRestartWideFrom = 40.0;
    // [min, max] absolute directions (degrees, team frame) for that clear.
    static std::pair<double, double> goalieRestartClearDirs(const Vector2D& ball);

  private:
    FormationSet set_;
};

}  // namespace ss2d
