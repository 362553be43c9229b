// Plain data structs for every message rcssserver 19 sends to a player (client
// version 18/19) or to an online coach (version 18/19). Filled by parser.h.
// Angles are in degrees exactly as the server sends them (relative where the
// server sends relative values); distances in metres. Nothing is converted.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace ss2d {

enum class Side { Left, Right, Neutral };

// 'l' / 'r'; Neutral for anything else.
Side sideFromChar(char c);
// "l" / "r" / "n".
std::string_view sideToString(Side s);

// Every play mode of rcssserver 19 (types.h PLAYMODE_STRINGS), in server order,
// plus the two pseudo modes the fullstate and referee use when a goalie holds the
// ball (goalie_catch_ball_l/r; the server's mode is then free_kick_x).
enum class PlayMode {
    Null,
    BeforeKickOff,
    TimeOver,
    PlayOn,
    KickOffLeft,
    KickOffRight,
    KickInLeft,
    KickInRight,
    FreeKickLeft,
    FreeKickRight,
    CornerKickLeft,
    CornerKickRight,
    GoalKickLeft,
    GoalKickRight,
    GoalLeft,
    GoalRight,
    DropBall,
    OffsideLeft,
    OffsideRight,
    PenaltyKickLeft,
    PenaltyKickRight,
    FirstHalfOver,
    Pause,
    HumanJudge,
    FoulChargeLeft,
    FoulChargeRight,
    FoulPushLeft,
    FoulPushRight,
    FoulMultipleAttackLeft,
    FoulMultipleAttackRight,
    FoulBallOutLeft,
    FoulBallOutRight,
    BackPassLeft,
    BackPassRight,
    FreeKickFaultLeft,
    FreeKickFaultRight,
    CatchFaultLeft,
    CatchFaultRight,
    IndirectFreeKickLeft,
    IndirectFreeKickRight,
    PenaltySetupLeft,
    PenaltySetupRight,
    PenaltyReadyLeft,
    PenaltyReadyRight,
    PenaltyTakenLeft,
    PenaltyTakenRight,
    PenaltyMissLeft,
    PenaltyMissRight,
    PenaltyScoreLeft,
    PenaltyScoreRight,
    IllegalDefenseLeft,
    IllegalDefenseRight,
    GoalieCatchBallLeft,
    GoalieCatchBallRight,
};

// Server spelling, e.g. "kick_off_l". Null -> "".
std::string_view playModeName(PlayMode m);
// Exact server spelling only; nullopt for anything else.
std::optional<PlayMode> playModeFromName(std::string_view name);
// The team a mode favours (the _l/_r suffix); Neutral for modes without one.
Side playModeSide(PlayMode m);
// The shoot-out's modes (setup, ready, taken, miss, score of either side).
bool isPenaltyShootoutMode(PlayMode m);

enum class ViewQuality { High, Low };
enum class ViewWidth { Narrow, Normal, Wide };
enum class Card { None, Yellow, Red };

std::string_view viewWidthName(ViewWidth w);  // "narrow" / "normal" / "wide"
// Half the visible angle in degrees for a view width, under synch_see (protocol 18+):
// visible_angle 90 times 2/3, 4/3 or 2 for narrow, normal and wide.
constexpr double visibleHalfAngle(ViewWidth w) {
    return w == ViewWidth::Narrow ? 30.0 : w == ViewWidth::Normal ? 60.0 : 90.0;
}
std::string_view viewQualityName(ViewQuality q);  // "high" / "low"

// Raw (name, value) pairs in server order; string values keep no quotes.
using ParamValues = std::vector<std::pair<std::string, std::string>>;

// ---------------------------------------------------------------------------
// Player messages

// (init l 1 before_kick_off)
struct InitMessage {
    Side side = Side::Neutral;
    int unum = 0;
    std::string play_mode;  // raw server name
    std::optional<PlayMode> mode;
};

// (reconnect l play_on)
struct ReconnectMessage {
    Side side = Side::Neutral;
    std::string play_mode;
    std::optional<PlayMode> mode;
};

// (server_param (name value)...)
struct ServerParamMessage {
    ParamValues values;
};

// (player_param (name value)...)
struct PlayerParamMessage {
    ParamValues values;
};

// (player_type (id 3) (player_speed_max 1.05)...); values includes "id".
struct PlayerTypeMessage {
    int id = -1;
    ParamValues values;
};

struct ArmState {
    int movable = 0;  // cycles until the arm can move again
    int expires = 0;  // cycles until pointing expires
    double target_dist = 0.0;
    double target_dir = 0.0;
    int count = 0;
};

