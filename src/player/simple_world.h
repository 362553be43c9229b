#pragma once

#include <optional>

#include "geom/vector2d.h"
#include "protocol/messages.h"

namespace ss2d {

// A deliberately small picture of the field for the first behaviour: where am I (from pairs of
// seen landmarks), where is the ball, and which seen players are nearer to it. The real world
// model (lib/world) replaces it; until then it keeps the sample team playing.
// All positions are in the server's global frame (left goal at x = -52.5).
class SimpleWorld {
public:
    void onSenseBody(const SenseBodyMessage& body);
    void onSee(const SeeMessage& see, const std::string& our_team);
    // A new cycle: self and ball are carried forward by their last known motion, so cycles
    // without a see still have an estimate. `turned` is the body turn we commanded last cycle.
    void newCycle(int cycle, double turned);

    bool selfKnown() const { return self_known_; }
    const Vector2D& selfPos() const { return self_pos_; }
    double bodyDir() const { return body_dir_; }   // global, degrees
    double headAngle() const { return head_angle_; }  // relative to body
    double speed() const { return speed_; }
    double stamina() const { return stamina_; }

    bool ballKnown() const { return ball_seen_cycle_ >= 0; }
    int ballAge() const { return cycle_ - ball_seen_cycle_; }
    const Vector2D& ballPos() const { return ball_pos_; }
    const Vector2D& ballVel() const { return ball_vel_; }
    double ballDist() const { return self_pos_.dist(ball_pos_); }
    double ballDirFromBody() const;  // relative to body, degrees
    // Seen teammates closer to the ball than I am (this cycle's see).
    int teammatesCloserToBall() const { return teammates_closer_; }
    // The nearest seen opponent's distance to the ball (large when none seen).
    double nearestOpponentToBall() const { return opp_to_ball_; }

private:
    int cycle_ = 0;
    bool self_known_ = false;
    Vector2D self_pos_{0.0, 0.0};
    double body_dir_ = 0.0;
    double head_angle_ = 0.0;
    double speed_ = 0.0;
    double stamina_ = 8000.0;
    int ball_seen_cycle_ = -1;
    Vector2D ball_pos_{0.0, 0.0};
    Vector2D ball_vel_{0.0, 0.0};
    Vector2D last_seen_ball_{0.0, 0.0};
    Vector2D self_vel_{0.0, 0.0};
    int teammates_closer_ = 0;
    double opp_to_ball_ = 1000.0;
};

}  // namespace ss2d
