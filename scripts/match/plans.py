"""What the planner promised against what the game did: each chain-action decision in the
players' debug logs (`--debug`, the action-chain level) joined with the game log.

`scripts/match.sh plans GAME.rcg LOGDIR [GAME.rcg LOGDIR ...] [--team NAME]` prints, by the
first action's kind, how often the holder kicked as planned and who touched the ball next (the
planned receiver, another teammate, an opponent), and for passes how that depended on the
planned cycles and on the number of kicks, and how late the receptions came against the plan;
then, by kind and by the third the ball was in, how often a goal followed within
FOLLOW_CYCLES (against us, for us): where a kind of decision costs goals; and the shots by the
margin the planner gave them, against how many went in: what the shot generator's chances
(shotChance()) are worth.

A decision is a debug-log line "CYCLE,0 LEVEL M chain KIND to RECEIVER ... [cycles D ...]":
D is the planned number of cycles from the decision to the receiver's control of the ball
(the frame that shows his first touch is decision + D when all goes to plan); its "margin M"
is the first action's safety margin (for a shot the lesser of the goalie's lead and the field
players', in cycles).
"""

import bisect
import collections
import re
from dataclasses import dataclass
from typing import Dict, List, Optional

from . import analysis
from .logs import LogError

_CHAIN = re.compile(r"^(\d+),\d+ \d+ M chain (\w+) to (\d+)(?:.* cycles (\d+))?")
_MARGIN = re.compile(r" margin (-?\d+)")
PASS_KINDS = ("pass", "lead_pass", "through_pass")
# A pass (or shot) decided again this soon after the last one by the same player is the same
# pass (shot).
SAME_PASS_CYCLES = 6
KICK_WINDOW = 4  # the first kick of a decision comes within this many cycles
HORIZON = 60  # no touch by anyone else within this many cycles: "none"
# A goal this soon after a decision is counted with it (about the time an attack takes from
# a ball won in midfield to the shot).
FOLLOW_CYCLES = 150
# A shot scored: a goal for us this soon after the decision (a shot from 30 m at 2.5 m/cycle
# is in the net in 15 cycles).
SHOT_CYCLES = 20
# The shot table's margins: at or below the first, at or above the last are pooled.
SHOT_MARGINS = (-2, -1, 0, 1, 2, 3)


@dataclass
class Plan:
    cycle: int
    unum: int  # the holder who decided
    kind: str
    receiver: int
    cycles: Optional[int]  # planned cycles to the receiver's control, when logged
    kicks: int  # the holder's consecutive kicks that carried it out (0: none)
    outcome: str  # receiver, mate, opp, restart, none, not_kicked
    next_cycle: Optional[int]  # frame of the next touch by someone else
    third: str = "mid"  # the ball's third at the decision, in `side`'s frame (analysis.THIRDS)
    goal: str = ""  # "against" or "for": the first goal within FOLLOW_CYCLES, if any
    goal_in: Optional[int] = None  # cycles from the decision to that goal
    margin: Optional[int] = None  # the first action's planned safety margin, when logged


def read_decisions(path: str) -> List[tuple]:
    """(cycle, kind, receiver, planned cycles or None, margin or None) of every chain line in
    a debug log."""
    out = []
    try:
        with open(path, errors="replace") as f:
            for line in f:
                m = _CHAIN.match(line)
                if m:
                    margin = _MARGIN.search(line)
                    out.append((int(m.group(1)), m.group(2), int(m.group(3)),
                                int(m.group(4)) if m.group(4) else None,
                                int(margin.group(1)) if margin else None))
    except OSError as e:
        raise LogError("cannot read %s: %s" % (path, e))
    return out


