#include "formation/formation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <string_view>
#include <system_error>

namespace ss2d {

const std::vector<std::string>& formationRoleNames() {
    static const std::vector<std::string> kNames = {"G", "CB", "SB", "DH", "OH", "SH", "SF", "CF"};
    return kNames;
}

namespace {

void setError(std::string* error, std::string msg) {
    if (error) *error = std::move(msg);
}

std::string at(int line) {
    return line > 0 ? "line " + std::to_string(line) + ": " : std::string();
}

// Shortest text that reads back to the same double, never in exponent form.
std::string formatNumber(double v) {
    std::array<char, 512> buf{};
    const auto res =
        std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed);
    if (res.ec != std::errc()) return "nan";
    return std::string(buf.data(), res.ptr);
}

std::string pad(const std::string& s, std::size_t width) {
    return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

bool parseDouble(std::string_view s, double& out) {
    if (s.empty()) return false;
    if (s.front() == '+') s.remove_prefix(1);  // from_chars refuses a leading '+'
    if (s.empty() || s.front() == '+') return false;
    double v = 0.0;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    if (res.ec != std::errc() || res.ptr != s.data() + s.size() || !std::isfinite(v)) return false;
    out = v;
    return true;
}

bool parseInt(std::string_view s, int& out) {
    if (s.empty()) return false;
    int v = 0;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    if (res.ec != std::errc() || res.ptr != s.data() + s.size()) return false;
    out = v;
    return true;
}

bool validName(const std::string& s) {
    if (s.empty()) return false;
    return std::all_of(s.begin(), s.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '-' || c == '_' || c == '.';
    });
}

bool knownRole(const std::string& r) {
    const auto& names = formationRoleNames();
    return std::find(names.begin(), names.end(), r) != names.end();
}

std::string str(const Vector2D& p) {
    return "(" + formatNumber(p.x) + ", " + formatNumber(p.y) + ")";
}

bool inField(const Vector2D& p) {
    return p.isValid() && std::fabs(p.x) <= kFormationHalfLength + kFormationFieldMargin &&
           std::fabs(p.y) <= kFormationHalfWidth + kFormationFieldMargin;
}

std::string fieldLimits() {
    return "|x| <= " + formatNumber(kFormationHalfLength + kFormationFieldMargin) +
           ", |y| <= " + formatNumber(kFormationHalfWidth + kFormationFieldMargin);
}

// Roles: names known, partners form pairs of the same role, exactly one goalie.
bool checkRoles(const Formation::Roles& r, const std::array<int, kFormationPlayers>& lines,
                std::string* error) {
    int goalies = 0;
    for (int i = 0; i < kFormationPlayers; ++i) {
        const int unum = i + 1;
        if (!knownRole(r.name[i])) {
            setError(error, at(lines[i]) + "player " + std::to_string(unum) + ": unknown role '" +
                                r.name[i] + "' (known: G CB SB DH OH SH SF CF)");
            return false;
        }
        const int m = r.mirror[i];
        if (m < 1 || m > kFormationPlayers) {
            setError(error, at(lines[i]) + "player " + std::to_string(unum) +
                                ": mirror partner must be 1..11, got " + std::to_string(m));
            return false;
        }
        if (r.mirror[m - 1] != unum) {
            setError(error, at(lines[i]) + "player " + std::to_string(unum) + " mirrors to " +
                                std::to_string(m) + " but " + std::to_string(m) + " mirrors to " +
                                std::to_string(r.mirror[m - 1]));
            return false;
        }
        if (r.name[m - 1] != r.name[i]) {
            setError(error, at(lines[i]) + "player " + std::to_string(unum) + " (" + r.name[i] +
                                ") and mirror partner " + std::to_string(m) + " (" + r.name[m - 1] +
                                ") have different roles");
            return false;
        }
        if (r.name[i] == "G") ++goalies;
    }
    if (goalies != 1) {
        setError(error, at(lines[kFormationPlayers - 1]) + "expected exactly one goalie (G), got " +
                            std::to_string(goalies));
        return false;
    }
    return true;
}

// One meaningful line: its number and its whitespace-separated tokens (comment stripped).
struct Line {
    int number = 0;
    std::string text;  // comment stripped, trimmed
    std::vector<std::string> tokens;
};

class LineReader {
  public:
    explicit LineReader(std::istream& in) : in_(in) {}

