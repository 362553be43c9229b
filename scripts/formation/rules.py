"""The team's formation design: a 4-3-3 whose home positions follow parametrised rules.

Each situation is a function ball -> 11 positions (team frame: we attack +x, y down) plus the
ball positions to sample it at. `generate()` samples the rules into a Formation; the Delaunay
interpolation between samples then reproduces the rules closely. Edit the parameters here and
run `scripts/formation_editor.py generate all` to rewrite formations-dt/.

Roles (uniform number: role, mirror partner; even numbers on the y < 0 side):
  1 G, 2/3 CB, 4/5 SB, 6 DH, 7/8 OH, 9/10 SF, 11 CF.
"""

from dataclasses import dataclass, replace
import math

from . import fileformat as ff

ROLES = ["G", "CB", "CB", "SB", "SB", "DH", "OH", "OH", "SF", "SF", "CF"]
MIRROR = [1, 3, 2, 5, 4, 6, 8, 7, 10, 9, 11]
GOALIE = 1

# Field players stay this far inside the lines; the goalie inside his penalty area.
X_MAX = 51.0
Y_MAX = 32.5
GOALIE_BOX = (-52.0, -37.0, 19.5)  # x min, x max, |y| max
MIN_SPACING = 4.0  # generator target; the files must keep >= 3 m after interpolation
# Their set plays push players onto the clear circle, where interpolation between samples
# brings them closer than elsewhere: more margin there.
CLEAR_SPACING = 5.0
CLEAR_DISTANCE = 11.0  # rcssserver clears 9.15 m (kick_off_clear_distance) at their set plays

# 4-3-3 layout: (fraction of the team depth in front of the back line, lateral offset at width 1).
LAYOUT = {
    2: (0.00, -7.0), 3: (0.00, 7.0),
    4: (0.04, -19.0), 5: (0.04, 19.0),
    6: (0.25, 0.0),
    7: (0.52, -11.0), 8: (0.52, 11.0),
    9: (0.85, -20.0), 10: (0.85, 20.0),
    11: (1.00, 0.0),
}


# Near our goal (ball x below -GUARD_FROM, fully at -GUARD_FROM - GUARD_SPAN) these follow the
# ball sideways by GUARD_SHIFT of its y instead of the shape's shift, and close up by
# GUARD_NARROW.
GUARDS = (2, 3, 4, 5, 6)
GUARD_FROM = 20.0
GUARD_SPAN = 22.0
GUARD_SHIFT = {2: 0.25, 3: 0.25, 4: 0.35, 5: 0.35, 6: 0.2}
GUARD_NARROW = 0.3

FORWARDS = (9, 10, 11)
FORWARD_OUTLET_AHEAD = 12.0  # defending: forwards this far ahead of the ball ...
FORWARD_OUTLET_MIN_X = -5.0  # ... and never deeper than this


def clamp(v, lo, hi):
    return max(lo, min(hi, v))


@dataclass(frozen=True)
class Shape:
    """Ball-following block. back line x = clamp(min(k bx + c, bx - gap), lo, hi)."""
    line_k: float
    line_c: float
    line_gap: float
    line_lo: float
    line_hi: float
    depth: float  # back line to centre forward
    width: float  # scale of LAYOUT's lateral offsets
    shift: float  # block centre y = shift * ball y
    attacking: bool  # offence: onside-ish cap, forwards narrow near goal, goalie steps out
    # Their set play: the whole block stays this far behind the ball (depth compressed down to
    # 10 m first), so nobody's home is inside the clear circle and nobody circles the ball.
    behind_ball: float = 0.0
    guard: bool = False  # defending near our goal, GUARDS hold the goal mouth (block())


OFFENSE = Shape(line_k=0.6, line_c=-6.0, line_gap=3.0, line_lo=-44.0, line_hi=22.0,
                depth=36.0, width=1.0, shift=0.4, attacking=True)