def plans(game: analysis.Game, side: str, logs: Dict[int, str]) -> List[Plan]:
    """The decisions of `side`'s players (`logs`: unum -> debug log path) made in play_on,
    each with what became of it."""
    touch_list = analysis._in_play_order(analysis.touches(game))
    touch_cycles = [t.cycle for t in touch_list]
    by_cycle = {f.cycle: f for f in game.frames}

    def after(cycle, until):
        """The touches in frames cycle+1 .. until, in play order."""
        return touch_list[bisect.bisect_right(touch_cycles, cycle):
                          bisect.bisect_right(touch_cycles, until)]

    restarts = [c for c, m in game.modes if m != "play_on"]
    goals = [(c, "for" if m == "goal_" + side else "against")
             for c, m in game.modes if m in ("goal_l", "goal_r")]
    goal_cycles = [c for c, _ in goals]
    sign = 1.0 if side == "l" else -1.0

    def context(cycle, frame):
        """The ball's third then, and the first goal in the FOLLOW_CYCLES after (which side's,
        and how many cycles after)."""
        third = analysis.third(sign * frame.ball[0])
        i = bisect.bisect_right(goal_cycles, cycle)
        if i < len(goals) and goals[i][0] <= cycle + FOLLOW_CYCLES:
            return third, goals[i][1], goals[i][0] - cycle
        return third, "", None

    out: List[Plan] = []
    for unum, path in sorted(logs.items()):
        last_decided = {}  # "pass" or "shoot": the cycle of the last such decision
        for cycle, kind, receiver, planned, margin in read_decisions(path):
            frame = by_cycle.get(cycle)
            if frame is None or frame.mode != "play_on":
                continue
            if kind in PASS_KINDS or kind == "shoot":
                group = "shoot" if kind == "shoot" else "pass"
                if group in last_decided and cycle - last_decided[group] < SAME_PASS_CYCLES:
                    continue
                last_decided[group] = cycle
            third, goal, goal_in = context(cycle, frame)
            mine = [t for t in after(cycle, cycle + KICK_WINDOW)
                    if t.side == side and t.unum == unum]
            if not mine:
                out.append(Plan(cycle, unum, kind, receiver, planned, 0, "not_kicked", None,
                                third, goal, goal_in, margin))
                continue
            last = mine[0].cycle
            for t in mine[1:]:
                if t.cycle == last + 1:
                    last = t.cycle
            kicks = sum(1 for t in mine if t.cycle <= last)
            nxt = next((t for t in after(last, last + HORIZON)
                        if not (t.side == side and t.unum == unum)), None)
            # The first change of play mode after the last kick, if it comes before nxt.
            i = bisect.bisect_right(restarts, last)
            if i < len(restarts) and (nxt is None or restarts[i] <= nxt.cycle):
                outcome, at = "restart", None
            elif nxt is None:
                outcome, at = "none", None
            elif nxt.side != side:
                outcome, at = "opp", nxt.cycle
            else:
                outcome, at = ("receiver" if nxt.unum == receiver else "mate"), nxt.cycle
            out.append(Plan(cycle, unum, kind, receiver, planned, kicks, outcome, at, third,
                            goal, goal_in, margin))
    return out


def team_logs(logdir: str, team: str) -> Dict[int, str]:
    """unum -> TEAM-UNUM.log in `logdir` (the players' debug logs); none is an error."""
    logs = analysis.debug_logs(logdir, team)
    if not logs:
        raise LogError("no debug logs %s-N.log in %s" % (team, logdir))
    return logs


def lateness(ps: List[Plan]) -> List[int]:
    """For passes the planned receiver took: cycles later (+) or sooner (-) than planned."""
    return sorted(p.next_cycle - p.cycle - p.cycles for p in ps
                  if p.kind in PASS_KINDS and p.outcome == "receiver" and p.cycles is not None)


def report(ps: List[Plan]) -> List[str]:
    lines = []
    outcomes = ("receiver", "mate", "opp", "restart", "none", "not_kicked")

    def table(title, key, rows):
        groups = collections.defaultdict(collections.Counter)
        for p in rows:
            groups[key(p)][p.outcome] += 1
        lines.append(title)
        for k in sorted(groups, key=str):
            n = sum(groups[k].values())
            lines.append("  %-14s n %5d  " % (k, n) + "  ".join(
                "%s %.2f" % (o, groups[k][o] / n) for o in outcomes if groups[k][o]))

    table("by kind (next touch by someone else):", lambda p: p.kind, ps)
    passes = [p for p in ps if p.kind in PASS_KINDS]
    if passes:
        table("passes by planned cycles:", lambda p: "?" if p.cycles is None else
              "<=5" if p.cycles <= 5 else "6-10" if p.cycles <= 10 else ">10", passes)
        table("passes by kicks:", lambda p: p.kicks, passes)
        late = lateness(passes)
        if late:
            lines.append("receptions against the plan (cycles late): median %d, quartiles %d "
                         "and %d, over %d" % (late[len(late) // 2], late[len(late) // 4],
                                              late[3 * len(late) // 4], len(late)))
    lines.append("by kind and third (the ball's at the decision): lost (next touch theirs), "
                 "and a goal within %d cycles:" % FOLLOW_CYCLES)
    cells = collections.defaultdict(list)
    for p in ps:
        cells[(analysis.THIRDS.index(p.third), p.kind)].append(p)
    for (t, kind), rows in sorted(cells.items()):
        n = len(rows)
        lines.append("  %-4s %-13s n %5d  lost %.2f  goal against %.3f  goal for %.3f" % (
            analysis.THIRDS[t], kind, n, sum(p.outcome == "opp" for p in rows) / n,
            sum(p.goal == "against" for p in rows) / n, sum(p.goal == "for" for p in rows) / n))
    shots = [p for p in ps if p.kind == "shoot" and p.kicks > 0 and p.margin is not None]
    if shots:
        lines.append("shots by the planner's margin (cycles; the lesser of the goalie's lead and "
                     "the field players'), and how many went in within %d cycles:" % SHOT_CYCLES)
        lo, hi = SHOT_MARGINS[0], SHOT_MARGINS[-1]
        for m in SHOT_MARGINS:
            rows = [p for p in shots if min(max(p.margin, lo), hi) == m]
            if not rows:
                continue
            scored = sum(p.goal == "for" and p.goal_in <= SHOT_CYCLES for p in rows)
            label = "<=%d" % m if m == lo else ">=%d" % m if m == hi else "%d" % m
            lines.append("  margin %-4s n %4d  scored %4d  (%.2f)" % (label, len(rows), scored,
                                                                    scored / len(rows)))
    return lines