// (sense_body T (view_mode high normal) (stamina s e c) (speed a d) (head_angle h)
//  (kick n) (dash n) (turn n) (say n) (turn_neck n) (catch n) (move n) (change_view n)
//  (change_focus n) (arm ...) (focus ...) (tackle ...) (collision ...) (foul ...)
//  (focus_point d dir))
struct SenseBodyMessage {
    int time = 0;
    ViewQuality view_quality = ViewQuality::High;
    ViewWidth view_width = ViewWidth::Normal;
    double stamina = 0.0;
    double effort = 0.0;
    std::optional<double> capacity;
    double speed_amount = 0.0;
    double speed_dir = 0.0;  // relative to the head direction
    double head_angle = 0.0;
    int kick_count = 0;
    int dash_count = 0;
    int turn_count = 0;
    int say_count = 0;
    int turn_neck_count = 0;
    int catch_count = 0;
    int move_count = 0;
    int change_view_count = 0;
    std::optional<int> change_focus_count;
    ArmState arm;
    // Focus target (attentionto); Neutral side means "none".
    Side focus_side = Side::Neutral;
    int focus_unum = 0;
    int focus_count = 0;
    int tackle_expires = 0;
    int tackle_count = 0;
    bool collision_ball = false;
    bool collision_player = false;
    bool collision_post = false;
    int foul_charged = 0;
    Card card = Card::None;
    std::optional<double> focus_dist;
    std::optional<double> focus_dir;
};

struct SeenFlag {
    std::string name;  // inner name, e.g. "f c", "f p l t", "g l", or "F"/"G"
    int id = -1;       // index into markers.h (markerIndex(name)); -1 for (F)/(G)
    bool is_goal = false;
    bool behind = false;  // capital short form (F)/(G): object close behind, no id
    double dist = 0.0;
    bool has_dist = true;  // false for the dir-only low-quality form
    double dir = 0.0;
    std::optional<double> dist_change;
    std::optional<double> dir_change;
};

struct SeenLine {
    char which = '?';  // 'l' 'r' 't' 'b'
    double dist = 0.0;
    bool has_dist = true;
    double dir = 0.0;
    std::optional<double> dist_change;
    std::optional<double> dir_change;
};

struct SeenBall {
    bool behind = false;  // "(B)"
    double dist = 0.0;
    bool has_dist = true;
    double dir = 0.0;
    std::optional<double> dist_change;
    std::optional<double> dir_change;
};

struct SeenPlayer {
    bool behind = false;              // "(P)"
    std::optional<std::string> team;  // absent for "(p)" and "(P)"
    std::optional<int> unum;          // absent for far players
    bool goalie = false;
    double dist = 0.0;
    bool has_dist = true;
    double dir = 0.0;
    std::optional<double> dist_change;
    std::optional<double> dir_change;
    std::optional<double> body_dir;  // relative to the observer's head
    std::optional<double> head_dir;
    std::optional<double> point_dir;  // arm pointing direction
    bool tackling = false;            // trailing 't'
    bool kicking = false;             // trailing 'k'
    bool fouling = false;             // trailing 'f' (not sent in see by v19; kept for safety)
    Card card = Card::None;           // trailing 'y'/'r' (same)
};

// (see T objects...)
struct SeeMessage {
    int time = 0;
    std::vector<SeenFlag> flags;  // flags and goals
    std::vector<SeenLine> lines;
    std::optional<SeenBall> ball;
    std::vector<SeenPlayer> players;
};

enum class HearSource {
    Referee,
    Self,
    Teammate,
    Opponent,
    OnlineCoachLeft,
    OnlineCoachRight,
    Coach,  // the trainer ("coach")
    Player  // pre-v8 form "(hear T dir msg)": direction only
};

// What a referee message means beyond its raw text.
enum class RefereeEvent {
    None,      // not a referee message
    PlayMode,  // text is a play mode name; see play_mode
    Goal,      // goal_l_N (number = the scoring team's new score)
    YellowCard,
    RedCard,  // yellow_card_l_5 / red_card_r_3 (number = unum)
    HalfTime,
    TimeUp,
    TimeUpWithoutATeam,
    TimeExtended,
    PenaltyOnfield,  // penalty_onfield_l
    PenaltyFoul,     // penalty_foul_l
    PenaltyWinner,   // penalty_winner_l
    PenaltyDraw,
    Other,  // anything else (training messages, unknown)
};

// (hear T referee play_on), (hear T self "msg"), (hear T dir our 3 "msg"),
// (hear T dir opp "msg"), (hear T our 3), (hear T opp), (hear T online_coach_left "msg"),
// (hear T coach "msg"), (hear T online_coach_left (freeform "msg")).
struct HearMessage {
    int time = 0;
    HearSource source = HearSource::Referee;
    std::optional<double> dir;
    std::optional<int> unum;
    std::string text;      // unquoted; clang messages kept raw, e.g. (freeform "x")
    bool has_text = true;  // false for the short "(hear T our 3)" / "(hear T opp)"
    // Referee only:
    RefereeEvent event = RefereeEvent::None;
    std::optional<PlayMode> play_mode;  // for event == PlayMode
    Side event_side = Side::Neutral;
    std::optional<int> event_number;
};

