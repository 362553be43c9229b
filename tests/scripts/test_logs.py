"""Result parsing on game logs recorded here (see data/README.md for how they were made)."""

import gzip
import os
import tempfile
import unittest

from match import logs
from match.result import outcome

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def fixture(name):
    return os.path.join(DATA, name)


def parsed(name):
    glog = logs.parse_rcg(fixture(name + ".rcg.gz"))
    ref = logs.parse_rcl(fixture(name + ".rcl.gz"))
    return glog, ref


class RecordedGames(unittest.TestCase):
    def test_full_time_with_goals(self):
        glog, ref = parsed("goals_l_2-1")
        self.assertEqual(glog.version, "ULG6")
        self.assertEqual((glog.team_l, glog.team_r), ("ss2d", "OPP"))
        self.assertEqual((glog.score_l, glog.score_r), (2, 1))
        self.assertIsNone(glog.pen_score_l)
        self.assertTrue(glog.complete)
        self.assertEqual(glog.last_cycle, 60)  # half_time=3: two 30-cycle halves
        self.assertEqual(glog.normal_time_cycles(), 60)
        self.assertIn((7, "goal_l"), glog.playmodes)
        self.assertIn((37, "goal_r"), glog.playmodes)
        o = outcome(glog, ref, "l")
        self.assertEqual((o.our_score, o.their_score, o.result, o.end_reason),
                         (2, 1, "W", "full_time"))
        self.assertEqual((o.our_name, o.their_name, o.cycles), ("ss2d", "OPP", 60))
        # The same game seen from the other side is a loss.
        o = outcome(glog, ref, "r")
        self.assertEqual((o.our_score, o.their_score, o.result), (1, 2, "L"))

    def test_extra_time_on_the_right(self):
        glog, ref = parsed("extra_r_2-1")
        self.assertEqual((glog.team_l, glog.team_r), ("OPP", "ss2d"))
        self.assertEqual((glog.score_l, glog.score_r), (1, 2))
        self.assertEqual(glog.last_cycle, 80)  # 2 x 20 normal + 2 x 20 extra
        self.assertTrue(ref.has("time_extended"))
        o = outcome(glog, ref, "r")
        self.assertEqual((o.our_score, o.their_score, o.result, o.end_reason),
                         (2, 1, "W", "extra_time"))
        # Without the text log the server_param record still tells normal time (40 cycles).
        self.assertEqual(glog.normal_time_cycles(), 40)
        self.assertEqual(outcome(glog, None, "r").end_reason, "extra_time")

    def test_penalty_shoot_out_decided_by_coin_toss(self):
        glog, ref = parsed("pens_cointoss_l")
        self.assertEqual((glog.score_l, glog.score_r), (0, 0))
        # (team 474 ss2d OPP 0 0 0 3 0 2): nobody scored; left missed 3, right 2.
        self.assertEqual((glog.pen_score_l, glog.pen_miss_l, glog.pen_score_r, glog.pen_miss_r),
                         (0, 3, 0, 2))
        self.assertEqual(ref.penalty_winner(), "l")
        self.assertEqual(ref.end_cycle(), 474)
        o = outcome(glog, ref, "l")
        self.assertEqual((o.result, o.end_reason, o.pen_our, o.pen_their),
                         ("W", "penalties", 0, 0))
        self.assertEqual(outcome(glog, ref, "r").result, "L")
        # Without the referee's word a level shoot-out is a draw.
        self.assertEqual(outcome(glog, None, "l").result, "D")
        self.assertEqual(outcome(glog, None, "l").end_reason, "penalties")

    def test_json_game_log(self):
        glog, ref = parsed("json_l_2-0")
        self.assertEqual(glog.version, "json")
        self.assertEqual((glog.team_l, glog.team_r, glog.score_l, glog.score_r),
                         ("ss2d", "OPP", 2, 0))
        self.assertTrue(glog.complete)
        self.assertEqual(glog.last_cycle, 40)
        self.assertEqual(outcome(glog, ref, "l").result, "W")

    def test_real_team_game(self):
        glog, ref = parsed("real_l_0-0")
        self.assertEqual((glog.team_l, glog.team_r, glog.score_l, glog.score_r),
                         ("ss2d", "OPP", 0, 0))
        self.assertTrue(glog.complete)
        o = outcome(glog, ref, "l")
        self.assertEqual((o.result, o.end_reason), ("D", "full_time"))
        # All 22 players and both coaches talked to the server until the end.
        self.assertEqual(len([k for k in ref.last_recv if not k.endswith("Coach")]), 22)
        self.assertEqual(ref.silent_clients("ss2d", 40 - 5), [])
        self.assertEqual(ref.silent_clients("OPP", 40 - 5), [])

    def test_crashed_team_falls_silent(self):
        glog, ref = parsed("crash_theirs_l")
        self.assertEqual((glog.score_l, glog.score_r), (1, 0))
        silent = ref.silent_clients("OPP", ref.end_cycle() - 5)
        self.assertEqual(len(silent), 11)  # the whole fake team died at cycle 25
        self.assertTrue(all(c == 24 for _, c in silent))
        self.assertEqual(ref.silent_clients("ss2d", ref.end_cycle() - 5), [])


