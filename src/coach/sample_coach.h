#pragma once

#include "agent/coach_agent.h"

namespace ss2d {

// The team's online coach. For now it watches (eye on, see_global every cycle) and keeps the
// game state; player-type assignment, substitutions and advice come with the team-play work.
class SampleCoach final : public CoachAgent {
public:
    explicit SampleCoach(CoachConfig config) : CoachAgent(std::move(config)) {}

protected:
    void onMessage(const CoachMessage& message) override;
    void decide(std::vector<std::string>& commands) override;

private:
    int last_seen_cycle_ = -1;
};

}  // namespace ss2d
