#include "protocol/command.h"

#include <cmath>
#include <cstdio>

namespace ss2d {
namespace command {
namespace {

bool isSayChar(char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == ' ' ||
           c == '(' || c == ')' || c == '.' || c == '+' || c == '-' || c == '*' || c == '/' ||
           c == '?' || c == '<' || c == '>' || c == '_';
}

// Team names must match the server's [-_a-zA-Z0-9]+.
bool isValidTeamName(std::string_view team) {
    if (team.empty() || team.size() > 15) return false;  // server: illegal_teamname_or_too_long
    for (char c : team) {
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
              c == '-' || c == '_'))
            return false;
    }
    return true;
}

std::string_view teamWord(Team t) {
    switch (t) {
        case Team::Our:
            return "our";
        case Team::Opp:
            return "opp";
        case Team::Left:
            return "l";
        case Team::Right:
            return "r";
    }
    return "our";
}

// "(name a)" / "(name a b)" with formatted numbers; empty if any is invalid.
std::string unary(std::string_view name, double a) {
    const std::string fa = formatNumber(a);
    if (fa.empty()) return {};
    std::string out;
    out.reserve(name.size() + fa.size() + 3);
    out += '(';
    out += name;
    out += ' ';
    out += fa;
    out += ')';
    return out;
}

std::string binary(std::string_view name, double a, double b) {
    const std::string fa = formatNumber(a);
    const std::string fb = formatNumber(b);
    if (fa.empty() || fb.empty()) return {};
    std::string out;
    out.reserve(name.size() + fa.size() + fb.size() + 4);
    out += '(';
    out += name;
    out += ' ';
    out += fa;
    out += ' ';
    out += fb;
    out += ')';
    return out;
}

}  // namespace

std::string formatNumber(double v) {
    if (!std::isfinite(v)) return {};
    // 4 decimals: finer than any server quantisation a command needs. 512 bytes
    // hold any finite double in %f form.
    char buf[512];
    const int n = std::snprintf(buf, sizeof(buf), "%.4f", v);
    if (n <= 0 || n >= static_cast<int>(sizeof(buf))) return {};
    std::string s(buf, static_cast<std::size_t>(n));
    // Guard against a non-"C" LC_NUMERIC set by the host program.
    for (char& c : s) {
        if (c == ',') c = '.';
    }
    const std::size_t dot = s.find('.');
    if (dot != std::string::npos) {
        std::size_t end = s.size();
        while (end > dot + 1 && s[end - 1] == '0') --end;
        if (end == dot + 1) end = dot;  // no fractional digits left: drop the '.'
        s.resize(end);
    }
    if (s == "-0") s = "0";
    return s;
}

bool isValidSayText(std::string_view msg) {
    if (msg.empty()) return false;
    for (char c : msg) {
        if (!isSayChar(c)) return false;
    }
    return true;
}

std::string init(std::string_view team, int version, bool goalie) {
    if (!isValidTeamName(team) || version <= 0) return {};
    std::string out = "(init ";
    out += team;
    out += " (version ";
    out += std::to_string(version);
    out += ')';
    if (goalie) out += " (goalie)";
    out += ')';
    return out;
}

std::string reconnect(std::string_view team, int unum) {
    if (!isValidTeamName(team) || unum < 1 || unum > 11) return {};
    std::string out = "(reconnect ";
    out += team;
    out += ' ';
    out += std::to_string(unum);
    out += ')';
    return out;
}

std::string bye() {
    return "(bye)";
}
std::string done() {
    return "(done)";
}
std::string senseBody() {
    return "(sense_body)";
}
std::string score() {
    return "(score)";
}
std::string synchSee() {
    return "(synch_see)";
}
std::string gaussianSee() {
    return "(gaussian_see)";
}

std::string clang(int min_ver, int max_ver) {
    if (min_ver < 0 || max_ver < min_ver) return {};
    return "(clang (ver " + std::to_string(min_ver) + ' ' + std::to_string(max_ver) + "))";
}

std::string compression(int level) {
    if (level < 0 || level > 9) return {};
    return "(compression " + std::to_string(level) + ')';
}

std::string dash(double power, std::optional<double> dir) {
    if (dir) return binary("dash", power, *dir);
    return unary("dash", power);
}

