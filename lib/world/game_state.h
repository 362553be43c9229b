#pragma once

#include <optional>
#include <string>

#include "debug/game_time.h"
#include "param/player_param.h"
#include "param/player_types.h"
#include "param/server_param.h"
#include "protocol/messages.h"

namespace ss2d {

// What the agent loop itself knows of the game, independent of any world model: who we are,
// the clock, the play mode, the score and the parameters the server announced.
struct GameState {
    std::string team_name;  // ours, to tell teammates from opponents in a see
    Side side = Side::Neutral;
    int unum = 0;  // 0 for the coach
    PlayMode mode = PlayMode::BeforeKickOff;
    GameTime time{0, 0};
    int our_score = 0;
    int their_score = 0;
    bool game_over = false;
    // Penalty shoot-out: the end of the field both teams shoot at (penalty_onfield_l/r, server
    // frame); Neutral until the referee announces it.
    Side penalty_field_side = Side::Neutral;
    ServerParam server_param;
    PlayerParam player_param;
    PlayerTypes player_types;

    // A new sensor time: the same cycle again means the clock is stopped (set plays).
    void advanceClock(int cycle);
    // A referee message: play mode, goals, the end of the game.
    void applyReferee(RefereeEvent event, const std::optional<PlayMode>& play_mode, Side side,
                      const std::optional<int>& number);
    void applyPlayerType(const PlayerTypeMessage& m);
};

}  // namespace ss2d
