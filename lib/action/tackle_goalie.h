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

// The goalie stands on the bisector of the angle the posts make at the ball, `depth` metres
// from the goal centre (less when the ball is near; the guard point), or a little further out
// where that leaves shots out of his reach (the cover point); facing the ball when there (a
// catch reaches only body +-90 degrees: both sides of him); moves backward when faster.
struct GoalieMove {
    double depth = 4.0;
    double tolerance = 0.7;
    double max_power = 100.0;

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
    // The guard point, or nearer the ball on the same bisector when from there some shot into
    // the goal mouth passes out of his reach (a wide ball close in: at the depth rule the goalie
    // hugs the line, metres from the near post). The deepest point on the bisector from which
    // every shot is reachable; if none, the one with the least shortfall, unless that still
    // leaves more than kMaxShortfall metres (then the guard point). Never more than
    // kMaxCoverShift from the guard point, nor nearer the ball than 2.5 m, nor out of the goal
    // area's depth plus 3 m. With the ball within kGridRange of the goal and some shot still
    // out of reach, the point off the bisector (toward the near post) with the best worst-shot
    // margin, when that beats the bisector's by 0.1 m and is within kMaxShortfall.
    static Vector2D coverPoint(const Vector2D& ball, double depth, const Reach& r);
    static constexpr double kMaxShortfall = -0.5;
    static constexpr double kMaxCoverShift = 2.0;  // metres from the guard point at most
    // Within this distance of the goal centre the point may leave the bisector (see coverPoint).
    static constexpr double kGridRange = 25.0;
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
