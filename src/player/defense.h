#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "geom/vector2d.h"
#include "param/player_type.h"
#include "param/server_param.h"
#include "world/world_model.h"

namespace ss2d {

// Cyrus2D-style blocking: the opponent who will have the ball is expected to dribble toward our
// goal (0.7 m per cycle, the paper's figure); the defender who can stand on that path first,
// before the dribbler gets there, blocks it. Everyone computes the same assignment from his
// own world model, so one player goes and the others keep the shape.
struct Blocker {
    int unum = 0;
    Vector2D pos;
    const PlayerType* type = nullptr;
};

struct BlockPlan {
    int unum = 0;    // who blocks
    Vector2D point;  // where
    int cycle = 0;   // when he is there
};

// `start`: where the opponent gets the ball, `start_cycle` cycles from now; `goal`: the point
// he heads for. Returns nothing when no blocker gets ahead of him within `horizon` cycles.
std::optional<BlockPlan> planBlock(const ServerParam& sp, const Vector2D& start, int start_cycle,
                                   const Vector2D& goal, const std::vector<Blocker>& blockers,
                                   int horizon = 30, double dribble_speed = 0.7);

// The blockers from the world model: self and recently seen teammates, goalie excluded.
std::vector<Blocker> fieldBlockers(const WorldModel& wm);

// Where a tackle should send the ball: of the directions every 10 degrees, the one whose ball
// (moved by the tackle and decaying) a teammate reaches before any opponent, furthest upfield;
// if none, the one that keeps it from them longest; in play rather than out, and away from a
// touchline it might go out over when it goes a little off. The tackler himself is frozen
// (tackle_cycles) and does not count. `accel(dir)` is the tackle's acceleration for a
// direction relative to the body. Players: positions with a top speed of ~1 m/cycle.
struct TackleChoice {
    double dir = 0.0;  // relative to the body, degrees
    bool to_teammate = false;
    Vector2D end;  // where the ball is after kTackleLookahead cycles
};
constexpr int kTackleLookahead = 20;
// Over a touchline or our goal line the ball is theirs to restart: worse than any ball still
// in play. A direction that goes out when sent kTackleSpread degrees off (the tackled man's
// kick in the same cycle adds to ours) is taken to go out with kTackleOutRisk: against
// helios-base half the kick-ins we gave away came from tackles (47 in 20 games), most of
// them ~30 degrees off the direction chosen.
constexpr double kTackleOutScore = 0.0;
constexpr double kTackleSpread = 30.0;
constexpr double kTackleOutRisk = 0.5;
TackleChoice chooseTackleDirection(const ServerParam& sp, const Vector2D& ball,
                                   const Vector2D& ball_vel,
                                   const std::function<Vector2D(double)>& accel,
                                   const std::vector<Vector2D>& teammates,
                                   const std::vector<Vector2D>& opponents);

// Team marking while they have the ball. Every player computes the same assignment from the
// formation homes (not from where teammates happen to stand), so one marker goes to each
// dangerous opponent and nobody doubles up.
struct MarkCandidate {
    int unum = 0;
    Vector2D home;       // the marker's formation home for this ball position
    double range = 0.0;  // the furthest opponent from home he takes on
};
// Greedy, most dangerous first (nearest our goal centre): each opponent gets the free candidate
// whose home is nearest, within that candidate's range. Result: (marker unum, opponent index).
std::vector<std::pair<int, int>> assignMarkers(const std::vector<MarkCandidate>& markers,
                                               const std::vector<Vector2D>& opponents);
// Where the marker of an opponent at `opp` stands: between him and our goal centre (not merely
// at a smaller x: an attacker on the byline is marked from inside, not from the goal line),
// leaning toward the ball to cut the pass, closer the nearer the ball.
Vector2D markPoint(const Vector2D& opp, const Vector2D& ball);

}  // namespace ss2d
