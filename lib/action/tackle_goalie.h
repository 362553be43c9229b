// Tackle toward a direction; the goalie's catch and positioning.
#pragma once

#include <optional>
#include <vector>

#include "action/action_context.h"
#include "geom/angle_deg.h"
#include "geom/vector2d.h"
#include "param/server_param.h"
#include "protocol/command_buffer.h"
#include "world/world_model.h"

namespace ss2d {

// Tackle so the ball goes toward an absolute direction, if the success probability (tackle
// model, ball where it is now) is at least min_probability. v19: (tackle DIR [foul]) with
// DIR relative to the body.
struct TackleToward {
    AngleDeg dir;
    double min_probability = 0.8;
    bool foul = false;

    // Success probability of a tackle now (0 when impossible or banned).
    static double probability(const WorldModel& world);
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

// The goalie catches the ball when it is in our penalty area, the catch is allowed (play on,
// no catch ban) and the catch model gives at least min_probability toward the ball.
struct GoalieCatch {
    double min_probability = 0.9;
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

// The goalie stands where he leaves the fewest shots out of his reach, near the bisector of the
// angle the posts make at the ball (the cover point), for the ball where they will have it;
// facing the ball when there (a catch reaches only body +-90 degrees: both sides of him);
// moves backward when faster.
struct GoalieMove {
    double depth = 4.0;
    double tolerance = 0.7;
    double max_power = 100.0;

    // On the bisector, `depth` metres from the goal centre (less when the ball is near).
    static Vector2D guardPoint(const Vector2D& ball, double depth,
                               double goal_half_width = 0.5 * ServerParam::DEFAULT_GOAL_WIDTH);

    // What the goalie can do against a shot, for coverPoint(), from the physics models: how
    // far a shot (0.9 ball_speed_max) has gone k cycles after the kick, how far the goalie has
    // got from rest after n full dashes at the worse of the forward and back rates (standing
    // square, a shot either side is one or the other), his reliable catch length. (In place
    // he now faces the ball and dashes sideways at side_dash_rate: the cover point is planned
    // with the faster figure, as it was measured.)
    struct Reach {
        std::vector<double> shot_travel;  // [k]: metres after k cycles, k = 0..kHorizon
        std::vector<double> moved;        // [n]: metres after n dashes
        double catch_reach = 1.2;
        double goal_half_width = 0.5 * ServerParam::DEFAULT_GOAL_WIDTH;
        static constexpr int kHorizon = 30;
        static Reach of(const ServerParam& sp, const PlayerType& goalie);
    };
    // The point with the best worst-shot margin (coverMargin(), counted up to kEnoughMargin)
    // less kRunCost a metre from `from` (where the goalie is) and kGuardPull a metre from the
    // guard point: the guard point, the bisector up to kMaxCoverShift nearer the ball, and
    // with the ball within kGridRange of the goal a grid in front of the goal (a wide ball close
    // in is covered from near the near post), refined round its best point. Never nearer the
    // ball than 2.5 m, nor out of the goal area's depth plus 3 m (the guard point when no
    // candidate is within these). The run's cost keeps the point from jumping: the best
    // margins are often within decimetres of each other metres apart, and a point metres away
    // covers nothing until he is there (against helios-base the goalie chasing the margin
    // alone was 5-8 m from it at half their close shots).
    static Vector2D coverPoint(const Vector2D& ball, double depth, const Reach& r,
                               const Vector2D& from);
    static constexpr double kEnoughMargin = 0.3;
    static constexpr double kRunCost = 0.25;
    static constexpr double kGuardPull = 0.02;
    static constexpr double kMaxCoverShift = 2.0;  // metres from the guard point at most
    static constexpr double kGridRange = 25.0;
    // The ball to cover: where the fastest opponent will have it, when he gets to it before
    // any of us and within kCoverAhead cycles (a pass across the box moves the cover point as
    // it is kicked, not when it arrives: the receiver's shot comes at once); else the ball now.
    static Vector2D coverBall(const WorldModel& world);
    static constexpr int kCoverAhead = 10;
    // The worst shot's margin from goalie position `g` (< 0: some shot gets past him).
    // Stops early (returning a value below it) once the margin is known to be below stop_below.
    static double coverMargin(const Vector2D& ball, const Vector2D& g, const Reach& r,
                              double stop_below = -1e9);
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

// A shot on its way into our goal: the full-power dash, in whichever direction the v19 dash
// allows (side and back dashes at their reduced rates), that brings the ball within the
// goalie's reliable catch reach soonest before it crosses the line, and inside a catch
// rectangle his body allows: catch directions span only body +-90 degrees, so a ball that
// reaches him behind his body is not caught (against helios-base 30 of 271 goals passed
// within 1.4 m of our goalie that way). Without a turn if a dash does it: a turn costs a cycle
// the shot seldom leaves (the generic intercept turns first, and on a noisy fast ball turns
// again every cycle); else one turn, to face the ball or a point of its path (then forward
// dashes, at the full rate, not side dashes), then the dashes.
struct GoalieSave {
    struct Plan {
        double dash_dir = 0.0;  // relative to the body, degrees; meaningless when wait
        bool wait = false;      // the ball comes within reach without a dash
        int cycle = 0;          // when the ball is within reach
        // Turn first (this moment), then the dashes: the ball would reach him behind his body,
        // where no catch direction (body +-90 degrees) covers it.
        std::optional<double> turn_moment;
    };
    // Plans that bring the ball within kSolidShare of the reach come first.
    static constexpr double kSolidShare = 0.6;
    // Nothing when no dash gets there before the ball crosses the goal line (x = -52.5).
    static std::optional<Plan> plan(const ActionContext& ctx, double reach, int horizon = 20);
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

}  // namespace ss2d
