"""The runner against a real rcssserver with the fake team (fake_team.py): normal games,
opponents that crash or never connect, signals, and GNU parallel with ':' as the only login.

Needs rcssserver: --server is taken from $RCSSSERVER or PATH (and $RCSSSERVER_LIBRARY_PATH for a
server run from its build tree); the tests are skipped without one. Games are 20-40 cycles.
"""

import csv
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from match.procs import pids_with_token

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
MATCH = os.path.join(REPO, "scripts", "match.sh")
FAKE = os.path.join(HERE, "fake_team.sh")
SERVER = os.environ.get("RCSSSERVER") or shutil.which("rcssserver")
SHORT = ["--server-opt", "server::half_time=1", "--server-opt", "server::nr_extra_halfs=0",
         "--server-opt", "server::penalty_shoot_outs=false"]
# Each test class uses its own ports, away from the runner's default 16000.
_port = [26000 + 100 * (os.getpid() % 50)]


def next_port():
    _port[0] += 30
    return _port[0]


def fake_args(mode, extra=""):
    return "-h {host} -p {port} -t {team} --mode %s %s" % (mode, extra)


@unittest.skipUnless(SERVER and os.access(SERVER, os.X_OK),
                     "no rcssserver (set RCSSSERVER or put it on PATH)")
class Faults(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="match-test-")
        self.out = os.path.join(self.tmp.name, "out")

    def tearDown(self):
        self.tmp.cleanup()

    def argv(self, opponent_mode, games, *extra, ours_mode="play", ours_extra="",
             opp_extra=""):
        return [MATCH, "--server", SERVER, "--team-script", FAKE,
                "--team-args", fake_args(ours_mode, ours_extra),
                "--opponent", FAKE, "--opponent-args", fake_args(opponent_mode, opp_extra),
                "--games", str(games), "--out", self.out, "--base-port", str(next_port()),
                "--connect-timeout", "5"] + SHORT + list(extra)

    def run_match(self, argv, timeout=240):
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           timeout=timeout, stdin=subprocess.DEVNULL)
        return p.returncode, p.stdout

    def rows(self):
        with open(os.path.join(self.out, "summary.csv"), newline="") as f:
            return list(csv.DictReader(f))

    def assert_nothing_left(self):
        with open(os.path.join(self.out, "match.json")) as f:
            token = json.load(f)["spec"]["token"]
        deadline = time.monotonic() + 5
        while pids_with_token(token, prefix=True) and time.monotonic() < deadline:
            time.sleep(0.2)
        self.assertEqual(pids_with_token(token, prefix=True), [])

    def assert_game_dir(self, n):
        d = os.path.join(self.out, "game-%03d" % n)
        for name in ("server.out", "ours.out", "theirs.out", "game.rcg", "game.rcl",
                     "result.json"):
            self.assertTrue(os.path.isfile(os.path.join(d, name)), name)

    def test_normal_games_alternate_sides(self):
        rc, out = self.run_match(self.argv("play", 2, "--seed", "7",
                                           "--server-opt", "server::coach_w_referee=true",
                                           ours_extra="--goals f@5"))
        self.assertEqual(rc, 0, out)
        rows = self.rows()
        self.assertEqual([r["our_side"] for r in rows], ["l", "r"])
        for r in rows:
            self.assertEqual((r["our_score"], r["their_score"], r["result"], r["end_reason"]),
                             ("1", "0", "W", "full_time"), r)
            self.assertEqual(r["cycles"], "20")
        # --seed S gives game k player::random_seed S+k-1.
        self.assertEqual([r["hetero_seed"] for r in rows], ["7", "8"])
        self.assertEqual(out.strip().splitlines()[-1],
                         "games=2 wins=2 draws=0 losses=0 win_rate=1.000[0.342,1.000] "
                         "goals_for=1.00+-0.00 goals_against=0.00+-0.00 failed=0")
        for n in (1, 2):
            self.assert_game_dir(n)
        try:
            import matplotlib  # noqa: F401
            self.assertTrue(os.path.isfile(os.path.join(self.out, "summary.png")))
        except ImportError:
            pass
        # `report` rebuilds the same summary from the game directories.
        p = subprocess.run([MATCH, "report", self.out, "--no-plot"], stdout=subprocess.PIPE,
                           text=True, timeout=60)
        self.assertEqual(p.stdout.strip().splitlines()[-1], out.strip().splitlines()[-1])
        self.assert_nothing_left()

    def test_opponent_that_exits_at_once(self):
        rc, out = self.run_match(self.argv("exit", 2))
        self.assertEqual(rc, 0, out)
        rows = self.rows()
        self.assertEqual(len(rows), 2)  # the second game was played after the first failed
        for r in rows:
            self.assertEqual((r["result"], r["end_reason"]), ("failed", "theirs_no_connect"))
            self.assertIn("rc=3", r["reason"])
            self.assertEqual(r["our_score"], "")
        self.assertTrue(out.strip().endswith("failed=2"), out)
        self.assert_nothing_left()

    def test_opponent_with_one_player_then_dies(self):
        rc, out = self.run_match(self.argv("one", 1))
        self.assertEqual(rc, 0, out)
        r = self.rows()[0]
        self.assertEqual((r["result"], r["end_reason"]), ("failed", "theirs_no_connect"))
        self.assertIn("1/11 players", r["reason"])
        self.assert_nothing_left()

    def test_opponent_crashes_during_the_game(self):
        rc, out = self.run_match(self.argv("crash", 2, "--server-opt", "server::half_time=2",
                                           opp_extra="--cycles 12"))
        self.assertEqual(rc, 0, out)
        rows = self.rows()
        self.assertEqual(len(rows), 2)
        for r in rows:
            self.assertEqual((r["result"], r["end_reason"]), ("failed", "theirs_crashed"), r)
            self.assertEqual(r["our_score"], "0")  # the partial score is kept
        for n in (1, 2):
            self.assert_game_dir(n)
            with open(os.path.join(self.out, "game-%03d" % n, "result.json")) as f:
                self.assertEqual(json.load(f)["theirs_rc"], 1)
        self.assert_nothing_left()

    def test_silent_opponent_and_its_escaped_child_are_stopped(self):
        rc, out = self.run_match(self.argv("silent", 1, "--connect-timeout", "3"))
        self.assertEqual(rc, 0, out)
        r = self.rows()[0]
        self.assertEqual((r["result"], r["end_reason"]), ("failed", "theirs_no_connect"))
        self.assertIn("0/11 players in 3 s", r["reason"])
        # fake_team's setsid'ed child is out of the process group: the token sweep got it.
        self.assert_nothing_left()

    def test_our_team_failing_is_ours(self):
        rc, out = self.run_match(self.argv("play", 1, ours_mode="exit"))
        self.assertEqual(rc, 0, out)
        self.assertEqual(self.rows()[0]["end_reason"], "ours_no_connect")
        self.assert_nothing_left()

    def test_bad_server_option(self):
        rc, out = self.run_match(self.argv("play", 1, "--server-opt", "server::no_such=1"))
        self.assertEqual(rc, 0, out)
        r = self.rows()[0]
        self.assertEqual((r["result"], r["end_reason"]), ("failed", "server_failed"))
        self.assertIn("no_such", r["reason"])
        self.assert_nothing_left()

    def _interrupt(self, sig):
        # A long game (the opponent never connects within 60 s): stop the runner mid-way.
        argv = self.argv("silent", 3, "--connect-timeout", "60")
        p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                             stdin=subprocess.DEVNULL)
        theirs = os.path.join(self.out, "game-001", "theirs.out")
        deadline = time.monotonic() + 30
        while not (os.path.isfile(theirs) and os.path.getsize(theirs) > 0):
            self.assertLess(time.monotonic(), deadline, "the game did not start")
            time.sleep(0.2)
        t0 = time.monotonic()
        p.send_signal(sig)
        out, _ = p.communicate(timeout=60)
        self.assertLess(time.monotonic() - t0, 30)
        self.assertEqual(p.returncode, 130, out)
        r = self.rows()
        self.assertEqual(len(r), 1)  # no further game was started
        self.assertEqual(r[0]["end_reason"], "interrupted")
        self.assert_nothing_left()

    def test_sigterm_stops_everything(self):
        self._interrupt(signal.SIGTERM)

    def test_ctrl_c_stops_everything(self):
        self._interrupt(signal.SIGINT)

    @unittest.skipUnless(shutil.which("parallel"), "GNU parallel is not installed")
    def test_gnu_parallel_with_local_login(self):
        logins = os.path.join(self.tmp.name, "logins")
        with open(logins, "w") as f:
            f.write(":\n")
        rc, out = self.run_match(self.argv("play", 3, "-j", "2", "--sshloginfile", logins,
                                           "--server-opt", "server::coach_w_referee=true",
                                           ours_extra="--goals a@5"))
        self.assertEqual(rc, 0, out)
        rows = self.rows()
        self.assertEqual([r["game"] for r in rows], ["1", "2", "3"])
        self.assertEqual([r["our_side"] for r in rows], ["l", "r", "l"])
        for r in rows:
            self.assertEqual((r["our_score"], r["their_score"], r["result"]), ("0", "1", "L"))
            self.assertEqual(r["out_dir"], os.path.join(self.out, "game-%03d" % int(r["game"])))
        self.assertTrue(os.path.isfile(os.path.join(self.out, "parallel.joblog")))
        self.assert_nothing_left()


