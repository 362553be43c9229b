#pragma once

#include "agent/player_agent.h"

namespace ss2d {

// The team's player. For now a deliberately simple behaviour on the world model: take the
// kick-off position, chase the ball when nobody of ours is nearer, kick it toward the opponent
// goal, keep a shape otherwise; the goalie guards the goal and catches. The neck follows the
// ball and the view width follows its distance.
class SamplePlayer final : public PlayerAgent {
public:
    explicit SamplePlayer(PlayerConfig config) : PlayerAgent(std::move(config)) {}

protected:
    void decide(CommandBuffer& commands) override;

private:
    bool goalie() const { return config().goalie; }
    // Home position for this uniform number in our frame (we defend x < 0), slid with the ball.
    Vector2D homePosition() const;

    void decideGoalie(CommandBuffer& commands);
    void decideFieldPlayer(CommandBuffer& commands);
    bool kickTowardGoal(CommandBuffer& commands);
    void goTo(const Vector2D& target, double tolerance, double power, CommandBuffer& commands);
    void turn(double angle, CommandBuffer& commands);
    void scan(CommandBuffer& commands);
    void lookAtBall(CommandBuffer& commands);
    bool ourSetPlay() const;
    bool theirSetPlay() const;
    bool restartLock();
    int teammatesNearerToBall() const;
    double nearestOpponentToBall() const;

    int set_play_kick_cycle_ = -1;  // when we last restarted play with a kick
};

}  // namespace ss2d
