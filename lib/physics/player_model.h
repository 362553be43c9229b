// Player body physics of rcssserver 19: dash (bipedal, with direction), turn,
// turn_neck, movement and the per-cycle stamina update.
//
// Dash (leg.cpp, Player::applyDashEffect). A (dash power dir) drives both legs
// with the same command; (dash (l p d) (r p d)) drives them separately.
//   power  clamped to [min_dash_power, max_dash_power]  (v19 default min is 0:
//          negative powers become 0 and the dash does nothing; dash backwards
//          with dir 180 instead)
//   dir    clamped to [min_dash_angle, max_dash_angle], rounded to dash_angle_step
//   need   per leg: power >= 0 ? power / 2 : -power; the legs' sum is capped to
//          stamina + extra_stamina and split back onto the legs
//   accel  per leg: effort * leg_power * dir_rate(dir) * dash_power_rate along
//          body + dir (reversed for negative power), divided by the team's
//          slowness_on_top when pos.y < 0
//          dir_rate = |dir| <= 90 ? side + (1 - side) (1 - |dir| / 90)
//                                 : back - (back - side) (1 - (|dir| - 90) / 90)
//   body   accel = mean of the two legs' accelerations; if the left leg dashed,
//          the body also turns by (v_l - v_r) . e_body / (2 player_size) radians
// Movement (object.cpp): accel capped to player_accel_max, then the moved
// velocity to the type's player_speed_max (both x slowness when y < 0, and only
// when accel != 0), noise |n| <= player_rand |u|, pos += u, vel = u * decay.
// Turn: body += moment / (1 + inertia_moment * |vel|), times (1 + r), |r| <= player_rand.
#pragma once

#include <cmath>
#include <optional>

#include "geom/angle_deg.h"
#include "geom/vector2d.h"
#include "param/player_type.h"
#include "param/server_param.h"
#include "physics/physics_types.h"
#include "physics/stamina_model.h"

namespace ss2d {

// Everything that changes about a player from cycle to cycle. The stamina part
// is the StaminaState base (stamina, effort, recovery, capacity).
struct PlayerState : StaminaState {
    Vector2D pos;
    Vector2D vel;  // after the last decay, as the server reports it
    AngleDeg body;
    double neck = 0.0;  // relative to the body, degrees
};

// One leg's part of a bipedal dash command.
struct LegDash {
    double power = 0.0;
    double dir = 0.0;
};

// What a dash command does to the player this cycle.
struct DashEffect {
    bool active = false;    // false: the server ignores it (no power)
    Vector2D accel;         // pushed on the player (before player_accel_max)
    double consumed = 0.0;  // stamina taken
    double turn = 0.0;      // noise-free body rotation of the bipedal model, degrees
};

class PlayerModel {
  public:
    PlayerModel() : PlayerModel(ServerParam{}, PlayerType::makeDefault(ServerParam{})) {}
    PlayerModel(const ServerParam& sp, const PlayerType& type, TeamSide side = TeamSide::Left);

    const StaminaModel& stamina() const { return stamina_; }
    double decay() const { return decay_; }
    double speedMax() const { return speed_max_; }
    double accelMax() const { return accel_max_; }
    double size() const { return size_; }
    double inertiaMoment() const { return inertia_; }
    double dashPowerRate() const { return dash_power_rate_; }
    // Actuator noise: player_rand (x prand_factor with team_actuator_noise).
    double rand() const { return rand_; }

    // ---- Dash. ----
    double normalizeDashPower(double power) const;
    // Clamped and rounded to dash_angle_step like the server.
    double normalizeDashDir(double dir) const;
    // Direction factor for an already normalised dir, in [0, 1].
    double dashDirRate(double dir) const;
    // Stamina a (dash power dir) needs before the stamina cap.
    double dashStaminaNeed(double power) const;
    // |effort * power * dir_rate * dash_power_rate| for a normalised command:
    // the acceleration without stamina limit and slowness.
    double dashAccelMagnitude(double power, double dir, double effort) const;
    // Power that gives acceleration `accel` in direction dir with `effort`;
    // nullopt if it needs more than max_dash_power (or the rate is 0).
    std::optional<double> dashPowerFor(double accel, double dir, double effort) const;

