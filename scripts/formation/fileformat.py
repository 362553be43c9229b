"""Reader and canonical writer of the ss2d formation text format (formations-dt/README.md).

The C++ reader (lib/formation) is authoritative; this one applies the same structural and
range checks so the editor can report problems without a build, and writes byte-identical
canonical text (shortest round-trip numbers, fixed columns).
"""

from dataclasses import dataclass, field
import math
import re

import numpy as np

VERSION = 1
PLAYERS = 11
HALF_LENGTH = 52.5
HALF_WIDTH = 34.0
FIELD_MARGIN = 2.0
MIN_BALL_SPACING = 0.01
AXIS_TOLERANCE = 1e-6
ROLE_NAMES = ("G", "CB", "SB", "DH", "OH", "SH", "SF", "CF")
HEADER_COMMENT = "# ss2d formation (Delaunay triangulation); format: formations-dt/README.md"

_NAME_RE = re.compile(r"^[A-Za-z0-9_.-]+$")
# The numbers C++ std::from_chars accepts (after an optional '+'), no inf/nan/hex.
_NUMBER_RE = re.compile(r"^[+]?-?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


class FormatError(Exception):
    """A broken file: line number (0 when not from a file) and reason."""

    def __init__(self, line, reason):
        super().__init__(f"line {line}: {reason}" if line else reason)
        self.line = line
        self.reason = reason


@dataclass
class Sample:
    ball: tuple
    players: list  # 11 (x, y) tuples, index unum - 1
    line: int = 0
    mirrored: bool = False


@dataclass
class Formation:
    name: str
    roles: list  # 11 role names
    mirror: list  # 11 partner unums
    symmetric: bool = False
    description: str = ""
    samples: list = field(default_factory=list)  # stored samples only

    def all_samples(self):
        """Stored samples, then the mirror images a symmetric formation adds (ball y < 0)."""
        out = list(self.samples)
        if self.symmetric:
            for s in self.samples:
                if s.ball[1] != 0.0:
                    out.append(mirror_sample(s, self.mirror, mirrored=True))
        return out

    def goalie(self):
        return self.roles.index("G") + 1


def mirror_sample(s, mirror, mirrored=False):
    players = [(s.players[mirror[u] - 1][0], _neg(s.players[mirror[u] - 1][1])) for u in range(PLAYERS)]
    return Sample((s.ball[0], _neg(s.ball[1])), players, s.line, mirrored)


def _neg(v):
    return -v + 0.0  # no negative zero in written files


def fmt(v):
    """Shortest decimal that reads back to the same double, never in exponent form."""
    return np.format_float_positional(float(v), unique=True, trim="-")


def _pad(s, width):
    return s.rjust(width)


def write(f):
    """Canonical text of f (identical to the C++ Formation::write)."""
    out = [HEADER_COMMENT, f"ss2d-formation {VERSION}", f"name {f.name}"]
    if f.description:
        out.append(f"description {f.description}")
    out.append(f"symmetric {'yes' if f.symmetric else 'no'}")
    for u in range(PLAYERS):
        out.append(f"role {_pad(str(u + 1), 2)} {f.roles[u].ljust(2)} {_pad(str(f.mirror[u]), 2)}")
    out.append(f"samples {len(f.samples)}")
    for i, s in enumerate(f.samples):
        out.append("")
        out.append(f"sample {i + 1}")
        out.append(f"ball {_pad(fmt(s.ball[0]), 8)} {_pad(fmt(s.ball[1]), 8)}")
        for u, p in enumerate(s.players):
            out.append(f"{_pad(str(u + 1), 4)} {_pad(fmt(p[0]), 8)} {_pad(fmt(p[1]), 8)}")
    return "\n".join(out) + "\n"


def _in_field(p):
    return (math.isfinite(p[0]) and math.isfinite(p[1])
            and abs(p[0]) <= HALF_LENGTH + FIELD_MARGIN and abs(p[1]) <= HALF_WIDTH + FIELD_MARGIN)


def _number(tok, line, what):
    if not _NUMBER_RE.match(tok):
        raise FormatError(line, f"{what}: '{tok}' is not a finite number")
    v = float(tok)
    if not math.isfinite(v):
        raise FormatError(line, f"{what}: '{tok}' is not a finite number")
    return v


def _int(tok, line, what):
    if not re.match(r"^-?\d+$", tok):
        raise FormatError(line, f"{what}: '{tok}' is not a whole number")
    return int(tok)


def parse(text):
    """Formation from text; raises FormatError on the first problem."""
    lines = []
    raw_lines = text.split("\n")
    if raw_lines and raw_lines[-1] == "":
        raw_lines.pop()
    for n, raw in enumerate(raw_lines, 1):
        body = raw.split("#", 1)[0].strip()
        if body:
            lines.append((n, body, body.split()))
    last = max(1, len(raw_lines))
    it = iter(lines)

    def need(what):
        try:
            return next(it)
        except StopIteration:
            raise FormatError(last, f"unexpected end of file, expected {what}") from None

    n, body, tok = need("'ss2d-formation 1'")
    if len(tok) != 2 or tok[0] != "ss2d-formation":
        raise FormatError(n, f"expected header 'ss2d-formation {VERSION}', got '{body}'")
    if _int(tok[1], n, "version") != VERSION:
        raise FormatError(n, f"unsupported format version {tok[1]}")
    n, body, tok = need("'name NAME'")
    if len(tok) != 2 or tok[0] != "name":
        raise FormatError(n, f"expected 'name NAME', got '{body}'")
    if not _NAME_RE.match(tok[1]):
        raise FormatError(n, f"name '{tok[1]}' may only use letters, digits, '-', '_' and '.'")
    name = tok[1]
    description = ""
    n, body, tok = need("'symmetric yes|no'")
    if tok[0] == "description":
        description = body[len("description"):].strip()
        n, body, tok = need("'symmetric yes|no'")
    if len(tok) != 2 or tok[0] != "symmetric" or tok[1] not in ("yes", "no"):
        raise FormatError(n, f"expected 'symmetric yes' or 'symmetric no', got '{body}'")
    symmetric = tok[1] == "yes"
    roles, mirror, role_lines = [], [], []
    for u in range(1, PLAYERS + 1):
        n, body, tok = need("a role line")
        if len(tok) != 4 or tok[0] != "role":
            raise FormatError(n, f"expected 'role {u} ROLE MIRROR', got '{body}'")
        if _int(tok[1], n, "unum") != u:
            raise FormatError(n, f"expected the role of player {u}, got '{tok[1]}'")
        if tok[2] not in ROLE_NAMES:
            raise FormatError(n, f"player {u}: unknown role '{tok[2]}' (known: {' '.join(ROLE_NAMES)})")
        roles.append(tok[2])
        mirror.append(_int(tok[3], n, "mirror partner"))
        role_lines.append(n)
    check_roles(roles, mirror, role_lines)
    n, body, tok = need("'samples N'")
    if len(tok) != 2 or tok[0] != "samples":
        raise FormatError(n, f"expected 'samples N', got '{body}'")
    count = _int(tok[1], n, "sample count")
    if count < 1:
        raise FormatError(n, "sample count must be at least 1")
    samples = []
    for s in range(1, count + 1):
        n, body, tok = need(f"'sample {s}' (the header says {count})")
        if tok != ["sample", str(s)]:
            raise FormatError(n, f"expected 'sample {s}', got '{body}'")
        sline = n
        n, body, tok = need(f"'ball X Y' of sample {s}")
        if len(tok) != 3 or tok[0] != "ball":
            raise FormatError(n, f"sample {s}: expected 'ball X Y', got '{body}'")
        ball = (_number(tok[1], n, f"sample {s}: ball"), _number(tok[2], n, f"sample {s}: ball"))
        if not _in_field(ball):
            raise FormatError(n, f"sample {s}: ball ({fmt(ball[0])}, {fmt(ball[1])}) is outside the field")
        players = []
        for u in range(1, PLAYERS + 1):
            n, body, tok = need(f"position of sample {s}: player {u}")
            if len(tok) != 3 or tok[0] != str(u):
                raise FormatError(n, f"sample {s}: expected '{u} X Y', got '{body}'")
            p = (_number(tok[1], n, f"sample {s}: player {u}"), _number(tok[2], n, f"sample {s}: player {u}"))
            if not _in_field(p):
                raise FormatError(n, f"sample {s}: player {u} ({fmt(p[0])}, {fmt(p[1])}) is outside the field")
            players.append(p)
        samples.append(Sample(ball, players, sline))
    extra = next(it, None)
    if extra is not None:
        raise FormatError(extra[0], f"unexpected '{extra[1]}' after the last sample (the header says {count})")
    f = Formation(name, roles, mirror, symmetric, description, samples)
    validate(f)
    return f


def check_roles(roles, mirror, lines=None):
    lines = lines or [0] * PLAYERS
    for i in range(PLAYERS):
        u, m = i + 1, mirror[i]
        if roles[i] not in ROLE_NAMES:
            raise FormatError(lines[i], f"player {u}: unknown role '{roles[i]}'")
        if not 1 <= m <= PLAYERS:
            raise FormatError(lines[i], f"player {u}: mirror partner must be 1..11, got {m}")
        if mirror[m - 1] != u:
            raise FormatError(lines[i], f"player {u} mirrors to {m} but {m} mirrors to {mirror[m - 1]}")
        if roles[m - 1] != roles[i]:
            raise FormatError(lines[i], f"player {u} ({roles[i]}) and mirror partner {m} ({roles[m - 1]}) have different roles")
    if roles.count("G") != 1:
        raise FormatError(lines[-1], f"expected exactly one goalie (G), got {roles.count('G')}")


def validate(f):
    """Semantic checks shared by parse() and the editor's commands (not the triangulation)."""
    check_roles(f.roles, f.mirror)
    if not f.samples:
        raise FormatError(0, "no samples")
    for i, s in enumerate(f.samples):
        if not _in_field(s.ball) or not all(_in_field(p) for p in s.players):
            raise FormatError(s.line, f"sample {i + 1}: a position is outside the field")
    order = sorted(range(len(f.samples)), key=lambda i: f.samples[i].ball[0])
    for a in range(len(order)):
        for b in range(a + 1, len(order)):
            sa, sb = f.samples[order[a]], f.samples[order[b]]
            if sb.ball[0] - sa.ball[0] >= MIN_BALL_SPACING:
                break
            if math.dist(sa.ball, sb.ball) < MIN_BALL_SPACING:
                first, second = sorted((order[a], order[b]))
                s1, s2 = f.samples[first], f.samples[second]
                raise FormatError(s2.line, f"sample {second + 1}: ball ({fmt(s2.ball[0])}, {fmt(s2.ball[1])}) "
                                           f"duplicates sample {first + 1} at ({fmt(s1.ball[0])}, {fmt(s1.ball[1])})")
    if f.symmetric:
        for i, s in enumerate(f.samples):
            if s.ball[1] > 0:
                raise FormatError(s.line, f"sample {i + 1}: ball y {fmt(s.ball[1])} > 0 in a symmetric formation "
                                          "(store only y <= 0; the other half is mirrored)")
            if s.ball[1] < 0:
                continue
            for u in range(PLAYERS):
                p, q = s.players[u], s.players[f.mirror[u] - 1]
                if abs(p[0] - q[0]) > AXIS_TOLERANCE or abs(p[1] + q[1]) > AXIS_TOLERANCE:
                    raise FormatError(s.line, f"sample {i + 1}: ball on y = 0 but player {u + 1} is not "
                                              f"the mirror image of player {f.mirror[u]}")


def read_file(path):
    with open(path, encoding="utf-8") as fh:
        return parse(fh.read())


def write_file(f, path):
    validate(f)
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(write(f))
