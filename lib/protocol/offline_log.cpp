#include "protocol/offline_log.h"

#include <charconv>
#include <system_error>

namespace ss2d {
namespace {

void setError(std::string* error, std::string msg) {
    if (error) *error = std::move(msg);
}

}  // namespace

std::optional<OfflineEvent> parseOfflineLine(std::string_view line, std::string* error) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    OfflineEvent ev;
    const char* first = line.data();
    const char* last = line.data() + line.size();
    const auto res = std::from_chars(first, last, ev.cycle);
    if (res.ec != std::errc() || res.ptr == first) {
        setError(error, "expected a cycle number");
        return std::nullopt;
    }
    std::size_t pos = static_cast<std::size_t>(res.ptr - first);
    if (pos >= line.size() || line[pos] != ' ' || pos + 1 >= line.size()) {
        setError(error, "expected ' <kind>' after the cycle");
        return std::nullopt;
    }
    ev.kind = line[pos + 1];
    if (ev.kind != 'r' && ev.kind != 's' && ev.kind != 'w') {
        setError(error, std::string("unknown event kind '") + ev.kind + "'");
        return std::nullopt;
    }
    pos += 2;
    if (ev.kind == 'w') {
        if (pos != line.size()) {
            setError(error, "timeout event carries text");
            return std::nullopt;
        }
        return ev;
    }
    if (pos >= line.size() || line[pos] != ' ') {
        setError(error, "expected ' <text>' after the kind");
        return std::nullopt;
    }
    ev.text.assign(line.substr(pos + 1));
    return ev;
}

std::string offlineLogTeam(const std::string& path) {
    std::ifstream in(path);
    std::string header;
    if (!std::getline(in, header)) return {};
    const auto pos = header.find(kOfflineLogTeamKey);
    if (pos == std::string::npos) return {};
    const auto from = pos + kOfflineLogTeamKey.size();
    return header.substr(from, header.find(' ', from) - from);
}

std::optional<std::vector<OfflineEvent>> readOfflineLog(const std::string& path,
                                                        std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        setError(error, path + ": cannot open");
        return std::nullopt;
    }
    std::vector<OfflineEvent> events;
    std::string line;
    std::size_t lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        if (lineno == 1) {
            if (line.compare(0, kOfflineLogHeader.size(), kOfflineLogHeader) != 0) {
                setError(error,
                         path + ":1: missing header '" + std::string(kOfflineLogHeader) + "'");
                return std::nullopt;
            }
            continue;
        }
        if (line.empty() || line == "\r" || line[0] == '#') continue;
        std::string why;
        auto ev = parseOfflineLine(line, &why);
        if (!ev) {
            setError(error, path + ":" + std::to_string(lineno) + ": " + why);
            return std::nullopt;
        }
        events.push_back(std::move(*ev));
    }
    if (lineno == 0) {
        setError(error, path + ": empty file");
        return std::nullopt;
    }
    return events;
}

bool OfflineLogWriter::open(const std::string& path, std::string_view comment) {
    out_.close();
    out_.clear();
    out_.open(path, std::ios::binary | std::ios::trunc);
    if (!out_) return false;
    out_ << kOfflineLogHeader;
    if (!comment.empty()) {
        out_ << ' ';
        for (char c : comment) out_ << ((c == '\n' || c == '\r') ? ' ' : c);
    }
    out_ << '\n';
    out_.flush();
    return static_cast<bool>(out_);
}

void OfflineLogWriter::close() {
    out_.close();
}

void OfflineLogWriter::received(int cycle, std::string_view message) {
    write(cycle, 'r', message);
}

void OfflineLogWriter::sent(int cycle, std::string_view commands) {
    write(cycle, 's', commands);
}

void OfflineLogWriter::timeout(int cycle) {
    if (!out_.is_open()) return;
    out_ << cycle << " w\n";
    out_.flush();
}

void OfflineLogWriter::write(int cycle, char kind, std::string_view text) {
    if (!out_.is_open()) return;
    // Server messages end with '\0' (and sometimes whitespace); keep the line clean.
    while (!text.empty() && (text.back() == '\0' || text.back() == '\n' || text.back() == '\r'))
        text.remove_suffix(1);
    std::string line;
    line.reserve(text.size() + 16);
    line += std::to_string(cycle);
    line += ' ';
    line += kind;
    line += ' ';
    for (char c : text) line += (c == '\n' || c == '\r' || c == '\0') ? ' ' : c;
    line += '\n';
    out_.write(line.data(), static_cast<std::streamsize>(line.size()));
    out_.flush();
}

}  // namespace ss2d
