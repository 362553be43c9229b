#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "geom/vector2d.h"
#include "world/observation.h"

namespace ss2d {

// One landmark as seen: where it is on the field, and what the see message said.
struct LandmarkSighting {
    Vector2D global;   // the landmark's field position
    Interval dist;     // true distances consistent with the report
    double dir = 0.0;  // reported direction relative to the head (whole degrees)
};

// One field line as seen ('l', 'r', 't' or 'b').
struct LineSighting {
    char which = 'l';
    double dir = 0.0;
};

// Self-localisation as a set-membership particle filter over (x, y, head direction).
//
// Each see message defines the set of poses consistent with every landmark's quantised
// distance and rounded direction, and with the seen line's direction. Particles that survive
// from the last cycle, moved by the odometry from sense_body, keep what earlier sights already
// ruled out; new particles are drawn from the nearest landmark's region when too few survive.
// The estimate is their mean. The random source is seeded, so a replay gives the same answer.
class SelfLocalizer {
  public:
    static constexpr int kParticles = 160;

    explicit SelfLocalizer(std::uint32_t seed = 0x55d2u) : rng_(seed) {}

    // Motion since the last update: the body's displacement and turn, each with a bound on its
    // error (uniform), and the new neck angle (relative to the body).
    void predict(const Vector2D& move, double move_error, double turn, double turn_error);

    // Folds in one see message. `neck` is the neck angle (body-relative) at the time of the see.
    // Returns false when no pose fits the sightings (the estimate is then kept as it was).
    bool update(const std::vector<LandmarkSighting>& landmarks,
                const std::optional<LineSighting>& line, double neck);

    // Forget everything (after a move command or a teleport by the referee).
    void reset() { particles_.clear(); }
    // Put the estimate at a known pose (e.g. our own move before kick-off).
    void setPose(const Vector2D& pos, double body, double spread);

    bool valid() const { return !particles_.empty(); }
    const Vector2D& position() const { return pos_; }
    double bodyDir() const { return body_; }
    // Radius of the particle cloud: an upper bound of the position error.
    double positionSpread() const { return pos_spread_; }
    double bodySpread() const { return body_spread_; }

  private:
    struct Particle {
        double x, y, body;
    };
    bool updateWith(const std::vector<LandmarkSighting>& landmarks,
                    const std::optional<LineSighting>& line, bool outside, double neck);
    bool consistent(const Particle& p, const std::vector<LandmarkSighting>& landmarks,
                    double neck) const;
    void summarise();
    double uniform(double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(rng_);
    }

    std::vector<Particle> particles_;
    std::mt19937 rng_;
    Vector2D pos_{0.0, 0.0};
    double body_ = 0.0;
    double pos_spread_ = 1e9;
    double body_spread_ = 360.0;
    // Head-direction window from the line (or from landmark pairs), for the current update.
    double head_lo_ = -180.0, head_hi_ = 180.0;
};

// The head directions (global, degrees) consistent with seeing `line` at its reported
// direction from a point inside the field (or outside, if `outside`).
Interval headFromLine(const LineSighting& line, bool outside);

}  // namespace ss2d
