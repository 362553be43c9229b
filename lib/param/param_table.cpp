#include "param/param_table.h"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace ss2d {

const char* toString(SetResult r) {
    switch (r) {
        case SetResult::Ok:
            return "ok";
        case SetResult::UnknownName:
            return "unknown name";
        case SetResult::BadValue:
            return "bad value";
    }
    return "invalid SetResult";
}

namespace param_detail {
namespace {

std::string_view trim(std::string_view s) {
    constexpr std::string_view kSpace = " \t\r\n";
    const auto first = s.find_first_not_of(kSpace);
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(kSpace);
    return s.substr(first, last - first + 1);
}

// from_chars rejects a leading '+', which a hand-written config may contain.
std::string_view dropPlus(std::string_view s) {
    if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
    return s;
}

bool equalsNoCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char c = a[i];
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
        if (c != b[i]) return false;
    }
    return true;
}

}  // namespace

bool parseInt(std::string_view text, int& out) {
    const std::string_view s = dropPlus(trim(text));
    if (s.empty()) return false;
    int v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size()) return false;
    out = v;
    return true;
}

bool parseDouble(std::string_view text, double& out) {
    const std::string_view s = dropPlus(trim(text));
    if (s.empty()) return false;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return false;
    out = v;
    return true;
}

bool parseBool(std::string_view text, bool& out) {
    const std::string_view s = trim(text);
    if (s == "1" || equalsNoCase(s, "true") || equalsNoCase(s, "on")) {
        out = true;
        return true;
    }
    if (s == "0" || equalsNoCase(s, "false") || equalsNoCase(s, "off")) {
        out = false;
        return true;
    }
    return false;
}

bool parseString(std::string_view text, std::string& out) {
    const std::string_view s = trim(text);
    if (!s.empty() && s.front() == '"') {
        // A quoted value must be closed; an unbalanced quote is a truncated message.
        if (s.size() < 2 || s.back() != '"') return false;
        out.assign(s.substr(1, s.size() - 2));
        return true;
    }
    out.assign(s);
    return true;
}

std::string formatInt(int v) {
    return std::to_string(v);
}

std::string formatDouble(double v) {
    std::array<char, 64> buf{};
    const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    if (ec != std::errc()) return "nan";
    return std::string(buf.data(), ptr);
}

std::string formatBool(bool v) {
    return v ? "1" : "0";
}

std::string formatString(const std::string& v) {
    return '"' + v + '"';
}

}  // namespace param_detail
}  // namespace ss2d