    // Next non-blank line; false at the end of the stream.
    bool next(Line& out) {
        std::string raw;
        while (std::getline(in_, raw)) {
            ++number_;
            const auto hash = raw.find('#');
            if (hash != std::string::npos) raw.erase(hash);
            std::istringstream ss(raw);
            Line l;
            l.number = number_;
            for (std::string tok; ss >> tok;) l.tokens.push_back(tok);
            if (l.tokens.empty()) continue;
            const auto first = raw.find_first_not_of(" \t\r\v\f");
            const auto last = raw.find_last_not_of(" \t\r\v\f");
            l.text = raw.substr(first, last - first + 1);
            out = std::move(l);
            return true;
        }
        return false;
    }
    int lastNumber() const { return number_; }

  private:
    std::istream& in_;
    int number_ = 0;
};

std::string quoted(const Line& l) {
    std::string t = l.text;
    if (t.size() > 60) t = t.substr(0, 57) + "...";
    return "'" + t + "'";
}

}  // namespace

std::optional<Formation> Formation::read(std::istream& in, std::string* error) {
    LineReader lr(in);
    Line l;
    auto need = [&](const char* what) {
        if (lr.next(l)) return true;
        setError(error,
                 at(std::max(1, lr.lastNumber())) + "unexpected end of file, expected " + what);
        return false;
    };
    auto fail = [&](const std::string& why) {
        setError(error, at(l.number) + why);
        return std::nullopt;
    };

    Formation f;
    if (!need("'ss2d-formation 1'")) return std::nullopt;
    int version = 0;
    if (l.tokens.size() != 2 || l.tokens[0] != "ss2d-formation" || !parseInt(l.tokens[1], version))
        return fail("expected header 'ss2d-formation " + std::to_string(kFormationVersion) +
                    "', got " + quoted(l));
    if (version != kFormationVersion)
        return fail("unsupported format version " + std::to_string(version) +
                    " (this reader: " + std::to_string(kFormationVersion) + ")");

    if (!need("'name NAME'")) return std::nullopt;
    if (l.tokens.size() != 2 || l.tokens[0] != "name")
        return fail("expected 'name NAME', got " + quoted(l));
    if (!validName(l.tokens[1]))
        return fail("name '" + l.tokens[1] + "' may only use letters, digits, '-', '_' and '.'");
    f.name_ = l.tokens[1];

    if (!need("'symmetric yes|no'")) return std::nullopt;
    if (l.tokens[0] == "description") {
        f.description_ = l.text.substr(std::string("description").size());
        const auto first = f.description_.find_first_not_of(" \t");
        f.description_ = first == std::string::npos ? std::string() : f.description_.substr(first);
        if (!need("'symmetric yes|no'")) return std::nullopt;
    }
    if (l.tokens.size() != 2 || l.tokens[0] != "symmetric" ||
        (l.tokens[1] != "yes" && l.tokens[1] != "no"))
        return fail("expected 'symmetric yes' or 'symmetric no', got " + quoted(l));
    f.symmetric_ = l.tokens[1] == "yes";

    std::array<int, kFormationPlayers> role_lines{};
    for (int i = 0; i < kFormationPlayers; ++i) {
        const int unum = i + 1;
        if (!need("a role line")) return std::nullopt;
        int u = 0;
        int m = 0;
        if (l.tokens.size() != 4 || l.tokens[0] != "role")
            return fail("expected 'role " + std::to_string(unum) + " ROLE MIRROR', got " +
                        quoted(l));
        if (!parseInt(l.tokens[1], u) || u != unum)
            return fail("expected the role of player " + std::to_string(unum) + ", got '" +
                        l.tokens[1] + "'");
        if (!parseInt(l.tokens[3], m))
            return fail("mirror partner '" + l.tokens[3] + "' is not a number");
        f.roles_.name[i] = l.tokens[2];
        f.roles_.mirror[i] = m;
        role_lines[i] = l.number;
        if (!knownRole(l.tokens[2]))
            return fail("player " + std::to_string(unum) + ": unknown role '" + l.tokens[2] +
                        "' (known: G CB SB DH OH SH SF CF)");
    }
    if (!checkRoles(f.roles_, role_lines, error)) return std::nullopt;

    if (!need("'samples N'")) return std::nullopt;
    int count = 0;
    if (l.tokens.size() != 2 || l.tokens[0] != "samples")
        return fail("expected 'samples N', got " + quoted(l));
    constexpr int kMaxSamples = 100000;
    if (!parseInt(l.tokens[1], count) || count < 1 || count > kMaxSamples)
        return fail("sample count '" + l.tokens[1] + "' must be a number in 1.." +
                    std::to_string(kMaxSamples));
    const int samples_line = l.number;

    auto point = [&](std::size_t first, Vector2D& p, const std::string& what) {
        if (!parseDouble(l.tokens[first], p.x) || !parseDouble(l.tokens[first + 1], p.y)) {
            setError(error, at(l.number) + what + ": '" + l.tokens[first] + " " +
                                l.tokens[first + 1] + "' is not a pair of finite numbers");
            return false;
        }
        if (!inField(p)) {
            setError(error, at(l.number) + what + " " + str(p) + " is outside the field (" +
                                fieldLimits() + ")");
            return false;
        }
        return true;
    };

    f.samples_.reserve(count);
    for (int s = 1; s <= count; ++s) {
        const std::string sname = "sample " + std::to_string(s);
        if (!need(("'" + sname + "' (the header says " + std::to_string(count) + ")").c_str()))
            return std::nullopt;
        int idx = 0;
        if (l.tokens.size() != 2 || l.tokens[0] != "sample" || !parseInt(l.tokens[1], idx) ||
            idx != s)
            return fail("expected '" + sname + "', got " + quoted(l));
        FormationSample smp;
        smp.line = l.number;
        if (!need(("'ball X Y' of " + sname).c_str())) return std::nullopt;
        if (l.tokens.size() != 3 || l.tokens[0] != "ball")
            return fail(sname + ": expected 'ball X Y', got " + quoted(l));
        if (!point(1, smp.ball, sname + ": ball")) return std::nullopt;
        for (int i = 0; i < kFormationPlayers; ++i) {
            const int unum = i + 1;
            const std::string what = sname + ": player " + std::to_string(unum);
            if (!need(("position of " + what).c_str())) return std::nullopt;
            int u = 0;
            if (l.tokens.size() != 3 || !parseInt(l.tokens[0], u) || u != unum)
                return fail(sname + ": expected '" + std::to_string(unum) + " X Y', got " +
                            quoted(l));
            if (!point(1, smp.players[i], what)) return std::nullopt;
        }
        f.samples_.push_back(smp);
    }
    if (lr.next(l))
        return fail("unexpected " + quoted(l) + " after the last sample (the header says " +
                    std::to_string(count) + ")");
    f.stored_count_ = f.samples_.size();
    return finish(std::move(f), samples_line, error);
}

