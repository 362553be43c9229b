#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "formation/formation_set.h"
#include "formation_test_util.h"

namespace ss2d {
namespace {

using formation_test::makeText;
using formation_test::parse;
using formation_test::Text;

const std::vector<Vector2D> kBalls = {{0, 0}, {20, 0}, {0, 20}, {-30, -25}};

// Parses t, expects failure and an error "line N: ..." containing `what`.
void expectError(const Text& t, int line, const std::string& what) {
    std::string err;
    const auto f = parse(t.str(), &err);
    EXPECT_FALSE(f) << "accepted:\n" << t.str();
    const std::string prefix = "line " + std::to_string(line) + ": ";
    EXPECT_EQ(err.rfind(prefix, 0), 0u) << "want prefix '" << prefix << "', got: " << err;
    EXPECT_NE(err.find(what), std::string::npos) << "want '" << what << "' in: " << err;
}

TEST(FormationReader, AcceptsTheBaseText) {
    std::string err;
    const auto f = parse(makeText(kBalls).str(), &err);
    ASSERT_TRUE(f) << err;
    EXPECT_EQ(f->name(), "test");
    EXPECT_EQ(f->samples().size(), 4u);
    EXPECT_EQ(f->role(1), "G");
    EXPECT_EQ(f->role(11), "CF");
    EXPECT_EQ(f->mirrorOf(4), 5);
    EXPECT_EQ(f->samples()[2].line, makeText(kBalls).lineOf("sample 3"));
    EXPECT_EQ(f->samples()[1].players[10], Vector2D(10 - 40 + 66, 0 + 10 - 5));
}

TEST(FormationReader, CommentsBlankLinesAndSpacingAreFree) {
    Text t = makeText(kBalls);
    t.lines.insert(t.lines.begin(), "# leading comment");
    t.lines[2] = "  name   test   # trailing comment";
    t.lines.push_back("");
    t.lines.push_back("   # trailing comment line");
    std::string err;
    const auto f = parse(t.str(), &err);
    ASSERT_TRUE(f) << err;
    EXPECT_EQ(f->name(), "test");
}

TEST(FormationReader, EmptyAndTruncatedInput) {
    expectError(Text{}, 1, "unexpected end of file");
    Text t = makeText(kBalls);
    t.lines.resize(t.lines.size() - 1);  // last player of the last sample missing
    expectError(t, static_cast<int>(t.lines.size()), "unexpected end of file");
}

TEST(FormationReader, HeaderErrors) {
    Text t = makeText(kBalls);
    t.lines[0] = "ss2d-formation 2";
    expectError(t, 1, "unsupported format version 2");
    t = makeText(kBalls);
    t.lines[0] = "formation 1";
    expectError(t, 1, "expected header");
    t = makeText(kBalls);
    t.lines[1] = "name";
    expectError(t, 2, "expected 'name NAME'");
    t = makeText(kBalls);
    t.lines[1] = "name a/b";
    expectError(t, 2, "may only use letters");
    t = makeText(kBalls);
    t.lines[2] = "symmetric maybe";
    expectError(t, 3, "expected 'symmetric yes' or 'symmetric no'");
}

TEST(FormationReader, RoleErrors) {
    const int first = makeText(kBalls).lineOf("role 1 G 1");
    Text t = makeText(kBalls);
    t.lines[first - 1 + 3] = "role 5 SB 4";  // where 4 is expected
    expectError(t, first + 3, "expected the role of player 4");
    t = makeText(kBalls);
    t.lines[first - 1 + 6] = "role 7 XX 8";
    expectError(t, first + 6, "unknown role 'XX'");
    t = makeText(kBalls);
    t.lines[first - 1 + 1] = "role 2 CB 4";  // 2 -> 4 but 4 -> 5
    expectError(t, first + 1, "player 2 mirrors to 4 but 4 mirrors to 5");
    t = makeText(kBalls);
    t.lines[first - 1 + 6] = "role 7 SF 8";
    expectError(t, first + 6, "have different roles");
    t = makeText(kBalls);
    t.lines[first - 1 + 5] = "role 6 G 6";
    expectError(t, first + 10, "expected exactly one goalie (G), got 2");
    t = makeText(kBalls);
    t.lines[first - 1 + 5] = "role 6 DH 6 extra";
    expectError(t, first + 5, "expected 'role 6 ROLE MIRROR'");
    t = makeText(kBalls);
    t.lines[first - 1 + 5] = "role 6 DH x";
    expectError(t, first + 5, "mirror partner 'x' is not a number");
}

TEST(FormationReader, CountErrors) {
    Text t = makeText(kBalls);
    const int samples = t.lineOf("samples 4");
    t.lines[samples - 1] = "samples four";
    expectError(t, samples, "sample count 'four' must be a number");
    t.lines[samples - 1] = "samples 0";
    expectError(t, samples, "must be a number in 1..");
    // Declared 5, only 4 present.
    t.lines[samples - 1] = "samples 5";
    expectError(t, static_cast<int>(t.lines.size()), "expected 'sample 5'");
    // Declared 3, 4 present.
    t.lines[samples - 1] = "samples 3";
    expectError(t, t.lineOf("sample 4"), "after the last sample");
    // A sample with only 10 players: the next sample's header is reported.
    t = makeText(kBalls);
    const int s3 = t.lineOf("sample 3");
    t.lines.erase(t.lines.begin() + (s3 - 3));  // player 11 of sample 2
    expectError(t, s3 - 1, "sample 2: expected '11 X Y', got 'sample 3'");
    // Players out of order.
    t = makeText(kBalls);
    const int s1 = t.lineOf("sample 1");
    std::swap(t.lines[s1 + 1], t.lines[s1 + 2]);
    expectError(t, s1 + 2, "sample 1: expected '1 X Y', got '2 ");
    // Sample numbering.
    t = makeText(kBalls);
    t.lines[t.lineOf("sample 2") - 1] = "sample 7";
    expectError(t, t.lineOf("sample 7"), "expected 'sample 2', got 'sample 7'");
}

TEST(FormationReader, NumberErrors) {
    const Text base = makeText(kBalls);
    const int ball2 = base.lineOf("sample 2") + 1;
    for (const std::string bad :
         {"abc", "nan", "inf", "1e999", "1.5.2", "0x10", "--1", "++1", "1,5"}) {
        Text t = base;
        t.lines[ball2 - 1] = "ball " + bad + " 0";
        expectError(t, ball2, "is not a pair of finite numbers");
        t = base;
        t.lines[ball2] = "1 0 " + bad;
        expectError(t, ball2 + 1, "sample 2: player 1: '0 " + bad + "'");
    }
    Text t = base;
    t.lines[ball2 - 1] = "ball 20 0 7";
    expectError(t, ball2, "expected 'ball X Y'");
    t = base;
    t.lines[ball2 + 3] = "4 1";
    expectError(t, ball2 + 4, "expected '4 X Y'");
    // A leading '+' is a number.
    t = base;
    t.lines[ball2 - 1] = "ball +20 0";
    std::string err;
    EXPECT_TRUE(parse(t.str(), &err)) << err;
}

TEST(FormationReader, FieldMarginErrors) {
    const Text base = makeText(kBalls);
    const int ball2 = base.lineOf("sample 2") + 1;
    Text t = base;
    t.lines[ball2 - 1] = "ball 54.6 0";
    expectError(t, ball2, "sample 2: ball (54.6, 0) is outside the field (|x| <= 54.5, |y| <= 36)");
    t = base;
    t.lines[ball2 + 6] = "7 0 -36.01";
    expectError(t, ball2 + 7, "sample 2: player 7 (0, -36.01) is outside the field");
    // On the margin is fine.
    t = base;
    t.lines[ball2 + 6] = "7 -54.5 36";
    std::string err;
    EXPECT_TRUE(parse(t.str(), &err)) << err;
}

TEST(FormationReader, DuplicateBall) {
    Text t = makeText({{0, 0}, {20, 0}, {0, 20}, {20.005, 0.005}});
    expectError(t, t.lineOf("sample 4"),
                "sample 4: ball (20.005, 0.005) duplicates sample 2 (line " +
                    std::to_string(t.lineOf("sample 2")) + ") at (20, 0)");
}

TEST(FormationReader, DegenerateTriangulation) {
    Text t = makeText({{0, 0}, {10, 10}, {20, 20}, {-5, -5}});
    expectError(t, t.lineOf("samples 4"), "degenerate sample set: all 4 points lie on one line");
    t = makeText({{0, 0}, {10, 10}});
    expectError(t, t.lineOf("samples 2"), "degenerate sample set");
    // One sample is a constant formation.
    std::string err;
    const auto f = parse(makeText({{0, 0}}).str(), &err);
    ASSERT_TRUE(f) << err;
    EXPECT_EQ(f->position(11, {30, -20}), Vector2D(26, 5));
}

TEST(FormationReader, SymmetricRules) {
    // Ball y > 0 may not be stored in a symmetric file.
    Text t = makeText({{20, -10}, {-20, -10}, {-20, 10}}, true);
    expectError(t, t.lineOf("sample 3"), "sample 3: ball y 10 > 0 in a symmetric formation");
    // The base text's sample on y = 0 is not mirror-symmetric.
    t = makeText({{0, 0}, {20, -10}, {-20, -10}}, true);
    expectError(
        t, t.lineOf("sample 1"),
        "ball on y = 0 but player 2 (-28, 5) is not the mirror image of player 3 (-22, -5)");
    // Mirror images can make a degenerate set non-degenerate: two stored samples, four in all.
    t = makeText({{0, -10}, {20, -10}}, true);
    std::string err;
    const auto f = parse(t.str(), &err);
    ASSERT_TRUE(f) << err;
    EXPECT_EQ(f->storedSampleCount(), 2u);
    EXPECT_EQ(f->samples().size(), 4u);
    EXPECT_EQ(f->triangulation().triangles().size(), 2u);
}

TEST(FormationReader, ReadFileReportsPath) {
    std::string err;
    EXPECT_FALSE(Formation::readFile("/nonexistent/x.conf", &err));
    EXPECT_EQ(err, "/nonexistent/x.conf: cannot open");
}

TEST(FormationReader, NeverCrashesOnMutatedText) {
    // Random byte damage must be rejected or accepted, never crash; accepted ones must be sane.
    const std::string base = makeText(kBalls).str();
    std::mt19937 rng(99);
    const std::string alphabet = "0123456789.-+eE# \nxnaif";
    for (int i = 0; i < 3000; ++i) {
        std::string s = base;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits; ++e) {
            const std::size_t pos = rng() % s.size();
            switch (rng() % 3) {
                case 0:
                    s[pos] = alphabet[rng() % alphabet.size()];
                    break;
                case 1:
                    s.erase(pos, 1 + rng() % 8);
                    break;
                default:
                    s.insert(pos, 1, alphabet[rng() % alphabet.size()]);
                    break;
            }
        }
        std::string err;
        const auto f = parse(s, &err);
        if (!f) {
            EXPECT_EQ(err.rfind("line ", 0), 0u) << err;
            continue;
        }
        for (int u = 1; u <= kFormationPlayers; ++u) {
            const Vector2D p = f->position(u, {1.0, 2.0});
            EXPECT_TRUE(p.isValid());
            EXPECT_LE(std::fabs(p.x), kFormationHalfLength + kFormationFieldMargin);
        }
    }
}

}  // namespace
}  // namespace ss2d