std::string turn(double moment) {
    return unary("turn", moment);
}
std::string turnNeck(double moment) {
    return unary("turn_neck", moment);
}
std::string kick(double power, double dir) {
    return binary("kick", power, dir);
}
std::string longKick(double power, double dir) {
    return binary("long_kick", power, dir);
}
std::string catchBall(double dir) {
    return unary("catch", dir);
}

std::string tackle(double power_or_dir, std::optional<bool> foul) {
    std::string base = unary("tackle", power_or_dir);
    if (base.empty() || !foul) return base;
    base.pop_back();
    base += *foul ? " on)" : " off)";
    return base;
}

std::string move(double x, double y) {
    return binary("move", x, y);
}

std::string changeView(ViewWidth width, std::optional<ViewQuality> quality) {
    std::string out = "(change_view ";
    out += viewWidthName(width);
    if (quality) {
        out += ' ';
        out += viewQualityName(*quality);
    }
    out += ')';
    return out;
}

std::string changeFocus(double moment_dist, double moment_dir) {
    return binary("change_focus", moment_dist, moment_dir);
}

std::string pointto(double dist, double dir) {
    return binary("pointto", dist, dir);
}
std::string pointtoOff() {
    return "(pointto off)";
}

std::string attentionto(Team team, int unum) {
    if (unum < 1 || unum > 11) return {};
    std::string out = "(attentionto ";
    out += teamWord(team);
    out += ' ';
    out += std::to_string(unum);
    out += ')';
    return out;
}

std::string attentiontoOff() {
    return "(attentionto off)";
}

std::string say(std::string_view msg, std::size_t max_len) {
    if (!isValidSayText(msg) || msg.size() > max_len) return {};
    std::string out = "(say \"";
    out += msg;
    out += "\")";
    return out;
}

std::string ear(bool on, Team team, std::optional<EarMode> mode) {
    std::string out = "(ear (";
    out += on ? "on " : "off ";
    out += teamWord(team);
    if (mode) out += *mode == EarMode::Complete ? " complete" : " partial";
    out += "))";
    return out;
}

std::string coachInit(std::string_view team, int version) {
    if (!isValidTeamName(team) || version <= 0) return {};
    return "(init " + std::string(team) + " (version " + std::to_string(version) + "))";
}

std::string changePlayerType(int unum, int type) {
    if (unum < 1 || unum > 11 || type < 0) return {};
    return "(change_player_type " + std::to_string(unum) + ' ' + std::to_string(type) + ')';
}

std::string changePlayerTypeGoalie(int unum) {
    if (unum < 1 || unum > 11) return {};
    return "(change_player_type " + std::to_string(unum) + " goalie)";
}

std::string coachSay(std::string_view text, std::size_t max_len) {
    if (!isValidSayText(text) || text.size() > max_len) return {};
    std::string out = "(say (freeform \"";
    out += text;
    out += "\"))";
    return out;
}

std::string coachSayClang(std::string_view clang_message) {
    // Balanced parentheses outside quotes, starts with '(' and has no control bytes.
    if (clang_message.empty() || clang_message.front() != '(') return {};
    int depth = 0;
    bool in_str = false;
    for (char c : clang_message) {
        if (static_cast<unsigned char>(c) < 0x20) return {};
        if (c == '"') {
            in_str = !in_str;
        } else if (!in_str && c == '(') {
            ++depth;
        } else if (!in_str && c == ')') {
            if (--depth < 0) return {};
        }
    }
    if (depth != 0 || in_str) return {};
    return "(say " + std::string(clang_message) + ')';
}

std::string teamGraphic(int x, int y, const std::vector<std::string>& xpm_lines) {
    if (x < 0 || x >= 32 || y < 0 || y >= 8 || xpm_lines.empty()) return {};
    std::string out = "(team_graphic (" + std::to_string(x) + ' ' + std::to_string(y);
    for (const std::string& line : xpm_lines) {
        for (char c : line) {
            if (c == '"' || static_cast<unsigned char>(c) < 0x20) return {};
        }
        out += " \"";
        out += line;
        out += '"';
    }
    out += "))";
    return out;
}

std::string eye(bool on) {
    return on ? "(eye on)" : "(eye off)";
}
std::string look() {
    return "(look)";
}
std::string checkBall() {
    return "(check_ball)";
}
std::string teamNames() {
    return "(team_names)";
}
std::string coachBye() {
    return "(bye)";
}
std::string coachDone() {
    return "(done)";
}

}  // namespace command
}  // namespace ss2d
