"""What a change does to the decisions, without playing games: two sets of players' debug logs
of the same recorded sessions (each player's offline log replayed with --offline-client-mode,
once per build or option set) compared cycle by cycle.

`scripts/match.sh decisions LOGDIR_A LOGDIR_B [--team NAME]` prints, for each third of the
pitch (by the player's own x), how often A and B chose the same kind of action with the ball
(the chain's first action) and without it (position, mark, intercept, block, ...), and the
commonest changes. Cycles where only one of them decided are counted apart: after a
different decision the replays see the same sensors but the players' plans drift.
"""

import collections
import re
from dataclasses import dataclass
from typing import Dict, List, Tuple

from . import analysis
from .logs import LogError
from .plans import team_logs

_SELF = re.compile(r"^(\d+),\d+ \d+ M self (\S+) ")
_CHAIN = re.compile(r"^(\d+),\d+ \d+ M chain (\w+) ")
_ACTION = re.compile(r"^(\d+),\d+ 8 M (\w+)")
# Action-level lines that only annotate another decision.
_NOT_DECISIONS = ("unmark",)
ZONES = ("own", "mid", "att")


@dataclass
class Decision:
    with_ball: bool
    kind: str
    x: float  # the player's own x (our frame) that cycle


def zone(x: float) -> str:
    """analysis.third() of `x`, under this report's names (ZONES)."""
    return ZONES[analysis.THIRDS.index(analysis.third(x))]


def read(path: str) -> Dict[int, Decision]:
    """cycle -> the decision of that cycle in one player's debug log: the chain's first action
    when he planned with the ball, else his first action-level decision."""
    out: Dict[int, Decision] = {}
    x = 0.0
    try:
        with open(path, errors="replace") as f:
            for line in f:
                m = _SELF.match(line)
                if m:
                    x = float(m.group(2))
                    continue
                m = _CHAIN.match(line)
                if m:
                    out[int(m.group(1))] = Decision(True, m.group(2), x)
                    continue
                m = _ACTION.match(line)
                if m and m.group(2) not in _NOT_DECISIONS and int(m.group(1)) not in out:
                    out[int(m.group(1))] = Decision(False, m.group(2), x)
    except OSError as e:
        raise LogError("cannot read %s: %s" % (path, e))
    return out


@dataclass
class Comparison:
    # (with the ball?, zone) -> Counter of (kind in A, kind in B), on the cycles where both
    # decided, both with the ball or both without
    pairs: Dict[Tuple[bool, str], collections.Counter]
    only_a: int
    only_b: int
    players: int


def compare(dir_a: str, dir_b: str, team: str) -> Comparison:
    logs_a, logs_b = team_logs(dir_a, team), team_logs(dir_b, team)
    common = sorted(set(logs_a) & set(logs_b))
    if not common:
        raise LogError("no player's debug log of %s in both %s and %s" % (team, dir_a, dir_b))
    pairs: Dict[Tuple[bool, str], collections.Counter] = collections.defaultdict(
        collections.Counter)
    only_a = only_b = 0
    for unum in common:
        a, b = read(logs_a[unum]), read(logs_b[unum])
        for cycle in sorted(set(a) | set(b)):
            da, db = a.get(cycle), b.get(cycle)
            if da is not None and db is not None and da.with_ball == db.with_ball:
                pairs[(da.with_ball, zone(da.x))][(da.kind, db.kind)] += 1
                continue
            a_ball = da is not None and da.with_ball
            b_ball = db is not None and db.with_ball
            only_a += a_ball and not b_ball
            only_b += b_ball and not a_ball
    return Comparison(pairs, only_a, only_b, len(common))


def report(c: Comparison, top: int = 8) -> List[str]:
    lines = ["%d players; cycles where only A or only B decided with the ball: %d / %d"
             % (c.players, c.only_a, c.only_b)]
    for with_ball in (True, False):
        lines.append("with the ball" if with_ball else "without the ball")
        for z in ZONES:
            counts = c.pairs.get((with_ball, z), collections.Counter())
            n = sum(counts.values())
            if n == 0:
                continue
            same = sum(v for (ka, kb), v in counts.items() if ka == kb)
            lines.append("  %-3s %6d cycles, same %.3f" % (z, n, same / n))
            changed = [(k, v) for k, v in counts.most_common() if k[0] != k[1]]
            for (ka, kb), v in changed[:top]:
                lines.append("      %-14s -> %-14s %d" % (ka, kb, v))
    return lines
