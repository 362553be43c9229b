#pragma once

#include <optional>

#include "chain_action/generators.h"

namespace ss2d {

// Cyrus2D's simple unmarking: while a teammate has (or is about to have) the ball, a player off
// the ball looks around his formation home for a spot the holder can pass to safely (the
// fastest opponent reaches the ball's path later than the ball), preferring spots upfield and
// near home. The pass check is the chain planner's, so a spot chosen here is one the holder's
// search will find.
struct UnmarkOptions {
    double max_from_home = 7.0;  // the furthest spot from the formation home
    double min_pass = 5.0;       // shorter passes are not worth a run
    double max_pass = 35.0;
    int directions = 8;  // spots on rings of 3.5 and 7 m around home
    // Last cycle's spot: kept unless another is clearly better (no dithering between two).
    std::optional<Vector2D> previous;
    double keep_bonus = 1.0;
};

struct UnmarkSpot {
    Vector2D pos;
    int margin = 0;      // cycles the fastest opponent is later than the ball
    double score = 0.0;  // higher is better
};

// `s`: the holder (s.holder) with the ball at s.ball, everybody where the world model has
// them; `me` one of s.ours. Nothing when no spot within reach of home is safe.
std::optional<UnmarkSpot> unmarkSpot(const chain::State& s, const chain::Context& ctx, int me,
                                     const Vector2D& home, const UnmarkOptions& o = {});

}  // namespace ss2d
