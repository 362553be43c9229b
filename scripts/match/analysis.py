"""What happened in a game, from its text game log (.rcg v4-6): who touched the ball, the
shots and how they ended, where the ball was; and pictures of chosen cycles.

`scripts/match.sh analyze RUN_DIR|GAME.rcg... [--team NAME]` prints a line per game and the
mean; `scripts/match.sh snapshot GAME.rcg OUT.png CYCLE...` draws the field at those cycles.
Touches are read from the players' kick and tackle counters, so a kick the server rejected
(ball out of reach) is not one; a catch is a touch by the goalie.
"""

import bisect
import itertools
import math
import os
import re
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

from .logs import LogError, _open_text, find_logs

PITCH_HALF_LENGTH = 52.5
GOAL_HALF_WIDTH = 7.01
THIRD_X = PITCH_HALF_LENGTH / 3.0  # the thirds of the pitch meet at +-THIRD_X
THIRDS = ("own", "mid", "opp")


def third(x: float) -> str:
    """The third (THIRDS) that `x` lies in, in a side's own frame (its goal at -x)."""
    return THIRDS[0] if x < -THIRD_X else THIRDS[1] if x < THIRD_X else THIRDS[2]

_SHOW = re.compile(r"^\(show (\d+) ")
_BALL = re.compile(r"\(\(b\) (\S+) (\S+) (\S+) (\S+)\)")
# ((side unum) type state x y vx vy body neck [pointto] (v ...) [(fp ...)] (s stamina ...)
#  [(f ...)] (c kick dash turn catch move turn_neck view say tackle pointto attention))
_PLAYER = re.compile(
    r"\(\(([lr]) (\d+)\) (\d+) (\S+) (\S+) (\S+) (\S+) (\S+) (\S+) (\S+)[^(]*"
    r"\(v [hl] \d+\)[^s]*\(s (\S+) [^)]*\)[^c]*"
    r"\(c (\d+) (\d+) (\d+) (\d+) (\d+) (\d+) (\d+) (\d+) (\d+)")


@dataclass
class Player:
    x: float
    y: float
    vx: float
    vy: float
    body: float
    stamina: float
    kick: int
    catch: int
    tackle: int
    goalie: bool


@dataclass
class Frame:
    cycle: int
    mode: str
    ball: Tuple[float, float, float, float]
    players: Dict[Tuple[str, int], Player]


@dataclass
class Game:
    frames: List[Frame]
    modes: List[Tuple[int, str]]  # (cycle, play mode) changes
    teams: Tuple[str, str] = ("", "")


@dataclass
class Touch:
    cycle: int
    side: str
    unum: int
    kind: str  # kick, tackle, catch
    x: float
    y: float


@dataclass
class Shot:
    cycle: int
    side: str  # who shot
    unum: int
    x: float
    y: float
    speed: float
    y_at_line: float  # where the ball's path crosses the goal line
    outcome: str  # goal, caught, saved (their touch), ours (a teammate's touch), out, ...


def read_game(path: str) -> Game:
    """The frames of a text .rcg (plain or gzip)."""
    frames: List[Frame] = []
    modes: List[Tuple[int, str]] = []
    teams = ("", "")
    mode = "before_kick_off"
    with _open_text(path) as f:
        for n, line in enumerate(f, 1):
            if line.startswith("(playmode "):
                parts = line.strip("()\n ").split()
                if len(parts) != 3:
                    raise LogError("%s:%d: bad playmode line" % (path, n))
                mode = parts[2]
                modes.append((int(parts[1]), mode))
            elif line.startswith("(team "):
                parts = line.strip("()\n ").split()
                if len(parts) >= 4:
                    teams = (parts[2], parts[3])
            elif line.startswith("(show "):
                m = _SHOW.match(line)
                b = _BALL.search(line)
                if not m or not b:
                    raise LogError("%s:%d: bad show line" % (path, n))
                players = {}
                for p in _PLAYER.finditer(line):
                    g = p.groups()
                    players[(g[0], int(g[1]))] = Player(
                        x=float(g[4]), y=float(g[5]), vx=float(g[6]), vy=float(g[7]),
                        body=float(g[8]), stamina=float(g[10]), kick=int(g[11]),
                        catch=int(g[14]), tackle=int(g[19]), goalie=bool(int(g[3], 16) & 0x8))
                frames.append(Frame(int(m.group(1)), mode,
                                    tuple(float(v) for v in b.groups()), players))
    if not frames:
        raise LogError("%s: no show lines (a text game log, version 4-6, is needed)" % path)
    return Game(frames, modes, teams)


