// Neck and view control. The neck is set after the body command of the cycle: every neck
// skill reads the buffer's body command through the action effector, so it aims from where
// self will be and how the body will face next cycle. The neck angle is relative to the body
// and limited to [minneckang, maxneckang]; what is seen spans the view width around it.
#pragma once

#include "geom/angle_deg.h"
#include "geom/vector2d.h"
#include "protocol/command_buffer.h"
#include "protocol/messages.h"
#include "world/world_model.h"

namespace ss2d {

// Half of the view cone of a view width, in degrees.
double viewHalfWidth(ViewWidth w);

// Turn the neck toward a point (as far as the neck reaches). Returns true when the point
// will be within the view cone next cycle.
struct NeckToPoint {
    Vector2D point;
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

// Turn the neck toward where the ball will be next cycle.
struct NeckToBall {
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

// Sweep: each call moves the view one width on, back to the other end at the neck's limit.
struct NeckScan {
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

// Keep the ball in view and, within that, look where the most relevant players are stale:
// the score of a neck angle sums, over the players its cone covers, how many cycles they
// have not been seen (capped) weighted by their closeness to the ball and to self, and, with
// a sector weight, over the directions it covers (those that cross the pitch) how long they
// were not looked at (WorldModel::dirCount): where a player never seen may stand.
// With `look_away`, a free ball just seen (mayLookAway) need not stay in view for a cycle.
// Falls back to NeckToBall when no angle keeps the ball in view, to NeckScan without a ball.
// Both options are off in the team: against helios-base neither changed the goals against
// (10 games each, stop 11), though they cut the passes lost to opponents the kicker had not
// seen; see the issue notes.
struct NeckBallAndPlayers {
    double ball_margin = 8.0;    // degrees inside the cone edge for the ball
    double sector_weight = 0.0;  // per direction sector and cycle not looked at (capped at 10)
    bool look_away = false;
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
    // The ball was seen this cycle with its velocity, the next see comes next cycle (narrow
    // view, synch mode), and no other player can reach it within 2 cycles.
    static bool mayLookAway(const WorldModel& world, ViewWidth next_width);
};

// View width for the play: narrow when the ball is close or about to be fought for (a see
// every cycle with synch see), normal at mid range, wide when the ball is far or lost; wide
// too at the ball while their fastest is kCalmAtBallCycles or more away.
inline constexpr int kCalmAtBallCycles = 4;
ViewWidth chooseViewWidth(const WorldModel& world);

// The body direction is known only from sight: a kick's direction is relative to it, so a
// kick made while it is uncertain goes off by that much. With the ball at our feet next cycle
// and the body then uncertain by more than kBodySightError degrees (this cycle's turn counted),
// the next see must come next cycle. In recorded games, of our kicks made without a see that
// cycle (the wide cone at the ball, after a turn) 26 of 92 were 4 or more degrees off, up to
// 18; of those made with a see, none. With this rule none of 272 were 2 degrees off
// (wm_accuracy's kick_body_off).
inline constexpr double kBodySightError = 1.5;
bool bodySightDue(const WorldModel& world, const CommandBuffer& commands);

// Sends change_view when the width differs from the current one: chooseViewWidth's, narrow
// when bodySightDue.
struct ChangeView {
    bool execute(const WorldModel& world, CommandBuffer& commands) const;
};

}  // namespace ss2d
