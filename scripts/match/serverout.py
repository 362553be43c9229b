"""Follows rcssserver's console output while a game runs.

The server tells on stdout who connected ("A new (v19) player (NAME UNUM) connected."), who
left ("A player disconnected : (NAME UNUM)", "An online coach disconnected : (NAME)"), when
it kicks off, when the game is over ("Waiting after end of match") and when it gives up on
slow clients ("Waiting too long for clients! Exiting"). The runner starts the server under
`stdbuf -oL` so these lines arrive as they happen.
"""

import re
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Set, Tuple

_CONNECT_RE = re.compile(r"A new \(v\d+\) player \((\S+) (\d+)\) connected\.")
_RECONNECT_RE = re.compile(r"A player \((\S+) (\d+)\) reconnected\.")
_COACH_RE = re.compile(r"A new \(v\d+\) online coach \((\S+)\) connected\.")
_PLAYER_GONE_RE = re.compile(r"A player disconnected : \((\S+) (\d+)\)")
_COACH_GONE_RE = re.compile(r"An online coach disconnected : \((\S+)\)")
_SIM_SEED_RE = re.compile(r"Simulator Random Seed: (-?\d+)")
_HETERO_SEED_RE = re.compile(r"Hetero Player Seed: (-?\d+)")


@dataclass
class ServerState:
    ready: bool = False  # the server is listening
    players: Dict[str, Set[int]] = field(default_factory=dict)  # team -> unums connected
    joined: Dict[str, Set[int]] = field(default_factory=dict)  # ... including those gone since
    team_order: List[str] = field(default_factory=list)  # first connected is the left team
    coaches: Set[str] = field(default_factory=set)
    kicked_off: bool = False
    game_over: bool = False  # time_over reached ("Waiting after end of match")
    exiting: bool = False  # "Game Over. Exiting..." or another final message
    gave_up_on_clients: bool = False
    # Departures while the game was still on: (team, unum or 0 for the coach, line).
    early_departures: List[Tuple[str, int, str]] = field(default_factory=list)
    missed_cycles: int = 0  # "Someone missed a cycle": a client did not answer in time
    sim_seed: Optional[int] = None
    hetero_seed: Optional[int] = None
    errors: List[str] = field(default_factory=list)

    def count(self, team: str) -> int:
        return len(self.players.get(team, ()))

    def count_joined(self, team: str) -> int:
        return len(self.joined.get(team, ()))

    def first_departure_of(self, team: str) -> Optional[str]:
        for t, _, line in self.early_departures:
            if t == team:
                return line
        return None


class ServerWatcher:
    """Feeds lines of server output into a ServerState; keeps the partial last line."""

    def __init__(self) -> None:
        self.state = ServerState()
        self._partial = ""

    def feed(self, text: str) -> None:
        text = self._partial + text
        lines = text.split("\n")
        self._partial = lines.pop()
        for line in lines:
            self.line(line)

    def line(self, line: str) -> None:
        s = self.state
        line = line.strip()
        if not line:
            return
        m = _CONNECT_RE.search(line) or _RECONNECT_RE.search(line)
        if m:
            team, unum = m.group(1), int(m.group(2))
            if team not in s.players:
                s.players[team] = set()
                s.joined[team] = set()
                s.team_order.append(team)
            s.players[team].add(unum)
            s.joined[team].add(unum)
            return
        m = _COACH_RE.search(line)
        if m:
            s.coaches.add(m.group(1))
            return
        m = _PLAYER_GONE_RE.search(line)
        if m:
            team, unum = m.group(1), int(m.group(2))
            s.players.get(team, set()).discard(unum)
            if not s.game_over:
                s.early_departures.append((team, unum, line))
            return
        m = _COACH_GONE_RE.search(line)
        if m:
            s.coaches.discard(m.group(1))
            if not s.game_over:
                s.early_departures.append((m.group(1), 0, line))
            return
        if line.startswith("Hit CTRL-C to exit"):
            s.ready = True
        elif line.startswith("Kick_off_"):
            s.kicked_off = True
        elif line.startswith("Waiting after end of match"):
            s.game_over = True
        elif line.startswith("Game Over. Exiting") or line.startswith("Quit Server. Exiting"):
            s.exiting = True
        elif line.startswith("Someone missed a cycle"):
            s.missed_cycles += 1
        elif "Waiting too long for clients" in line:
            s.gave_up_on_clients = True
            s.errors.append(line)
        elif "error while loading shared libraries" in line or line.startswith("Error"):
            s.errors.append(line)
        else:
            m = _SIM_SEED_RE.search(line)
            if m:
                s.sim_seed = int(m.group(1))
                return
            m = _HETERO_SEED_RE.search(line)
            if m:
                s.hetero_seed = int(m.group(1))
            elif "error" in line.lower() and "parsing" in line.lower():
                s.errors.append(line)
            elif "has no parameter called" in line:
                s.errors.append(line)


def parse_server_output(text: str) -> ServerState:
    w = ServerWatcher()
    w.feed(text + "\n")
    return w.state
