"""Delaunay interpolation of a formation for checks and plots (matplotlib.tri / qhull).

Same rule as lib/formation: barycentric blend inside the triangle holding the ball; outside the
hull the ball is projected onto the nearest hull edge. Where four sample balls are cocircular
the Delaunay triangulation is not unique and qhull may pick the other diagonal than the C++
code; the generated files avoid such ties (staggered sample rows), and the C++ side decides.
"""

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.tri as mtri  # noqa: E402

from . import fileformat as ff  # noqa: E402

# Field geometry (rcssserver defaults), team frame.
PENALTY_X = -ff.HALF_LENGTH + 16.5
PENALTY_HALF_WIDTH = 20.16
CENTER_CIRCLE_R = 9.15


class Interpolator:
    def __init__(self, formation):
        self.f = formation
        self.samples = formation.all_samples()
        self.balls = np.array([s.ball for s in self.samples], dtype=float)
        self.players = np.array([s.players for s in self.samples], dtype=float)  # (n, 11, 2)
        self.tri = None
        if len(self.samples) == 1:
            return
        if len(self.samples) == 2:
            raise ff.FormatError(0, "degenerate sample set: 2 points lie on one line")
        try:
            self.tri = mtri.Triangulation(self.balls[:, 0], self.balls[:, 1])
        except (RuntimeError, ValueError) as e:
            raise ff.FormatError(0, f"degenerate sample set: {e}") from None
        self.finder = self.tri.get_trifinder()
        # Boundary edges: the triangle side with no neighbour (edge k joins vertex k, k+1).
        edges = []
        for t, nb in enumerate(self.tri.neighbors):
            for k in range(3):
                if nb[k] == -1:
                    edges.append((self.tri.triangles[t][k], self.tri.triangles[t][(k + 1) % 3]))
        self.hull_edges = np.array(edges)

    def weights(self, ball):
        """[(sample index, weight)] for one ball position."""
        if self.tri is None:
            return [(0, 1.0)]
        bx, by = ball
        t = int(self.finder(bx, by))
        if t >= 0:
            i, j, k = self.tri.triangles[t]
            a, b, c = self.balls[i], self.balls[j], self.balls[k]
            m = np.array([[b[0] - a[0], c[0] - a[0]], [b[1] - a[1], c[1] - a[1]]])
            wb, wc = np.linalg.solve(m, np.array([bx - a[0], by - a[1]]))
            return [(i, 1.0 - wb - wc), (j, wb), (k, wc)]
        p = np.array(ball, dtype=float)
        u = self.balls[self.hull_edges[:, 0]]
        v = self.balls[self.hull_edges[:, 1]]
        e = v - u
        s = np.clip(np.einsum("ij,ij->i", p - u, e) / np.einsum("ij,ij->i", e, e), 0.0, 1.0)
        d = np.linalg.norm(u + e * s[:, None] - p, axis=1)
        best = int(np.argmin(d))
        return [(self.hull_edges[best, 0], 1.0 - s[best]), (self.hull_edges[best, 1], s[best])]

    def positions(self, ball):
        """(11, 2) array of home positions."""
        out = np.zeros((ff.PLAYERS, 2))
        for i, w in self.weights(ball):
            out += w * self.players[i]
        return out


def grid(step=1.5, beyond=1.5):
    xs = np.arange(-ff.HALF_LENGTH - beyond, ff.HALF_LENGTH + beyond + 1e-9, step)
    ys = np.arange(-ff.HALF_WIDTH - beyond, ff.HALF_WIDTH + beyond + 1e-9, step)
    return [(float(x), float(y)) for x in xs for y in ys]


def check(formation, min_spacing=3.0, step=1.5):
    """Problems found over a grid of ball positions (the same checks as the C++ file test)."""
    problems = []
    ip = Interpolator(formation)
    g = formation.goalie() - 1
    worst = {}

    def note(kind, msg):
        # One line per kind of problem: the first occurrence.
        if kind not in worst:
            worst[kind] = msg
            problems.append(msg)

    for ball in grid(step):
        pos = ip.positions(ball)
        b = f"ball ({ball[0]:.1f}, {ball[1]:.1f})"
        for u in range(ff.PLAYERS):
            x, y = pos[u]
            if abs(x) > ff.HALF_LENGTH + 1e-9 or abs(y) > ff.HALF_WIDTH + 1e-9:
                note(f"field{u}", f"{b}: player {u + 1} at ({x:.2f}, {y:.2f}) is off the field")
        gx, gy = pos[g]
        if gx > PENALTY_X or abs(gy) > PENALTY_HALF_WIDTH:
            note("goalie", f"{b}: goalie at ({gx:.2f}, {gy:.2f}) is outside his penalty area")
        d = np.linalg.norm(pos[:, None, :] - pos[None, :, :], axis=2)
        d[np.diag_indices(ff.PLAYERS)] = np.inf
        i, j = np.unravel_index(np.argmin(d), d.shape)
        if d[i, j] < min_spacing:
            note(f"close{min(i, j)}-{max(i, j)}",
                 f"{b}: players {min(i, j) + 1} and {max(i, j) + 1} are {d[i, j]:.2f} m apart (< {min_spacing})")
    return problems
