// Offline session log: what a client received and sent, one event per line.
//
//   # ss2d offline log v1 <free text>
//   <cycle> r <message>     received from the server
//   <cycle> s <commands>    sent to the server
//   <cycle> w               receive timed out
//
// Messages are written verbatim minus trailing '\0' and line breaks (server
// messages contain no newlines; any '\n' or '\r' inside is replaced by a space
// so one event stays one line).
#pragma once

#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ss2d {

inline constexpr std::string_view kOfflineLogHeader = "# ss2d offline log v1";
// The agents name their team in the header's comment as `team=NAME`.
inline constexpr std::string_view kOfflineLogTeamKey = "team=";

struct OfflineEvent {
    int cycle = 0;
    char kind = 'r';  // 'r' received, 's' sent, 'w' timeout
    std::string text;
};

// Reads a whole log. On failure returns nullopt and, if error is not null,
// sets *error to "path:line: reason". Lines starting with '#' and empty lines
// after the header are ignored.
std::optional<std::vector<OfflineEvent>> readOfflineLog(const std::string& path,
                                                        std::string* error);

// The team named in a log's header (`team=NAME`), or "" if the file or the key is missing.
std::string offlineLogTeam(const std::string& path);

// Parses one event line (no header handling). nullopt on malformed input.
std::optional<OfflineEvent> parseOfflineLine(std::string_view line, std::string* error);

// Appends events; every line is flushed so a crash loses nothing.
class OfflineLogWriter {
  public:
    OfflineLogWriter() = default;
    // Truncates/creates path and writes the header (comment appended after it).
    bool open(const std::string& path, std::string_view comment = {});
    bool isOpen() const { return out_.is_open(); }
    void close();

    void received(int cycle, std::string_view message);
    void sent(int cycle, std::string_view commands);
    void timeout(int cycle);

  private:
    void write(int cycle, char kind, std::string_view text);
    std::ofstream out_;
};

}  // namespace ss2d
