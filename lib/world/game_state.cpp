#include "world/game_state.h"

namespace ss2d {

void GameState::advanceClock(int cycle) {
    if (cycle == time.cycle) {
        ++time.stopped;
    } else {
        time = GameTime{cycle, 0};
    }
}

void GameState::applyReferee(RefereeEvent event, const std::optional<PlayMode>& play_mode,
                             Side event_side, const std::optional<int>& number) {
    if (play_mode) mode = *play_mode;
    if (event == RefereeEvent::PenaltyOnfield) penalty_field_side = event_side;
    if (event == RefereeEvent::TimeUp || event == RefereeEvent::TimeUpWithoutATeam ||
        mode == PlayMode::TimeOver) {
        game_over = true;
    }
    // goal_l_N carries the scorer's new total, which also repairs a missed message.
    if (event == RefereeEvent::Goal && number) {
        (event_side == side ? our_score : their_score) = *number;
    }
}

void GameState::applyPlayerType(const PlayerTypeMessage& m) {
    PlayerType t = PlayerType::makeDefault(server_param);
    t.apply(m.values);
    player_types.set(t);
}

}  // namespace ss2d