def touches(game: Game) -> List[Touch]:
    """Every kick, tackle and catch, at the cycle of the frame that shows its effect."""
    out: List[Touch] = []
    for prev, cur in zip(game.frames, game.frames[1:]):
        for key, p in cur.players.items():
            q = prev.players.get(key)
            if q is None:
                continue
            for kind, now, before in (("kick", p.kick, q.kick), ("tackle", p.tackle, q.tackle),
                                      ("catch", p.catch, q.catch)):
                if now > before:
                    out.append(Touch(cur.cycle, key[0], key[1], kind, prev.ball[0], prev.ball[1]))
    return out


class _PlayOrder(list):
    """Touches already in play order (what _in_play_order() returns): passed on to the next
    measure, they are not ordered again."""


def _in_play_order(touch_list: List[Touch]) -> List[Touch]:
    """Both sides touching in one cycle: the side that had the ball first, then the other
    (the order touches() lists them in says nothing)."""
    if isinstance(touch_list, _PlayOrder):
        return touch_list
    ordered = _PlayOrder()
    for _, group in itertools.groupby(touch_list, key=lambda t: t.cycle):
        holder = ordered[-1].side if ordered else None
        ordered.extend(sorted(group, key=lambda t: t.side != holder))  # stable
    return ordered


def possessions(game: Game, side: str,
                touch_list: Optional[List[Touch]] = None) -> List[List[Touch]]:
    """The spells of `side`'s touches between two of the other side's, in play order."""
    out: List[List[Touch]] = []
    run: List[Touch] = []
    for t in _in_play_order(touches(game) if touch_list is None else touch_list):
        if t.side == side:
            run.append(t)
        elif run:
            out.append(run)
            run = []
    if run:
        out.append(run)
    return out


# A player's debug log line with his intercept estimates (the world level, kWorld):
# "CYCLE,SUB LEVEL M icpt self N mate U@K/pcP opp U@K/pcP ...", "-" for nobody.
_ICPT = re.compile(r"^(\d+),0 \d+ M icpt self (\d+) mate (?:\d+@(\d+)\S*|-) "
                   r"opp (?:\d+@(\d+)\S*|-)")
NOBODY = 1000  # the estimate for nobody, as the player's intercept table gives it


def read_judgments(path: str) -> List[Tuple[int, int, int]]:
    """(cycle, our best, their best) intercept cycles from one player's debug log."""
    out: List[Tuple[int, int, int]] = []
    with _open_text(path) as f:
        for line in f:
            m = _ICPT.match(line)
            if not m:
                continue
            own = int(m.group(2))
            mate = int(m.group(3)) if m.group(3) else NOBODY
            opp = int(m.group(4)) if m.group(4) else NOBODY
            out.append((int(m.group(1)), min(own, mate), opp))
    return out


def debug_logs(logdir: str, team: str) -> Dict[int, str]:
    """unum -> path of each of the team's players' debug logs (TEAM-UNUM.log, written with
    --debug) found in `logdir`."""
    logs = {}
    for unum in range(1, 12):
        path = os.path.join(logdir, "%s-%d.log" % (team, unum))
        if os.path.isfile(path):
            logs[unum] = path
    return logs


def calibration(game: Game, side: str, judgments: Sequence[Tuple[int, int, int]],
                max_lead: int = 9) -> Dict[Tuple[str, int], List[int]]:
    """How the players' "whose ball" estimates turned out. For each judgment in play_on with
    the ball loose (nobody estimated at 0 cycles): the zone of the ball (own, mid, opp third
    of `side`), their estimate minus ours (clamped to +-max_lead), and whether the next touch
    was `side`'s. Returns {(zone, lead): [next touch ours, next touch theirs]}."""
    frames = {f.cycle: f for f in game.frames}
    order = _in_play_order(touches(game))
    starts = [t.cycle for t in order]
    sign = 1.0 if side == "l" else -1.0
    out: Dict[Tuple[str, int], List[int]] = {}
    for cycle, ours, theirs in judgments:
        f = frames.get(cycle)
        if f is None or f.mode != "play_on" or min(ours, theirs) == 0:
            continue
        i = bisect.bisect_right(starts, cycle)  # a touch shown at `cycle` came before
        if i == len(order):
            continue
        x = sign * f.ball[0]
        zone = third(x)
        lead = max(-max_lead, min(max_lead, theirs - ours))
        cell = out.setdefault((zone, lead), [0, 0])
        cell[0 if order[i].side == side else 1] += 1
    return out


