"""Plays one game: a server and two teams, each in its own session, with fault handling.

Order of events: start the server and wait until it listens; start the team that plays on the
left and wait for its 11 players (the server gives the left side to the first team that
connects); then the right team; then follow the server's output until it exits after the game.
A team that does not bring 11 players within the connect timeout, a player or coach that
leaves before time_over, a team script that exits non-zero before time_over, a server that
gives up or a game over its time limit make the game "failed": the server is stopped with
SIGINT (so it still closes its logs), every group is stopped, and the reason is recorded.
"""

import dataclasses
import json
import os
import shutil
import signal
import socket
import threading
import time
from dataclasses import dataclass, field
from typing import Dict, List, Optional

from . import logs
from .procs import TOKEN_VAR, Proc, pid_alive, pids_with_token, sweep
from .result import FAILED, outcome
from .serverout import ServerWatcher

DEFAULT_TEAM_ARGS = ["-h", "{host}", "-p", "{port}", "-P", "{coach_port}", "-t", "{team}"]
PLAYERS = 11
# Seconds a departure may precede the server's end-of-game message.
FAULT_GRACE = 3.0
# The server kicks off kick_off_wait (100) steps after the last player connects, about 5 s.
KICKOFF_TIMEOUT = 30.0
# A client last heard this many cycles before time_over had left before the end.
DEPARTURE_SLACK = 5


@dataclass
class GameSpec:
    index: int
    game_dir: str
    our_side: str  # 'l' or 'r'
    server: str
    our_script: str
    their_script: str
    our_name: str = "ss2d"
    their_name: str = "OPP"
    our_args: List[str] = field(default_factory=lambda: list(DEFAULT_TEAM_ARGS))
    their_args: List[str] = field(default_factory=lambda: list(DEFAULT_TEAM_ARGS))
    server_opts: List[str] = field(default_factory=list)
    server_lib_path: str = ""
    seed: Optional[int] = None
    team_env: Dict[str, str] = field(default_factory=dict)
    host: str = "127.0.0.1"
    port: int = 16000
    connect_timeout: float = 60.0
    game_timeout: float = 1200.0
    end_grace: float = 10.0
    token: str = ""

    def to_json(self) -> str:
        return json.dumps(dataclasses.asdict(self), sort_keys=True)

    @staticmethod
    def from_json(text: str) -> "GameSpec":
        data = json.loads(text)
        names = {f.name for f in dataclasses.fields(GameSpec)}
        return GameSpec(**{k: v for k, v in data.items() if k in names})


def server_argv(spec: GameSpec) -> List[str]:
    d = os.path.abspath(spec.game_dir)
    p = spec.port
    argv = []
    # Line-buffered stdout, so connects and disconnects are seen as they happen.
    stdbuf = shutil.which("stdbuf")
    if stdbuf:
        argv += [stdbuf, "-oL", "-eL"]
    argv += [spec.server,
             "server::port=%d" % p, "server::coach_port=%d" % (p + 1),
             "server::olcoach_port=%d" % (p + 2),
             "server::synch_mode=true", "server::auto_mode=true",
             # The runner enforces its own connect timeout; keep the server from kicking off
             # with a team missing before that.
             "server::connect_wait=10000",
             "server::game_log_dir=%s" % d, "server::text_log_dir=%s" % d,
             "server::keepaway_log_dir=%s" % d,
             "server::game_log_dated=false", "server::text_log_dated=false",
             "server::game_log_fixed=true", "server::text_log_fixed=true",
             "server::game_log_fixed_name=game", "server::text_log_fixed_name=game"]
    if spec.seed is not None:
        # rcssserver 19 takes no server::random_seed; player::random_seed fixes the
        # heterogeneous player types. The simulator's own seed is the start time.
        argv.append("player::random_seed=%d" % spec.seed)
    argv += list(spec.server_opts)
    return argv


def _team_argv(script: str, template: List[str], spec: GameSpec, name: str) -> List[str]:
    # {dir}: this game's output directory, e.g. for per-game debug or think-time logs.
    values = {"host": spec.host, "port": spec.port, "coach_port": spec.port + 2, "team": name,
              "dir": spec.game_dir}
    args = [a.format(**values) for a in template]
    if os.access(script, os.X_OK):
        return [script] + args
    return ["/bin/bash", script] + args


