// The player's own commands read back from the text sent to the server ("(dash 100 30)(turn_neck
// 10)"). The world model predicts the next cycle from what was sent, and it reads it in the
// same form whether the agent is live or an offline log is being analysed.
#pragma once

#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include "protocol/messages.h"

namespace ss2d {

struct DashCommand {
    double power = 0.0;
    double dir = 0.0;  // relative to the body
};
struct TurnCommand {
    double moment = 0.0;
};
struct TurnNeckCommand {
    double moment = 0.0;
};
struct KickCommand {
    double power = 0.0;
    double dir = 0.0;
};
struct TackleCommand {
    double power_or_dir = 0.0;
    bool foul = false;
};
struct CatchCommand {
    double dir = 0.0;
};
struct MoveCommand {
    double x = 0.0, y = 0.0;
};
struct ChangeViewCommand {
    ViewWidth width = ViewWidth::Normal;
};
struct ChangeFocusCommand {
    double moment_dist = 0.0, moment_dir = 0.0;
};
struct PointToCommand {
    bool off = false;
    double dist = 0.0, dir = 0.0;
};
// Everything else (say, attentionto, done, bye, init, ...): kept by name only.
struct OtherCommand {
    std::string_view name;
};

using PlayerCommand = std::variant<DashCommand, TurnCommand, TurnNeckCommand, KickCommand,
                                   TackleCommand, CatchCommand, MoveCommand, ChangeViewCommand,
                                   ChangeFocusCommand, PointToCommand, OtherCommand>;

// Reads every top-level command of one datagram. Malformed commands are skipped (the server
// would reject them too); the views in OtherCommand point into `text`.
std::vector<PlayerCommand> parsePlayerCommands(std::string_view text);

}  // namespace ss2d