def carry_speed(game: Game, side: str, touch_list: Optional[List[Touch]] = None) -> float:
    """How fast `side` carries the ball: over every run of two or more touches by one player
    in a row (in play order, no restart between), the ball's way from the first touch to the
    last, in metres per cycle of those runs. A player who dribbles on covers most of a
    player's speed; one who holds, turns and holds again, little."""
    ordered = _in_play_order(touches(game) if touch_list is None else touch_list)
    dist = 0.0
    cycles = 0
    for (team, _), group in itertools.groupby(ordered, key=lambda t: (t.side, t.unum)):
        run = list(group)
        if team != side or len(run) < 2 or _restart_between(game, run[0], run[-1]):
            continue
        dist += math.hypot(run[-1].x - run[0].x, run[-1].y - run[0].y)
        cycles += run[-1].cycle - run[0].cycle
    return dist / cycles if cycles else 0.0


PUSH_MIN = 2.0  # metres: a shorter own-touch kick is a hold or a turn with the ball
PUSH_MAX_CYCLES = 15  # a kick that long before the kicker's next touch is no dribble


@dataclass
class Pushes:
    on: int  # pushes of PUSH_MIN metres or more
    forward: int  # those of them within 60 degrees of straight at their goal line
    short: int  # shorter touches


def pushes(game: Game, side: str, touch_list: Optional[List[Touch]] = None) -> Pushes:
    """`side`'s kicks in midfield (between the thirds) that the kicker touches next, 2 to
    PUSH_MAX_CYCLES cycles later with no restart between (a cycle later it is one kick
    sequence, a pass kicked twice). A dribbler who carries the ball pushes it on; one who
    holds and turns touches it on the spot. Against helios-base (20 games) ours made 179
    pushes a game, 81% forward, and 146 short touches; helios-base against itself (20
    team-games) 118, 96% and 43."""
    ordered = _in_play_order(touches(game) if touch_list is None else touch_list)
    sign = 1.0 if side == "l" else -1.0
    out = Pushes(0, 0, 0)
    for a, b in zip(ordered, ordered[1:]):
        if a.side != side or a.kind != "kick" or (b.side, b.unum) != (a.side, a.unum):
            continue
        if not 1 < b.cycle - a.cycle <= PUSH_MAX_CYCLES or abs(a.x) > THIRD_X:
            continue
        if _restart_between(game, a, b):
            continue
        length = math.hypot(b.x - a.x, b.y - a.y)
        if length < PUSH_MIN:
            out.short += 1
            continue
        out.on += 1
        out.forward += 1 if sign * (b.x - a.x) > 0.5 * length else 0
    return out


def team_depth(game: Game, side: str, touch_list: Optional[List[Touch]] = None
               ) -> Tuple[float, float]:
    """Mean x (toward the opponent goal) of `side`'s field players in play_on, while its
    side touched the ball last and while the other did: how far up the team stands with the
    ball and without it. In a cycle both sides touched, the last is the side that took it
    (the play order of possessions() and turnovers())."""
    touch_list = _in_play_order(touches(game) if touch_list is None else touch_list)
    sign = 1.0 if side == "l" else -1.0
    sums = {True: [0.0, 0], False: [0.0, 0]}
    i, last = 0, None
    for f in game.frames:
        while i < len(touch_list) and touch_list[i].cycle <= f.cycle:
            last = touch_list[i].side
            i += 1
        if f.mode != "play_on" or last is None:
            continue
        xs = [sign * p.x for (s, _), p in f.players.items() if s == side and not p.goalie]
        if xs:
            acc = sums[last == side]
            acc[0] += sum(xs) / len(xs)
            acc[1] += 1
    mean = {k: (v[0] / v[1] if v[1] else 0.0) for k, v in sums.items()}
    return mean[True], mean[False]


def turnovers(game: Game, side: str,
              touch_list: Optional[List[Touch]] = None) -> List[Tuple[Touch, Touch, bool]]:
    """Each time `side` lost the ball: (its last touch, the opponent's first touch, contested).
    Contested: the opponent touched it within 2 cycles, in open play, less than 2 m from
    where we did; both players at the ball, the kind of loss a better kick cannot prevent
    (the server adds up kicks taken in the same cycle)."""
    ordered = _in_play_order(touches(game) if touch_list is None else touch_list)
    out = []
    for a, b in zip(ordered, ordered[1:]):
        if a.side != side or b.side == side:
            continue
        near = math.hypot(b.x - a.x, b.y - a.y) < 2.0
        out.append((a, b, not _restart_between(game, a, b) and b.cycle - a.cycle <= 2 and near))
    return out


