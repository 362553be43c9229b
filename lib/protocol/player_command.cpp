#include "protocol/player_command.h"

#include <charconv>
#include <cstdlib>
#include <string>

namespace ss2d {

namespace {

// Splits "(name a b c)" into name and up to 4 argument tokens; false on a malformed command.
struct Parts {
    std::string_view name;
    std::string_view args[4];
    int count = 0;
};

bool number(std::string_view s, double& out) {
    if (s.empty() || s.size() > 64) return false;
    char buf[65];
    s.copy(buf, s.size());
    buf[s.size()] = '\0';
    char* end = nullptr;
    out = std::strtod(buf, &end);
    return end == buf + s.size();
}

Parts split(std::string_view body) {
    Parts p;
    std::size_t i = 0;
    auto token = [&]() -> std::string_view {
        while (i < body.size() && body[i] == ' ') ++i;
        const std::size_t start = i;
        while (i < body.size() && body[i] != ' ') ++i;
        return body.substr(start, i - start);
    };
    p.name = token();
    while (p.count < 4) {
        std::string_view t = token();
        if (t.empty()) break;
        p.args[p.count++] = t;
    }
    return p;
}

std::optional<PlayerCommand> toCommand(const Parts& p) {
    double a = 0.0, b = 0.0;
    const bool a_ok = p.count >= 1 && number(p.args[0], a);
    const bool b_ok = p.count >= 2 && number(p.args[1], b);
    if (p.name == "dash" && a_ok) return DashCommand{a, b_ok ? b : 0.0};
    if (p.name == "turn" && a_ok) return TurnCommand{a};
    if (p.name == "turn_neck" && a_ok) return TurnNeckCommand{a};
    if (p.name == "kick" && a_ok && b_ok) return KickCommand{a, b};
    if (p.name == "tackle" && a_ok) {
        return TackleCommand{a, p.count >= 2 && p.args[1] == "on"};
    }
    if (p.name == "catch" && a_ok) return CatchCommand{a};
    if (p.name == "move" && a_ok && b_ok) return MoveCommand{a, b};
    if (p.name == "change_view" && p.count >= 1) {
        if (p.args[0] == "narrow") return ChangeViewCommand{ViewWidth::Narrow};
        if (p.args[0] == "normal") return ChangeViewCommand{ViewWidth::Normal};
        if (p.args[0] == "wide") return ChangeViewCommand{ViewWidth::Wide};
        return std::nullopt;
    }
    if (p.name == "change_focus" && a_ok && b_ok) return ChangeFocusCommand{a, b};
    if (p.name == "pointto") {
        if (p.count >= 1 && p.args[0] == "off") return PointToCommand{true, 0.0, 0.0};
        if (a_ok && b_ok) return PointToCommand{false, a, b};
        return std::nullopt;
    }
    if (p.name.empty()) return std::nullopt;
    return OtherCommand{p.name};
}

}  // namespace

std::vector<PlayerCommand> parsePlayerCommands(std::string_view text) {
    std::vector<PlayerCommand> out;
    std::size_t i = 0;
    while (i < text.size()) {
        if (text[i] != '(') {
            ++i;
            continue;
        }
        // Find the matching ')' (say messages may hold quoted parentheses).
        int depth = 0;
        bool quoted = false;
        std::size_t j = i;
        for (; j < text.size(); ++j) {
            const char c = text[j];
            if (c == '"') quoted = !quoted;
            if (quoted) continue;
            if (c == '(') ++depth;
            if (c == ')' && --depth == 0) break;
        }
        if (j >= text.size()) break;  // unterminated: nothing more to read
        const std::string_view body = text.substr(i + 1, j - i - 1);
        if (auto cmd = toCommand(split(body))) out.push_back(*cmd);
        i = j + 1;
    }
    return out;
}

}  // namespace ss2d
