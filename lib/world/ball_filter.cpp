#include "world/ball_filter.h"

#include <Eigen/Dense>
#include <cmath>

namespace ss2d {

Eigen::Matrix2d sightCovariance(double dist, double dist_sd, double dir_global, double dir_sd_deg,
                                double self_sd) {
    const double a = dir_global * M_PI / 180.0;
    Eigen::Matrix2d R;
    R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    const double tangential = dist * dir_sd_deg * M_PI / 180.0;
    Eigen::Matrix2d D = Eigen::Matrix2d::Zero();
    D(0, 0) = dist_sd * dist_sd;
    D(1, 1) = tangential * tangential;
    return R * D * R.transpose() + Eigen::Matrix2d::Identity() * self_sd * self_sd;
}

void BallFilter::reset(const Vector2D& pos, double pos_var, const Vector2D& vel, double vel_var) {
    x_ << pos.x, pos.y, vel.x, vel.y;
    P_.setZero();
    P_(0, 0) = P_(1, 1) = pos_var;
    P_(2, 2) = P_(3, 3) = vel_var;
    valid_ = true;
    markSight();
}

void BallFilter::predict(const Vector2D& accel, double accel_var) {
    if (!valid_) return;
    ++steps_since_sight_;
    // With the kick first: v1 = v + a; pos += v1; v = decay * v1.
    x_(2) += accel.x;
    x_(3) += accel.y;
    P_(2, 2) += accel_var;
    P_(3, 3) += accel_var;
    Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
    F(0, 2) = 1.0;
    F(1, 3) = 1.0;
    F(2, 2) = decay_;
    F(3, 3) = decay_;
    // The server perturbs the velocity by up to rand * |v| in each axis, uniformly.
    const double speed = std::hypot(x_(2), x_(3));
    const double q = std::pow(rand_ * speed, 2) / 3.0;
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
    Q(0, 0) = Q(1, 1) = q;
    Q(2, 2) = Q(3, 3) = q * decay_ * decay_;
    Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = q * decay_;
    x_ = F * x_;
    P_ = F * P_ * F.transpose() + Q;
}

bool BallFilter::update(const Observation& obs) {
    if (!valid_) {
        reset(obs.pos, obs.pos_cov.trace() * 0.5, obs.has_vel ? obs.vel : Vector2D(0.0, 0.0),
              obs.has_vel ? obs.vel_cov.trace() * 0.5 : 4.0);
        return true;
    }
    // Position.
    Eigen::Vector2d z(obs.pos.x, obs.pos.y);
    Eigen::Vector2d innov = z - x_.head<2>();
    Eigen::Matrix2d S = P_.topLeftCorner<2, 2>() + obs.pos_cov;
    const double mahal = innov.dot(S.ldlt().solve(innov));
    bool consistent = mahal < 16.0;
    if (consistent && obs.has_vel) {
        Eigen::Vector2d vz(obs.vel.x, obs.vel.y);
        Eigen::Vector2d vinnov = vz - x_.tail<2>();
        Eigen::Matrix2d VS = P_.bottomRightCorner<2, 2>() + obs.vel_cov;
        consistent = vinnov.dot(VS.ldlt().solve(vinnov)) < 25.0;
    }
    if (!consistent) {
        // Kicked by someone we could not foresee: start over from this sight. Without a seen
        // velocity, take it from the move since the last sight, as if the kick came right after
        // it (a ball taken as still would have the intercept table send nobody after a pass).
        const int n = steps_since_sight_;
        Vector2D vel(0.0, 0.0);
        Eigen::Matrix2d vel_cov = Eigen::Matrix2d::Identity() * 4.0;
        if (obs.has_vel) {
            vel = obs.vel;
            vel_cov = obs.vel_cov;
        } else if (n >= 1 && n <= 3) {
            double travel = 0.0;  // distance factor of n steps of a decaying ball
            for (int i = 0; i < n; ++i) travel += std::pow(decay_, i);
            const double scale = std::pow(decay_, n) / travel;
            const Eigen::Vector2d v = scale * (z - sight_pos_);
            vel = Vector2D(v(0), v(1));
            // Unsure when in those steps it was kicked: the more steps, the less sure.
            vel_cov = scale * scale * (obs.pos_cov + sight_pos_cov_) +
                      Eigen::Matrix2d::Identity() * (0.01 + 0.1 * (n - 1));
        }
        reset(obs.pos, 0.0, vel, 0.0);
        P_.topLeftCorner<2, 2>() = obs.pos_cov;
        P_.bottomRightCorner<2, 2>() = vel_cov;
        markSight();
        return false;
    }
    Eigen::Matrix<double, 4, 2> K = P_.leftCols<2>() * S.inverse();
    x_ += K * innov;
    P_ = (Eigen::Matrix4d::Identity() - K * Eigen::Matrix<double, 2, 4>::Identity()) * P_;
    if (obs.has_vel) {
        Eigen::Vector2d vz(obs.vel.x, obs.vel.y);
        Eigen::Vector2d vinnov = vz - x_.tail<2>();
        Eigen::Matrix2d VS = P_.bottomRightCorner<2, 2>() + obs.vel_cov;
        Eigen::Matrix<double, 4, 2> KV = P_.rightCols<2>() * VS.inverse();
        x_ += KV * vinnov;
        Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
        H(0, 2) = 1.0;
        H(1, 3) = 1.0;
        P_ = (Eigen::Matrix4d::Identity() - KV * H) * P_;
    }
    markSight();
    return true;
}

}  // namespace ss2d