class _Game:
    def __init__(self, spec: GameSpec, stop: threading.Event) -> None:
        self.spec = spec
        self.stop = stop
        self.dir = os.path.abspath(spec.game_dir)
        self.watcher = ServerWatcher()
        self.server: Optional[Proc] = None
        self.teams: Dict[str, Proc] = {}  # "ours" / "theirs"
        self.names: Dict[str, str] = {}  # "ours"/"theirs" -> name seen by the server
        self.fail_kind: Optional[str] = None
        self.fail_reason = ""
        self.suspect = None  # (kind, reason) of a departure seen near the end of the game
        self._out_pos = 0

    # -- helpers -------------------------------------------------------------------------
    def fail(self, kind: str, reason: str) -> None:
        if self.fail_kind is None:
            self.fail_kind, self.fail_reason = kind, reason

    def pump(self) -> None:
        """Reads what the server printed since the last call."""
        path = os.path.join(self.dir, "server.out")
        try:
            with open(path, "rb") as f:
                f.seek(self._out_pos)
                data = f.read()
        except OSError:
            return
        if data:
            self._out_pos += len(data)
            self.watcher.feed(data.decode("utf-8", "replace"))

    def env(self, base_extra: Dict[str, str], who: str) -> Dict[str, str]:
        env = dict(os.environ)
        env.update(base_extra)
        # <game token>-<who>: the sweep matches the game token as a prefix, and the
        # liveness check finds one team's processes.
        env[TOKEN_VAR] = "%s-%s" % (self.spec.token, who)
        env.pop("PYTHONPATH", None)
        return env

    def start_server(self) -> None:
        conf = os.path.join(self.dir, "server-conf")
        os.makedirs(conf, exist_ok=True)
        extra = {"RCSS_CONF_DIR": conf, "HOME": conf}
        if self.spec.server_lib_path:
            old = os.environ.get("LD_LIBRARY_PATH", "")
            extra["LD_LIBRARY_PATH"] = self.spec.server_lib_path + (":" + old if old else "")
        self.server = Proc("server", server_argv(self.spec), self.dir, self.env(extra, "server"),
                           os.path.join(self.dir, "server.out"))

    def start_team(self, who: str) -> Proc:
        s = self.spec
        script, template, name = ((s.our_script, s.our_args, s.our_name) if who == "ours" else
                                  (s.their_script, s.their_args, s.their_name))
        cwd = os.path.join(self.dir, who)
        os.makedirs(cwd, exist_ok=True)
        extra = dict(s.team_env)
        extra["SS2D_RUN_DIR"] = os.path.join(cwd, "run")
        proc = Proc(who, _team_argv(script, template, s, name), cwd, self.env(extra, who),
                    os.path.join(self.dir, who + ".out"))
        self.teams[who] = proc
        return proc

    def server_gone(self) -> bool:
        return self.server is None or self.server.poll() is not None

    def interrupted(self) -> bool:
        if self.stop.is_set():
            self.fail("interrupted", "interrupted (signal)")
            return True
        return False

    # -- phases --------------------------------------------------------------------------
    def wait_server_ready(self, timeout: float = 20.0) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            self.pump()
            if self.watcher.state.ready:
                return True
            if self.server_gone():
                self.pump()
                errs = "; ".join(self.watcher.state.errors[-3:]) or _tail(
                    os.path.join(self.dir, "server.out"))
                self.fail("server_failed", "server exited at start (rc=%s): %s" %
                          (self.server.returncode, errs))
                return False
            if self.interrupted():
                return False
            time.sleep(0.1)
        self.fail("server_failed", "server not ready after %.0f s" % timeout)
        return False

    def wait_team(self, who: str, other_name: Optional[str]) -> bool:
        """Waits for 11 players of the team just started; learns the name it connects with."""
        proc = self.teams[who]
        deadline = time.monotonic() + self.spec.connect_timeout
        while True:
            self.pump()
            st = self.watcher.state
            name = next((t for t in st.team_order if t != other_name), None)
            n = st.count(name) if name else 0
            if name:
                self.names[who] = name
            if n >= PLAYERS:
                return True
            if self.interrupted():
                return False
            if self.server_gone():
                self.fail("server_failed", "server exited while %s connected (rc=%s)" %
                          (who, self.server.returncode))
                return False
            rc = proc.poll()
            if rc is not None and rc != 0:
                time.sleep(0.2)  # let the server report what did connect
                self.pump()
                name = next((t for t in st.team_order if t != other_name), None)
                n = st.count_joined(name) if name else 0
                self.fail(who + "_no_connect", "%s script exited rc=%d with %d/%d players "
                          "connected" % (who, rc, n, PLAYERS))
                return False
            dep = st.early_departures
            if dep:
                culprit = self.who_is(dep[0][0]) or who
                self.fail(culprit + "_crashed", "%s lost a client before kick-off: %s" %
                          (culprit, dep[0][2]))
                return False
            if time.monotonic() > deadline:
                self.fail(who + "_no_connect", "%s connected %d/%d players in %.0f s" %
                          (who, n, PLAYERS, self.spec.connect_timeout))
                return False
            time.sleep(0.1)

    def follow_game(self, start: float) -> None:
        # Players may quit as soon as they see time_over, a moment before the server prints
        # "Waiting after end of match": a fault only counts if the game is not over soon after.
        suspect_since: Optional[float] = None
        suspect = ("", "")
        # The processes of each team once both have connected: one of them ending before
        # time_over is a crash even when the server cannot tell (a dead UDP client).
        connected = time.monotonic()
        time.sleep(1.0)
        alive_at_start = {who: set(pids_with_token("%s-%s" % (self.spec.token, who)))
                          for who in self.teams}

        def look_for_faults() -> None:
            nonlocal suspect, suspect_since
            if suspect_since is not None:
                return
            st = self.watcher.state
            if st.early_departures:
                team, _, line = st.early_departures[0]
                who = self.who_is(team)
                suspect = ((who or "unknown") + "_crashed",
                           "%s left during the game: %s" % (who or team, line))
                suspect_since = time.monotonic()
                return
            for who, proc in self.teams.items():
                rc = proc.poll()
                gone = sorted(p for p in alive_at_start[who] if not pid_alive(p))
                if rc is not None and rc != 0:
                    suspect = (who + "_crashed",
                               "%s script exited rc=%d during the game" % (who, rc))
                elif gone:
                    suspect = (who + "_crashed", "%s process(es) %s ended during the game%s"
                               % (who, ",".join(map(str, gone)), self.missed_note()))
                else:
                    continue
                suspect_since = time.monotonic()
                return

        while True:
            self.pump()
            st = self.watcher.state
            if self.server_gone():
                self.pump()
                break
            if self.interrupted():
                return
            # Also after the end: a fast game may be over before this loop first looks.
            look_for_faults()
            if suspect_since is not None and not st.game_over and \
                    time.monotonic() - suspect_since > FAULT_GRACE:
                self.fail(*suspect)
                return
            if not st.kicked_off and time.monotonic() - connected > KICKOFF_TIMEOUT:
                # e.g. nr_normal_halfs=0: auto mode never kicks off.
                self.fail("no_kickoff", "no kick-off %.0f s after both teams connected" %
                          KICKOFF_TIMEOUT)
                return
            if time.monotonic() - start > self.spec.game_timeout:
                self.fail("timeout", "game still running after %.0f s" % self.spec.game_timeout)
                return
            time.sleep(0.2)
        if self.watcher.state.game_over:
            look_for_faults()  # the text log tells whether that was before time_over
        # The server exited with the fault still unexplained by the end of the game.
        if suspect_since is not None and not self.watcher.state.game_over:
            self.fail(*suspect)
        self.suspect = suspect if suspect_since is not None else None

    def check_departures(self, ref: "logs.RefereeLog") -> None:
        """A client left around the end of a fast game: was it before time_over? The text log
        tells the last cycle each client was heard from."""
        end = ref.end_cycle()
        if end is None:
            self.fail(*self.suspect)
            return
        for who in ("ours", "theirs"):
            name = self.names.get(who)
            silent = ref.silent_clients(name, end - DEPARTURE_SLACK) if name else []
            if silent:
                client, cycle = silent[0]
                self.fail(who + "_crashed", "%s: %s fell silent at cycle %d of %d (%s)" %
                          (who, client, cycle, end, self.suspect[1]))
                return

    def missed_note(self) -> str:
        n = self.watcher.state.missed_cycles
        return " (server: %d missed cycle(s))" % n if n else ""

    def who_is(self, team: str) -> Optional[str]:
        for who, name in self.names.items():
            if name == team:
                return who
        return None

    def shutdown(self) -> None:
        """Stops everything of this game; the server first with SIGINT so it closes its logs."""
        if self.server is not None:
            if self.fail_kind is None:
                # Normal end: the server has exited; let the teams notice and leave.
                deadline = time.monotonic() + self.spec.end_grace
                while time.monotonic() < deadline and any(
                        p.poll() is None for p in self.teams.values()):
                    if self.stop.is_set():
                        break
                    time.sleep(0.1)
            self.server.stop(first=signal.SIGINT, grace=5.0)
        for proc in self.teams.values():
            proc.stop(first=signal.SIGTERM, grace=3.0)
        if self.spec.token:
            sweep(self.spec.token + "-", prefix=True)
        self.pump()

    # -- the whole game ------------------------------------------------------------------
    def run(self) -> dict:
        s = self.spec
        os.makedirs(self.dir, exist_ok=True)
        t0 = time.monotonic()
        order = ["ours", "theirs"] if s.our_side == "l" else ["theirs", "ours"]
        try:
            self.start_server()
            if self.wait_server_ready():
                self.start_team(order[0])
                if self.wait_team(order[0], None):
                    self.start_team(order[1])
                    if self.wait_team(order[1], self.names.get(order[0])):
                        self.follow_game(t0)
        except OSError as e:
            self.fail("start_failed", "cannot start a process: %s" % e)
        finally:
            self.shutdown()
        wall = time.monotonic() - t0
        return self.result(wall)

    def result(self, wall: float) -> dict:
        s = self.spec
        st = self.watcher.state
        row = {
            "game": s.index, "our_side": s.our_side, "our_score": None, "their_score": None,
            "pen_our": None, "pen_their": None, "result": FAILED, "end_reason": "",
            "wall_seconds": round(wall, 1), "out_dir": self.dir, "reason": "",
            "our_name": self.names.get("ours", s.our_name),
            "their_name": self.names.get("theirs", s.their_name), "cycles": None,
            "sim_seed": st.sim_seed, "hetero_seed": st.hetero_seed,
            "host": socket.gethostname(), "port": s.port,
            "server_rc": self.server.returncode if self.server else None,
            "ours_rc": self.teams["ours"].returncode if "ours" in self.teams else None,
            "theirs_rc": self.teams["theirs"].returncode if "theirs" in self.teams else None,
        }
        if self.fail_kind is None and st.gave_up_on_clients:
            self.fail("server_gave_up", "server: waiting too long for clients")
        rcg, rcl = logs.find_logs(self.dir)
        parsed = None
        try:
            if rcg is None:
                raise logs.LogError("no .rcg in %s" % self.dir)
            glog = logs.parse_rcg(rcg)
            ref = logs.parse_rcl(rcl) if rcl else None
            parsed = outcome(glog, ref, s.our_side)
            if self.fail_kind is None and self.suspect is not None and ref is not None:
                self.check_departures(ref)
        except logs.LogError as e:
            self.fail("log_error", str(e))
        # A game stopped before kick-off has no score worth reporting.
        if parsed is not None and (st.kicked_off or self.fail_kind is None):
            row.update(our_score=parsed.our_score, their_score=parsed.their_score,
                       pen_our=parsed.pen_our, pen_their=parsed.pen_their,
                       cycles=parsed.cycles)
            want = self.names.get("ours")
            if self.fail_kind is None and want and parsed.our_name != want:
                self.fail("log_error", "the log has %r on our side (%s), expected %r" %
                          (parsed.our_name, s.our_side, want))
            if self.fail_kind is None and parsed.end_reason == "incomplete":
                self.fail("incomplete", "the game log ends at cycle %d before time_over" %
                          parsed.cycles)
            if self.fail_kind is None and parsed.end_reason == "no_opponent":
                self.fail("no_opponent", "the referee ended the game with a team missing")
            if self.fail_kind is None:
                row.update(result=parsed.result, end_reason=parsed.end_reason)
        if self.fail_kind is not None:
            row.update(result=FAILED, end_reason=self.fail_kind, reason=self.fail_reason)
        return row


def _tail(path: str, n: int = 3) -> str:
    try:
        with open(path, "rb") as f:
            lines = [l.strip() for l in f.read().decode("utf-8", "replace").splitlines()]
    except OSError:
        return "(no output)"
    lines = [l for l in lines if l]
    return " | ".join(lines[-n:]) if lines else "(no output)"


def play_game(spec: GameSpec, stop: Optional[threading.Event] = None) -> dict:
    """Plays one game and writes <game_dir>/result.json; returns the result row."""
    game = _Game(spec, stop or threading.Event())
    row = game.run()
    with open(os.path.join(game.dir, "result.json"), "w") as f:
        json.dump(row, f, indent=1, sort_keys=True)
        f.write("\n")
    return row