def _restart_between(game: Game, a: Touch, b: Touch) -> bool:
    """Whether play stopped after touch `a` and up to touch `b`."""
    return any(a.cycle < c <= b.cycle and m != "play_on" for c, m in game.modes)


LOSS_KINDS = ("contested", "tackled", "long", "dribble", "pass")


def loss_kind(game: Game, lost: Tuple[Touch, Touch, bool],
              by_cycle: Optional[Dict[int, Frame]] = None) -> Optional[str]:
    """How a ball was lost in open play (None across a restart): contested (turnovers()),
    tackled off us, or from our kick by its ball speed and how far it went before their touch:
    long (at least 2.2 m/cycle and 15 m: a clear or a long ball), dribble (under 1.2 m/cycle
    and 8 m: kept close, taken off the player), else pass (a kick they cut out)."""
    a, b, contested = lost
    if _restart_between(game, a, b):
        return None
    if contested:
        return "contested"
    if b.kind == "tackle":
        return "tackled"
    by_cycle = by_cycle if by_cycle is not None else {f.cycle: f for f in game.frames}
    f = by_cycle.get(a.cycle)
    speed = math.hypot(f.ball[2], f.ball[3]) if f else 0.0
    travel = math.hypot(b.x - a.x, b.y - a.y)
    if speed >= 2.2 and travel >= 15.0:
        return "long"
    if speed < 1.2 and travel < 8.0:
        return "dribble"
    return "pass"


@dataclass
class Pass:
    kick: Touch
    next: Touch  # the next touch, by another player
    completed: bool  # that player is the kicker's teammate
    forward: bool  # the ball left within 60 degrees of straight at the opponent goal line


def passes(game: Game, side: str, touch_list: Optional[List[Touch]] = None,
           min_speed: float = 1.2, by_cycle: Optional[Dict[int, Frame]] = None) -> List[Pass]:
    """`side`'s passes in open play: kicks that sent the ball off at `min_speed` or more, up
    to the next touch by another player with no restart between (a teammate's: completed; an
    opponent's: lost). A kick the kicker touches again next is no pass (a dribble, or the
    first kicks of a sequence); a clear counts as one. Against helios-base 61% of our forward
    ones were completed, 81% of theirs."""
    ordered = _in_play_order(touches(game) if touch_list is None else touch_list)
    by_cycle = by_cycle if by_cycle is not None else {f.cycle: f for f in game.frames}
    sign = 1.0 if side == "l" else -1.0
    out: List[Pass] = []
    for a, b in zip(ordered, ordered[1:]):
        if a.side != side or a.kind != "kick" or (b.side == side and b.unum == a.unum):
            continue
        f = by_cycle.get(a.cycle)
        if f is None or f.mode != "play_on" or _restart_between(game, a, b):
            continue
        vx, vy = f.ball[2], f.ball[3]
        speed = math.hypot(vx, vy)
        if speed < min_speed:
            continue
        out.append(Pass(a, b, b.side == side, sign * vx >= 0.5 * speed))
    return out


def other_side(side: str) -> str:
    """The other team's side letter (l or r)."""
    return "r" if side == "l" else "l"


def _goal_x(shooter_side: str) -> float:
    """The x of the goal the side attacks (left attacks +x)."""
    return PITCH_HALF_LENGTH if shooter_side == "l" else -PITCH_HALF_LENGTH


def shots(game: Game, touch_list: Optional[List[Touch]] = None, min_speed: float = 1.5,
          max_cycles: int = 40) -> List[Shot]:
    """Kicks whose ball, at the speed it left the foot, heads between the posts within
    `max_cycles` (ball decay 0.94); the outcome is the next touch or play mode after it."""
    touch_list = touches(game) if touch_list is None else touch_list
    by_cycle = {f.cycle: f for f in game.frames}
    out: List[Shot] = []
    for i, t in enumerate(touch_list):
        if t.kind != "kick":
            continue
        f = by_cycle.get(t.cycle)
        if f is None:
            continue
        x, y, vx, vy = f.ball
        gx = _goal_x(t.side)
        speed = math.hypot(vx, vy)
        if speed < min_speed or (gx - x) * vx <= 0.0:
            continue
        # Distance to the line along the path; the ball covers v (1 - d^k) / (1 - d) in k.
        along = (gx - x) / vx * speed
        reach = speed * (1.0 - 0.94 ** max_cycles) / 0.06
        if along > reach:
            continue
        y_line = y + vy / vx * (gx - x)
        if abs(y_line) > GOAL_HALF_WIDTH + 0.5:
            continue
        out.append(Shot(t.cycle, t.side, t.unum, t.x, t.y, speed, y_line,
                        _outcome(game, touch_list, i, t)))
    return out