struct FullStatePlayer {
    Side side = Side::Neutral;
    int unum = 0;
    bool goalie = false;
    int type = 0;
    double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;
    double body = 0.0, neck = 0.0;  // absolute body direction, neck relative to body
    std::optional<double> point_dist;
    std::optional<double> point_dir;
    std::optional<double> focus_dist;
    std::optional<double> focus_dir;
    double stamina = 0.0, effort = 0.0, recovery = 0.0;
    std::optional<double> capacity;
    bool tackling = false, kicking = false, fouling = false;
    Card card = Card::None;
};

// (fullstate T (pmode m) (vmode q w) (count ...) (arm ...) (score o p) ((b) x y vx vy)
//  ((p l 1 g 0) x y vx vy body neck [pd pdir] (focus_point d dir) (stamina s e r c) [t|k|f] [r|y])
//  ...)
struct FullStateMessage {
    int time = 0;
    std::string play_mode;
    std::optional<PlayMode> mode;
    ViewQuality view_quality = ViewQuality::High;
    ViewWidth view_width = ViewWidth::Normal;
    // (count kick dash turn catch move turn_neck change_view say [change_focus])
    std::vector<int> counts;
    ArmState arm;
    int score_our = 0;  // v8+: own team first
    int score_opp = 0;
    double ball_x = 0.0, ball_y = 0.0, ball_vx = 0.0, ball_vy = 0.0;
    std::vector<FullStatePlayer> players;
};

// (change_player_type 3 5) for a teammate, (change_player_type 3) for an opponent,
// (change_player_type l 3 goalie) when a player becomes goalie (v16+ broadcast).
struct ChangePlayerTypeMessage {
    int unum = 0;
    std::optional<int> type;
    Side side = Side::Neutral;  // only in the goalie form
    bool goalie = false;
};

// (score T our opp)
struct ScoreMessage {
    int time = 0;
    int our = 0;
    int opp = 0;
};

// (ok command args...): args are the remaining top-level elements as raw text
// (quoted strings unquoted, sub-lists kept with their parentheses).
struct OkMessage {
    std::string command;
    std::vector<std::string> args;
};

// (error text...) / (warning text...): everything after the keyword, raw.
struct ErrorMessage {
    std::string text;
};
struct WarningMessage {
    std::string text;
};

// (think): synch-mode "decide now" trigger.
struct ThinkMessage {};

using PlayerMessage =
    std::variant<InitMessage, ReconnectMessage, ServerParamMessage, PlayerParamMessage,
                 PlayerTypeMessage, SenseBodyMessage, SeeMessage, HearMessage, FullStateMessage,
                 ChangePlayerTypeMessage, ScoreMessage, OkMessage, ErrorMessage, WarningMessage,
                 ThinkMessage>;

// ---------------------------------------------------------------------------
// Online coach messages

// (init l ok)
struct CoachInitMessage {
    Side side = Side::Neutral;
};

struct GlobalGoal {
    Side side = Side::Neutral;
    double x = 0.0, y = 0.0;
};

struct GlobalBall {
    double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;
};

struct GlobalPlayer {
    std::string team;
    int unum = 0;
    bool goalie = false;
    double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;
    double body = 0.0, neck = 0.0;  // integer degrees from the server
    std::optional<double> point_dir;
    bool tackling = false, kicking = false, fouling = false;
    Card card = Card::None;
};

// (see_global T ((g l) -52.5 0) ((g r) 52.5 0) ((b) x y vx vy)
//  ((p "team" 1 goalie) x y vx vy body neck [point] [t|k] [f] [r|y]) ...)
// Also the reply to (look): (ok look T ...) with from_look = true.
struct SeeGlobalMessage {
    int time = 0;
    bool from_look = false;
    std::vector<GlobalGoal> goals;
    std::optional<GlobalBall> ball;
    std::vector<GlobalPlayer> players;
};

enum class CoachHearSource { Referee, Player, OnlineCoachLeft, OnlineCoachRight, Coach };

// (hear T referee msg), (hear T (p "team" 3) "msg"), (hear T (p "team" 1 goalie) "msg")
struct CoachHearMessage {
    int time = 0;
    CoachHearSource source = CoachHearSource::Referee;
    std::string team;  // player source only
    int unum = 0;
    bool goalie = false;
    std::string text;  // unquoted
    RefereeEvent event = RefereeEvent::None;
    std::optional<PlayMode> play_mode;
    Side event_side = Side::Neutral;
    std::optional<int> event_number;
};

// (clang (ver (p "team" 3) min max)): a player's clang version announcement.
struct ClangVersionMessage {
    std::string team;
    int unum = 0;
    int min = 0;
    int max = 0;
};

using CoachMessage =
    std::variant<CoachInitMessage, ServerParamMessage, PlayerParamMessage, PlayerTypeMessage,
                 SeeGlobalMessage, CoachHearMessage, ChangePlayerTypeMessage, ClangVersionMessage,
                 OkMessage, ErrorMessage, WarningMessage, ThinkMessage>;

}  // namespace ss2d
