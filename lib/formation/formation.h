#pragma once

// Delaunay-triangulation formation: samples pair a ball position with the home positions of
// the eleven players; for any ball position a player's position is the barycentric blend of
// the three samples whose ball positions form the Delaunay triangle holding the ball. A ball
// outside the convex hull of the sample balls is first projected onto the hull (its nearest
// point on the nearest hull edge), so the position blends that edge's two samples.
//
// Coordinates are in our team frame (we attack towards +x, y down as in rcssserver), metres.
// The text format is documented in formations-dt/README.md; read() never throws and reports
// the first problem with its line number.

#include <array>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "formation/triangulation.h"
#include "geom/vector2d.h"
#include "param/server_param.h"

namespace ss2d {

inline constexpr int kFormationPlayers = 11;
inline constexpr int kFormationVersion = 1;

// Sample positions (ball and players) must lie within the pitch grown by this margin.
inline constexpr double kFormationHalfLength = ServerParam::PITCH_HALF_LENGTH;
inline constexpr double kFormationHalfWidth = ServerParam::PITCH_HALF_WIDTH;
inline constexpr double kFormationFieldMargin = 2.0;
// Ball positions closer than this are duplicates (they would make needle triangles).
inline constexpr double kFormationMinBallSpacing = 0.01;
// A symmetric formation's samples on y = 0 must be their own mirror image within this.
inline constexpr double kFormationAxisTolerance = 1e-6;

struct FormationSample {
    Vector2D ball;
    std::array<Vector2D, kFormationPlayers> players{};  // index unum - 1
    int line = 0;           // line of "sample N" in the file (0: not read from a file)
    bool mirrored = false;  // made from a stored sample by the symmetric flag
};

// The role names the reader accepts (goalie, centre back, side back, defensive half,
// offensive half, side half, side forward, centre forward).
const std::vector<std::string>& formationRoleNames();

class Formation {
  public:
    struct Roles {
        std::array<std::string, kFormationPlayers> name;
        std::array<int, kFormationPlayers> mirror{};  // partner unum; own unum if central
    };

    // Parse and validate a whole file; nullopt with "line N: reason" in *error on failure.
    static std::optional<Formation> read(std::istream& in, std::string* error);
    static std::optional<Formation> readFile(const std::string& path, std::string* error);

    // Same checks as read() for a formation made in code. `stored` are the samples to be
    // written; with `symmetric` the mirror images (ball y < 0 only) are added.
    static std::optional<Formation> create(std::string name, std::string description, Roles roles,
                                           bool symmetric, std::vector<FormationSample> stored,
                                           std::string* error);

    // Canonical text; read(write(f)) reproduces f exactly (shortest round-trip numbers).
    // Returns false if the stream fails.
    bool write(std::ostream& out) const;

    const std::string& name() const { return name_; }
    const std::string& description() const { return description_; }
    bool symmetric() const { return symmetric_; }
    const Roles& roles() const { return roles_; }
    // Role name of unum 1..11; empty for any other number.
    const std::string& role(int unum) const;
    // Mirror partner of unum 1..11; 0 for any other number.
    int mirrorOf(int unum) const;

    // Stored samples first (file order), then the generated mirror images.
    const std::vector<FormationSample>& samples() const { return samples_; }
    std::size_t storedSampleCount() const { return stored_count_; }
    // Built over samples()[i].ball, same indices.
    const Triangulation& triangulation() const { return tri_; }

    // Home position of unum 1..11 for this ball position. Invalid for a bad unum or ball.
    Vector2D position(int unum, const Vector2D& ball) const;
    // All eleven at once (one triangle lookup); index unum - 1.
    std::array<Vector2D, kFormationPlayers> positions(const Vector2D& ball) const;

  private:
    Formation() = default;
    static std::optional<Formation> finish(Formation f, int samples_line, std::string* error);

    std::string name_;
    std::string description_;
    bool symmetric_ = false;
    Roles roles_;
    std::vector<FormationSample> samples_;
    std::size_t stored_count_ = 0;
    Triangulation tri_;
};

}  // namespace ss2d