# Buckets of the goal's opening angle (degrees) for shots_by_angle(): the upper bounds.
SHOT_ANGLE_BOUNDS = (10.0, 20.0, 35.0)
SHOT_ANGLE_NAMES = ("<10", "10-20", "20-35", "35+")


def goal_angle(shooter_side: str, x: float, y: float) -> float:
    """Degrees of the goal mouth the shooter sees from (x, y), at the goal `shooter_side`
    attacks: where a shot was taken from, as one number. From the penalty spot 65, from the
    edge of the area straight in front 46, from the byline 20 m wide of the goal 3."""
    dx = abs(_goal_x(shooter_side) - x)
    return math.degrees(abs(math.atan2(GOAL_HALF_WIDTH - y, dx) -
                            math.atan2(-GOAL_HALF_WIDTH - y, dx)))


def shots_by_angle(shot_list: Sequence[Shot], side: str) -> Dict[str, Tuple[int, int]]:
    """`side`'s shots and goals from them by the goal's opening angle (SHOT_ANGLE_NAMES).
    Against helios-base over 50 games 49 of our 123 shots were taken from under 10 degrees (by
    the byline) and 2 went in; 54 of their 129 from 35 or more, and 41 went in."""
    names = [SHOT_ANGLE_NAMES[sum(1 for b in SHOT_ANGLE_BOUNDS
                                  if goal_angle(s.side, s.x, s.y) >= b)] for s in shot_list]
    return _shots_and_goals(shot_list, names, side, SHOT_ANGLE_NAMES)


def _shots_and_goals(shot_list: Sequence[Shot], names: Sequence[str], side: str,
                     all_names: Sequence[str]) -> Dict[str, Tuple[int, int]]:
    """`side`'s shots and goals from them by bucket, `names` giving each shot's (one of
    `all_names`): what shots_by_angle(), shots_by_path() and shots_by_setup() count."""
    out = {name: (0, 0) for name in all_names}
    for s, name in zip(shot_list, names):
        if s.side != side:
            continue
        n, goals = out[name]
        out[name] = (n + 1, goals + (s.outcome == "goal"))
    return out


# A shot's path is blocked when a field player of the defending side (not the goalie) stands
# within PATH_BLOCK_WIDTH of it, between the kick and the goal line, in the cycle of the kick.
PATH_BLOCK_WIDTH = 2.0
SHOT_PATHS = ("clear", "blocked")


def shot_blockers(game: Game, shot_list: Sequence[Shot]) -> List[int]:
    """For each shot, how many of the defending side's field players stood within
    PATH_BLOCK_WIDTH of its path (the kick point to where it crosses the goal line) in the frame
    before the kick. Against helios-base (40 games) 61 of our 117 shots had one there and 46 of
    their 92; of those with a clear path theirs went in 33 times of 46, ours 16 of 56: it is not
    the blocks alone that tell the sides apart."""
    by_cycle = {f.cycle: f for f in game.frames}
    out: List[int] = []
    for s in shot_list:
        f = by_cycle.get(s.cycle - 1)
        gx = _goal_x(s.side)
        length = math.hypot(gx - s.x, s.y_at_line - s.y)
        if f is None or length < 1e-6:
            out.append(0)
            continue
        ux, uy = (gx - s.x) / length, (s.y_at_line - s.y) / length
        n = 0
        for (sd, _), p in f.players.items():
            if sd == s.side or p.goalie:
                continue
            along = (p.x - s.x) * ux + (p.y - s.y) * uy
            off = abs(-(p.x - s.x) * uy + (p.y - s.y) * ux)
            n += 0.0 < along < length and off < PATH_BLOCK_WIDTH
        out.append(n)
    return out


def shots_by_path(shot_list: Sequence[Shot], blockers: Sequence[int],
                  side: str) -> Dict[str, Tuple[int, int]]:
    """`side`'s shots and goals from them by SHOT_PATHS; `blockers` is shot_blockers() of the
    same shots."""
    names = [SHOT_PATHS[1] if n_block else SHOT_PATHS[0] for n_block in blockers]
    return _shots_and_goals(shot_list, names, side, SHOT_PATHS)