# Defending, the back line stays well behind the ball (16 m at the centre spot, 8 m at least):
# their through balls behind it were their best chances. Against helios-base (stop 13) 7.53
# goals a game over 40 games beside 8.05 over 40 for c -12 / gap 5, in four paired runs of 10
# (6.4/7.5, 7.8/8.1, 7.8/8.4, 8.1/8.2); c -20 / gap 10 gave 6.9 over 10. A narrower, shorter
# block was worse (9.4 over 5).
DEFENSE = Shape(line_k=0.55, line_c=-16.0, line_gap=8.0, line_lo=-47.0, line_hi=0.0,
                depth=26.0, width=0.75, shift=0.55, attacking=False, guard=True)


def front_cap(bx, attacking):
    """Furthest x a field player takes."""
    if attacking:
        # Onside-ish: up to a guess of their defensive line, or level with the ball.
        return max(clamp(0.5 * bx + 24.0, 20.0, 43.0), min(bx - 1.0, 48.0))
    # Defending: at most a few metres ahead of the ball, but forwards keep a counter outlet.
    return max(bx + 4.0, -15.0)


def goalie_position(ball, attacking):
    bx, by = ball
    if attacking:
        x = -49.0 + 0.12 * (bx + 52.5)
        y = 0.12 * by
    else:
        # On the line from the goal centre to the ball, further out for a far ball.
        dx, dy = bx + 52.5, by
        d = math.hypot(dx, dy)
        r = clamp(2.5 + 0.04 * d, 2.5, 5.0)
        x, y = (-52.5 + r * dx / d, r * dy / d) if d > 1e-9 else (-50.0, 0.0)
        x = max(x, -51.5)
    return clamp_goalie((x, clamp(y, -5.0, 5.0)))


def clamp_goalie(p):
    x0, x1, ym = GOALIE_BOX
    return (clamp(p[0], x0, x1), clamp(p[1], -ym, ym))


def clamp_field(p):
    return (clamp(p[0], -X_MAX, X_MAX), clamp(p[1], -Y_MAX, Y_MAX))


def block(ball, sh):
    """Positions {unum: (x, y)} of the ball-following block."""
    bx, by = ball
    line = clamp(min(sh.line_k * bx + sh.line_c, bx - sh.line_gap), sh.line_lo, sh.line_hi)
    cap = front_cap(bx, sh.attacking)
    depth = sh.depth
    if sh.behind_ball > 0.0:
        front = bx - sh.behind_ball
        depth = clamp(front - line, 10.0, sh.depth)
        line = max(min(line, front - depth), sh.line_lo)
        cap = math.inf  # near our goal line_lo wins; clear_ball() handles the rest
    # Attacking deep, the side forwards come inside towards the goal.
    narrow = clamp((bx - 25.0) / 27.5, 0.0, 1.0) if sh.attacking else 0.0
    pos = {GOALIE: goalie_position(ball, sh.attacking)}
    # Defending near our goal, the back four and the defensive half hold the goal mouth and
    # the edge of the area instead of following the ball out wide: the cut-back from the
    # byline to the penalty spot is where the goals come from.
    guarding = sh.guard and not sh.attacking
    guard = clamp((-bx - GUARD_FROM) / GUARD_SPAN, 0.0, 1.0) if guarding else 0.0
    for u, (fx, fy) in LAYOUT.items():
        w = sh.width * (1.0 - 0.35 * narrow if u in (9, 10) else 1.0)
        shift = sh.shift
        if u in GUARDS:
            shift = sh.shift + (GUARD_SHIFT[u] - sh.shift) * guard
            w *= 1.0 - GUARD_NARROW * guard
        ucap = cap
        if not sh.attacking and sh.behind_ball == 0.0 and u in FORWARDS:
            # Defending, the forwards stay up as the outlet for a counter.
            ucap = max(bx + FORWARD_OUTLET_AHEAD, FORWARD_OUTLET_MIN_X)
        pos[u] = clamp_field((min(line + fx * depth, ucap), shift * by + fy * w))
    return pos


