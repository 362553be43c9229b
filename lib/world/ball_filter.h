#pragma once

#include <Eigen/Core>

#include "geom/vector2d.h"

namespace ss2d {

// Ball position and velocity as a Kalman filter over (x, y, vx, vy) with the server's ball
// dynamics (pos += vel; vel *= decay, noise proportional to speed). Sights come with the
// anisotropic error of a quantised distance and a rounded direction; a sight that the
// prediction cannot explain means someone kicked the ball, and the filter restarts there.
class BallFilter {
  public:
    struct Observation {
        Vector2D pos;
        Eigen::Matrix2d pos_cov;
        bool has_vel = false;
        Vector2D vel;
        Eigen::Matrix2d vel_cov;
    };

    void configure(double decay, double rand) {
        decay_ = decay;
        rand_ = rand;
    }
    // One simulation step; `accel` is a kick we know of (ours), applied before the move.
    void predict(const Vector2D& accel = Vector2D(0.0, 0.0), double accel_var = 0.0);
    // Returns false when the sight contradicted the prediction and the filter restarted.
    bool update(const Observation& obs);
    // Start from a known state (set plays place the ball; fullstate; a teammate's message).
    void reset(const Vector2D& pos, double pos_var, const Vector2D& vel, double vel_var);

    bool valid() const { return valid_; }
    Vector2D pos() const { return {x_(0), x_(1)}; }
    Vector2D vel() const { return {x_(2), x_(3)}; }
    double posStdDev() const { return std::sqrt(0.5 * (P_(0, 0) + P_(1, 1))); }
    double velStdDev() const { return std::sqrt(0.5 * (P_(2, 2) + P_(3, 3))); }

  private:
    void markSight() {
        sight_pos_ = x_.head<2>();
        sight_pos_cov_ = P_.topLeftCorner<2, 2>();
        steps_since_sight_ = 0;
    }

    Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
    Eigen::Matrix4d P_ = Eigen::Matrix4d::Identity() * 1e4;
    // The position right after the last sight (or reset) and the steps since: a restart
    // without a seen velocity takes it from the move since then.
    Eigen::Vector2d sight_pos_ = Eigen::Vector2d::Zero();
    Eigen::Matrix2d sight_pos_cov_ = Eigen::Matrix2d::Identity() * 1e4;
    int steps_since_sight_ = 0;
    bool valid_ = false;
    double decay_ = 0.94;
    double rand_ = 0.05;
};

// The covariance of a sight at `dist` (its consistent interval `dist_sd` as a standard
// deviation) and direction `dir_global` with a rounded direction, seen from a position known to
// within `self_sd`.
Eigen::Matrix2d sightCovariance(double dist, double dist_sd, double dir_global, double dir_sd_deg,
                                double self_sd);

}  // namespace ss2d
