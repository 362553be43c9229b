"""Two replays' decisions compared cycle by cycle (scripts/match/decisions.py), on hand-written
debug logs whose differences are known."""

import os
import tempfile
import unittest

from match import decisions
from match.logs import LogError


def log(lines):
    return "\n".join(lines) + "\n"


# Player 7: at x -30 (own third) cycles 1-3, then at 0 (midfield) cycles 4-6.
A7 = log([
    "1,0 4 M self -30.0 5.0 body 0 ball -29.5 5.0",
    "1,0 1048576 M chain pass to 9 value 1.0 nodes 3",
    "2,0 4 M self -30.0 5.0 body 0 ball -29.5 5.0",
    "2,0 1048576 M chain dribble to 7 value 1.0 nodes 3",
    "3,0 4 M self -30.0 5.0 body 0 ball -20.0 5.0",
    "3,0 8 M position -28.0 3.0 power 40",
    "4,0 4 M self 0.0 0.0 body 0 ball 10.0 0.0",
    "4,0 8 M unmark margin 3",
    "4,0 8 M position 2.0 0.0 power 40",
    "5,0 4 M self 0.0 0.0 body 0 ball 10.0 0.0",
    "5,0 8 M mark 3.0 1.0 power 60",
    "6,0 4 M self 0.0 0.0 body 0 ball 0.5 0.0",
    "6,0 1048576 M chain hold to 7 value 1.0 nodes 3",
])
B7 = log([
    "1,0 4 M self -30.0 5.0 body 0 ball -29.5 5.0",
    "1,0 1048576 M chain pass to 9 value 1.0 nodes 3",
    "2,0 4 M self -30.0 5.0 body 0 ball -29.5 5.0",
    "2,0 1048576 M chain clear to 0 value 1.0 nodes 3",
    "3,0 4 M self -30.0 5.0 body 0 ball -20.0 5.0",
    "3,0 8 M position -28.0 3.0 power 40",
    "4,0 4 M self 0.0 0.0 body 0 ball 10.0 0.0",
    "4,0 8 M mark 2.0 0.0 power 40",
    "5,0 4 M self 0.0 0.0 body 0 ball 10.0 0.0",
    "5,0 8 M mark 3.0 1.0 power 60",
    "6,0 4 M self 0.0 0.0 body 0 ball 0.5 0.0",
    "6,0 8 M position 1.0 0.0 power 40",
])


class DecisionsTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.a = os.path.join(self.tmp.name, "a")
        self.b = os.path.join(self.tmp.name, "b")
        for d, text in ((self.a, A7), (self.b, B7)):
            os.makedirs(d)
            with open(os.path.join(d, "ss2d-7.log"), "w") as f:
                f.write(text)

    def tearDown(self):
        self.tmp.cleanup()

    def test_reads_the_decision_of_each_cycle(self):
        d = decisions.read(os.path.join(self.a, "ss2d-7.log"))
        self.assertEqual(sorted(d), [1, 2, 3, 4, 5, 6])
        self.assertEqual((d[1].with_ball, d[1].kind, d[1].x), (True, "pass", -30.0))
        # "unmark" annotates the position decision that follows it.
        self.assertEqual((d[4].with_ball, d[4].kind), (False, "position"))
        self.assertEqual(decisions.zone(d[4].x), "mid")

    def test_compares_by_third_with_and_without_the_ball(self):
        c = decisions.compare(self.a, self.b, "ss2d")
        self.assertEqual(c.players, 1)
        self.assertEqual(c.pairs[(True, "own")], {("pass", "pass"): 1, ("dribble", "clear"): 1})
        self.assertEqual(c.pairs[(False, "own")], {("position", "position"): 1})
        self.assertEqual(c.pairs[(False, "mid")],
                         {("position", "mark"): 1, ("mark", "mark"): 1})
        # Cycle 6: A planned with the ball, B did not.
        self.assertEqual((c.only_a, c.only_b), (1, 0))
        text = "\n".join(decisions.report(c))
        self.assertIn("own      2 cycles, same 0.500", text)
        self.assertIn("dribble        -> clear          1", text)

    def test_logs_of_different_players_are_an_error(self):
        os.rename(os.path.join(self.b, "ss2d-7.log"), os.path.join(self.b, "ss2d-8.log"))
        with self.assertRaises(LogError):
            decisions.compare(self.a, self.b, "ss2d")


if __name__ == "__main__":
    unittest.main()
