"""Command line of scripts/match.sh (see its --help)."""

import argparse
import base64
import json
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import threading
import time
import uuid
from typing import List, Optional

from . import analysis, decisions, plans, report
from .game import DEFAULT_TEAM_ARGS, GameSpec, play_game
from .procs import sweep, udp_ports_free

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
MATCH_SH = os.path.join(REPO, "scripts", "match.sh")
RESULT_TAG = "MATCH-RESULT "
PORT_STRIDE = 10  # a game uses port, port+1 (trainer) and port+2 (online coach)


class Stop:
    """Turns SIGINT / SIGTERM / SIGHUP into an event the games watch."""

    def __init__(self) -> None:
        self.event = threading.Event()
        self.signum: Optional[int] = None

    def install(self) -> None:
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(sig, self._handler)

    def _handler(self, signum, _frame) -> None:
        if not self.event.is_set():
            print("match: signal %d, stopping the games..." % signum, file=sys.stderr, flush=True)
        self.signum = signum
        self.event.set()


def _die(msg: str) -> None:
    print("match: " + msg, file=sys.stderr)
    sys.exit(2)


def find_server(option: Optional[str]) -> str:
    """--server, else $RCSSSERVER, else rcssserver on PATH."""
    cand = option or os.environ.get("RCSSSERVER") or shutil.which("rcssserver")
    if not cand:
        _die("no rcssserver: pass --server PATH, set RCSSSERVER, or put rcssserver on PATH")
    path = shutil.which(cand) or cand
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        _die("rcssserver %r is not an executable file" % cand)
    return os.path.abspath(path)


def team_name_for(script: str, ours_script: str, ours_name: str) -> str:
    if os.path.realpath(script) == os.path.realpath(ours_script):
        return "OPP"
    base = os.path.basename(os.path.dirname(os.path.realpath(script)))
    name = re.sub(r"[^-_a-zA-Z0-9]", "", base)[:15]
    if not name or name == ours_name:
        return "OPP"
    return name


def game_dir_name(index: int) -> str:
    return "game-%03d" % index


def side_of(index: int) -> str:
    """Games alternate sides: odd games we play on the left."""
    return "l" if index % 2 == 1 else "r"


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="match.sh", add_help=False,
                                description="Play games of our team against an opponent.")
    p.add_argument("--help", action="store_true")
    p.add_argument("--opponent", metavar="START_SCRIPT")
    p.add_argument("--games", type=int, metavar="N")
    p.add_argument("-j", "--jobs", type=int, default=1, metavar="J")
    p.add_argument("--out", metavar="DIR")
    p.add_argument("--server-opt", action="append", default=[], metavar="OPT")
    p.add_argument("--seed", type=int)
    p.add_argument("--server", metavar="PATH")
    p.add_argument("--server-lib-path", metavar="DIRS",
                   default=os.environ.get("RCSSSERVER_LIBRARY_PATH", ""))
    p.add_argument("--team-script", default=os.path.join(REPO, "start.sh"))
    p.add_argument("--team-name", default="ss2d")
    p.add_argument("--opponent-name")
    p.add_argument("--team-args", default=" ".join(DEFAULT_TEAM_ARGS),
                   help="our start script's arguments; {host} {port} {coach_port} {team} {dir} "
                        "(the game's directory) are filled in")
    p.add_argument("--opponent-args", default=" ".join(DEFAULT_TEAM_ARGS))
    p.add_argument("--base-port", type=int, default=16000)
    p.add_argument("--connect-timeout", type=float, default=60.0)
    p.add_argument("--game-timeout", type=float, default=1200.0)
    p.add_argument("--sshloginfile", metavar="FILE")
    p.add_argument("--remote-match", metavar="PATH", default=MATCH_SH)
    p.add_argument("--no-plot", action="store_true")
    return p


def usage() -> str:
    """The comment block at the top of match.sh is the manual."""
    try:
        with open(MATCH_SH) as f:
            lines = f.read().splitlines()
    except OSError:
        return "see scripts/match.sh"
    out = []
    for line in lines[1:]:
        if not line.startswith("#"):
            break
        out.append(line[2:] if line.startswith("# ") else line[1:])
    return "\n".join(out)