@unittest.skipUnless(SERVER and os.access(SERVER, os.X_OK), "no rcssserver")
class RealTeam(unittest.TestCase):
    """One short game of our own team (start.sh) against the crashing fake, when built."""

    BIN = os.environ.get("SS2D_BIN_DIR", os.path.join(REPO, "build", "bin"))

    def test_real_team_against_crashing_opponent(self):
        if not os.access(os.path.join(self.BIN, "sample_player"), os.X_OK):
            self.skipTest("no team binaries in %s (set SS2D_BIN_DIR)" % self.BIN)
        with tempfile.TemporaryDirectory(prefix="match-test-") as tmp:
            out = os.path.join(tmp, "out")
            env = dict(os.environ, SS2D_BIN_DIR=self.BIN)
            p = subprocess.run(
                [MATCH, "--server", SERVER, "--opponent", FAKE,
                 "--opponent-args", fake_args("crash", "--cycles 15"), "--games", "1",
                 "--out", out, "--base-port", str(next_port()), "--no-plot",
                 "--server-opt", "server::half_time=2"] + SHORT[2:],
                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                timeout=240)
            self.assertEqual(p.returncode, 0, p.stdout)
            with open(os.path.join(out, "game-001", "result.json")) as f:
                r = json.load(f)
            self.assertEqual((r["result"], r["end_reason"]), ("failed", "theirs_crashed"), r)
            self.assertEqual(r["our_name"], "ss2d")
            with open(os.path.join(out, "match.json")) as f:
                token = json.load(f)["spec"]["token"]
            self.assertEqual(pids_with_token(token, prefix=True), [])


if __name__ == "__main__":
    unittest.main()
