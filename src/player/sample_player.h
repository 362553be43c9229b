#pragma once

#include "agent/player_agent.h"
#include "simple_world.h"

namespace ss2d {

// The team's player. For now a deliberately simple behaviour on top of the agent loop:
// take the kick-off position, chase the ball when nobody of ours is nearer, kick it toward
// the opponent goal, keep a shape otherwise; the goalie guards the goal and catches.
class SamplePlayer final : public PlayerAgent {
public:
    explicit SamplePlayer(PlayerConfig config) : PlayerAgent(std::move(config)) {}

protected:
    void onMessage(const PlayerMessage& message) override;
    void decide(CommandBuffer& commands) override;

private:
    bool goalie() const { return config().goalie; }
    // Own-half home position for this uniform number, in our side's frame (x < 0 is ours).
    Vector2D homePosition() const;
    // Global frame <-> our side's frame (the right team plays toward -x).
    Vector2D toGlobal(const Vector2D& own) const;

    void decideGoalie(CommandBuffer& commands);
    void decideFieldPlayer(CommandBuffer& commands);
    bool kickTowardGoal(CommandBuffer& commands);
    void goTo(const Vector2D& target, double tolerance, double power, CommandBuffer& commands);
    void faceBall(CommandBuffer& commands);
    void turn(double angle, CommandBuffer& commands);
    bool ourSetPlay() const;
    bool restartLock();
    bool theirSetPlay() const;

    SimpleWorld world_;
    int last_move_cycle_ = -1;
    double last_turn_ = 0.0;
    int set_play_kick_cycle_ = -1;  // when we last restarted play with a kick  // body turn we expect from last cycle's command
};

}  // namespace ss2d
