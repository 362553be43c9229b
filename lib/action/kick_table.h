// The kick table: a grid of keep-away ball positions around the body, and the search for the
// shortest kick sequence (1 to 3 kicks) that gives the ball a requested velocity.
//
// The grid is built once from the parameters and the player type: rings between the
// player's body (plus a margin, so the ball never collides with him) and the kickable
// area (minus a margin for the kick noise), every few degrees, in the body frame (x forward).
// Each position carries its kick rate. A sequence moves the ball through grid positions
// (placed around where self will be next cycle, inertia included) and then kicks it with the
// requested velocity; every kick is checked with the KickModel (rate, power, ball_accel_max,
// ball_speed_max), and intermediate positions must stay out of the opponents' reach.
//
// Velocities are "moved velocities": the ball moves by the requested velocity in the step
// right after the last kick (its reported velocity then is that times ball_decay).
#pragma once

#include <optional>
#include <vector>

#include "action/action_context.h"
#include "geom/angle_deg.h"
#include "geom/vector2d.h"
#include "param/player_type.h"
#include "param/server_param.h"
#include "physics/kick_model.h"

namespace ss2d {

struct KickGridState {
    Vector2D rel;  // body frame: x forward, y to the right
    double dist = 0.0;
    double rate = 0.0;
    double accel_max = 0.0;  // longest acceleration a kick from here gives
};

struct KickRequest {
    Vector2D self_pos, self_vel;
    AngleDeg body;
    Vector2D ball_pos, ball_vel;
    AngleDeg dir;        // wanted direction of the ball after the last kick (absolute)
    double speed = 0.0;  // wanted moved speed (capped at ball_speed_max)
    int max_kicks = 3;
    std::vector<Threat> threats;
};

struct KickSequence {
    int kicks = 0;
    bool reached = false;  // the requested velocity is met; otherwise the fastest toward dir
    double speed = 0.0;    // moved speed after the last kick (toward dir)
    KickSolution first;    // this cycle's command
    // Where the ball is after each kick but the last (the intermediate keep-away positions).
    std::vector<Vector2D> via;
    double safety = 1e3;  // smallest margin of an intermediate position to an opponent's reach
};

class KickTable {
  public:
    struct Config {
        double inner_margin = 0.1;   // beyond player_size + ball_size
        double outer_margin = 0.15;  // inside the kickable area
        double ring_step = 0.1;
        int angle_steps = 36;
        // Unreached speed: take more kicks only if they add at least this much.
        double extra_kick_gain = 0.1;
    };

    KickTable(const ServerParam& sp, const PlayerType& type) : KickTable(sp, type, Config{}) {}
    KickTable(const ServerParam& sp, const PlayerType& type, Config config);

    const std::vector<KickGridState>& states() const { return states_; }
    const KickModel& model() const { return kick_; }
    int typeId() const { return type_id_; }
    const Config& config() const { return cfg_; }

    // The shortest sequence; nullopt when the ball is not kickable now or nothing moves it
    // toward `dir` at all.
    std::optional<KickSequence> search(const KickRequest& request) const;

    // Velocity one kick can reach exactly (the inverse kick model), for tests and skills.
    bool oneKickReaches(const Vector2D& self_pos, AngleDeg body, const Vector2D& ball_pos,
                        const Vector2D& ball_vel, const Vector2D& target_vel) const;

  private:
    KickModel kick_;
    BallModel ball_;
    double player_decay_;
    int type_id_;
    Config cfg_;
    std::vector<KickGridState> states_;
};

// A request from the current situation (self, ball, threats of the context).
KickRequest makeKickRequest(const ActionContext& ctx, AngleDeg dir, double speed,
                            int max_kicks = 3);

}  // namespace ss2d