# How the shooter came by the ball, for shot_setup(): a first-time shot is taken within
# FIRST_TIME_CYCLES of his first touch of a teammate's pass; a pass "from the byline" was kicked
# within BYLINE_DEPTH of the goal line the shooter attacks, more than BYLINE_WIDE off its centre
# (the cut-back).
SHOT_SETUPS = ("first-time, cut-back", "first-time, other pass", "pass, then on", "own ball")
FIRST_TIME_CYCLES = 2
BYLINE_DEPTH = 8.5
BYLINE_WIDE = 9.0


def shot_setup(shot: Shot, touch_list: List[Touch]) -> str:
    """One of SHOT_SETUPS: whether the shooter got the ball from a teammate's kick, and if so
    whether he shot first time and the pass came back from by the byline; "own ball" when he
    won it from them or a loose ball (or dribbled from a restart). Against helios-base (40
    games) 30 of the 45 goals it scored from under 16 m were first-time shots after a pass."""
    return _setup_in(shot, _in_play_order(touch_list))


def _setup_in(shot: Shot, ordered: List[Touch]) -> str:
    """shot_setup() over touches already in play order."""
    i = next((k for k, t in enumerate(ordered)
              if t.cycle == shot.cycle and t.side == shot.side and t.unum == shot.unum), None)
    if i is None:
        return SHOT_SETUPS[3]
    # Back over the shooter's own touches to the first of his spell, then the touch before.
    first = i
    while (first > 0 and ordered[first - 1].side == shot.side and
           ordered[first - 1].unum == shot.unum):
        first -= 1
    if first == 0:
        return SHOT_SETUPS[3]
    before = ordered[first - 1]
    if before.side != shot.side or before.kind != "kick":
        return SHOT_SETUPS[3]
    if shot.cycle - ordered[first].cycle > FIRST_TIME_CYCLES:
        return SHOT_SETUPS[2]
    depth = abs(_goal_x(shot.side) - before.x)
    cut_back = depth < BYLINE_DEPTH and abs(before.y) > BYLINE_WIDE
    return SHOT_SETUPS[0] if cut_back else SHOT_SETUPS[1]


def shot_setups(shot_list: Sequence[Shot], touch_list: List[Touch]) -> List[str]:
    """shot_setup() of each shot, the touches put in play order once for all of them."""
    ordered = _in_play_order(touch_list)
    return [_setup_in(s, ordered) for s in shot_list]


def shots_by_setup(shot_list: Sequence[Shot], touch_list: List[Touch], side: str,
                   setups: Optional[Sequence[str]] = None) -> Dict[str, Tuple[int, int]]:
    """`side`'s shots and goals from them by shot_setup(); `setups`, when given, is
    shot_setups() of the same shots (a caller that has them saves ordering the touches)."""
    if setups is None:
        setups = shot_setups(shot_list, touch_list)
    return _shots_and_goals(shot_list, setups, side, SHOT_SETUPS)


def _outcome(game: Game, touch_list: List[Touch], i: int, t: Touch) -> str:
    nxt = next((u for u in touch_list[i + 1:] if u.cycle > t.cycle), None)
    mode = next(((c, m) for c, m in game.modes if c >= t.cycle and m != "play_on"), None)
    if mode and (nxt is None or mode[0] <= nxt.cycle):
        c, m = mode
        if m == "goal_" + t.side:
            return "goal"
        if m.startswith("goal_kick") or m.startswith("corner_kick"):
            return "out"
        return m
    if nxt is None:
        return "none"
    if nxt.side == t.side:
        return "ours"
    return "caught" if nxt.kind == "catch" else "saved"


@dataclass
class GoalOrigin:
    goal_cycle: int
    start: Touch  # the scorers' first touch of the spell that ended in the goal
    zone: str  # where, in the conceding side's frame: own_third, midfield, their_third
    how: str  # restart, or how the conceding side lost it (loss_kind())
    cycles: int  # from that touch to the goal


def goal_origins(game: Game, side: str,
                 touch_list: Optional[List[Touch]] = None) -> List[GoalOrigin]:
    """For each goal `side` conceded: where and how the scorers' spell of possession began
    (their first touch after `side`'s last, or after a restart), and how long it took. Against
    helios-base 57 of our 72 goals against in 20 games came from spells begun in our third,
    a median of 20 cycles before the goal."""
    other = other_side(side)
    sign = 1.0 if side == "l" else -1.0
    ordered = _in_play_order(touches(game) if touch_list is None else touch_list)
    by_cycle = {f.cycle: f for f in game.frames}
    lost = {(b.cycle, b.unum): (a, b, c) for a, b, c in turnovers(game, side, ordered)}
    cycles = [t.cycle for t in ordered]
    out: List[GoalOrigin] = []
    for gc, mode in game.modes:
        if mode != "goal_" + other:
            continue
        j = bisect.bisect_right(cycles, gc) - 1
        first = None
        while j >= 0 and ordered[j].side == other:
            first = ordered[j]
            j -= 1
        if first is None:
            continue
        x = sign * first.x
        zone = "own_third" if x < -THIRD_X else "midfield" if x <= THIRD_X else "their_third"
        turnover = lost.get((first.cycle, first.unum)) if j >= 0 else None
        how = (loss_kind(game, turnover, by_cycle) if turnover else None) or "restart"
        out.append(GoalOrigin(gc, first, zone, how, gc - first.cycle))
    return out


