#pragma once

#include <array>

#include "agent/coach_agent.h"

namespace ss2d {

// The team's online coach. Before kick-off it gives the fastest heterogeneous types to the
// players who run most (forwards and wide players first), within the server's limit of pt_max
// players per type; the goalie keeps the default type.
class SampleCoach final : public CoachAgent {
  public:
    explicit SampleCoach(CoachConfig config) : CoachAgent(std::move(config)) {}

    // The uniform numbers in the order they get a faster type.
    static constexpr int kPriority[10] = {11, 10, 9, 8, 7, 6, 4, 5, 2, 3};

    // Type per uniform number (index 1..11) for the given types: pure, so it can be tested.
    static std::array<int, 12> assignTypes(const PlayerTypes& types, const ServerParam& sp,
                                           const PlayerParam& pp);

  protected:
    void decide(std::vector<std::string>& commands) override;

  private:
    bool types_assigned_ = false;
};

}  // namespace ss2d