    // Effect of (dash power dir) on state s (uses s.pos, s.vel, s.body, stamina).
    DashEffect dashEffect(const PlayerState& s, double power, double dir = 0.0) const;
    // Effect of a bipedal dash; an absent leg is not commanded.
    DashEffect legDashEffect(const PlayerState& s, const std::optional<LegDash>& left,
                             const std::optional<LegDash>& right) const;

    // ---- Movement. ----
    // Limits at a position (slowness_on_top applies when pos.y < 0).
    double maxAccelAt(const Vector2D& pos) const {
        return pos.y < 0.0 ? accel_max_ * slow_ : accel_max_;
    }
    double maxSpeedAt(const Vector2D& pos) const {
        return pos.y < 0.0 ? speed_max_ * slow_ : speed_max_;
    }
    // Velocity the player moves with this step (before noise and decay).
    Vector2D movedVelocity(const Vector2D& pos, const Vector2D& vel, const Vector2D& accel) const {
        if (accel.x == 0.0 && accel.y == 0.0) return vel;
        Vector2D a = accel;
        const double amax = maxAccelAt(pos);
        if (a.r2() > amax * amax) a *= amax / a.r();
        Vector2D u = vel + a;
        const double smax = maxSpeedAt(pos);
        if (u.r2() > smax * smax) u *= smax / u.r();
        return u;
    }
    // pos += u, vel = u * decay (no stamina update).
    void move(PlayerState& s, const Vector2D& accel) const {
        const Vector2D u = movedVelocity(s.pos, s.vel, accel);
        s.pos += u;
        s.vel = u * decay_;
    }
    // Largest movement noise for moved velocity u: rand * |u|.
    double moveNoiseMax(const Vector2D& moved_vel) const { return rand_ * moved_vel.r(); }

    // ---- Whole cycles (noise free, stamina recovery included). ----
    PlayerState dash(const PlayerState& s, double power, double dir = 0.0) const;
    PlayerState legDash(const PlayerState& s, const std::optional<LegDash>& left,
                        const std::optional<LegDash>& right) const;
    // n cycles of the same dash.
    PlayerState dashRepeated(const PlayerState& s, double power, double dir, int n) const;
    PlayerState turn(const PlayerState& s, double moment) const;
    // A cycle without dash or turn (kick, catch, tackle, turn_neck only, nothing).
    PlayerState idle(const PlayerState& s) const;

    // ---- Turn. ----
    double normalizeMoment(double moment) const;
    // Body rotation (degrees) of (turn moment) at speed |vel|, noise free.
    double effectiveTurn(double moment, double speed) const {
        return normalizeMoment(moment) / (1.0 + inertia_ * speed);
    }
    // Largest rotation to the right (positive) at this speed.
    double maxTurn(double speed) const { return max_moment_ / (1.0 + inertia_ * speed); }
    // Moment that rotates by `angle` degrees at this speed; nullopt if out of range.
    std::optional<double> momentForTurn(double angle, double speed) const;
    // Largest deviation of a rotation from its noise-free value.
    double turnNoiseMax(double rotation) const { return rand_ * std::fabs(rotation); }

    // ---- Neck (relative to the body, not normalised, only clamped). ----
    double normalizeNeckMoment(double moment) const;
    double turnNeck(double neck, double moment) const;

  private:
    Vector2D legAccel(const PlayerState& s, double cmd_power, double dir, double leg_used) const;

    StaminaModel stamina_;
    double decay_;
    double speed_max_;
    double accel_max_;
    double size_;
    double inertia_;
    double dash_power_rate_;
    double rand_;
    double slow_;  // slowness_on_top for this team
    double min_dash_power_, max_dash_power_;
    double min_dash_angle_, max_dash_angle_, dash_angle_step_;
    double side_rate_, back_rate_;
    double min_moment_, max_moment_;
    double min_neck_moment_, max_neck_moment_;
    double min_neck_angle_, max_neck_angle_;
};

}  // namespace ss2d