namespace ss2d {
namespace {

TEST(FormationSetLoad, ReportsFileAndNameMismatch) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(testing::TempDir()) / "ss2d_formation_set_test";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string err;
    EXPECT_FALSE(FormationSet::load(dir.string(), &err));
    EXPECT_EQ(err, dir.string() + ": no *.conf formation files");
    EXPECT_FALSE(FormationSet::load((dir / "missing").string(), &err));
    EXPECT_EQ(err, (dir / "missing").string() + ": not a directory");

    // "name test" in other.conf.
    std::ofstream(dir / "other.conf") << formation_test::makeText({{0, 0}}).str();
    EXPECT_FALSE(FormationSet::load(dir.string(), &err));
    EXPECT_EQ(err,
              (dir / "other.conf").string() + ": name 'test' differs from the file name 'other'");
    fs::rename(dir / "other.conf", dir / "test.conf");
    std::ofstream(dir / "notes.txt") << "not a formation";
    const auto set = FormationSet::load(dir.string(), &err);
    ASSERT_TRUE(set) << err;
    EXPECT_EQ(set->names(), std::vector<std::string>{"test"});
    EXPECT_NE(set->find("test"), nullptr);
    EXPECT_EQ(set->find("other"), nullptr);

    // A broken file is reported with its path and line.
    std::ofstream(dir / "broken.conf") << "ss2d-formation 1\nname broken\nsymmetric perhaps\n";
    EXPECT_FALSE(FormationSet::load(dir.string(), &err));
    EXPECT_EQ(err.rfind((dir / "broken.conf").string() + ": line 3: ", 0), 0u) << err;
    fs::remove_all(dir);
}

}  // namespace
}  // namespace ss2d