std::optional<Formation> Formation::readFile(const std::string& path, std::string* error) {
    std::ifstream in(path);
    if (!in) {
        setError(error, path + ": cannot open");
        return std::nullopt;
    }
    std::string why;
    auto f = read(in, &why);
    if (!f) setError(error, path + ": " + why);
    return f;
}

std::optional<Formation> Formation::create(std::string name, std::string description, Roles roles,
                                           bool symmetric, std::vector<FormationSample> stored,
                                           std::string* error) {
    Formation f;
    if (!validName(name)) {
        setError(error, "name '" + name + "' may only use letters, digits, '-', '_' and '.'");
        return std::nullopt;
    }
    if (description.find_first_of("#\r\n") != std::string::npos ||
        (!description.empty() && (description.front() == ' ' || description.back() == ' '))) {
        setError(error, "description must be one line without '#' or surrounding spaces");
        return std::nullopt;
    }
    f.name_ = std::move(name);
    f.description_ = std::move(description);
    f.symmetric_ = symmetric;
    f.roles_ = std::move(roles);
    if (!checkRoles(f.roles_, {}, error)) return std::nullopt;
    if (stored.empty()) {
        setError(error, "no samples");
        return std::nullopt;
    }
    for (auto& s : stored) s.mirrored = false;
    f.samples_ = std::move(stored);
    f.stored_count_ = f.samples_.size();
    return finish(std::move(f), 0, error);
}

