#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "geom/vector2d.h"
#include "protocol/messages.h"
#include "protocol/player_command.h"
#include "world/ball_filter.h"
#include "world/dir_counts.h"
#include "world/game_state.h"
#include "world/intercept_table.h"
#include "world/self_localizer.h"

namespace ss2d {

// Every position, velocity and direction here is in OUR TEAM'S FRAME: we attack toward +x,
// whichever side the server put us on (for the right team the server's frame is turned by
// 180 degrees). Counts are cycles since the quantity was last observed (0 = this cycle).

struct SelfObject {
    Side side = Side::Neutral;
    int unum = 0;
    bool goalie = false;
    int type = 0;
    Vector2D pos{0.0, 0.0};
    Vector2D vel{0.0, 0.0};
    double body = 0.0;  // global body direction
    double neck = 0.0;  // relative to the body
    double head() const;
    int pos_count = 1000;
    double pos_error = 1e3;  // bound from the localisation's particle spread
    double body_error = 180.0;
    double stamina = 8000.0, effort = 1.0, recovery = 1.0, capacity = 130600.0;
    double speed = 0.0;
    ViewWidth view_width = ViewWidth::Normal;
    ViewQuality view_quality = ViewQuality::High;
    ArmState arm;
    int tackle_expires = 0;
    int catch_ban = 0;  // cycles until a catch is possible again (catch_ban_cycle)
    Card card = Card::None;
    bool collision_ball = false, collision_player = false, collision_post = false;
    int foul_charged = 0;
    Side focus_side = Side::Neutral;
    int focus_unum = 0;
};

struct BallObject {
    Vector2D pos{0.0, 0.0};
    Vector2D vel{0.0, 0.0};
    int pos_count = 1000;
    int vel_count = 1000;
    int seen_count = 1000;  // cycles since the ball was last in a see message
    double dist_from_self = 1e3;
    bool known() const { return pos_count < 1000; }
};

struct PlayerObject {
    Side side = Side::Neutral;  // Neutral: team unknown
    int unum = 0;               // 0: unknown
    bool goalie = false;
    int type = -1;  // -1: unknown
    Vector2D pos{0.0, 0.0};
    Vector2D vel{0.0, 0.0};
    std::optional<double> body;  // global
    std::optional<double> neck;  // relative to body
    std::optional<double> point_dir;
    bool tackling = false, kicking = false;
    Card card = Card::None;
    int pos_count = 0, vel_count = 1000, body_count = 1000;
    int unum_count = 1000;  // cycles since the number was last seen with the player
    double pos_var = 1.0;
    double dist_from_self = 1e3;
    double dist_from_ball = 1e3;
};

// A pass a teammate announced by say (comm::PassItem): who passes to whom, where the ball goes.
struct HeardPass {
    int sender = 0;
    int receiver = 0;
    Vector2D target{0.0, 0.0};
    GameTime time;  // when we heard it
};

// What a player takes from the server's fullstate messages (sent with server::fullstate_l/r):
//   None     nothing (the normal game)
//   All      everything: ball, self and players exact
//   Players  the players exact; ball and self from our own senses
//   Seen     the players exact as of the last cycle we had them in view (within our view cone
//            or visible_distance), carried on while unseen as the tracker does: perfect sight
//            with our own coverage
//   Shared   as Seen, but also when any teammate had them in view (his true head, a normal
//            view width assumed): perfect sight shared by the whole team without delay
//   SharedAtBall  as Shared while we are within kAtBallDist of the ball (at it, or about to
//            be), else as Seen: the team's sight for the player who decides with the ball
//   Ball     the ball exact; self and players from our own senses
//   Opponents, Teammates  as Players, for that side only; the other from our own senses
// The modes after All measure what a better picture of some part would be worth.
enum class FullstateUse {
    None,
    All,
    Players,
    Seen,
    Shared,
    SharedAtBall,
    Ball,
    Opponents,
    Teammates
};
std::optional<FullstateUse> parseFullstateUse(std::string_view name);

// The player's picture of the game, built from the server's sensor messages and from the
// commands it sent (which say how self and ball will move). It knows the timing quirks: see
// before or after sense_body, cycles without a see, view widths changing, lost commands (the
// sense_body counters tell whether a command was executed).
class WorldModel {
  public:
    WorldModel();

    GameState& game() { return game_; }
    const GameState& game() const { return game_; }

    // Who we are before the server says more: our team name and whether we are the goalie;
    // `trust_fullstate` takes fullstate messages as the truth when the server sends them.
    void configure(const std::string& team_name, bool goalie, bool trust_fullstate);
    void setFullstateUse(FullstateUse use) { fullstate_use_ = use; }
    // FullstateUse::SharedAtBall: the ball within this distance of self.
    static constexpr double kAtBallDist = 3.0;
    // Who we are, once the server told us.
    void setSelf(Side side, int unum, bool goalie);

    // Every message the server sends goes here: the game state (init, parameters, types,
    // clock, referee, score) and the world (sensors) are updated from it.
    void handle(const PlayerMessage& message);

    // Sensor messages. onSenseBody starts a new cycle (or a stopped-clock step).
    void onSenseBody(const SenseBodyMessage& m);
    void onSee(const SeeMessage& m);
    void onHear(const HearMessage& m);
    void onFullState(const FullStateMessage& m);
    void onChangePlayerType(const ChangePlayerTypeMessage& m);
    // The commands sent this cycle, read back from the datagram.
    void onCommandsSent(const std::vector<PlayerCommand>& commands);

