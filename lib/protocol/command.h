// Composers for every client -> server command (player and online coach).
//
// Number format (deterministic, so offline replays compare byte for byte):
// fixed-point with at most 4 decimals, trailing zeros and a trailing '.' removed,
// "-0" printed as "0", no exponent. 100 -> "100", 12.5 -> "12.5",
// 0.123456 -> "0.1235", -0.00001 -> "0". Every output matches the server's
// lexer (INT or REAL: [+-]?[0-9]*\.[0-9]+). NaN and infinities are invalid.
//
// Commands whose arguments are invalid (NaN/inf, a say message with characters
// the server rejects or too long, an empty team name, ...) return an EMPTY
// string; callers must check before sending. Range clamping (power, moment) is
// left to the server, which clamps to its own parameters.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/messages.h"

namespace ss2d {
namespace command {

// Whose player/ears a command refers to.
enum class Team { Our, Opp, Left, Right };
enum class EarMode { Complete, Partial };

// Format one number as described above. NaN/inf -> empty string.
std::string formatNumber(double v);

// True if every character of msg is allowed in a say message
// ([-0-9a-zA-Z ().+*/?<>_]) and msg is not empty.
bool isValidSayText(std::string_view msg);

// Default say_msg_size / freeform_msg_size of rcssserver 19.
inline constexpr std::size_t kDefaultSayMsgSize = 10;
inline constexpr std::size_t kDefaultFreeformMsgSize = 128;

// --- player: connection -----------------------------------------------------
// (init TEAM (version V)) / (init TEAM (version V) (goalie))
std::string init(std::string_view team, int version, bool goalie = false);
// (reconnect TEAM UNUM)
std::string reconnect(std::string_view team, int unum);
std::string bye();          // (bye)
std::string done();         // (done)   synch mode: finished this cycle
std::string senseBody();    // (sense_body)
std::string score();        // (score)
std::string synchSee();     // (synch_see)
std::string gaussianSee();  // (gaussian_see)
// (clang (ver MIN MAX))
std::string clang(int min_ver, int max_ver);
// (compression LEVEL)
std::string compression(int level);

// --- player: body -------------------------------------------------------------
// (dash POWER) or (dash POWER DIR)
std::string dash(double power, std::optional<double> dir = {});
std::string turn(double moment);                 // (turn M)
std::string turnNeck(double moment);             // (turn_neck M)
std::string kick(double power, double dir);      // (kick P D)
std::string longKick(double power, double dir);  // (long_kick P D)
std::string catchBall(double dir);               // (catch D)
// (tackle P) or (tackle P on|off): foul = true asks for an intentional foul.
std::string tackle(double power_or_dir, std::optional<bool> foul = {});
std::string move(double x, double y);  // (move X Y)
// (change_view WIDTH) or (change_view WIDTH QUALITY). v19 players normally send
// only the width (synch_see players must keep high quality).
std::string changeView(ViewWidth width, std::optional<ViewQuality> quality = {});
// (change_focus DIST DIR)  (v18+)
std::string changeFocus(double moment_dist, double moment_dir);
std::string pointto(double dist, double dir);  // (pointto D DIR)
std::string pointtoOff();                      // (pointto off)
// (attentionto our|opp|l|r UNUM)
std::string attentionto(Team team, int unum);
std::string attentiontoOff();  // (attentionto off)
// (say "MSG"); empty if invalid chars or longer than max_len.
std::string say(std::string_view msg, std::size_t max_len = kDefaultSayMsgSize);
// (ear (on|off our|opp|l|r complete|partial)) or without a mode: (ear (on our))
std::string ear(bool on, Team team, std::optional<EarMode> mode = {});

// --- online coach ---------------------------------------------------------------
// (init TEAM (version V))
std::string coachInit(std::string_view team, int version);
// (change_player_type UNUM TYPE)
std::string changePlayerType(int unum, int type);
// (change_player_type UNUM goalie)
std::string changePlayerTypeGoalie(int unum);
// (say (freeform "TEXT")); empty if invalid chars or longer than max_len.
std::string coachSay(std::string_view text, std::size_t max_len = kDefaultFreeformMsgSize);
// (say RAW): a pre-built clang message, e.g. "(info ...)"; empty if unbalanced.
std::string coachSayClang(std::string_view clang_message);
// (team_graphic (X Y "line" "line" ...)): one 8x8 XPM tile; lines must not
// contain '"'; x < 32, y < 8.
std::string teamGraphic(int x, int y, const std::vector<std::string>& xpm_lines);
std::string eye(bool on);  // (eye on|off)
std::string look();        // (look)
std::string checkBall();   // (check_ball)
std::string teamNames();   // (team_names)
std::string coachBye();    // (bye)
std::string coachDone();   // (done)

}  // namespace command
}  // namespace ss2d
