"""Reads the results of a game from rcssserver's logs.

The .rcg game log (text versions 3..6, or the JSON form written with game_log_version=-1) carries
the team names and scores in `(team CYCLE LEFT RIGHT SCORE_L SCORE_R [PEN_SCORE_L PEN_MISS_L
PEN_SCORE_R PEN_MISS_R])` records and the play modes in `(playmode CYCLE MODE)`. The .rcl text log
carries the referee's messages (`CYCLE,SUB\t(referee MSG)`), which tell extra time, penalty
winners (including a coin toss) and "time_up_without_a_team". Either file may be gzip-compressed.
Bad or truncated input gives a LogError or a GameLog with complete=False, never a guess.
"""

import gzip
import json
import os
import re
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple


class LogError(Exception):
    """A log that cannot be read or is not an rcssserver log."""


@dataclass
class GameLog:
    """What the game log says about one game (sides are the server's: 'l' and 'r')."""

    version: str = ""
    team_l: Optional[str] = None  # None: no team connected on that side ("null")
    team_r: Optional[str] = None
    score_l: int = 0
    score_r: int = 0
    pen_score_l: Optional[int] = None  # None: no penalty shoot-out
    pen_miss_l: Optional[int] = None
    pen_score_r: Optional[int] = None
    pen_miss_r: Optional[int] = None
    last_cycle: int = 0
    last_playmode: str = ""
    playmodes: List[Tuple[int, str]] = field(default_factory=list)
    # Rules from the log's server_param record, when present.
    params: Dict[str, float] = field(default_factory=dict)

    @property
    def complete(self) -> bool:
        """The server reached time_over: the game was played to its end."""
        return self.last_playmode == "time_over"

    @property
    def had_penalties(self) -> bool:
        return self.pen_score_l is not None or any(m.startswith("penalty_") and
                                                   not m.startswith("penalty_kick")
                                                   for _, m in self.playmodes)

    def normal_time_cycles(self) -> Optional[int]:
        """Cycles of the normal halves, from the log's server_param (half_time is in seconds)."""
        p = self.params
        if "half_time" not in p or "nr_normal_halfs" not in p:
            return None
        step = p.get("simulator_step", 100.0) or 100.0
        return int(round(p["half_time"] * 1000.0 / step)) * int(p["nr_normal_halfs"])


@dataclass
class RefereeLog:
    """Referee messages from the .rcl, in order: (cycle, message); and per client
    ("TEAM_UNUM" or "TEAM_Coach") the last cycle the server received something from it."""

    messages: List[Tuple[int, str]] = field(default_factory=list)
    last_recv: Dict[str, int] = field(default_factory=dict)

    def end_cycle(self) -> Optional[int]:
        for c, m in reversed(self.messages):
            if m == "time_over":
                return c
        return None

    def silent_clients(self, team: str, before: int) -> List[Tuple[str, int]]:
        """Clients of `team` whose last message came before cycle `before`, oldest first."""
        out = [(k, c) for k, c in self.last_recv.items()
               if k.rsplit("_", 1)[0] == team and c < before]
        return sorted(out, key=lambda kc: kc[1])

    def has(self, msg: str) -> bool:
        return any(m == msg for _, m in self.messages)

    def penalty_winner(self) -> Optional[str]:
        """'l', 'r', 'draw' or None (no shoot-out decided in the log)."""
        for _, m in reversed(self.messages):
            if m == "penalty_winner_l":
                return "l"
            if m == "penalty_winner_r":
                return "r"
            if m == "penalty_draw":
                return "draw"
        return None


def _open_text(path: str):
    with open(path, "rb") as probe:
        magic = probe.read(2)
    if magic == b"\x1f\x8b":
        return gzip.open(path, "rt", encoding="utf-8", errors="replace")
    return open(path, "rt", encoding="utf-8", errors="replace")


_PARAM_RE = re.compile(r"\((half_time|nr_normal_halfs|nr_extra_halfs|extra_half_time|"
                       r"simulator_step|penalty_shoot_outs|pen_nr_kicks) (-?[0-9.]+)\)")
_SHOW_RE = re.compile(r"\(show (\d+)")
_PLAYMODE_RE = re.compile(r"\(playmode (\d+) ([a-z_]+)\)")


def _team_name(token: str) -> Optional[str]:
    return None if token == "null" else token


def _apply_team_text(log: GameLog, line: str) -> None:
    # (team CYCLE L R SL SR [PSL PML PSR PMR])
    tokens = line.strip().lstrip("(").rstrip(")").split()
    if len(tokens) not in (6, 10) or tokens[0] != "team":
        raise LogError("bad team record: %r" % line.strip()[:120])
    try:
        nums = [int(t) for t in tokens[4:]]
        cycle = int(tokens[1])
    except ValueError:
        raise LogError("bad team record: %r" % line.strip()[:120]) from None
    log.team_l, log.team_r = _team_name(tokens[2]), _team_name(tokens[3])
    log.score_l, log.score_r = nums[0], nums[1]
    if len(nums) == 6:
        log.pen_score_l, log.pen_miss_l, log.pen_score_r, log.pen_miss_r = nums[2:]
    log.last_cycle = max(log.last_cycle, cycle)


