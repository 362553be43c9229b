#pragma once

#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "agent/coach_agent.h"

namespace ss2d {

// The team's online coach. Before kick-off it sends the team graphic and gives every field
// player the fastest heterogeneous type left (kPriority's order), within the server's limit of
// pt_max players per type; the goalie keeps the default type. During the
// game it substitutes tired players at stoppages (the server allows subs_max, never in
// play_on): a substitute comes on with a full tank (stamina, recovery and capacity).
class SampleCoach final : public CoachAgent {
  public:
    explicit SampleCoach(CoachConfig config) : CoachAgent(std::move(config)) {}

    // The uniform numbers in the order they get a faster type.
    // The centre backs early: against helios-base the long balls behind our back line went to
    // its fastest forwards, and our backs had the slowest types of all (the server's).
    static constexpr int kPriority[10] = {11, 2, 3, 10, 9, 4, 5, 6, 7, 8};

    // Type per uniform number (index 1..11) for the given types: the goalie keeps the
    // default, the field players in kPriority order take the fastest types left (pt_max
    // each, the default's own included). Pure, so it can be tested.
    static std::array<int, 12> assignTypes(const PlayerTypes& types, const ServerParam& sp,
                                           const PlayerParam& pp);
    // The (unum, type) commands that take the team from `current` to `plan`, in an order the
    // server accepts: each type asked for has room (pt_max) at that moment. Pure.
    static std::vector<std::pair<int, int>> typeChanges(std::array<int, 12> current,
                                                        const std::array<int, 12>& plan,
                                                        int type_count, const PlayerParam& pp);

    // Before kick-off the types wait for the whole team, for at most kTeamWaitCycles of the
    // coach's cycles; then they go to those on the field, and a player still missing keeps
    // the type he has (`here`: index 1..11). Pure.
    static constexpr int kTeamWaitCycles = 100;
    static std::array<int, 12> keepAbsentTypes(std::array<int, 12> plan,
                                               const std::array<int, 12>& current,
                                               const std::array<bool, 12>& here);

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
    int team_wait_ = 0;  // coach cycles before kick-off spent waiting for the whole team
    bool graphic_sent_ = false;
    int subs_ = 0;
    int last_sub_cycle_ = -1000;
    std::array<int, 12> fresh_since_{};  // cycle of each unum's last substitution
    bool kick_off_counted_ = false;
    std::array<int, 64> type_uses_{};  // each type's uses, as the server counts (ids < 64)
};

}  // namespace ss2d
