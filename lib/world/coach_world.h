#pragma once

#include <array>
#include <optional>
#include <string>

#include "geom/vector2d.h"
#include "protocol/messages.h"
#include "world/game_state.h"

namespace ss2d {

// The online coach's picture: see_global gives exact positions and velocities, so there is
// nothing to filter. What the coach must work out is who is who and what they are: our
// players' types come from change_player_type; the opponents' are announced only as
// "changed", so they are inferred from how fast each opponent is seen to run.
// Positions are in OUR TEAM'S FRAME (we attack +x).
class CoachWorld {
  public:
    struct Player {
        bool seen = false;
        bool goalie = false;
        Vector2D pos, vel;
        double body = 0.0, neck = 0.0;
        int type = 0;            // ours: exact; theirs: the inferred type (0 until changed)
        bool type_known = true;  // false for an opponent whose type changed and is not inferred
        double max_speed_seen = 0.0;  // after-decay speed, the largest seen
        bool kicking = false, tackling = false;
        Card card = Card::None;
    };

    GameState& game() { return game_; }
    const GameState& game() const { return game_; }

    void handle(const CoachMessage& message);

    const Player& teammate(int unum) const { return ours_[static_cast<std::size_t>(unum - 1)]; }
    const Player& opponent(int unum) const { return theirs_[static_cast<std::size_t>(unum - 1)]; }
    const std::optional<Vector2D>& ballPos() const { return ball_pos_; }
    const Vector2D& ballVel() const { return ball_vel_; }
    const std::string& opponentName() const { return their_name_; }
    // What a teammate last said of his stamina (lib/comm StaminaItem, stamina_max units) and
    // when we heard it; nullopt if he never did.
    struct HeardStamina {
        double fraction = 1.0;
        int time = 0;
    };
    std::optional<HeardStamina> teammateStamina(int unum) const {
        if (unum < 1 || unum > 11) return std::nullopt;
        return heard_stamina_[static_cast<std::size_t>(unum - 1)];
    }

  private:
    Vector2D frame(double x, double y) const {
        return game_.side == Side::Right ? Vector2D(-x, -y) : Vector2D(x, y);
    }
    void inferOpponentType(Player& p);

    GameState game_;
    std::array<Player, 11> ours_{}, theirs_{};
    std::optional<Vector2D> ball_pos_;
    Vector2D ball_vel_;
    std::string their_name_;
    std::array<std::optional<HeardStamina>, 11> heard_stamina_{};
};

}  // namespace ss2d
