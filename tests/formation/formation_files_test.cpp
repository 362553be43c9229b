// The committed formations-dt/ files: they load, are in canonical form, and keep the design
// rules documented in formations-dt/README.md for a grid of ball positions.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>

#include "formation/formation_set.h"

namespace ss2d {
namespace {

// rcssserver default geometry (team frame: our goal at x = -52.5).
constexpr double kHalfLength = 52.5;
constexpr double kHalfWidth = 34.0;
constexpr double kPenaltyX = -kHalfLength + 16.5;
constexpr double kPenaltyHalfWidth = 20.16;
constexpr double kCenterCircleR = 9.15;
constexpr double kGoalKickX = kHalfLength - 5.5;
constexpr double kGoalKickY = 9.16;
constexpr double kMinSpacing = 3.0;

const FormationSet& set() {
    static const FormationSet s = [] {
        std::string err;
        auto loaded = FormationSet::load(SS2D_FORMATION_DIR, &err);
        EXPECT_TRUE(loaded) << err;
        return loaded ? std::move(*loaded) : FormationSet();
    }();
    return s;
}

const Formation& get(const std::string& name) {
    const Formation* f = set().find(name);
    if (!f) {
        ADD_FAILURE() << "no formation " << name;
        static const Formation kEmpty = *Formation::create(
            "empty", "",
            Formation::Roles{{"G", "CB", "CB", "SB", "SB", "DH", "OH", "OH", "SF", "SF", "CF"},
                             {1, 3, 2, 5, 4, 6, 8, 7, 10, 9, 11}},
            false, {FormationSample{}}, nullptr);
        return kEmpty;
    }
    return *f;
}

// Ball positions over the pitch and 1.5 m beyond it (projection onto the hull).
std::vector<Vector2D> ballGrid(double step = 1.5) {
    std::vector<Vector2D> out;
    for (double x = -kHalfLength - 1.5; x <= kHalfLength + 1.5 + 1e-9; x += step)
        for (double y = -kHalfWidth - 1.5; y <= kHalfWidth + 1.5 + 1e-9; y += step)
            out.emplace_back(x, y);
    return out;
}

int goalieOf(const Formation& f) {
    for (int u = 1; u <= kFormationPlayers; ++u)
        if (f.role(u) == "G") return u;
    return 0;
}

const std::vector<std::string> kSituations = {
    formation_situation::kBeforeKickOff,       formation_situation::kNormalOffense,
    formation_situation::kNormalDefense,       formation_situation::kKickInOur,
    formation_situation::kKickInOpp,           formation_situation::kCornerOur,
    formation_situation::kCornerOpp,           formation_situation::kFreeKickOur,
    formation_situation::kFreeKickOpp,         formation_situation::kIndirectFreeKickOur,
    formation_situation::kIndirectFreeKickOpp, formation_situation::kGoalKickOur,
    formation_situation::kGoalKickOpp,         formation_situation::kGoalieCatchOur,
};

TEST(FormationFiles, EverySituationLoads) {
    std::vector<std::string> want = kSituations;
    std::sort(want.begin(), want.end());
    EXPECT_EQ(set().names(), want);
}

TEST(FormationFiles, FilesAreCanonical) {
    // Written by the C++ writer byte for byte: the generator and lib/formation agree on the
    // layout, and nothing was hand-edited out of form.
    for (const auto& name : set().names()) {
        std::ifstream in(std::string(SS2D_FORMATION_DIR) + "/" + name + ".conf");
        std::stringstream file;
        file << in.rdbuf();
        std::ostringstream out;
        ASSERT_TRUE(get(name).write(out));
        EXPECT_EQ(out.str(), file.str()) << name;
    }
}

TEST(FormationFiles, InsideFieldGoalieInAreaAndSpaced) {
    for (const auto& name : set().names()) {
        const Formation& f = get(name);
        const int g = goalieOf(f);
        ASSERT_GT(g, 0) << name;
        int failures = 0;
        for (const Vector2D& ball : ballGrid()) {
            const auto pos = f.positions(ball);
            for (int u = 1; u <= kFormationPlayers; ++u) {
                const Vector2D& p = pos[u - 1];
                if (!(std::fabs(p.x) <= kHalfLength && std::fabs(p.y) <= kHalfWidth)) {
                    ADD_FAILURE() << name << " ball " << ball << ": player " << u << " at " << p
                                  << " is off the field";
                    ++failures;
                }
            }
            const Vector2D& gp = pos[g - 1];
            if (!(gp.x >= -kHalfLength && gp.x <= kPenaltyX &&
                  std::fabs(gp.y) <= kPenaltyHalfWidth)) {
                ADD_FAILURE() << name << " ball " << ball << ": goalie at " << gp
                              << " outside the penalty area";
                ++failures;
            }
            for (int a = 0; a < kFormationPlayers; ++a) {
                for (int b = a + 1; b < kFormationPlayers; ++b) {
                    if (pos[a].dist(pos[b]) < kMinSpacing) {
                        ADD_FAILURE()
                            << name << " ball " << ball << ": players " << a + 1 << " and " << b + 1
                            << " are " << pos[a].dist(pos[b]) << " m apart";
                        ++failures;
                    }
                }
            }
            ASSERT_LT(failures, 10) << name << ": stopping after 10 failures";
        }
    }
}

// For every ball from `balls`, every player satisfies `ok`.
void expectAll(const std::string& name, const std::vector<Vector2D>& balls,
               const std::function<bool(int, const Vector2D&, const Vector2D&)>& ok,
               const std::string& rule) {
    const Formation& f = get(name);
    int failures = 0;
    for (const Vector2D& ball : balls) {
        const auto pos = f.positions(ball);
        for (int u = 1; u <= kFormationPlayers && failures < 5; ++u) {
            if (!ok(u, ball, pos[u - 1])) {
                ADD_FAILURE() << name << " ball " << ball << ": player " << u << " (" << f.role(u)
                              << ") at " << pos[u - 1] << " breaks: " << rule;
                ++failures;
            }
        }
    }
}

TEST(FormationFiles, BeforeKickOffOwnHalfOutsideCircle) {
    expectAll(
        formation_situation::kBeforeKickOff, {{0, 0}},
        [](int, const Vector2D&, const Vector2D& p) {
            return p.x < 0.0 && p.r() >= kCenterCircleR;
        },
        "own half, outside the centre circle");
}

// Their kick-ins and free kicks keep the 9.15 m while the ball is at least 22.5 m from our goal
// line; closer in the files fade to the open-play defence (see formations-dt/README.md).
constexpr double kClearFromX = -30.0;

TEST(FormationFiles, TheirSetPlaysKeepClear) {
    auto clear = [](int, const Vector2D& b, const Vector2D& p) {
        return p.dist(b) >= kCenterCircleR;
    };
    std::vector<Vector2D> touchline;
    for (double x = kClearFromX; x <= kHalfLength; x += 1.5) {
        touchline.emplace_back(x, -kHalfWidth);
        touchline.emplace_back(x, kHalfWidth);
    }
    expectAll(formation_situation::kKickInOpp, touchline, clear, "9.15 m from the ball");
    expectAll(formation_situation::kCornerOpp, {{-51.5, -33}, {-51.5, 33}}, clear,
              "9.15 m from the ball");
    std::vector<Vector2D> free_kicks;
    for (const Vector2D& b : ballGrid()) {
        if (b.x >= kClearFromX && std::fabs(b.x) <= kHalfLength && std::fabs(b.y) <= kHalfWidth)
            free_kicks.push_back(b);
    }
    expectAll(formation_situation::kFreeKickOpp, free_kicks, clear, "9.15 m from the ball");
    expectAll(formation_situation::kIndirectFreeKickOpp, free_kicks, clear, "9.15 m from the ball");
    expectAll(
        formation_situation::kGoalKickOpp, {{kGoalKickX, -kGoalKickY}, {kGoalKickX, kGoalKickY}},
        [](int, const Vector2D&, const Vector2D& p) {
            return p.x < -kPenaltyX || std::fabs(p.y) > kPenaltyHalfWidth;
        },
        "outside their penalty area");
}

TEST(FormationFiles, OurSetPlaysHaveATaker) {
    auto nearest = [](const std::string& name, const Vector2D& ball) {
        double best = 1e9;
        for (const auto& p : get(name).positions(ball)) best = std::min(best, p.dist(ball));
        return best;
    };
    for (const double y : {-33.0, 33.0})
        EXPECT_LE(nearest(formation_situation::kCornerOur, {51.5, y}), 2.0);
    for (const double y : {-kGoalKickY, kGoalKickY}) {
        const Vector2D ball(-kGoalKickX, y);
        const auto& f = get(formation_situation::kGoalKickOur);
        EXPECT_LE(f.position(goalieOf(f), ball).dist(ball), 1.5) << "goalie takes the goal kick";
    }
    // The goalie holds the ball wherever he caught it in his area.
    const auto& gc = get(formation_situation::kGoalieCatchOur);
    for (const Vector2D& b : ballGrid(1.0)) {
        if (b.x < -kHalfLength + 0.5 || b.x > kPenaltyX - 1.0 ||
            std::fabs(b.y) > kPenaltyHalfWidth - 1.0)
            continue;
        EXPECT_LE(gc.position(goalieOf(gc), b).dist(b), 1.0) << b;
    }
    // Kick-ins and free kicks: someone within 7 m (one step of the sample lattice blends two
    // candidate takers); the nearest player then walks to the ball.
    for (double x = -45; x <= 45; x += 3)
        EXPECT_LE(nearest(formation_situation::kKickInOur, {x, -kHalfWidth}), 7.0) << x;
    for (const Vector2D& b : ballGrid(4.5)) {
        if (std::fabs(b.x) > 45 || std::fabs(b.y) > kHalfWidth) continue;
        EXPECT_LE(nearest(formation_situation::kFreeKickOur, b), 7.0) << b;
        EXPECT_LE(nearest(formation_situation::kIndirectFreeKickOur, b), 7.0) << b;
    }
}

TEST(FormationFiles, DefendersBetweenBallAndGoalAndCompact) {
    const auto& f = get(formation_situation::kNormalDefense);
    for (const Vector2D& b : ballGrid()) {
        const auto pos = f.positions(b);
        double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
        for (int u = 1; u <= kFormationPlayers; ++u) {
            const Vector2D& p = pos[u - 1];
            if (f.role(u) == "CB" && b.x >= -40.0) {
                EXPECT_LT(p.x, b.x - 1.0) << "centre back " << u << " not goal-side of ball " << b;
            }
            if (f.role(u) == "G") continue;
            x0 = std::min(x0, p.x);
            x1 = std::max(x1, p.x);
            y0 = std::min(y0, p.y);
            y1 = std::max(y1, p.y);
        }
        EXPECT_LE(x1 - x0, 30.0) << "depth at ball " << b;
        EXPECT_LE(y1 - y0, 40.0) << "width at ball " << b;
    }
}

TEST(FormationFiles, DefendingTheBackLineStaysWellBehindTheBall) {
    // Their through balls behind a line close to the ball were their best chances: the centre
    // backs stand at least 8 m goal-side of it (rules.py, gap 8), and 16 m at the centre spot.
    const auto& f = get(formation_situation::kNormalDefense);
    for (const Vector2D& b : ballGrid()) {
        if (b.x < -30.0 || b.x > 30.0) continue;  // nearer our goal the guard rule holds
        const auto pos = f.positions(b);
        for (int u = 1; u <= kFormationPlayers; ++u) {
            if (f.role(u) != "CB") continue;
            EXPECT_LT(pos[u - 1].x, b.x - 7.0) << "centre back " << u << " at ball " << b;
            if (std::fabs(b.x) < 1.0) {
                EXPECT_LT(pos[u - 1].x, -14.5) << "centre back " << u << " at ball " << b;
            }
        }
    }
}

TEST(FormationFiles, OffenseOnsideIshAndCompact) {
    const auto& f = get(formation_situation::kNormalOffense);
    for (const Vector2D& b : ballGrid()) {
        const auto pos = f.positions(b);
        double x0 = 1e9, x1 = -1e9;
        for (int u = 1; u <= kFormationPlayers; ++u) {
            if (f.role(u) == "G") continue;
            const Vector2D& p = pos[u - 1];
            // Onside-ish (README): nobody beyond a guess of their last line,
            // clamp(0.5 bx + 24, 20, 43), unless level with the ball (up to 48); 2.5 m for the
            // blend across the kinks of that rule.
            const double line =
                std::max(std::clamp(0.5 * b.x + 24.0, 20.0, 43.0), std::min(b.x - 1.0, 48.0));
            EXPECT_LE(p.x, line + 2.5) << "player " << u << " ball " << b;
            x0 = std::min(x0, p.x);
            x1 = std::max(x1, p.x);
        }
        EXPECT_LE(x1 - x0, 40.0) << "depth at ball " << b;
    }
}

}  // namespace
}  // namespace ss2d
