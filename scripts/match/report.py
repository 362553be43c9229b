"""The match report: a table on stdout, a summary CSV and a PNG plot."""

import csv
import os
from collections import Counter
from typing import Iterable, List, Optional

from .stats import Summary, summarize, summary_line

CSV_COLUMNS = ["game", "our_side", "our_score", "their_score", "pen_our", "pen_their", "result",
               "end_reason", "wall_seconds", "out_dir", "reason", "our_name", "their_name",
               "cycles", "sim_seed", "hetero_seed", "host"]


def _cell(v) -> str:
    return "" if v is None else str(v)


def game_table(rows: List[dict]) -> str:
    head = ["game", "side", "score", "pen", "result", "end", "wall_s", "note"]
    body = []
    for r in rows:
        score = ("%s-%s" % (r["our_score"], r["their_score"])
                 if r.get("our_score") is not None else "-")
        pen = ("%s-%s" % (r["pen_our"], r["pen_their"])
               if r.get("pen_our") is not None else "")
        body.append([str(r["game"]), r["our_side"], score, pen, r["result"],
                     _cell(r.get("end_reason")), "%.1f" % float(r.get("wall_seconds") or 0),
                     _cell(r.get("reason"))])
    widths = [max(len(x) for x in col) for col in zip(head, *body)]
    widths[-1] = 0  # the note runs to the end of the line

    def fmt(cells):
        return "  ".join(c.ljust(w) for c, w in zip(cells, widths)).rstrip()
    return "\n".join([fmt(head)] + [fmt(b) for b in body])


def summary_text(s: Summary, rows: List[dict]) -> str:
    lines = []
    lines.append("W/D/L: %d/%d/%d of %d decided games (%d failed)" %
                 (s.wins, s.draws, s.losses, s.played, s.failed))
    if s.win_ci is not None:
        lines.append("win rate: %.3f  95%% Wilson interval [%.3f, %.3f]" %
                     (s.win_rate, s.win_ci[0], s.win_ci[1]))
    else:
        lines.append("win rate: n/a (no decided game)")

    def ms(m, se):
        if m is None:
            return "n/a"
        return "%.2f +- %.2f (s.e.)" % (m, se) if se is not None else "%.2f (one game)" % m
    lines.append("goals for: %s   goals against: %s" % (ms(s.goals_for, s.goals_for_sem),
                                                        ms(s.goals_against, s.goals_against_sem)))
    failed = [r for r in rows if r["result"] == "failed"]
    if failed:
        kinds = Counter(r["end_reason"] for r in failed)
        lines.append("failed games: %s" % ", ".join(
            "%s x%d" % (k, n) for k, n in sorted(kinds.items())))
        for r in failed:
            lines.append("  game %s: %s" % (r["game"], r.get("reason") or r["end_reason"]))
    return "\n".join(lines)


def full_report(rows: List[dict]) -> str:
    rows = sorted(rows, key=lambda r: int(r["game"]))
    s = summarize(rows)
    return "\n".join([game_table(rows), "", summary_text(s, rows), summary_line(s)])


def write_csv(rows: Iterable[dict], path: str) -> None:
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in sorted(rows, key=lambda r: int(r["game"])):
            w.writerow({k: _cell(r.get(k)) for k in CSV_COLUMNS})


def read_csv(path: str) -> List[dict]:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("our_score", "their_score", "pen_our", "pen_their"):
            r[k] = int(r[k]) if r.get(k) not in (None, "") else None
        r["game"] = int(r["game"])
    return rows


def write_plot(rows: List[dict], path: str, title: str = "") -> Optional[str]:
    """Score distribution and win rate with its interval. Returns an error text or None."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        return "no plot: matplotlib missing (apt-get install python3-matplotlib): %s" % e
    s = summarize(rows)
    ok = [r for r in rows if r["result"] in ("W", "D", "L")]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.2),
                                   gridspec_kw={"width_ratios": [3, 1.3]})
    # Left: how often each final score (ours-theirs) happened, coloured by result.
    counts = Counter((r["our_score"], r["their_score"], r["result"]) for r in ok)
    keys = sorted(counts, key=lambda k: (k[0] - k[1], k[0]), reverse=True)
    colours = {"W": "#2e7d32", "D": "#9e9e9e", "L": "#c62828"}
    # A level score that the shoot-out decided is marked with its result.
    labels = ["%d-%d%s" % (a, b, " (%s pen)" % res if a == b and res != "D" else "")
              for a, b, res in keys]
    ax1.bar(range(len(keys)), [counts[k] for k in keys], color=[colours[k[2]] for k in keys])
    ax1.set_xticks(range(len(keys)))
    ax1.set_xticklabels(labels, rotation=45 if len(keys) > 8 else 0, ha="right"
                        if len(keys) > 8 else "center")
    ax1.set_xlabel("final score (ours-theirs)")
    ax1.set_ylabel("games")
    ax1.set_title("score distribution (%d games, %d failed)" % (s.played, s.failed))
    ax1.yaxis.get_major_locator().set_params(integer=True)
    # Right: the win rate and its 95% Wilson interval.
    if s.win_ci is not None:
        lo, hi = s.win_ci
        ax2.errorbar([0], [s.win_rate], yerr=[[s.win_rate - lo], [hi - s.win_rate]], fmt="o",
                     color="#1565c0", capsize=8, markersize=8)
        # Label beside the point, moved down near the top so that it stays inside the axes.
        ax2.annotate("%.2f [%.2f, %.2f]" % (s.win_rate, lo, hi), (0, s.win_rate),
                     textcoords="offset points", xytext=(12, -14 if s.win_rate > 0.9 else 0),
                     va="center")
    else:
        ax2.text(0, 0.5, "no decided game", ha="center")
    ax2.axhline(0.5, color="#bbbbbb", linestyle="--", linewidth=1)
    ax2.set_xlim(-1, 1.6)
    ax2.set_ylim(-0.03, 1.05)
    ax2.set_xticks([])
    ax2.set_ylabel("win rate")
    ax2.set_title("W/D/L %d/%d/%d" % (s.wins, s.draws, s.losses))
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return None