def _apply_team_json(log: GameLog, team: dict) -> None:
    for side in ("l", "r"):
        t = team.get(side)
        if not isinstance(t, dict):
            continue
        name = t.get("name")
        score = int(t.get("score", 0))
        if side == "l":
            log.team_l, log.score_l = name, score
        else:
            log.team_r, log.score_r = name, score
        if "pen_score" in t:
            ps, pm = int(t["pen_score"]), int(t.get("pen_miss", 0))
            if side == "l":
                log.pen_score_l, log.pen_miss_l = ps, pm
            else:
                log.pen_score_r, log.pen_miss_r = ps, pm
    # The shoot-out fields appear once either side has taken a kick: fill the other with 0.
    if (log.pen_score_l is None) != (log.pen_score_r is None):
        if log.pen_score_l is None:
            log.pen_score_l, log.pen_miss_l = 0, 0
        else:
            log.pen_score_r, log.pen_miss_r = 0, 0
    if "time" in team:
        log.last_cycle = max(log.last_cycle, int(team["time"]))


def _parse_json_line(log: GameLog, line: str) -> None:
    text = line.strip().rstrip(",")
    if not text.startswith("{"):
        return
    try:
        obj = json.loads(text)
    except ValueError:
        # A line cut short by a killed server: treat like a truncated text record.
        return
    if not isinstance(obj, dict):
        return
    if "team" in obj and isinstance(obj["team"], dict):
        _apply_team_json(log, obj["team"])
    if "playmode" in obj and isinstance(obj["playmode"], dict):
        pm = obj["playmode"]
        cycle, mode = int(pm.get("time", 0)), str(pm.get("mode", ""))
        log.playmodes.append((cycle, mode))
        log.last_playmode = mode
        log.last_cycle = max(log.last_cycle, cycle)
    if "show" in obj and isinstance(obj["show"], dict):
        show = obj["show"]
        log.last_cycle = max(log.last_cycle, int(show.get("time", 0)))
        if isinstance(show.get("team"), dict):
            _apply_team_json(log, show["team"])
    if "server_param" in obj and isinstance(obj["server_param"], dict):
        for k in ("half_time", "nr_normal_halfs", "nr_extra_halfs", "extra_half_time",
                  "simulator_step", "penalty_shoot_outs", "pen_nr_kicks"):
            if k in obj["server_param"]:
                try:
                    log.params[k] = float(obj["server_param"][k])
                except (TypeError, ValueError):
                    pass


def parse_rcg(path: str) -> GameLog:
    """Reads a game log. Raises LogError when the file is missing or not a game log."""
    if not os.path.isfile(path):
        raise LogError("no game log at %s" % path)
    log = GameLog()
    seen_team = False
    try:
        with _open_text(path) as f:
            header = f.readline()
            if header.startswith("ULG"):
                log.version = header.strip()
                is_json = False
            elif header.lstrip().startswith(("[", "{")):
                log.version = "json"
                is_json = True
                _parse_json_line(log, header.lstrip().lstrip("["))
            else:
                raise LogError("%s is not an rcssserver game log (header %r)" % (path, header[:16]))
            for line in f:
                if is_json:
                    if '"team"' in line:
                        seen_team = True
                    _parse_json_line(log, line)
                    continue
                if line.startswith("(show "):
                    m = _SHOW_RE.match(line)
                    if m:
                        log.last_cycle = max(log.last_cycle, int(m.group(1)))
                elif line.startswith("(playmode "):
                    m = _PLAYMODE_RE.match(line)
                    if m:  # a record cut off mid-line by a killed server is skipped
                        cycle, mode = int(m.group(1)), m.group(2)
                        log.playmodes.append((cycle, mode))
                        log.last_playmode = mode
                        log.last_cycle = max(log.last_cycle, cycle)
                elif line.startswith("(team "):
                    if line.rstrip().endswith(")"):
                        _apply_team_text(log, line)
                        seen_team = True
                elif line.startswith("(server_param "):
                    for k, v in _PARAM_RE.findall(line):
                        log.params[k] = float(v)
    except (OSError, EOFError, gzip.BadGzipFile) as e:
        raise LogError("cannot read %s: %s" % (path, e)) from None
    if not seen_team and not log.playmodes:
        raise LogError("%s has no team or playmode record" % path)
    return log


_REFEREE_RE = re.compile(r"^(\d+),\d+\s+\(referee ([A-Za-z0-9_]+)\)")
_RECV_RE = re.compile(r"^(\d+),\d+\s+Recv ([-_A-Za-z0-9]+_(?:\d+|Coach)): ")


def parse_rcl(path: str) -> RefereeLog:
    """Reads the referee messages of a text log. Raises LogError when the file is missing."""
    if not os.path.isfile(path):
        raise LogError("no text log at %s" % path)
    ref = RefereeLog()
    try:
        with _open_text(path) as f:
            for line in f:
                if "\tRecv " in line:
                    m = _RECV_RE.match(line)
                    if m:
                        ref.last_recv[m.group(2)] = int(m.group(1))
                    continue
                if "(referee " not in line:
                    continue
                m = _REFEREE_RE.match(line)
                if m:
                    ref.messages.append((int(m.group(1)), m.group(2)))
    except (OSError, EOFError, gzip.BadGzipFile) as e:
        raise LogError("cannot read %s: %s" % (path, e)) from None
    return ref


def find_logs(directory: str) -> Tuple[Optional[str], Optional[str]]:
    """The .rcg and .rcl in a game directory (compressed or not), or None for a missing one."""
    rcg = rcl = None
    try:
        names = sorted(os.listdir(directory))
    except OSError:
        return None, None
    for n in names:
        if rcg is None and (n.endswith(".rcg") or n.endswith(".rcg.gz")):
            rcg = os.path.join(directory, n)
        if rcl is None and (n.endswith(".rcl") or n.endswith(".rcl.gz")):
            rcl = os.path.join(directory, n)
    return rcg, rcl