    const SelfObject& self() const { return self_; }
    const BallObject& ball() const { return ball_; }
    const std::vector<PlayerObject>& players() const { return players_; }
    std::vector<const PlayerObject*> teammates() const;
    std::vector<const PlayerObject*> opponents() const;

    // Offside line (x of the second-last opponent or the ball, at least 0) and our defence
    // line (x of our second-last player or the ball, at most 0), team frame.
    double offsideLineX() const { return offside_line_x_; }
    double ourDefenceLineX() const { return our_defence_line_x_; }

    // Who reaches the ball first, on its predicted path (computed on first use each update).
    // Result ids: -1 is self, otherwise the index into players().
    const InterceptTable& intercept() const;
    int selfInterceptCycle() const;
    const InterceptResult* fastestTeammate() const;
    const InterceptResult* fastestOpponent() const;

    // Cycles since the direction `dir_deg` (global, team frame) around self was last inside
    // the view cone of a see, in sectors of kDirSectorDeg; what a neck looks for beside the
    // players it already knows (a player never seen is in no list).
    static constexpr int kDirSectors = DirCounts::kSectors;
    static constexpr double kDirSectorDeg = DirCounts::kSectorDeg;
    int dirCount(double dir_deg) const { return dir_count_.at(dir_deg); }
    const DirCounts& dirCounts() const { return dir_count_; }

    // Whether `p` is in our view cone now, `margin_deg` inside its edges.
    bool inViewCone(const Vector2D& p, double margin_deg) const;

    bool selfKickable() const;
    bool selfCatchable() const;
    bool selfTackleable() const;
    bool kickableBy(const PlayerObject& p) const;

    // Hook for team communication: a teammate's say, decoded with lib/comm (anything else is
    // ignored); its ball and players go to onHeardBall/onHeardPlayer, one cycle older than
    // the sender's knowledge (we hear in the cycle after the say).
    void onTeammateSaid(int unum, double dir, std::string_view text);
    // The last pass a teammate announced, if any (check its time for freshness).
    std::optional<HeardPass> heardPass() const { return heard_pass_; }
    // The stamina a teammate last told us (stamina_max units); -1 if never heard or no such unum.
    double teammateStamina(int unum) const;
    // Facts a teammate told us, `age` cycles old; they replace only older knowledge of ours.
    void onHeardBall(const Vector2D& pos, const Vector2D& vel, int age);
    void onHeardPlayer(Side side, int unum, const Vector2D& pos, int age);

    // Team frame <-> server frame.
    Vector2D toTeamFrame(const Vector2D& global) const;
    double toTeamFrameDir(double global_deg) const;

  private:
    void updateSelfFromSight(const SeeMessage& m);
    void updateBallFromSight(const SeeMessage& m);
    void updatePlayersFromSight(const SeeMessage& m);
    void removeGhosts(const SeeMessage& m);
    void updateLines();
    void applyTeammateTypes();
    void stepPlayers();
    static void stepUnseen(PlayerObject& p, double decay);
    // Fullstate Seen/Shared: `who` is within our view (or, teammates_too, a teammate's).
    bool inSightOfTeam(const FullStateMessage& m, const FullStatePlayer& who,
                       bool teammates_too) const;
    void markSeenDirections();
    std::optional<Vector2D> refereeBallSpot() const;
    void stepAheadOfSenseBody();
    const PlayerType& selfType() const;

    GameState game_;
    SelfObject self_;
    BallObject ball_;
    std::vector<PlayerObject> players_;
    SelfLocalizer localizer_;
    BallFilter ball_filter_;

    // What we commanded last cycle, to predict this one.
    std::optional<DashCommand> last_dash_;
    std::optional<TurnCommand> last_turn_;
    std::optional<KickCommand> last_kick_;
    std::optional<MoveCommand> last_move_;
    std::optional<TackleCommand> last_tackle_;
    std::optional<CatchCommand> last_catch_;
    std::optional<TurnNeckCommand> last_turn_neck_;
    int last_turn_neck_count_ = 0;
    int last_counts_[4] = {0, 0, 0, 0};  // kick dash turn move, from the previous sense_body
    int last_sense_time_ = -1;
    FullstateUse fullstate_use_ = FullstateUse::None;
    // FullstateUse::Seen/Shared: each player as last in view, by side (left, right) and unum.
    std::array<std::array<std::optional<PlayerObject>, 12>, 2> fullstate_memory_;
    int last_see_time_ = -1;
    int stepped_by_see_ = -1;
    PlayMode last_mode_ =
        PlayMode::BeforeKickOff;  // a see stepped the world to this cycle before its sense_body
    mutable InterceptTable intercept_;
    mutable long intercept_generation_ = -1;
    long generation_ = 0;  // bumped by every sensor update
    DirCounts dir_count_;
    double offside_line_x_ = 0.0;
    double our_defence_line_x_ = 0.0;
    // Heard from teammates.
    std::optional<HeardPass> heard_pass_;
    std::array<double, 12> teammate_stamina_{-1.0, -1.0, -1.0, -1.0, -1.0, -1.0,
                                             -1.0, -1.0, -1.0, -1.0, -1.0, -1.0};  // by unum
    // Our players' types by unum (change_player_type), -1 unknown: the message comes once,
    // often before we have a track of him, and a track lost and found again starts blank.
    std::array<int, 12> teammate_types_{-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
};

}  // namespace ss2d