class DamagedLogs(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text, compress=False):
        path = os.path.join(self.tmp.name, name)
        opener = gzip.open if compress else open
        with opener(path, "wt") as f:
            f.write(text)
        return path

    def test_truncated_log_is_incomplete(self):
        with gzip.open(fixture("goals_l_2-1.rcg.gz"), "rt") as f:
            lines = f.readlines()
        # Cut after the second goal, in the middle of a line, as a killed server leaves it.
        cut = next(i for i, l in enumerate(lines) if l.startswith("(team 22 "))
        text = "".join(lines[:cut + 5]) + lines[cut + 5][:17]
        glog = logs.parse_rcg(self.write("cut.rcg", text))
        self.assertFalse(glog.complete)
        self.assertEqual((glog.score_l, glog.score_r), (2, 0))
        self.assertEqual(outcome(glog, None, "l").end_reason, "incomplete")

    def test_hand_written_shoot_out(self):
        # (team T L R SL SR PSL PML PSR PMR): 1-1, shoot-out 4 scored 1 missed vs 3 and 2.
        path = self.write("p.rcg", "ULG6\n(playmode 6100 penalty_score_l)\n"
                          "(team 6100 A B 1 1 4 1 3 2)\n(playmode 6101 time_over)\n")
        glog = logs.parse_rcg(path)
        self.assertEqual((glog.pen_score_l, glog.pen_miss_l, glog.pen_score_r, glog.pen_miss_r),
                         (4, 1, 3, 2))
        self.assertEqual(outcome(glog, None, "l").result, "W")
        self.assertEqual(outcome(glog, None, "r").result, "L")
        self.assertEqual((outcome(glog, None, "r").pen_our, outcome(glog, None, "r").pen_their),
                         (3, 4))

    def test_team_that_never_connected_is_null(self):
        path = self.write("n.rcg", "ULG6\n(playmode 1 kick_off_l)\n(team 1 ss2d null 0 0)\n",
                          compress=True)
        glog = logs.parse_rcg(path)
        self.assertEqual((glog.team_l, glog.team_r), ("ss2d", None))

    def test_not_a_game_log(self):
        with self.assertRaises(logs.LogError):
            logs.parse_rcg(self.write("x.rcg", "hello\n(team 1 a b 0 0)\n"))
        with self.assertRaises(logs.LogError):
            logs.parse_rcg(self.write("e.rcg", ""))
        with self.assertRaises(logs.LogError):
            logs.parse_rcg(os.path.join(self.tmp.name, "missing.rcg"))
        with self.assertRaises(logs.LogError):
            logs.parse_rcg(self.write("bad.rcg", "ULG6\n(team 1 a b x 0)\n"))
        with self.assertRaises(logs.LogError):
            logs.parse_rcg(self.write("empty.rcg", "ULG6\n(show 1 ((b) 0 0 0 0))\n"))
        with self.assertRaises(logs.LogError):
            logs.parse_rcl(os.path.join(self.tmp.name, "missing.rcl"))

    def test_find_logs(self):
        self.write("game.rcg.gz", "", compress=True)
        self.write("game.rcl", "")
        rcg, rcl = logs.find_logs(self.tmp.name)
        self.assertEqual(os.path.basename(rcg), "game.rcg.gz")
        self.assertEqual(os.path.basename(rcl), "game.rcl")
        self.assertEqual(logs.find_logs(os.path.join(self.tmp.name, "nope")), (None, None))

    def test_bad_side(self):
        glog, ref = parsed("goals_l_2-1")
        with self.assertRaises(ValueError):
            outcome(glog, ref, "left")


if __name__ == "__main__":
    unittest.main()
