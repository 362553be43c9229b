#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "geom/angle_deg.h"
#include "geom/vector2d.h"
#include "param/player_type.h"
#include "param/server_param.h"
#include "world/dir_counts.h"

namespace ss2d::chain {

// Cycles of staleness credited to an opponent: seen `pos_count` cycles ago, he is planned
// against as if up to this many cycles nearer (passes, dribbles, shots and the ORE term). At
// 3 every plan near a player not seen this cycle looked lost (long ago: 5.0 goals against a
// game, 4.2 with 1; 0 looked worse then). Now none: against helios-base over 60 games (seeds
// 41-52) 0.65 goals for and 1.37 against a game with 0, 0.38 and 1.35 with 1 (10 wins to 7).
constexpr int kStaleCredit = 0;

// A player as the chain-action planner sees him: where he is (or will be) and how fast he can
// get elsewhere. Everything in our team's frame (we attack +x).
struct Player {
    int unum = 0;
    Vector2D pos;
    const PlayerType* type = nullptr;
    bool goalie = false;
    int pos_count = 0;           // staleness of the position, cycles
    std::optional<double> body;  // body direction (degrees), when recently seen
    Vector2D vel{0.0, 0.0};
    // Cycles he may be nearer than planned, for having been seen pos_count cycles ago.
    int staleCredit() const { return std::min(pos_count, kStaleCredit); }
};

// A predicted state: who holds the ball where, after how many cycles, and where everyone is.
struct State {
    Vector2D ball;
    int holder = 0;  // our uniform number holding (or about to control) the ball; 0 = nobody
    int time = 0;    // cycles from now
    // Their offside line (x of their second-last player or the ball) when the plan starts: a
    // pass to a teammate beyond it, and ahead of the ball, is an offside.
    double offside_x = ServerParam::PITCH_HALF_LENGTH;
    // Set at the root when an opponent is about to reach the ball: there is time for one kick
    // only, and one kick from where the ball lies reaches at most one_kick_speed[i] toward the
    // absolute direction i * 10 degrees (-180 + i * 10). Later states have no such limit.
    bool one_kick = false;
    // Set at the root: one_kick_speed holds what one kick gives from there, pressed or not; a
    // pass faster than that takes a second kick, and leaves a cycle later.
    bool kick_speed_known = false;
    std::array<double, 36> one_kick_speed{};
    double oneKickSpeedToward(const Vector2D& to) const {
        const double deg = (to - ball).th().degree();
        const int i = static_cast<int>(std::lround((deg + 180.0) / 10.0)) % 36;
        return one_kick_speed[static_cast<std::size_t>(i)];
    }
    std::vector<Player> ours;
    std::vector<Player> theirs;
    // At the root (time 0, the ball at our feet): cycles since each direction from here was
    // last in view; lanes nobody has looked down.
    bool view_known = false;
    DirCounts dir_unseen;

    const Player* teammate(int unum) const {
        for (const Player& p : ours) {
            if (p.unum == unum) return &p;
        }
        return nullptr;
    }
};

enum class Kind { Pass, LeadPass, ThroughPass, Cross, Dribble, SelfPass, Shoot, Hold, Clear };
// A dribble or a self pass: the holder keeps the ball, kicking it ahead and running after it.
inline bool keepsBall(Kind k) {
    return k == Kind::Dribble || k == Kind::SelfPass;
}
// A pass of any kind, a cross or a shot: the ball is kicked away to a point (a smart kick).
inline bool sendsBall(Kind k) {
    return k == Kind::Pass || k == Kind::LeadPass || k == Kind::ThroughPass || k == Kind::Cross ||
           k == Kind::Shoot;
}
std::string kindName(Kind k);

// One step of a plan: what the holder does, and what the planner expects of it.
struct Action {
    Kind kind = Kind::Hold;
    int from = 0;              // the holder
    int to = 0;                // the receiver (passes), else the holder
    Vector2D target;           // where the ball goes (receive point, dribble end, goal point)
    double first_speed = 0.0;  // ball speed right after the kick (0 for hold)
    int duration = 0;          // cycles until the receiver controls the ball
    int safety_margin = 0;     // cycles the fastest opponent arrives after (0: a risky pass)
    double success = 1.0;      // the chance it comes off (a shot's: shotChance())
    double cost = 0.0;         // taken off the chain's value (a dribble that turns first)
};

}  // namespace ss2d::chain
