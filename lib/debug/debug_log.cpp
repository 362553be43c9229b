#include "debug/debug_log.h"

#include <cstdio>

namespace ss2d {

namespace {
// Fixed precision keeps files compact and identical across replays of the same session.
void putNumber(std::ofstream& out, double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), " %.3f", v);
    out << buf;
}

// Newlines would split one record into two; the viewer reads a record per line.
void putText(std::ofstream& out, std::string_view s) {
    for (char c : s) out << (c == '\n' || c == '\r' ? ' ' : c);
}
}  // namespace

bool DebugLog::open(const std::string& dir, const std::string& team, int unum, std::uint32_t levels,
                    std::string* error) {
    close();
    std::string path = dir;
    if (!path.empty() && path.back() != '/') path += '/';
    path += team + (unum == 12 ? std::string("-coach") : "-" + std::to_string(unum)) + ".log";
    out_.open(path, std::ios::out | std::ios::trunc);
    if (!out_) {
        if (error) *error = "cannot open debug log '" + path + "'";
        return false;
    }
    levels_ = levels;
    return true;
}

void DebugLog::close() {
    if (out_.is_open()) out_.close();
    levels_ = 0;
}

void DebugLog::begin(std::uint32_t level, char type) {
    out_ << time_.cycle << ',' << time_.stopped << ' ' << level << ' ' << type;
}

void DebugLog::text(std::uint32_t level, std::string_view msg) {
    if (!enabled(level)) return;
    begin(level, 'M');
    out_ << ' ';
    putText(out_, msg);
    out_ << '\n';
}

void DebugLog::point(std::uint32_t level, double x, double y, std::string_view color) {
    if (!enabled(level)) return;
    begin(level, 'p');
    putNumber(out_, x);
    putNumber(out_, y);
    if (!color.empty()) out_ << ' ' << color;
    out_ << '\n';
}

void DebugLog::line(std::uint32_t level, double x1, double y1, double x2, double y2,
                    std::string_view color) {
    if (!enabled(level)) return;
    begin(level, 'l');
    for (double v : {x1, y1, x2, y2}) putNumber(out_, v);
    if (!color.empty()) out_ << ' ' << color;
    out_ << '\n';
}

void DebugLog::circle(std::uint32_t level, double x, double y, double r, std::string_view color,
                      bool fill) {
    if (!enabled(level)) return;
    begin(level, fill ? 'C' : 'c');
    for (double v : {x, y, r}) putNumber(out_, v);
    if (!color.empty()) out_ << ' ' << color;
    out_ << '\n';
}

void DebugLog::rect(std::uint32_t level, double left, double top, double width, double height,
                    std::string_view color, bool fill) {
    if (!enabled(level)) return;
    begin(level, fill ? 'R' : 'r');
    for (double v : {left, top, width, height}) putNumber(out_, v);
    if (!color.empty()) out_ << ' ' << color;
    out_ << '\n';
}

void DebugLog::sector(std::uint32_t level, double x, double y, double min_r, double max_r,
                      double start_deg, double span_deg, std::string_view color, bool fill) {
    if (!enabled(level)) return;
    begin(level, fill ? 'S' : 's');
    for (double v : {x, y, min_r, max_r, start_deg, span_deg}) putNumber(out_, v);
    if (!color.empty()) out_ << ' ' << color;
    out_ << '\n';
}

void DebugLog::triangle(std::uint32_t level, double x1, double y1, double x2, double y2, double x3,
                        double y3, std::string_view color, bool fill) {
    if (!enabled(level)) return;
    begin(level, fill ? 'T' : 't');
    for (double v : {x1, y1, x2, y2, x3, y3}) putNumber(out_, v);
    if (!color.empty()) out_ << ' ' << color;
    out_ << '\n';
}

void DebugLog::message(std::uint32_t level, double x, double y, std::string_view msg,
                       std::string_view color) {
    if (!enabled(level)) return;
    begin(level, 'm');
    putNumber(out_, x);
    putNumber(out_, y);
    if (!color.empty()) out_ << " (c " << color << ')';
    out_ << ' ';
    putText(out_, msg);
    out_ << '\n';
}

void DebugLog::flush() {
    if (out_.is_open()) out_.flush();
}

}  // namespace ss2d
