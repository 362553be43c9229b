// Tackle of rcssserver 19 (Player::tackle, client version >= 12).
//
// With the ball at `rel` in the tackler's body frame (x forward, y to the right):
//   dist   = rel.x > 0 ? tackle_dist : tackle_back_dist   (|dist| <= 1e-5: always fails;
//            the v19 default tackle_back_dist is 0, so balls behind cannot be tackled)
//   fail   = (|rel.x| / dist)^e + (|rel.y| / tackle_width)^e,
//            e = foul_exponent for a foul tackle while an opponent can kick the
//            ball, tackle_exponent otherwise; success probability 1 - fail (if fail < 1)
//   accel  (tackle dir [foul]): dir clamped to [minmoment, maxmoment];
//          power = (max_back_tackle_power + (max_tackle_power - max_back_tackle_power)
//                   * (1 - |dir|/180)) * tackle_power_rate
//                  * (1 - 0.5 |angle of rel| / 180), along body + dir
//   noise  |n| <= kick_rand * tackle_rand_factor * (pos_rate + speed_rate),
//          pos_rate = 0.5 + 0.5 (1 - fail), speed_rate as for the kick
// The ball then applies ball_accel_max / ball_speed_max (BallModel).
#pragma once

#include "geom/angle_deg.h"
#include "geom/vector2d.h"
#include "param/player_type.h"
#include "param/server_param.h"
#include "physics/physics_types.h"

namespace ss2d {

class TackleModel {
  public:
    TackleModel() : TackleModel(ServerParam{}, PlayerType::makeDefault(ServerParam{})) {}
    TackleModel(const ServerParam& sp, const PlayerType& type, TeamSide side = TeamSide::Left);

    // Ball position in the body frame of a player at `player_pos` facing `body`.
    static Vector2D relativeBall(const Vector2D& player_pos, AngleDeg body,
                                 const Vector2D& ball_pos) {
        return (ball_pos - player_pos).rotate(-body);
    }

    // Failure probability; >= 1 means the tackle cannot succeed. `foul` selects
    // foul_exponent: pass true only for a foul tackle while some opponent has
    // the ball within its kickable area (the server checks that itself).
    double failProbability(const Vector2D& rel, bool foul = false) const;
    double successProbability(const Vector2D& rel, bool foul = false) const;
    double successProbability(const Vector2D& player_pos, AngleDeg body, const Vector2D& ball_pos,
                              bool foul = false) const {
        return successProbability(relativeBall(player_pos, body, ball_pos), foul);
    }

    double normalizeDir(double dir) const;
    // Acceleration length of (tackle dir) with the ball at `rel`.
    double effectivePower(double dir, const Vector2D& rel) const;
    // Noise-free acceleration vector (absolute frame) of a successful tackle.
    Vector2D accel(double dir, AngleDeg body, const Vector2D& rel) const {
        return Vector2D::polar2vector(effectivePower(dir, rel), body + AngleDeg(normalizeDir(dir)));
    }
    // Largest tackle noise for a ball at `rel` moving with speed `ball_speed`.
    double noiseMax(const Vector2D& rel, double ball_speed, bool foul = false) const;

  private:
    double tackle_dist_, tackle_back_dist_, tackle_width_;
    double exponent_, foul_exponent_;
    double power_rate_, max_power_, max_back_power_;
    double min_moment_, max_moment_;
    double noise_rand_;  // kick_rand * tackle_rand_factor
    double ball_speed_max_, ball_decay_;
};

}  // namespace ss2d