def relax(pos, fixed=(), after=None, rounds=80, spacing=MIN_SPACING):
    """Push apart pairs closer than `spacing` (fixed players do not move)."""
    fixed = set(fixed) | {GOALIE}
    for _ in range(rounds):
        moved = False
        for i in range(1, 12):
            for j in range(i + 1, 12):
                (xi, yi), (xj, yj) = pos[i], pos[j]
                dx, dy = xj - xi, yj - yi
                d = math.hypot(dx, dy)
                if d >= spacing:
                    continue
                if i in fixed and j in fixed:
                    continue
                if d < 1e-9:
                    dx, dy, d = 1.0, 0.0, 1.0  # stacked: split along x (keeps y = 0 symmetric)
                push = spacing - d + 1e-3
                ux, uy = dx / d, dy / d
                if i in fixed:
                    pos[j] = (xj + ux * push, yj + uy * push)
                elif j in fixed:
                    pos[i] = (xi - ux * push, yi - uy * push)
                else:
                    pos[i] = (xi - ux * push / 2, yi - uy * push / 2)
                    pos[j] = (xj + ux * push / 2, yj + uy * push / 2)
                moved = True
        for u in range(2, 12):
            if u not in fixed:
                pos[u] = clamp_field(pos[u])
        if after:
            after(pos)
        if not moved:
            break
    return pos


def pull_to_ball(pos, ball, reach=20.0, strength=0.95):
    """Our set play: the players near the ball close in (the nearest ends up at it)."""
    for u in range(2, 12):
        x, y = pos[u]
        d = math.hypot(ball[0] - x, ball[1] - y)
        f = strength * max(0.0, 1.0 - d / reach)
        pos[u] = (x + f * (ball[0] - x), y + f * (ball[1] - y))
    return pos


def clear_ball(pos, ball, radius=None):
    """Their set play: field players keep `radius` (default CLEAR_DISTANCE) from the ball."""
    radius = CLEAR_DISTANCE if radius is None else radius
    for u in range(2, 12):
        x, y = pos[u]
        dx, dy = x - ball[0], y - ball[1]
        d = math.hypot(dx, dy)
        if d >= radius or radius <= 0.0:
            continue
        if d < 1e-9:
            dx, dy, d = -1.0, 0.0, 1.0  # on the ball: step back towards our goal
        p = clamp_field((ball[0] + dx / d * radius, ball[1] + dy / d * radius))
        if math.hypot(p[0] - ball[0], p[1] - ball[1]) < radius:
            # Clamped back inside by a line: slide along it until clear, away from our goal side.
            gap = radius * radius - (p[1] - ball[1]) ** 2
            if gap > 0:
                p = (clamp(ball[0] - math.sqrt(gap) if dx < 0 else ball[0] + math.sqrt(gap),
                           -X_MAX, X_MAX), p[1])
        pos[u] = p
    return pos


def shifted(base, ball, ref, kx, ky):
    """base {unum: (x, y)} for ball at ref, moved by (kx, ky) times the ball's offset."""
    return {u: clamp_field((x + kx * (ball[0] - ref[0]), y + ky * (ball[1] - ref[1])))
            for u, (x, y) in base.items()}


# --- Situations -------------------------------------------------------------------------

def normal_offense(ball):
    return relax(block(ball, OFFENSE))


def normal_defense(ball):
    return relax(block(ball, DEFENSE))


def _our_set_play(ball, sh):
    pos = pull_to_ball(block(ball, sh), ball)
    return relax(pos)


# Their set plays deep in our half: within CLEAR_FADE_X..CLEAR_FULL_X the clear distance fades
# to nothing, so by our penalty area the shape is the open-play defence (there is no room to
# stand 10 m off the ball on the goal side, and pushing players around the ball makes them
# circle it between samples). The server still clears 9.15 m there (referee.cpp).
CLEAR_FULL_X = -36.75
CLEAR_FADE_X = -47.25


def clear_fade(ball):
    return clamp((ball[0] - CLEAR_FADE_X) / (CLEAR_FULL_X - CLEAR_FADE_X), 0.0, 1.0)