std::optional<Formation> Formation::finish(Formation f, int samples_line, std::string* error) {
    const std::size_t n = f.stored_count_;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& s = f.samples_[i];
        const std::string sname = at(s.line) + "sample " + std::to_string(i + 1);
        if (!inField(s.ball)) {
            setError(error, sname + ": ball " + str(s.ball) + " is outside the field (" +
                                fieldLimits() + ")");
            return std::nullopt;
        }
        for (int u = 0; u < kFormationPlayers; ++u) {
            if (!inField(s.players[u])) {
                setError(error, sname + ": player " + std::to_string(u + 1) + " " +
                                    str(s.players[u]) + " is outside the field (" + fieldLimits() +
                                    ")");
                return std::nullopt;
            }
        }
    }
    // Duplicates among the stored balls (mirror images cannot collide: see below).
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return f.samples_[a].ball.x < f.samples_[b].ball.x;
    });
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            const auto& sa = f.samples_[order[a]];
            const auto& sb = f.samples_[order[b]];
            if (sb.ball.x - sa.ball.x >= kFormationMinBallSpacing) break;
            if (sa.ball.dist(sb.ball) < kFormationMinBallSpacing) {
                const std::size_t first = std::min(order[a], order[b]);
                const std::size_t second = std::max(order[a], order[b]);
                const auto& s1 = f.samples_[first];
                const auto& s2 = f.samples_[second];
                setError(error, at(s2.line) + "sample " + std::to_string(second + 1) + ": ball " +
                                    str(s2.ball) + " duplicates sample " +
                                    std::to_string(first + 1) +
                                    (s1.line > 0 ? " (line " + std::to_string(s1.line) + ")" : "") +
                                    " at " + str(s1.ball));
                return std::nullopt;
            }
        }
    }
    if (f.symmetric_) {
        // Only the y <= 0 half is stored; samples on the axis must already be symmetric.
        for (std::size_t i = 0; i < n; ++i) {
            const auto& s = f.samples_[i];
            const std::string sname = at(s.line) + "sample " + std::to_string(i + 1);
            if (s.ball.y > 0.0) {
                setError(error, sname + ": ball y " + formatNumber(s.ball.y) +
                                    " > 0 in a symmetric formation (store only y <= 0; the "
                                    "other half is mirrored)");
                return std::nullopt;
            }
            if (s.ball.y < 0.0) continue;
            for (int u = 0; u < kFormationPlayers; ++u) {
                const Vector2D& p = s.players[u];
                const Vector2D& q = s.players[f.roles_.mirror[u] - 1];
                if (std::fabs(p.x - q.x) > kFormationAxisTolerance ||
                    std::fabs(p.y + q.y) > kFormationAxisTolerance) {
                    setError(error, sname + ": ball on y = 0 but player " + std::to_string(u + 1) +
                                        " " + str(p) + " is not the mirror image of player " +
                                        std::to_string(f.roles_.mirror[u]) + " " + str(q));
                    return std::nullopt;
                }
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            const FormationSample& s = f.samples_[i];
            if (s.ball.y == 0.0) continue;
            FormationSample m;
            m.ball = Vector2D(s.ball.x, -s.ball.y);
            for (int u = 0; u < kFormationPlayers; ++u) {
                const Vector2D& q = s.players[f.roles_.mirror[u] - 1];
                m.players[u] = Vector2D(q.x, -q.y);
            }
            m.line = s.line;
            m.mirrored = true;
            f.samples_.push_back(m);
        }
    }
    std::vector<Vector2D> balls;
    balls.reserve(f.samples_.size());
    for (const auto& s : f.samples_) balls.push_back(s.ball);
    std::string why;
    auto tri = Triangulation::build(std::move(balls), &why);
    if (!tri) {
        setError(error, at(samples_line) + "degenerate sample set: " + why +
                            " (ball positions of " + std::to_string(f.samples_.size()) +
                            " samples" + (f.symmetric_ ? ", mirror images included)" : ")"));
        return std::nullopt;
    }
    f.tri_ = std::move(*tri);
    return f;
}

