#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>

#include "debug/game_time.h"

namespace ss2d {

// Per-agent debug log in the text format soccerwindow2 reads next to a game log:
// one line per record, `<cycle>,<stopped> <level> <type> <content>`, in a file named
// `<team>-<unum>.log` (or `<team>-coach.log`). Types: M text, p point, l line, c/C circle,
// r/R rectangle, s/S sector, t/T triangle, m text at a point. Levels are bit flags so a
// developer can show or hide one topic at a time in the viewer.
class DebugLog {
  public:
    enum Level : std::uint32_t {
        kSystem = 1u << 0,
        kSensor = 1u << 1,
        kWorld = 1u << 2,
        kAction = 1u << 3,
        kInterCept = 1u << 4,
        kKick = 1u << 5,
        kHold = 1u << 6,
        kDribble = 1u << 7,
        kPass = 1u << 8,
        kCross = 1u << 9,
        kShoot = 1u << 10,
        kClear = 1u << 11,
        kBlock = 1u << 12,
        kMark = 1u << 13,
        kPositioning = 1u << 14,
        kRole = 1u << 15,
        kPlan = 1u << 16,
        kTeam = 1u << 17,
        kCommunication = 1u << 18,
        kAnalyzer = 1u << 19,
        kActionChain = 1u << 20,
        kTraining = 1u << 31,
        kAll = 0xffffffffu,
    };

    DebugLog() = default;

    // Opens `<dir>/<team>-<unum>.log` (unum 12 means the coach). Returns false and leaves the
    // log disabled when the file cannot be written.
    bool open(const std::string& dir, const std::string& team, int unum, std::uint32_t levels,
              std::string* error);
    void close();
    bool enabled(std::uint32_t level) const { return out_.is_open() && (levels_ & level); }

    void setTime(const GameTime& t) { time_ = t; }
    const GameTime& time() const { return time_; }

    void text(std::uint32_t level, std::string_view msg);
    void point(std::uint32_t level, double x, double y, std::string_view color = {});
    void line(std::uint32_t level, double x1, double y1, double x2, double y2,
              std::string_view color = {});
    void circle(std::uint32_t level, double x, double y, double r, std::string_view color = {},
                bool fill = false);
    void rect(std::uint32_t level, double left, double top, double width, double height,
              std::string_view color = {}, bool fill = false);
    void sector(std::uint32_t level, double x, double y, double min_r, double max_r,
                double start_deg, double span_deg, std::string_view color = {}, bool fill = false);
    void triangle(std::uint32_t level, double x1, double y1, double x2, double y2, double x3,
                  double y3, std::string_view color = {}, bool fill = false);
    void message(std::uint32_t level, double x, double y, std::string_view msg,
                 std::string_view color = {});
    void flush();

  private:
    void begin(std::uint32_t level, char type);

    std::ofstream out_;
    std::uint32_t levels_ = 0;
    GameTime time_{0, 0};
};

}  // namespace ss2d
