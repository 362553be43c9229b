#include "protocol/messages.h"

#include <array>

namespace ss2d {
namespace {

// Order matches enum PlayMode exactly (server order, then the two pseudo modes).
constexpr std::array<std::string_view, 54> kPlayModeNames{{
    "",
    "before_kick_off",
    "time_over",
    "play_on",
    "kick_off_l",
    "kick_off_r",
    "kick_in_l",
    "kick_in_r",
    "free_kick_l",
    "free_kick_r",
    "corner_kick_l",
    "corner_kick_r",
    "goal_kick_l",
    "goal_kick_r",
    "goal_l",
    "goal_r",
    "drop_ball",
    "offside_l",
    "offside_r",
    "penalty_kick_l",
    "penalty_kick_r",
    "first_half_over",
    "pause",
    "human_judge",
    "foul_charge_l",
    "foul_charge_r",
    "foul_push_l",
    "foul_push_r",
    "foul_multiple_attack_l",
    "foul_multiple_attack_r",
    "foul_ballout_l",
    "foul_ballout_r",
    "back_pass_l",
    "back_pass_r",
    "free_kick_fault_l",
    "free_kick_fault_r",
    "catch_fault_l",
    "catch_fault_r",
    "indirect_free_kick_l",
    "indirect_free_kick_r",
    "penalty_setup_l",
    "penalty_setup_r",
    "penalty_ready_l",
    "penalty_ready_r",
    "penalty_taken_l",
    "penalty_taken_r",
    "penalty_miss_l",
    "penalty_miss_r",
    "penalty_score_l",
    "penalty_score_r",
    "illegal_defense_l",
    "illegal_defense_r",
    "goalie_catch_ball_l",
    "goalie_catch_ball_r",
}};

static_assert(static_cast<std::size_t>(PlayMode::GoalieCatchBallRight) + 1 == kPlayModeNames.size(),
              "play mode table out of sync with enum");

}  // namespace

Side sideFromChar(char c) {
    if (c == 'l') return Side::Left;
    if (c == 'r') return Side::Right;
    return Side::Neutral;
}

std::string_view sideToString(Side s) {
    switch (s) {
        case Side::Left:
            return "l";
        case Side::Right:
            return "r";
        case Side::Neutral:
            break;
    }
    return "n";
}

std::string_view playModeName(PlayMode m) {
    const auto i = static_cast<std::size_t>(m);
    return i < kPlayModeNames.size() ? kPlayModeNames[i] : std::string_view{};
}

std::optional<PlayMode> playModeFromName(std::string_view name) {
    if (name.empty()) return std::nullopt;
    for (std::size_t i = 1; i < kPlayModeNames.size(); ++i) {
        if (kPlayModeNames[i] == name) return static_cast<PlayMode>(i);
    }
    return std::nullopt;
}

bool isPenaltyShootoutMode(PlayMode m) {
    switch (m) {
        case PlayMode::PenaltySetupLeft:
        case PlayMode::PenaltySetupRight:
        case PlayMode::PenaltyReadyLeft:
        case PlayMode::PenaltyReadyRight:
        case PlayMode::PenaltyTakenLeft:
        case PlayMode::PenaltyTakenRight:
        case PlayMode::PenaltyMissLeft:
        case PlayMode::PenaltyMissRight:
        case PlayMode::PenaltyScoreLeft:
        case PlayMode::PenaltyScoreRight:
            return true;
        default:
            return false;
    }
}

Side playModeSide(PlayMode m) {
    const std::string_view n = playModeName(m);
    if (n.size() > 2 && n[n.size() - 2] == '_') return sideFromChar(n.back());
    return Side::Neutral;
}

std::string_view viewWidthName(ViewWidth w) {
    switch (w) {
        case ViewWidth::Narrow:
            return "narrow";
        case ViewWidth::Normal:
            return "normal";
        case ViewWidth::Wide:
            return "wide";
    }
    return "normal";
}

std::string_view viewQualityName(ViewQuality q) {
    return q == ViewQuality::Low ? "low" : "high";
}

}  // namespace ss2d
