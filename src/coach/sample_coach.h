#pragma once

#include <array>
#include <optional>

#include "agent/coach_agent.h"

namespace ss2d {

// The team's online coach. Before kick-off it sends the team graphic and gives the fastest
// heterogeneous types to the players who run most (forwards and wide players first), within the
// server's limit of pt_max players per type; the goalie keeps the default type. During the
// game it substitutes tired players at stoppages (the server allows subs_max, never in
// play_on): a substitute comes on with a full tank (stamina, recovery and capacity).
class SampleCoach final : public CoachAgent {
  public:
    explicit SampleCoach(CoachConfig config) : CoachAgent(std::move(config)) {}

    // The uniform numbers in the order they get a faster type.
    static constexpr int kPriority[10] = {11, 10, 9, 8, 7, 6, 4, 5, 2, 3};

    // Type per uniform number (index 1..11) for the given types: pure, so it can be tested.
    static std::array<int, 12> assignTypes(const PlayerTypes& types, const ServerParam& sp,
                                           const PlayerParam& pp);

    // A substitution now, as (unum, type): the most tired field player who said he is below
    // kTiredFraction in the last kStaminaFreshness cycles (and since his last substitution),
    // given his own type again if that type has not been used for a substitution yet, else
    // the quickest unused type with room on the field (pt_max); nullopt when none. Pure.
    struct Substitute {
        int unum = 0;
        int type = 0;
    };
    static constexpr double kTiredFraction = 0.3;
    static constexpr int kStaminaFreshness = 100;
    // `type_uses`: the server's count of each type's uses (Team::ptypeUsedCount): the
    // types worn at the first kick-off, then every substitution into a type. A type used
    // pt_max times is refused (no_left_of_that_type), the tired player's own type included,
    // unless it is the default and allow_mult_default_type is on.
    static std::optional<Substitute> chooseSubstitute(const CoachWorld& world,
                                                      const std::array<int, 12>& fresh_since,
                                                      const std::array<int, 64>& type_uses,
                                                      int now);
    // At the first kick-off the server counts every type on the field as used once per player
    // wearing it (Team::assignPlayerTypes): add ours to `used`.
    static void countKickOffTypes(const CoachWorld& world, std::array<int, 64>& used);

  protected:
    void decide(std::vector<std::string>& commands) override;

  private:
    bool types_assigned_ = false;
    bool graphic_sent_ = false;
    int subs_ = 0;
    int last_sub_cycle_ = -1000;
    std::array<int, 12> fresh_since_{};  // cycle of each unum's last substitution
    bool kick_off_counted_ = false;
    std::array<int, 64> type_uses_{};  // each type's uses, as the server counts (ids < 64)
};

}  // namespace ss2d