def _their_set_play(ball, sh):
    fade = clear_fade(ball)
    radius = CLEAR_DISTANCE * fade
    pos = clear_ball(block(ball, replace(sh, behind_ball=sh.behind_ball * fade)), ball, radius)
    pos = relax(pos, after=lambda p: clear_ball(p, ball, radius), spacing=CLEAR_SPACING)
    # Where the circle presses players onto the goalie (ball near our goal) spacing wins.
    return relax(pos)


KICKIN_OUR = replace(OFFENSE, shift=0.5)
FREEKICK_OUR = OFFENSE
# An indirect free kick cannot score directly: the block stands 3 m higher for the pass.
INDIRECT_OUR = replace(OFFENSE, line_c=OFFENSE.line_c + 3.0)
# Wider than open play: ten players around a 10 m circle need the room.
# (The set-play line is the one open play had before it went deeper: the clear circle keeps
# their players off our back anyway.)
SETPLAY_DEF = replace(DEFENSE, line_c=-12.0, line_gap=5.0, shift=0.6, width=0.9,
                      behind_ball=CLEAR_DISTANCE + 0.5, guard=False)
INDIRECT_DEF = replace(SETPLAY_DEF, line_c=SETPLAY_DEF.line_c + 2.0)


def kickin_our(ball):
    return _our_set_play(ball, KICKIN_OUR)


def kickin_opp(ball):
    return _their_set_play(ball, SETPLAY_DEF)


def freekick_our(ball):
    return _our_set_play(ball, FREEKICK_OUR)


def freekick_opp(ball):
    return _their_set_play(ball, SETPLAY_DEF)


def indirect_freekick_our(ball):
    return _our_set_play(ball, INDIRECT_OUR)


def indirect_freekick_opp(ball):
    return _their_set_play(ball, INDIRECT_DEF)


CORNER_SPOT = (ff.HALF_LENGTH - 1.0, -(ff.HALF_WIDTH - 1.0))  # ckick_margin 1 m

# Our corner from the y < 0 corner: 9 takes it, 11 near post, 10 far post, 7 short option.
CORNER_OUR = {
    1: (-40.0, -2.0),
    2: (4.0, -10.0), 3: (4.0, 10.0),
    4: (30.0, -24.0), 5: (24.0, 18.0),
    6: (32.0, 0.0),
    7: (45.5, -26.0), 8: (38.5, 9.0),
    10: (46.5, 5.0),
    11: (47.0, -3.5),
}

# Their corner at our y < 0 corner: zonal box, 9 on the edge, 11 up for the counter.
CORNER_OPP = {
    1: (-51.0, -3.0),
    2: (-48.5, -6.5), 3: (-48.5, 3.0),
    4: (-46.0, -21.5), 5: (-49.0, 9.0),
    6: (-43.0, -1.0),
    7: (-43.5, -12.0), 8: (-41.0, 8.5),
    9: (-36.0, -22.0), 10: (-31.0, 13.0),
    11: (-22.0, 0.0),
}


def _blend(a, b, s):
    return {u: (a[u][0] + s * (b[u][0] - a[u][0]), a[u][1] + s * (b[u][1] - a[u][1]))
            for u in range(1, 12)}


def corner_weight(ball):
    """1 near the corner flag rows (|y| >= 21), 0 in the middle (|y| <= 10.5)."""
    return clamp((abs(ball[1]) - 10.5) / 10.5, 0.0, 1.0)


def corner_our(ball):
    box = shifted(CORNER_OUR, ball, CORNER_SPOT, 0.3, 0.3)
    # The kicker and the short option move with the ball.
    box[9] = clamp_field((ball[0] - 1.0, ball[1] + 1.0))
    box[7] = clamp_field((ball[0] - 5.0, ball[1] + 7.0))
    box[1] = clamp_goalie(box[1])
    # Away from the flags (only reached between the two corners) the normal offence shape.
    pos = _blend(block(ball, OFFENSE), box, corner_weight(ball))
    return relax(pos)


