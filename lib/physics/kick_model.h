// Kick of rcssserver 19 (Player::kick) and its inverse.
//
//   kickable    |ball - player| <= player_size + kickable_margin + ball_size
//   power       clamped to [minpower, maxpower]; dir to [minmoment, maxmoment]
//   rate        kick_power_rate * (1 - 0.25 dir_diff/180 - 0.25 dist_ball/kickable_margin)
//               dir_diff = |direction of the ball relative to the body| (deg),
//               dist_ball = centre distance - player_size - ball_size
//   accel       polar(power * rate, body + dir) + noise; the ball then applies
//               ball_accel_max and ball_speed_max (see BallModel::movedVelocity)
//   noise       |n| uniform in [0, max_rand], direction uniform, with
//               max_rand = kick_rand * |power|/maxpower * (pos_rate + speed_rate)
//               pos_rate = 0.5 + 0.25 (dir_diff/180 + dist_ball/kickable_margin)
//               speed_rate = 0.5 + 0.5 |ball_vel| / (ball_speed_max * ball_decay)
//               kick_rand is the player type's (x kick_rand_factor_l/r with
//               team_actuator_noise)
// Accelerations of several kickers in one cycle add up before the cap.
#pragma once

#include <optional>

#include "geom/angle_deg.h"
#include "geom/vector2d.h"
#include "param/player_type.h"
#include "param/server_param.h"
#include "physics/ball_model.h"
#include "physics/physics_types.h"

namespace ss2d {

struct KickSolution {
    double power = 0.0;
    double dir = 0.0;  // relative to the body, degrees
};

class KickModel {
  public:
    KickModel() : KickModel(ServerParam{}, PlayerType::makeDefault(ServerParam{})) {}
    KickModel(const ServerParam& sp, const PlayerType& type, TeamSide side = TeamSide::Left);

    const BallModel& ball() const { return ball_; }
    double kickableArea() const { return kickable_area_; }
    double kickRand() const { return kick_rand_; }
    double maxPower() const { return max_power_; }

    bool isKickable(const Vector2D& player_pos, const Vector2D& ball_pos) const {
        return player_pos.dist2(ball_pos) <= kickable_area_ * kickable_area_;
    }
    // Power rate for a ball at centre distance `center_dist` and direction
    // difference `dir_diff_deg` from the body (sign ignored). 0 when the ball is
    // out of reach or the input is not finite. Like the server, dist_ball is not
    // clamped at 0 (an overlapping ball gives a slightly higher rate).
    double kickRate(double center_dist, double dir_diff_deg) const;
    double kickRate(const Vector2D& player_pos, AngleDeg body, const Vector2D& ball_pos) const;

    double normalizePower(double power) const;
    double normalizeDir(double dir) const;
    // Noise-free acceleration of (kick power dir), before the ball's cap.
    Vector2D accel(double power, double dir, AngleDeg body, double rate) const {
        return Vector2D::polar2vector(normalizePower(power) * rate,
                                      body + AngleDeg(normalizeDir(dir)));
    }
    // Longest acceleration one kick can give at this rate (ball_accel_max included).
    double maxAccel(double rate) const;
    // Velocity the ball moves with after the kick (before noise and decay).
    Vector2D kickedVelocity(const Vector2D& ball_vel, const Vector2D& accel) const {
        return ball_.movedVelocity(ball_vel, accel);
    }

    // Largest kick noise (length of the noise added to the acceleration).
    double noiseMax(double power, double center_dist, double dir_diff_deg, double ball_speed) const;
    double noiseMax(double power, const Vector2D& player_pos, AngleDeg body,
                    const Vector2D& ball_pos, const Vector2D& ball_vel) const;

    // (kick power dir) that makes the ball move with `target_vel` right after
    // the kick (the ball's next position is ball_pos + target_vel; its reported
    // velocity then is target_vel * ball_decay). nullopt if the rate is 0, the
    // target is faster than ball_speed_max, or it needs more than maxAccel(rate).
    std::optional<KickSolution> commandFor(const Vector2D& ball_vel, const Vector2D& target_vel,
                                           AngleDeg body, double rate) const;
    // Fastest moved speed one kick can give towards absolute direction `dir`
    // (ball_speed_max included); nullopt if that direction cannot be reached.
    std::optional<double> maxSpeedToward(const Vector2D& ball_vel, AngleDeg dir, double rate) const;

  private:
    BallModel ball_;
    double player_size_;
    double kickable_margin_;
    double kickable_area_;
    double kick_power_rate_;
    double kick_rand_;
    double min_power_, max_power_;
    double min_moment_, max_moment_;
};

}  // namespace ss2d