bool Formation::write(std::ostream& out) const {
    out << "# ss2d formation (Delaunay triangulation); format: formations-dt/README.md\n";
    out << "ss2d-formation " << kFormationVersion << "\n";
    out << "name " << name_ << "\n";
    if (!description_.empty()) out << "description " << description_ << "\n";
    out << "symmetric " << (symmetric_ ? "yes" : "no") << "\n";
    for (int i = 0; i < kFormationPlayers; ++i) {
        std::string r = roles_.name[i];
        if (r.size() < 2) r += std::string(2 - r.size(), ' ');
        out << "role " << pad(std::to_string(i + 1), 2) << " " << r << " "
            << pad(std::to_string(roles_.mirror[i]), 2) << "\n";
    }
    out << "samples " << stored_count_ << "\n";
    for (std::size_t i = 0; i < stored_count_; ++i) {
        const auto& s = samples_[i];
        out << "\nsample " << (i + 1) << "\n";
        out << "ball " << pad(formatNumber(s.ball.x), 8) << " " << pad(formatNumber(s.ball.y), 8)
            << "\n";
        for (int u = 0; u < kFormationPlayers; ++u)
            out << pad(std::to_string(u + 1), 4) << " " << pad(formatNumber(s.players[u].x), 8)
                << " " << pad(formatNumber(s.players[u].y), 8) << "\n";
    }
    return static_cast<bool>(out);
}

const std::string& Formation::role(int unum) const {
    static const std::string kNone;
    if (unum < 1 || unum > kFormationPlayers) return kNone;
    return roles_.name[unum - 1];
}

int Formation::mirrorOf(int unum) const {
    if (unum < 1 || unum > kFormationPlayers) return 0;
    return roles_.mirror[unum - 1];
}

Vector2D Formation::position(int unum, const Vector2D& ball) const {
    if (unum < 1 || unum > kFormationPlayers || samples_.empty() || !ball.isValid())
        return Vector2D::invalid();
    const auto loc = tri_.locate(ball);
    const int u = unum - 1;
    return samples_[loc.vertex[0]].players[u] * loc.weight[0] +
           samples_[loc.vertex[1]].players[u] * loc.weight[1] +
           samples_[loc.vertex[2]].players[u] * loc.weight[2];
}

std::array<Vector2D, kFormationPlayers> Formation::positions(const Vector2D& ball) const {
    std::array<Vector2D, kFormationPlayers> out;
    if (samples_.empty() || !ball.isValid()) {
        out.fill(Vector2D::invalid());
        return out;
    }
    const auto loc = tri_.locate(ball);
    const auto& a = samples_[loc.vertex[0]].players;
    const auto& b = samples_[loc.vertex[1]].players;
    const auto& c = samples_[loc.vertex[2]].players;
    for (int u = 0; u < kFormationPlayers; ++u)
        out[u] = a[u] * loc.weight[0] + b[u] * loc.weight[1] + c[u] * loc.weight[2];
    return out;
}

}  // namespace ss2d