def corner_opp(ball):
    spot = (-CORNER_SPOT[0], CORNER_SPOT[1])
    box = shifted(CORNER_OPP, ball, spot, 0.2, 0.2)
    box[1] = clamp_goalie(box[1])
    shape = replace(SETPLAY_DEF, behind_ball=0.0)
    pos = clear_ball(_blend(block(ball, shape), box, corner_weight(ball)), ball)
    return relax(pos, after=lambda p: clear_ball(p, ball), spacing=CLEAR_SPACING)


GOAL_KICK_X = -ff.HALF_LENGTH + 5.5  # goal area length; y = +-9.16 (goal area half width)

# Our goal kick (the goalie takes it), for the ball at (GOAL_KICK_X, 0).
GOALKICK_OUR = {
    2: (-37.0, -21.5), 3: (-37.0, 21.5),
    4: (-25.0, -30.0), 5: (-25.0, 30.0),
    6: (-29.0, 0.0),
    7: (-15.0, -13.0), 8: (-15.0, 13.0),
    9: (-2.0, -25.0), 10: (-2.0, 25.0),
    11: (4.0, 0.0),
}

# Their goal kick at their goal area: press, everybody outside their penalty area (x < 36).
GOALKICK_OPP = {
    1: (-40.0, 0.0),
    2: (-6.0, -9.0), 3: (-6.0, 9.0),
    4: (0.0, -27.0), 5: (0.0, 27.0),
    6: (12.0, 0.0),
    7: (24.0, -12.0), 8: (24.0, 12.0),
    9: (33.5, -23.0), 10: (33.5, 23.0),
    11: (33.5, 0.0),
}

# Our goalie holds the ball (ball at (-47, 0)): the others spread for the throw.
GOALIE_CATCH_OUR = {
    2: (-33.0, -24.0), 3: (-33.0, 24.0),
    4: (-21.0, -31.0), 5: (-21.0, 31.0),
    6: (-25.0, 0.0),
    7: (-11.0, -14.0), 8: (-11.0, 14.0),
    9: (1.0, -26.0), 10: (1.0, 26.0),
    11: (6.0, 0.0),
}

BEFORE_KICK_OFF = {
    1: (-49.0, 0.0),
    2: (-25.0, -5.0), 3: (-25.0, 5.0),
    4: (-23.0, -17.0), 5: (-23.0, 17.0),
    6: (-17.0, 0.0),
    7: (-11.0, -9.5), 8: (-11.0, 9.5),
    9: (-3.0, -20.0), 10: (-3.0, 20.0),
    11: (-10.5, 0.0),
}


def goalkick_our(ball):
    pos = shifted(GOALKICK_OUR, ball, (GOAL_KICK_X, 0.0), 0.4, 0.3)
    pos[1] = clamp_goalie((ball[0] - 0.8, ball[1]))
    return relax(pos)


def goalkick_opp(ball):
    pos = shifted(GOALKICK_OPP, ball, (-GOAL_KICK_X, 0.0), 0.0, 0.25)
    pos = {u: (min(x, 34.0), y) for u, (x, y) in pos.items()}
    return relax(pos, after=lambda p: p.update({u: (min(x, 34.0), y) for u, (x, y) in p.items()}))


def goalie_catch_our(ball):
    pos = shifted(GOALIE_CATCH_OUR, ball, (GOAL_KICK_X, 0.0), 0.3, 0.25)
    pos[1] = clamp_goalie(ball)
    return relax(pos)


def before_kick_off(ball):
    return dict(BEFORE_KICK_OFF)


# --- Sample layouts ---------------------------------------------------------------------
# Rows alternate between two x grids so that no four samples are cocircular: the Delaunay
# triangulation is then unique, and qhull (the editor) and lib/formation agree on it.

def field_lattice():
    pts = []
    for r, y in enumerate((-34.0, -25.5, -17.0, -8.5, 0.0)):
        if r % 2 == 0:
            xs = [-52.5 + 10.5 * i for i in range(11)]
        else:
            xs = [-52.5] + [-47.25 + 10.5 * i for i in range(10)] + [52.5]
        pts += [(x, y) for x in xs]
    return pts


