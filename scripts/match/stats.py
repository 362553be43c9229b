"""Statistics over a series of games: W/D/L, win rate with a Wilson interval, goal means."""

import math
from dataclasses import dataclass
from typing import Iterable, Optional, Sequence, Tuple

# Two-sided 95% normal quantile.
Z95 = 1.959963984540054


def wilson_interval(wins: int, n: int, z: float = Z95) -> Optional[Tuple[float, float]]:
    """Wilson score interval for a binomial proportion; None when n == 0."""
    if n < 0 or wins < 0 or wins > n:
        raise ValueError("need 0 <= wins <= n, got wins=%d n=%d" % (wins, n))
    if n == 0:
        return None
    p = wins / n
    z2 = z * z
    denom = 1.0 + z2 / n
    centre = (p + z2 / (2.0 * n)) / denom
    half = z * math.sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denom
    # 0/n and n/n reach exactly 0 and 1 in exact arithmetic; do not let rounding move them.
    lo = 0.0 if wins == 0 else max(0.0, centre - half)
    hi = 1.0 if wins == n else min(1.0, centre + half)
    return lo, hi


def mean_and_sem(values: Sequence[float]) -> Tuple[Optional[float], Optional[float]]:
    """Mean and standard error of the mean (sample standard deviation / sqrt(n)).

    None for the mean of nothing; None for the error with fewer than two values.
    """
    n = len(values)
    if n == 0:
        return None, None
    mean = sum(values) / n
    if n < 2:
        return mean, None
    var = sum((v - mean) ** 2 for v in values) / (n - 1)
    return mean, math.sqrt(var / n)


@dataclass
class Summary:
    games: int  # all games attempted, failed ones included
    wins: int
    draws: int
    losses: int
    failed: int
    win_rate: Optional[float]  # wins / decided games (W + D + L); draws count as not won
    win_ci: Optional[Tuple[float, float]]
    goals_for: Optional[float]
    goals_for_sem: Optional[float]
    goals_against: Optional[float]
    goals_against_sem: Optional[float]

    @property
    def played(self) -> int:
        return self.wins + self.draws + self.losses


def summarize(rows: Iterable[dict]) -> Summary:
    """rows: dicts with 'result' (W/D/L/failed), 'our_score', 'their_score'."""
    rows = list(rows)
    ok = [r for r in rows if r.get("result") in ("W", "D", "L")]
    wins = sum(1 for r in ok if r["result"] == "W")
    draws = sum(1 for r in ok if r["result"] == "D")
    losses = sum(1 for r in ok if r["result"] == "L")
    n = len(ok)
    gf, gf_se = mean_and_sem([float(r["our_score"]) for r in ok])
    ga, ga_se = mean_and_sem([float(r["their_score"]) for r in ok])
    return Summary(games=len(rows), wins=wins, draws=draws, losses=losses,
                   failed=len(rows) - n, win_rate=(wins / n) if n else None,
                   win_ci=wilson_interval(wins, n), goals_for=gf, goals_for_sem=gf_se,
                   goals_against=ga, goals_against_sem=ga_se)


def _num(x: Optional[float], digits: int) -> str:
    return "nan" if x is None else "%.*f" % (digits, x)


def summary_line(s: Summary) -> str:
    """The machine-readable last line of a match report."""
    if s.win_ci is None:
        wr = "nan[nan,nan]"
    else:
        wr = "%.3f[%.3f,%.3f]" % (s.win_rate, s.win_ci[0], s.win_ci[1])
    gf = "%s+-%s" % (_num(s.goals_for, 2), _num(s.goals_for_sem, 2))
    ga = "%s+-%s" % (_num(s.goals_against, 2), _num(s.goals_against_sem, 2))
    return ("games=%d wins=%d draws=%d losses=%d win_rate=%s goals_for=%s goals_against=%s "
            "failed=%d" % (s.games, s.wins, s.draws, s.losses, wr, gf, ga, s.failed))