def summary(game: Game, side: str) -> Dict[str, float]:
    """Numbers for `side` (l or r): goals, shots, share of play_on with the ball in its own
    third and in the opponent's, touches and tackles, balls lost (turnovers()), possessions
    (possessions()) and the team's depth (team_depth()), the infringements it was called
    for."""
    other = other_side(side)
    ts = _in_play_order(touches(game))  # once, for every measure below
    sh = shots(game, ts)
    sign = 1.0 if side == "l" else -1.0  # x toward the opponent goal
    play = [f for f in game.frames if f.mode == "play_on"]
    n = max(1, len(play))
    own = sum(1 for f in play if sign * f.ball[0] < -THIRD_X)
    theirs = sum(1 for f in play if sign * f.ball[0] > THIRD_X)
    goals = {s: sum(1 for _, m in game.modes if m == "goal_" + s) for s in "lr"}
    lost = turnovers(game, side, ts)
    spells = possessions(game, side, ts)
    own_spells = [r for r in spells if sign * r[0].x < -THIRD_X]
    mid_spells = [r for r in spells if abs(r[0].x) <= THIRD_X]

    def reaching(spell_list, beyond):
        """The share of the spells with a touch whose x, toward their goal, passes `beyond`."""
        return (sum(1 for r in spell_list if any(beyond(sign * t.x) for t in r))
                / max(1, len(spell_list)))
    depth_with, depth_without = team_depth(game, side, ts)

    by_cycle = {f.cycle: f for f in game.frames}
    kinds = [loss_kind(game, t, by_cycle) for t in lost]
    passed = passes(game, side, ts, by_cycle=by_cycle)
    pushed = pushes(game, side, ts)

    def called(*names):  # play modes named after the side that infringed
        return sum(1 for _, m in game.modes if m in {n + "_" + side for n in names})

    return {
        "goals_for": goals[side],
        "goals_against": goals[other],
        "shots_for": sum(1 for s in sh if s.side == side),
        "shots_against": sum(1 for s in sh if s.side == other),
        "own_third": own / n,
        "their_third": theirs / n,
        "kicks": sum(1 for t in ts if t.side == side and t.kind == "kick"),
        "tackles": sum(1 for t in ts if t.side == side and t.kind == "tackle"),
        "opp_tackles": sum(1 for t in ts if t.side == other and t.kind == "tackle"),
        # Where the ball was lost, and where they got it: a ball lost in our third is a
        # chance against us; the ball is often lost in midfield and won by them deeper.
        "losses": len(lost),
        "losses_own_third": sum(1 for a, _, _ in lost if sign * a.x < -THIRD_X),
        "opp_wins_own_third": sum(1 for _, b, _ in lost if sign * b.x < -THIRD_X),
        "contested_losses": sum(1 for _, _, c in lost if c),
        # How the open-play losses came (loss_kind()): against helios-base most were passes
        # cut out and clears that landed with them; with exact players, far fewer of both.
        "losses_tackled": kinds.count("tackled"),
        "losses_long": kinds.count("long"),
        "losses_dribble": kinds.count("dribble"),
        "losses_pass": kinds.count("pass"),
        # Goals against from spells the scorers began in our third (goal_origins()).
        "goals_against_won_own_third": sum(1 for o in goal_origins(game, side, ts)
                                           if o.zone == "own_third"),
        # Passes (passes()) and how many a teammate got; the forward ones apart.
        "passes": len(passed),
        "passes_completed": sum(1 for p in passed if p.completed),
        "passes_forward": sum(1 for p in passed if p.forward),
        "passes_forward_completed": sum(1 for p in passed if p.forward and p.completed),
        # Spells of possession, and the share of them that got the ball into their third;
        # where the team stands with the ball and without it (against helios-base our side
        # stood 11 m deeper with the ball in midfield than theirs did).
        "possessions": len(spells),
        "poss_to_their_third": reaching(spells, lambda x: x > THIRD_X),
        # By where they started: from our third, the share that got out of it; from
        # midfield, the share that got into their third. Against helios-base ours were 24%
        # and 3% (10 games), helios-base's against itself 60% and 39% (4 games).
        "poss_own_out": reaching(own_spells, lambda x: x >= -THIRD_X),
        "poss_mid_to_their_third": reaching(mid_spells, lambda x: x > THIRD_X),
        "carry_speed": carry_speed(game, side, ts),
        # Own-touch kicks in midfield (pushes()): pushes on, the share forward, short touches.
        "pushes_mid": pushed.on,
        "pushes_mid_forward": pushed.forward / max(1, pushed.on),
        "short_touches_mid": pushed.short,
        "depth_with_ball": depth_with,
        "depth_without_ball": depth_without,
        # Infringements by `side`; drop balls (a set play not taken in time) by either.
        "fouls": called("foul_charge", "foul_push"),
        "back_passes": called("back_pass"),
        "kick_faults": called("free_kick_fault"),
        "drop_balls": sum(1 for _, m in game.modes if m == "drop_ball"),
    }