def corner_lattice(sign):
    rows = ((-33.0, (41.5, 46.5, 51.5)), (-27.0, (39.0, 44.0, 49.0)), (-21.0, (41.5, 46.5, 51.5)),
            (-10.5, (39.0, 44.0, 49.0)), (0.0, (41.5, 46.5, 51.5)))
    return [(sign * x, y) for y, xs in rows for x in xs]


def goal_area_lattice(sign):
    rows = ((-18.0, (-49.25, -44.75, -40.25)), (-9.16, (-51.5, -47.0, -42.5)),
            (0.0, (-49.25, -44.75, -40.25)))
    return [(sign * x, y) for y, xs in rows for x in xs]


def penalty_area_lattice():
    rows = ((-19.5, (-51.5, -46.5, -41.5, -37.0)), (-13.0, (-49.0, -44.0, -39.0)),
            (-6.5, (-51.5, -46.5, -41.5, -37.0)), (0.0, (-49.0, -44.0, -39.0)))
    return [(x, y) for y, xs in rows for x in xs]


@dataclass(frozen=True)
class Situation:
    rule: object
    balls: object  # () -> list of (x, y), y <= 0
    about: str


SITUATIONS = {
    "before-kick-off": Situation(before_kick_off, lambda: [(0.0, 0.0)],
                                 "kick-off positions: own half, outside the centre circle"),
    "normal-offense": Situation(normal_offense, field_lattice, "play on, our ball"),
    "normal-defense": Situation(normal_defense, field_lattice, "play on, their ball"),
    "kickin-our": Situation(kickin_our, field_lattice, "our kick-in"),
    "kickin-opp": Situation(kickin_opp, field_lattice, "their kick-in (10 m clear)"),
    "corner-our": Situation(corner_our, lambda: corner_lattice(1), "our corner kick"),
    "corner-opp": Situation(corner_opp, lambda: corner_lattice(-1), "their corner kick (10 m clear)"),
    "freekick-our": Situation(freekick_our, field_lattice, "our free kick"),
    "freekick-opp": Situation(freekick_opp, field_lattice, "their free kick (10 m clear)"),
    "indirect-freekick-our": Situation(indirect_freekick_our, field_lattice, "our indirect free kick"),
    "indirect-freekick-opp": Situation(indirect_freekick_opp, field_lattice,
                                       "their indirect free kick (10 m clear)"),
    "goalkick-our": Situation(goalkick_our, lambda: goal_area_lattice(1), "our goal kick"),
    "goalkick-opp": Situation(goalkick_opp, lambda: goal_area_lattice(-1),
                              "their goal kick (outside their penalty area)"),
    "goalie-catch-our": Situation(goalie_catch_our, penalty_area_lattice,
                                  "our goalie holds the ball"),
}


def _round(v):
    return round(v, 2) + 0.0  # + 0.0: no negative zero


def symmetrize(players):
    """Mirror-symmetric copy (for a ball on y = 0): partners averaged, central players on y = 0."""
    out = list(players)
    for u in range(1, 12):
        m = MIRROR[u - 1]
        if m == u:
            out[u - 1] = (players[u - 1][0], 0.0)
        elif u < m:
            p, q = players[u - 1], players[m - 1]
            a = (_round((p[0] + q[0]) / 2), _round((p[1] - q[1]) / 2))
            out[u - 1] = a
            out[m - 1] = (a[0], -a[1] + 0.0)
    return out


def generate(name):
    sit = SITUATIONS[name]
    samples = []
    for ball in sit.balls():
        pos = sit.rule(ball)
        players = [(_round(pos[u][0]), _round(pos[u][1])) for u in range(1, 12)]
        if ball[1] == 0.0:
            players = symmetrize(players)
        samples.append(ff.Sample((_round(ball[0]), _round(ball[1])), players))
    desc = (f"{sit.about}; generated by scripts/formation_editor.py generate "
            f"(rules: scripts/formation/rules.py)")
    f = ff.Formation(name, list(ROLES), list(MIRROR), symmetric=True, description=desc,
                     samples=samples)
    ff.validate(f)
    return f
