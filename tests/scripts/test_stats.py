"""Statistics on hand-worked cases (z = 1.959964, z^2 = 3.841459)."""

import unittest

from match.stats import mean_and_sem, summarize, summary_line, wilson_interval


class Wilson(unittest.TestCase):
    def test_half_of_ten(self):
        # centre = 0.5; half = z*sqrt(0.025 + z^2/400)/(1 + z^2/10) = 0.364593/1.384146
        lo, hi = wilson_interval(5, 10)
        self.assertAlmostEqual(lo, 0.236593, places=5)
        self.assertAlmostEqual(hi, 0.763407, places=5)

    def test_none_of_ten(self):
        # p = 0: centre = half = (z^2/20)/(1 + z^2/10) = 0.192073/1.384146
        lo, hi = wilson_interval(0, 10)
        self.assertEqual(lo, 0.0)
        self.assertAlmostEqual(hi, 0.277535, places=5)

    def test_all_of_ten_mirrors_none(self):
        lo, hi = wilson_interval(10, 10)
        self.assertAlmostEqual(lo, 1 - 0.277535, places=5)
        self.assertEqual(hi, 1.0)

    def test_one_of_one(self):
        # centre = (1 + z^2/2)/(1 + z^2) = 0.603275; half = z*sqrt(z^2/4)/(1 + z^2) = 0.396724
        lo, hi = wilson_interval(1, 1)
        self.assertAlmostEqual(lo, 0.206551, places=5)
        self.assertAlmostEqual(hi, 1.0, places=9)

    def test_no_games_and_bad_input(self):
        self.assertIsNone(wilson_interval(0, 0))
        with self.assertRaises(ValueError):
            wilson_interval(3, 2)
        with self.assertRaises(ValueError):
            wilson_interval(-1, 2)


class MeanSem(unittest.TestCase):
    def test_four_values(self):
        # mean 2.5; sample variance (2.25 + 0.25 + 0.25 + 2.25)/3 = 5/3; s.e. sqrt(5/3)/2
        m, se = mean_and_sem([1, 2, 3, 4])
        self.assertAlmostEqual(m, 2.5)
        self.assertAlmostEqual(se, 0.645497, places=6)

    def test_constant_values_have_no_spread(self):
        self.assertEqual(mean_and_sem([2, 2, 2]), (2.0, 0.0))

    def test_too_few(self):
        self.assertEqual(mean_and_sem([3]), (3.0, None))
        self.assertEqual(mean_and_sem([]), (None, None))


class Summary(unittest.TestCase):
    ROWS = [
        {"result": "W", "our_score": 2, "their_score": 0},
        {"result": "W", "our_score": 3, "their_score": 1},
        {"result": "D", "our_score": 1, "their_score": 1},
        {"result": "L", "our_score": 0, "their_score": 2},
        {"result": "failed", "our_score": 5, "their_score": 0},  # never counted
    ]

    def test_counts_and_rates(self):
        s = summarize(self.ROWS)
        self.assertEqual((s.games, s.wins, s.draws, s.losses, s.failed, s.played),
                         (5, 2, 1, 1, 1, 4))
        self.assertAlmostEqual(s.win_rate, 0.5)
        # Wilson for 2 of 4: half = z*sqrt(1/16 + z^2/64)/(1 + z^2/4) = 0.686053/1.960365
        self.assertAlmostEqual(s.win_ci[0], 0.150038, places=5)
        self.assertAlmostEqual(s.win_ci[1], 0.849962, places=5)
        # Goals for 2,3,1,0: mean 1.5, s.e. sqrt(5/3)/2; against 0,1,1,2: 1.0, sqrt(2/3)/2.
        self.assertAlmostEqual(s.goals_for, 1.5)
        self.assertAlmostEqual(s.goals_for_sem, 0.645497, places=6)
        self.assertAlmostEqual(s.goals_against, 1.0)
        self.assertAlmostEqual(s.goals_against_sem, 0.408248, places=6)

    def test_last_line(self):
        self.assertEqual(summary_line(summarize(self.ROWS)),
                         "games=5 wins=2 draws=1 losses=1 win_rate=0.500[0.150,0.850] "
                         "goals_for=1.50+-0.65 goals_against=1.00+-0.41 failed=1")

    def test_all_failed(self):
        s = summarize([{"result": "failed", "our_score": None, "their_score": None}])
        self.assertIsNone(s.win_rate)
        self.assertEqual(summary_line(s),
                         "games=1 wins=0 draws=0 losses=0 win_rate=nan[nan,nan] "
                         "goals_for=nan+-nan goals_against=nan+-nan failed=1")


if __name__ == "__main__":
    unittest.main()
