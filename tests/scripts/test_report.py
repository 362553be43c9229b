"""Server console output recorded here, and the report: table, CSV, PNG."""

import csv
import os
import tempfile
import unittest

from match import report
from match.serverout import ServerWatcher, parse_server_output

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def read(name):
    with open(os.path.join(DATA, name)) as f:
        return f.read()


class ServerOutput(unittest.TestCase):
    def test_normal_game(self):
        st = parse_server_output(read("real_l_0-0.server.out"))
        self.assertTrue(st.ready)
        self.assertEqual(st.team_order, ["ss2d", "OPP"])  # ss2d connected first: left
        self.assertTrue(st.kicked_off)
        self.assertTrue(st.game_over)
        self.assertEqual(st.sim_seed, 1797166213)
        self.assertEqual(st.hetero_seed, 1797166213)
        self.assertEqual(st.coaches, set())  # both coaches left after the game
        # All 22 players left, but only after "Waiting after end of match".
        self.assertEqual(st.early_departures, [])
        self.assertEqual(st.count("ss2d"), 0)
        self.assertEqual(st.missed_cycles, 0)

    def test_crashed_team(self):
        st = parse_server_output(read("crash_theirs_l.server.out"))
        self.assertEqual(st.team_order, ["ss2d", "OPP"])
        self.assertEqual(st.missed_cycles, 1)
        self.assertGreater(len(st.early_departures), 0)
        self.assertEqual({t for t, _, _ in st.early_departures}, {"OPP"})
        self.assertIn("A player disconnected : (OPP", st.first_departure_of("OPP"))
        self.assertIsNone(st.first_departure_of("ss2d"))
        self.assertTrue(st.game_over)  # ss2d left only after the end

    def test_lines_split_across_reads(self):
        w = ServerWatcher()
        w.feed("A new (v19) player (abc 1) conn")
        self.assertEqual(w.state.count("abc"), 0)
        w.feed("ected.\nA new (v19) player (abc 2) connected.\n")
        self.assertEqual(w.state.count("abc"), 2)
        w.feed("Waiting too long for clients! Exiting\n")
        self.assertTrue(w.state.gave_up_on_clients)

    def test_bad_server_option_is_an_error(self):
        st = parse_server_output(
            "cmd line args: 1: error: while parsing \"server::nope\"\n"
            "cmd line args: 1: error: 'server' has no parameter called 'nope'\n")
        self.assertFalse(st.ready)
        self.assertEqual(len(st.errors), 2)


ROWS = [
    {"game": 2, "our_side": "r", "our_score": 0, "their_score": 0, "pen_our": 3,
     "pen_their": 2, "result": "W", "end_reason": "penalties", "wall_seconds": 80.5,
     "out_dir": "/x/game-002", "reason": ""},
    {"game": 1, "our_side": "l", "our_score": 2, "their_score": 1, "pen_our": None,
     "pen_their": None, "result": "W", "end_reason": "full_time", "wall_seconds": 75.0,
     "out_dir": "/x/game-001", "reason": ""},
    {"game": 3, "our_side": "l", "our_score": None, "their_score": None, "pen_our": None,
     "pen_their": None, "result": "failed", "end_reason": "theirs_crashed",
     "wall_seconds": 12.0, "out_dir": "/x/game-003", "reason": "theirs script exited rc=1"},
]


class Report(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def test_csv_columns_and_round_trip(self):
        path = os.path.join(self.tmp.name, "s.csv")
        report.write_csv(ROWS, path)
        with open(path, newline="") as f:
            header = next(csv.reader(f))
        self.assertEqual(header[:10], ["game", "our_side", "our_score", "their_score", "pen_our",
                                       "pen_their", "result", "end_reason", "wall_seconds",
                                       "out_dir"])
        back = report.read_csv(path)
        self.assertEqual([r["game"] for r in back], [1, 2, 3])  # sorted by game
        self.assertEqual((back[1]["pen_our"], back[1]["pen_their"]), (3, 2))
        self.assertIsNone(back[2]["our_score"])
        self.assertEqual(back[2]["reason"], "theirs script exited rc=1")

    def test_report_text(self):
        text = report.full_report(ROWS)
        lines = text.splitlines()
        self.assertTrue(lines[1].startswith("1 "))  # games in order
        self.assertIn("0-0    3-2", lines[2])
        self.assertIn("failed games: theirs_crashed x1", text)
        # 2 wins of 2: Wilson [0.342, 1]; goals for 2, 0: mean 1, s.e. 1.
        self.assertEqual(lines[-1], "games=3 wins=2 draws=0 losses=0 "
                         "win_rate=1.000[0.342,1.000] goals_for=1.00+-1.00 "
                         "goals_against=0.50+-0.50 failed=1")

    def test_plot_is_a_png(self):
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            self.skipTest("python3-matplotlib is not installed")
        path = os.path.join(self.tmp.name, "s.png")
        self.assertIsNone(report.write_plot(ROWS, path, "t"))
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertGreater(os.path.getsize(path), 5000)


if __name__ == "__main__":
    unittest.main()
