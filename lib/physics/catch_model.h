// Goalie catch of rcssserver 19 (Player::goalieCatch, heterogeneous goalie).
//
//   dir      clamped to [min_catch_angle, max_catch_angle]; the catch frame's x
//            axis points along body + dir
//   areas    rectangles from the goalie along x, catchable_area_w wide (|y| <= w/2),
//            reliable length l_min = l - delta, max length l_max = l + delta,
//            delta = catchable_area_l * (catchable_area_l_stretch - 1); edges included
//   success  inside l_min: catch_probability; between l_min and l_max:
//            catch_probability * (1 - (x - l_min) / (l_max - l_min)); outside: 0
//   failure  inside the max area but unlucky: the ball is punched, its velocity
//            mirrored across the catch direction's normal (x component negated in
//            the catch frame). Outside the max area nothing happens to the ball.
// catch_ban_cycle starts with every accepted catch command, successful or not.
#pragma once

#include "geom/angle_deg.h"
#include "geom/vector2d.h"
#include "param/player_type.h"
#include "param/server_param.h"

namespace ss2d {

class CatchModel {
  public:
    CatchModel() : CatchModel(ServerParam{}, PlayerType::makeDefault(ServerParam{})) {}
    CatchModel(const ServerParam& sp, const PlayerType& type);

    double reliableLength() const { return l_min_; }
    double maxLength() const { return l_max_; }
    double width() const { return width_; }

    double normalizeDir(double dir) const;
    // Ball in the catch frame for (catch dir) of a goalie at `pos` facing `body`.
    Vector2D catchFrame(const Vector2D& pos, AngleDeg body, double dir,
                        const Vector2D& ball_pos) const {
        return (ball_pos - pos).rotate(-(body + AngleDeg(normalizeDir(dir))));
    }
    bool inMaxArea(const Vector2D& rel) const { return inRect(rel, l_max_); }
    bool inReliableArea(const Vector2D& rel) const { return inRect(rel, l_min_); }
    // Success probability for a ball at `rel` in the catch frame.
    double probability(const Vector2D& rel) const;
    double probability(const Vector2D& pos, AngleDeg body, double dir,
                       const Vector2D& ball_pos) const {
        return probability(catchFrame(pos, body, dir, ball_pos));
    }
    // Catch direction aimed straight at the ball (clamped to the allowed range).
    double dirToward(const Vector2D& pos, AngleDeg body, const Vector2D& ball_pos) const {
        return normalizeDir(((ball_pos - pos).th() - body).degree());
    }
    // Ball velocity after a failed catch within the max area (catch_angle absolute).
    static Vector2D punchedVelocity(const Vector2D& ball_vel, AngleDeg catch_angle) {
        Vector2D v = ball_vel.rotatedVector(-catch_angle);
        v.x = -v.x;
        return v.rotate(catch_angle);
    }

  private:
    bool inRect(const Vector2D& rel, double len) const {
        return rel.x >= 0.0 && rel.x <= len && rel.y >= -width_ * 0.5 && rel.y <= width_ * 0.5;
    }

    double l_min_, l_max_, width_;
    double prob_;
    double min_angle_, max_angle_, min_moment_, max_moment_;
};

}  // namespace ss2d