def template_spec(a, server: str, out: str, token: str) -> GameSpec:
    team_env = {}
    if "SS2D_BIN_DIR" in os.environ:
        team_env["SS2D_BIN_DIR"] = os.environ["SS2D_BIN_DIR"]
    return GameSpec(index=0, game_dir=out, our_side="l", server=server,
                    our_script=os.path.abspath(a.team_script),
                    their_script=os.path.abspath(a.opponent), our_name=a.team_name,
                    their_name=a.opponent_name, our_args=shlex.split(a.team_args),
                    their_args=shlex.split(a.opponent_args), server_opts=list(a.server_opt),
                    server_lib_path=a.server_lib_path, seed=a.seed, team_env=team_env,
                    port=a.base_port, connect_timeout=a.connect_timeout,
                    game_timeout=a.game_timeout, token=token)


def spec_for(template: GameSpec, index: int, game_dir: str, port: int) -> GameSpec:
    d = json.loads(template.to_json())
    d.update(index=index, game_dir=game_dir, our_side=side_of(index), port=port,
             token="%s-%d" % (template.token, index),
             seed=None if template.seed is None else template.seed + index - 1)
    return GameSpec(**d)


class PortPool:
    """Blocks of ports for concurrent local games: claimed while a game runs, and free."""

    def __init__(self, base: int) -> None:
        self.base = base
        self.used = set()
        self.lock = threading.Lock()

    def claim(self) -> int:
        with self.lock:
            for k in range(2000):
                p = self.base + PORT_STRIDE * k
                if p + 2 > 65535:
                    break
                if p in self.used or not udp_ports_free((p, p + 1, p + 2)):
                    continue
                self.used.add(p)
                return p
        raise RuntimeError("no free UDP port block from %d" % self.base)

    def release(self, p: int) -> None:
        with self.lock:
            self.used.discard(p)


def _announce(row: dict) -> None:
    score = ("%s-%s" % (row["our_score"], row["their_score"])
             if row.get("our_score") is not None else "-")
    print("game %s (%s): %s %s %s %.1f s%s" % (
        row["game"], row["our_side"], score, row["result"], row["end_reason"],
        float(row["wall_seconds"]), (" - " + row["reason"]) if row.get("reason") else ""),
        flush=True)


def run_local(a, template: GameSpec, out: str, stop: Stop) -> List[dict]:
    pool = PortPool(a.base_port)
    pending = list(range(1, a.games + 1))
    rows: List[dict] = []
    lock = threading.Lock()

    def worker() -> None:
        while not stop.event.is_set():
            with lock:
                if not pending:
                    return
                index = pending.pop(0)
            try:
                port = pool.claim()
            except RuntimeError as e:
                print("match: %s" % e, file=sys.stderr)
                stop.event.set()
                return
            try:
                spec = spec_for(template, index, os.path.join(out, game_dir_name(index)), port)
                row = play_game(spec, stop.event)
            finally:
                pool.release(port)
            with lock:
                rows.append(row)
            _announce(row)

    threads = [threading.Thread(target=worker, daemon=True)
               for _ in range(max(1, min(a.jobs, a.games)))]
    for t in threads:
        t.start()
    # The main thread only waits, so signal handlers run promptly.
    while any(t.is_alive() for t in threads):
        time.sleep(0.2)
    return rows


