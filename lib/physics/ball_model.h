// Ball movement as rcssserver 19 simulates it (object.cpp MPObject::_inc):
//
//   if accel != 0:  accel capped to ball_accel_max, u = vel + accel,
//                   u capped to ball_speed_max
//   else:           u = vel               (no speed cap without acceleration)
//   u += noise      |noise| uniform in [0, ball_rand * |u|], direction uniform
//   pos += u;  vel = u * ball_decay
//
// Wind is 0 on a stock server (wind_rand 0) and not modelled. Goal posts are
// in collision.h (movePastPosts); collisions with players in collision.h.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "geom/vector2d.h"
#include "param/server_param.h"

namespace ss2d {

struct BallState {
    Vector2D pos;
    Vector2D vel;  // velocity after the last decay (what the server reports)
};

// Worst-case distance between the real and the predicted position/velocity.
struct NoiseBound {
    double pos = 0.0;
    double vel = 0.0;
};

class BallModel {
  public:
    static constexpr int kNever = std::numeric_limits<int>::max();

    BallModel() : BallModel(ServerParam{}) {}
    explicit BallModel(const ServerParam& sp);

    double decay() const { return decay_; }
    double speedMax() const { return speed_max_; }
    double accelMax() const { return accel_max_; }
    double rand() const { return rand_; }
    double size() const { return size_; }

    // ---- One step. ----
    // accel scaled down to ball_accel_max if longer.
    Vector2D capAccel(const Vector2D& accel) const {
        const double r2 = accel.r2();
        if (r2 > accel_max_ * accel_max_) return accel * (accel_max_ / std::sqrt(r2));
        return accel;
    }
    // Velocity the ball moves with this step (before noise and decay). Like the
    // server, the speed cap is only applied when there is an acceleration.
    Vector2D movedVelocity(const Vector2D& vel, const Vector2D& accel) const {
        if (accel.x == 0.0 && accel.y == 0.0) return vel;
        Vector2D u = vel + capAccel(accel);
        const double r2 = u.r2();
        if (r2 > speed_max_ * speed_max_) u *= speed_max_ / std::sqrt(r2);
        return u;
    }
    // Noise-free server step (summed accelerations of all kicks this cycle).
    BallState step(const BallState& s, const Vector2D& accel = Vector2D()) const {
        const Vector2D u = movedVelocity(s.vel, accel);
        return {s.pos + u, u * decay_};
    }
    // Largest movement noise of one step for moved velocity u: ball_rand * |u|.
    double stepNoiseMax(const Vector2D& moved_vel) const { return rand_ * moved_vel.r(); }

    // ---- Free movement, closed forms (no acceleration, no noise). ----
    // n < 0 is treated as 0.
    double decayPow(int n) const { return n <= 0 ? 1.0 : std::pow(decay_, n); }
    // 1 + d + ... + d^(n-1): distance factor of n steps.
    double travelFactor(int n) const;
    // Distance covered in n steps by a ball whose first moved speed is `first_speed`.
    double distanceAfter(double first_speed, int n) const { return first_speed * travelFactor(n); }
    // How far a ball rolls in all before it stops (the limit of distanceAfter).
    double rollDistance(double first_speed) const { return first_speed / (1.0 - decay_); }
    double speedAfter(double first_speed, int n) const { return first_speed * decayPow(n); }
    Vector2D velAfter(const Vector2D& vel, int n) const { return vel * decayPow(n); }
    Vector2D posAfter(const Vector2D& pos, const Vector2D& vel, int n) const {
        return pos + vel * travelFactor(n);
    }
    BallState stateAfter(const BallState& s, int n) const {
        return {posAfter(s.pos, s.vel, n), velAfter(s.vel, n)};
    }
    // Total distance until the ball stops: speed / (1 - decay); +inf if decay >= 1.
    double stopDistance(double speed) const;
    Vector2D stopPoint(const Vector2D& pos, const Vector2D& vel) const;

    // Fewest steps after which a ball with first moved speed `first_speed` has
    // covered at least `dist`. 0 for dist <= 0; kNever when it stops short (or bad input).
    int cyclesToTravel(double first_speed, double dist) const;
    // First moved speed that covers exactly `dist` in n steps. It may exceed
    // speedMax() (compare before using it). nullopt for n < 1, dist < 0 or non-finite.
    std::optional<double> firstSpeedFor(double dist, int n) const;
    // Speed the ball has (reported velocity) at the moment it has covered
    // `dist` in n steps, i.e. firstSpeedFor(dist, n) * decay^n.
    std::optional<double> arrivalSpeed(double dist, int n) const;

    // Worst-case accumulated ball_rand noise after n free steps starting with
    // moved speed `first_speed` (triangle inequality, compounding included).
    NoiseBound noiseBound(double first_speed, int n) const;

  private:
    double decay_;
    double speed_max_;
    double accel_max_;
    double rand_;
    double size_;
};

}  // namespace ss2d