def side_of_team(game: Game, team: str) -> str:
    if game.teams[0] == team:
        return "l"
    if game.teams[1] == team:
        return "r"
    raise LogError("team %r is not in this game (%s vs %s)" % (team, *game.teams))


def snapshot(game: Game, cycles: Sequence[int], out: str) -> None:
    """Draw the field at each cycle (a grid, three a row): players with their numbers and
    facing, the ball with its next three cycles of velocity."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    by_cycle: Dict[int, Frame] = {}
    for f in game.frames:
        by_cycle.setdefault(f.cycle, f)
    missing = [c for c in cycles if c not in by_cycle]
    if missing:
        raise LogError("no frame at cycle(s) %s" % ", ".join(map(str, missing)))
    cols = min(3, len(cycles))
    rows = (len(cycles) + cols - 1) // cols
    fig, axs = plt.subplots(rows, cols, figsize=(6.5 * cols, 4.4 * rows), squeeze=False)
    for ax in axs.flat[len(cycles):]:
        ax.axis("off")
    colors = {"l": "tab:blue", "r": "tab:red"}
    for ax, c in zip(axs.flat, cycles):
        f = by_cycle[c]
        ax.set_xlim(-55, 55)
        ax.set_ylim(36, -36)  # y grows downward on the server's field
        ax.set_aspect("equal")
        ax.plot([-52.5, 52.5, 52.5, -52.5, -52.5], [-34, -34, 34, 34, -34], "g-", lw=0.8)
        ax.plot([0, 0], [-34, 34], "g-", lw=0.5)
        for s in (-1, 1):
            ax.plot([s * 52.5, s * 36, s * 36, s * 52.5], [-20.16, -20.16, 20.16, 20.16],
                    "g-", lw=0.5)
            ax.plot([s * 52.5, s * 52.5], [-GOAL_HALF_WIDTH, GOAL_HALF_WIDTH], "k-", lw=3)
        for (side, unum), p in sorted(f.players.items()):
            col = colors[side]
            ax.plot(p.x, p.y, "s" if p.goalie else "o", color=col, ms=7)
            ax.text(p.x + 0.7, p.y - 0.7, str(unum), fontsize=7, color=col)
            r = math.radians(p.body)
            ax.plot([p.x, p.x + 1.6 * math.cos(r)], [p.y, p.y + 1.6 * math.sin(r)], "-",
                    color=col, lw=1)
        bx, by, bvx, bvy = f.ball
        ax.plot(bx, by, "ko", ms=4)
        ax.plot([bx, bx + 3 * bvx], [by, by + 3 * bvy], "k-", lw=1.2)
        ax.set_title("cycle %d %s   %s (blue) vs %s (red)" % (c, f.mode, *game.teams),
                     fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=70)
    plt.close(fig)


def game_logs(paths: Sequence[str]) -> List[str]:
    """The .rcg files named, or the game log of a game directory, or of each game directory
    in a match run's directory (game-NNN/)."""
    out: List[str] = []
    for p in paths:
        if os.path.isdir(p):
            rcg = find_logs(p)[0]
            found = [rcg] if rcg else [
                r for r in (find_logs(os.path.join(p, d))[0] for d in sorted(os.listdir(p)))
                if r]
            if not found:
                raise LogError("no .rcg under %s" % p)
            out += found
        elif os.path.isfile(p):
            out.append(p)
        else:
            raise LogError("%s: no such file or directory" % p)
    return out