def run_parallel(a, template: GameSpec, out: str, stop: Stop) -> List[dict]:
    """Hands the games to GNU parallel: each job is `match.sh game ...` on some host."""
    exe = shutil.which("parallel")
    if not exe:
        _die("--sshloginfile needs GNU parallel (apt-get install parallel)")
    spec_b64 = base64.b64encode(template.to_json().encode()).decode()
    job = " ".join(shlex.quote(x) for x in [
        a.remote_match, "game", "--spec-b64", spec_b64, "--jobs", str(a.jobs)])
    job += " --index {} --slot {%}"
    argv = [exe, "--sshloginfile", os.path.abspath(a.sshloginfile), "--jobs", str(a.jobs),
            "--joblog", os.path.join(out, "parallel.joblog"),
            # Give a stopped game time to stop its server and teams before the KILL.
            "--termseq", "TERM,20000,KILL,25",
            "--return", "game-{}", "--cleanup", "--line-buffer",
            job, ":::"] + ["%03d" % i for i in range(1, a.games + 1)]
    with open(os.path.join(out, "parallel.cmd"), "w") as f:
        f.write(" ".join(shlex.quote(x) for x in argv) + "\n")
    proc = subprocess.Popen(argv, cwd=out, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            text=True, start_new_session=True)
    rows: List[dict] = []

    def reader() -> None:
        for line in proc.stdout:
            if line.startswith(RESULT_TAG):
                try:
                    row = json.loads(line[len(RESULT_TAG):])
                except ValueError:
                    continue
                local = os.path.join(out, game_dir_name(int(row["game"])))
                if os.path.isdir(local):
                    row["out_dir"] = local
                rows.append(row)
                _announce(row)
            else:
                sys.stdout.write(line)
                sys.stdout.flush()

    t = threading.Thread(target=reader, daemon=True)
    t.start()
    sent = False
    while proc.poll() is None:
        if stop.event.is_set() and not sent:
            try:
                os.kill(proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            sent = True
        time.sleep(0.2)
    t.join(timeout=5)
    # Results of games whose stdout line was lost (a job killed late) from their directories.
    have = {int(r["game"]) for r in rows}
    for i in range(1, a.games + 1):
        path = os.path.join(out, game_dir_name(i), "result.json")
        if i not in have and os.path.isfile(path):
            with open(path) as f:
                row = json.load(f)
            row["out_dir"] = os.path.dirname(path)
            rows.append(row)
    return rows


def cmd_game(argv: List[str]) -> int:
    """One game, as run by GNU parallel: prints a MATCH-RESULT line with the result."""
    p = argparse.ArgumentParser(prog="match.sh game")
    p.add_argument("--spec-b64", required=True)
    p.add_argument("--index", required=True, type=int)
    p.add_argument("--slot", type=int, default=1)
    p.add_argument("--jobs", type=int, default=1)
    a = p.parse_args(argv)
    template = GameSpec.from_json(base64.b64decode(a.spec_b64).decode())
    stop = Stop()
    stop.install()
    # Slot k starts at its own block; when that is taken, it looks further on in steps that
    # the other slots of this host do not use.
    port = None
    start = template.port + PORT_STRIDE * (a.slot - 1)
    for k in range(500):
        cand = start + PORT_STRIDE * max(1, a.jobs) * k
        if cand + 2 <= 65535 and udp_ports_free((cand, cand + 1, cand + 2)):
            port = cand
            break
    if port is None:
        print("match: no free UDP port block on this host", file=sys.stderr)
        return 3
    spec = spec_for(template, a.index, os.path.abspath(game_dir_name(a.index)), port)
    row = play_game(spec, stop.event)
    print(RESULT_TAG + json.dumps(row, sort_keys=True), flush=True)
    return 130 if stop.event.is_set() else 0


def finish(rows: List[dict], out: str, no_plot: bool, title: str) -> None:
    csv_path = os.path.join(out, "summary.csv")
    png_path = os.path.join(out, "summary.png")
    report.write_csv(rows, csv_path)
    print()
    text = report.full_report(rows)
    with open(os.path.join(out, "summary.txt"), "w") as f:
        f.write(text + "\n")
    lines = text.splitlines()
    print("\n".join(lines[:-1]))
    print("csv: %s" % csv_path)
    if not no_plot:
        err = report.write_plot(rows, png_path, title)
        print(("plot: %s" % png_path) if err is None else ("plot: %s" % err))
    print(lines[-1], flush=True)


def cmd_report(argv: List[str]) -> int:
    """Re-makes the table, CSV and PNG of an output directory from its games' result.json."""
    p = argparse.ArgumentParser(prog="match.sh report")
    p.add_argument("out")
    p.add_argument("--no-plot", action="store_true")
    a = p.parse_args(argv)
    rows = []
    for n in sorted(os.listdir(a.out)):
        path = os.path.join(a.out, n, "result.json")
        if n.startswith("game-") and os.path.isfile(path):
            with open(path) as f:
                rows.append(json.load(f))
    if not rows:
        _die("no game results under %s" % a.out)
    title = ""
    try:
        with open(os.path.join(a.out, "match.json")) as f:
            spec = json.load(f)["spec"]
        title = "%s vs %s" % (spec["our_name"], spec["their_name"])
    except (OSError, ValueError, KeyError, TypeError):
        pass
    finish(rows, a.out, a.no_plot, title)
    return 0


ANALYSIS_COLUMNS = ("goals_for", "goals_against", "shots_for", "shots_against", "own_third",
                    "their_third", "kicks", "tackles", "opp_tackles", "losses",
                    "losses_own_third", "opp_wins_own_third", "contested_losses",
                    "losses_tackled", "losses_long", "losses_dribble", "losses_pass",
                    "goals_against_won_own_third",
                    "passes", "passes_completed", "passes_forward",
                    "passes_forward_completed", "possessions", "poss_to_their_third",
                    "poss_own_out", "poss_mid_to_their_third", "carry_speed",
                    "pushes_mid", "pushes_mid_forward", "short_touches_mid",
                    "depth_with_ball", "depth_without_ball", "fouls", "back_passes",
                    "kick_faults", "drop_balls")


def cmd_analyze(argv: List[str]) -> int:
    """A line of numbers per game log (for the team --team names), the mean, and a CSV."""
    p = argparse.ArgumentParser(prog="match.sh analyze")
    p.add_argument("paths", nargs="+", help="game logs (.rcg[.gz]) or match run directories")
    p.add_argument("--team", default="ss2d", help="whose numbers (default ss2d)")
    p.add_argument("--csv", help="also write the table here")
    p.add_argument("--shots", action="store_true", help="list every shot")
    p.add_argument("--goals", action="store_true",
                   help="list every goal against: where and how the scorers' spell began")
    a = p.parse_args(argv)
    by_angle = {who: {name: (0, 0) for name in analysis.SHOT_ANGLE_NAMES}
                for who in ("for", "against")}
    by_setup = {who: {name: (0, 0) for name in analysis.SHOT_SETUPS}
                for who in ("for", "against")}
    by_path = {who: {name: (0, 0) for name in analysis.SHOT_PATHS}
               for who in ("for", "against")}
    try:
        logs = analysis.game_logs(a.paths)
        rows = []
        for path in logs:
            game = analysis.read_game(path)
            side = analysis.side_of_team(game, a.team)
            row = analysis.summary(game, side)
            rows.append(row)
            print("%s (%s): " % (path, side) + " ".join(
                ("%s=%.3f" if isinstance(row[k], float) else "%s=%d") % (k, row[k])
                for k in ANALYSIS_COLUMNS))
            if a.shots:
                game_touches = analysis.touches(game)
                game_shots = analysis.shots(game, game_touches)
                setups = analysis.shot_setups(game_shots, game_touches)
                blockers = analysis.shot_blockers(game, game_shots)
                for s, setup, n_block in zip(game_shots, setups, blockers):
                    print("  shot %d %s%d from (%.1f, %.1f) %.2f m/cycle, y at the line %.1f, "
                          "%s, %d on its path: %s" % (s.cycle, s.side, s.unum, s.x, s.y, s.speed,
                                                       s.y_at_line, setup, n_block, s.outcome))
                for who, sd in (("for", side), ("against", analysis.other_side(side))):
                    for total, game_counts in (
                            (by_angle, analysis.shots_by_angle(game_shots, sd)),
                            (by_setup, analysis.shots_by_setup(game_shots, game_touches, sd,
                                                               setups)),
                            (by_path, analysis.shots_by_path(game_shots, blockers, sd))):
                        for name, (n, goals) in game_counts.items():
                            n0, g0 = total[who][name]
                            total[who][name] = (n0 + n, g0 + goals)
            if a.goals:
                for o in analysis.goal_origins(game, side):
                    how = ("after a restart" if o.how == "restart"
                           else "after our ball was lost (%s)" % o.how)
                    print("  goal against at %d: their spell from %d (%s%d at (%.1f, %.1f)), "
                          "%s, %s, %d cycles" % (o.goal_cycle, o.start.cycle, o.start.side,
                                                 o.start.unum, o.start.x, o.start.y, o.zone,
                                                 how, o.cycles))
    except analysis.LogError as e:
        _die(str(e))
    if a.shots:
        # Where the shots came from: the goal's opening angle seen from the shot, in degrees.
        for who in ("for", "against"):
            print("shots %s by the goal's opening angle: " % who + " ".join(
                "%s %d (%d goals)" % (name, n, goals)
                for name, (n, goals) in by_angle[who].items()))
        # How the shooter came by the ball (analysis.shot_setup()).
        for who in ("for", "against"):
            print("shots %s by how the shooter got the ball: " % who + ", ".join(
                "%s %d (%d goals)" % (name, n, goals)
                for name, (n, goals) in by_setup[who].items()))
        # Whether a defender stood on the shot's path (analysis.shot_blockers()).
        for who in ("for", "against"):
            print("shots %s by their path at the kick (a defender within %g m: blocked): " %
                  (who, analysis.PATH_BLOCK_WIDTH) + ", ".join(
                      "%s %d (%d goals)" % (name, n, goals)
                      for name, (n, goals) in by_path[who].items()))
    print("mean of %d: " % len(rows) + " ".join(
        "%s=%.3f" % (k, sum(r[k] for r in rows) / len(rows)) for k in ANALYSIS_COLUMNS))
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("log," + ",".join(ANALYSIS_COLUMNS) + "\n")
            for path, r in zip(logs, rows):
                f.write(path + "," + ",".join(str(r[k]) for k in ANALYSIS_COLUMNS) + "\n")
    return 0


def _game_and_logs_args(prog: str, level: str, argv: List[str]) -> argparse.Namespace:
    """rcg, logdir and --team: a game log and the players' debug logs of that game."""
    p = argparse.ArgumentParser(prog=prog)
    p.add_argument("rcg", help="the game log (.rcg[.gz])")
    p.add_argument("logdir", help="the players' debug logs of that game (TEAM-UNUM.log, "
                                  "written with --debug and the %s level)" % level)
    p.add_argument("--team", default="ss2d", help="whose logs (default ss2d)")
    return p.parse_args(argv)


def cmd_calibrate(argv: List[str]) -> int:
    """How often the players' "whose ball" estimate came true, by zone and lead."""
    a = _game_and_logs_args("match.sh calibrate", "world (4)", argv)
    try:
        game = analysis.read_game(a.rcg)
        side = analysis.side_of_team(game, a.team)
        judgments = []
        for path in analysis.debug_logs(a.logdir, a.team).values():
            judgments += analysis.read_judgments(path)
    except analysis.LogError as e:
        _die(str(e))
    if not judgments:
        _die("no intercept estimates in %s (debug logs at the world level are needed)" % a.logdir)
    table = analysis.calibration(game, side, judgments)
    print("lead = their fastest player's cycles to the ball minus ours; share = how often "
          "the next touch was ours")
    for zone in ("own", "mid", "opp"):
        leads = sorted(k[1] for k in table if k[0] == zone)
        print("%s third:" % zone)
        for lead in leads:
            ours, theirs = table[(zone, lead)]
            print("  lead %+3d  n %6d  ours %.2f" % (lead, ours + theirs, ours / (ours + theirs)))
    return 0


def cmd_plans(argv: List[str]) -> int:
    """The planner's decisions (players' debug logs) against what the game logs show."""
    p = argparse.ArgumentParser(prog="match.sh plans")
    p.add_argument("games", nargs="+", metavar="RCG LOGDIR",
                   help="pairs of a game log (.rcg[.gz]) and the players' debug logs of that "
                        "game (TEAM-UNUM.log, written with --debug and the action-chain "
                        "(1 << 20) level)")
    p.add_argument("--team", default="ss2d", help="whose logs (default ss2d)")
    a = p.parse_args(argv)
    if len(a.games) % 2:
        _die("plans takes pairs of a game log and its debug-log directory (%d paths given)"
             % len(a.games))
    found = []
    try:
        for rcg, logdir in zip(a.games[::2], a.games[1::2]):
            game = analysis.read_game(rcg)
            side = analysis.side_of_team(game, a.team)
            found += plans.plans(game, side, plans.team_logs(logdir, a.team))
    except analysis.LogError as e:
        _die(str(e))
    if not found:
        _die("no chain decisions in the logs of %s (the action-chain debug level is needed)"
             % " ".join(a.games[1::2]))
    print("\n".join(plans.report(found)))
    return 0


def cmd_decisions(argv: List[str]) -> int:
    """Two replays' debug logs of the same sessions, decision by decision."""
    p = argparse.ArgumentParser(prog="match.sh decisions")
    p.add_argument("logdir_a", help="debug logs (TEAM-UNUM.log) of the first replay")
    p.add_argument("logdir_b", help="debug logs of the second replay")
    p.add_argument("--team", default="ss2d", help="whose logs (default ss2d)")
    a = p.parse_args(argv)
    try:
        c = decisions.compare(a.logdir_a, a.logdir_b, a.team)
    except analysis.LogError as e:
        _die(str(e))
    if not c.pairs:
        _die("no decisions in the logs (the action and action-chain debug levels are needed)")
    print("\n".join(decisions.report(c)))
    return 0


def cmd_snapshot(argv: List[str]) -> int:
    """The field at chosen cycles of a game log, as a PNG."""
    p = argparse.ArgumentParser(prog="match.sh snapshot")
    p.add_argument("rcg")
    p.add_argument("out", help="PNG to write")
    p.add_argument("cycles", nargs="+", type=int)
    a = p.parse_args(argv)
    try:
        analysis.snapshot(analysis.read_game(a.rcg), a.cycles, a.out)
    except analysis.LogError as e:
        _die(str(e))
    print("wrote %s" % a.out)
    return 0


def main(argv: Optional[List[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "analyze":
        return cmd_analyze(argv[1:])
    if argv and argv[0] == "snapshot":
        return cmd_snapshot(argv[1:])
    if argv and argv[0] == "calibrate":
        return cmd_calibrate(argv[1:])
    if argv and argv[0] == "plans":
        return cmd_plans(argv[1:])
    if argv and argv[0] == "decisions":
        return cmd_decisions(argv[1:])
    if argv and argv[0] == "game":
        return cmd_game(argv[1:])
    if argv and argv[0] == "report":
        return cmd_report(argv[1:])
    a = build_parser().parse_args(argv)
    if a.help:
        print(usage())
        return 0
    if not a.opponent or a.games is None:
        _die("--opponent START_SCRIPT and --games N are required (see --help)")
    if a.games < 1:
        _die("--games must be at least 1")
    if a.jobs < 1:
        _die("-j must be at least 1")
    for label, path in (("opponent", a.opponent), ("team", a.team_script)):
        if not os.path.isfile(path):
            _die("%s start script %r not found" % (label, path))
    if a.sshloginfile and not os.path.isfile(a.sshloginfile):
        _die("sshloginfile %r not found" % a.sshloginfile)
    if not re.fullmatch(r"[-_a-zA-Z0-9]{1,15}", a.team_name):
        _die("bad team name %r" % a.team_name)
    if a.opponent_name is None:
        a.opponent_name = team_name_for(a.opponent, a.team_script, a.team_name)
    if not re.fullmatch(r"[-_a-zA-Z0-9]{1,15}", a.opponent_name) or \
            a.opponent_name == a.team_name:
        _die("bad opponent name %r (1-15 of [-_a-zA-Z0-9], not %r)" %
             (a.opponent_name, a.team_name))
    for opt in a.server_opt:
        if not re.fullmatch(r"[A-Za-z_]+::[A-Za-z_0-9]+=\S*", opt):
            _die("server option %r is not of the form module::name=value" % opt)
    server = find_server(a.server)
    out = os.path.abspath(a.out or os.path.join(
        "match-out", time.strftime("%Y%m%d-%H%M%S")))
    os.makedirs(out, exist_ok=True)
    token = "match-%s" % uuid.uuid4().hex[:12]
    template = template_spec(a, server, out, token)
    with open(os.path.join(out, "match.json"), "w") as f:
        json.dump({"argv": argv, "spec": json.loads(template.to_json())}, f, indent=1)
        f.write("\n")
    print("match: %s (%s) vs %s (%s), %d game(s), -j %d, out %s" % (
        a.team_name, a.team_script, a.opponent_name, a.opponent, a.games, a.jobs, out),
        flush=True)
    stop = Stop()
    stop.install()
    try:
        if a.sshloginfile:
            rows = run_parallel(a, template, out, stop)
        else:
            rows = run_local(a, template, out, stop)
    finally:
        # Anything still carrying this run's token on this host is stopped by pid.
        left = sweep(token, prefix=True)
        if left:
            print("match: stopped %d leftover process(es)" % len(left), file=sys.stderr)
    if rows:
        finish(rows, out, a.no_plot, "%s vs %s" % (a.team_name, a.opponent_name))
    else:
        print("match: no game finished", file=sys.stderr)
    if stop.event.is_set():
        return 130
    return 0 if rows else 1
