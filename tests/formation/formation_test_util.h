#pragma once

// Shared fixtures: the 4-3-3 role table and a text builder whose lines the tests can address.

#include <sstream>
#include <string>
#include <vector>

#include "formation/formation.h"

namespace ss2d::formation_test {

inline Formation::Roles roles433() {
    Formation::Roles r;
    r.name = {"G", "CB", "CB", "SB", "SB", "DH", "OH", "OH", "SF", "SF", "CF"};
    r.mirror = {1, 3, 2, 5, 4, 6, 8, 7, 10, 9, 11};
    return r;
}

// A file as a vector of lines (index i is line i + 1), built like the canonical writer.
struct Text {
    std::vector<std::string> lines;

    std::string str() const {
        std::string s;
        for (const auto& l : lines) s += l + "\n";
        return s;
    }
    // 1-based number of the first line equal to `l` at or after line `from`; 0 if none.
    int lineOf(const std::string& l, int from = 1) const {
        for (int i = from - 1; i < static_cast<int>(lines.size()); ++i)
            if (lines[i] == l) return i + 1;
        return 0;
    }
};

// Sample i: ball balls[i]; player u at (ball.x / 2 - 40 + 6 u, ball.y / 2 + (u % 3) * 5 - 5).
inline Text makeText(const std::vector<Vector2D>& balls, bool symmetric = false) {
    Text t;
    t.lines = {"ss2d-formation 1", "name test",
               "symmetric " + std::string(symmetric ? "yes" : "no")};
    const auto r = roles433();
    for (int u = 1; u <= kFormationPlayers; ++u)
        t.lines.push_back("role " + std::to_string(u) + " " + r.name[u - 1] + " " +
                          std::to_string(r.mirror[u - 1]));
    t.lines.push_back("samples " + std::to_string(balls.size()));
    for (std::size_t i = 0; i < balls.size(); ++i) {
        t.lines.push_back("");
        t.lines.push_back("sample " + std::to_string(i + 1));
        std::ostringstream b;
        b << "ball " << balls[i].x << " " << balls[i].y;
        t.lines.push_back(b.str());
        for (int u = 1; u <= kFormationPlayers; ++u) {
            std::ostringstream p;
            p << u << " " << balls[i].x / 2 - 40 + 6 * u << " " << balls[i].y / 2 + (u % 3) * 5 - 5;
            t.lines.push_back(p.str());
        }
    }
    return t;
}

inline std::optional<Formation> parse(const std::string& s, std::string* err) {
    std::istringstream in(s);
    return Formation::read(in, err);
}

}  // namespace ss2d::formation_test
