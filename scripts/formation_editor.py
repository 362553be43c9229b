#!/usr/bin/python3
"""Author and check Delaunay-triangulation formations (formations-dt/, format in its README.md).

  formation_editor.py check FILE...                 parse, triangulate, grid checks
  formation_editor.py plot FILE --ball=X,Y --out PNG     (write --ball=X,Y: X may be negative)
  formation_editor.py add FILE --ball=X,Y (--interpolate | --positions "x,y;...;x,y"
                                           | --positions-file F) [--set U=X,Y ...] [--out F2]
  formation_editor.py remove FILE --ball=X,Y [--out F2]
  formation_editor.py mirror FILE --out F2 [--expand]
  formation_editor.py generate NAME|all [--dir DIR] [--check]
  formation_editor.py list

Run with Debian's /usr/bin/python3 (python3-numpy, python3-matplotlib). lib/formation (C++)
is authoritative: tests/formation loads every committed file and repeats the grid checks.
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from formation import fileformat as ff  # noqa: E402

DEFAULT_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "formations-dt")


def point(text):
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y, got '{text}'") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise argparse.ArgumentTypeError(f"not finite: '{text}'")
    return (x, y)


def load(path):
    try:
        return ff.read_file(path)
    except ff.FormatError as e:
        sys.exit(f"{path}: {e}")
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")


def save(f, path):
    from formation import interp
    try:
        ff.validate(f)
        interp.Interpolator(f)  # refuse to write a degenerate sample set
    except ff.FormatError as e:
        sys.exit(f"{path}: not written: {e}")
    ff.write_file(f, path)
    print(f"wrote {path} ({len(f.samples)} samples)")


def cmd_check(args):
    from formation import interp
    bad = 0
    for path in args.files:
        try:
            f = ff.read_file(path)
            ip = interp.Interpolator(f)
        except ff.FormatError as e:
            print(f"{path}: {e}")
            bad += 1
            continue
        except OSError as e:
            print(f"{path}: {e.strerror}")
            bad += 1
            continue
        problems = interp.check(f, min_spacing=args.spacing)
        with open(path, encoding="utf-8") as fh:
            if fh.read() != ff.write(f):
                problems.append("not in the canonical layout the C++ writer produces")
        ntri = 0 if ip.tri is None else len(ip.tri.triangles)
        head = (f"{path}: {f.name}: {len(f.samples)} samples ({len(ip.samples)} with mirrors), "
                f"{ntri} triangles")
        if problems:
            bad += 1
            print(f"{head}: {len(problems)} problem(s)")
            for p in problems:
                print(f"  {p}")
        else:
            print(f"{head}: ok")
    return 1 if bad else 0


def cmd_plot(args):
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Rectangle
    from formation import interp

    f = load(args.file)
    ip = interp.Interpolator(f)
    fig, ax = plt.subplots(figsize=(10.5, 6.8))
    ax.add_patch(Rectangle((-52.5, -34), 105, 68, fill=True, color="#3a7d3a", zorder=0))
    line = dict(color="white", lw=1, zorder=1)
    ax.add_patch(Rectangle((-52.5, -34), 105, 68, fill=False, **line))
    ax.plot([0, 0], [-34, 34], **line)
    ax.add_patch(Circle((0, 0), interp.CENTER_CIRCLE_R, fill=False, **line))
    for sx in (-1, 1):
        ax.add_patch(Rectangle((sx * 52.5 - (16.5 if sx > 0 else 0), -20.16), 16.5, 40.32,
                               fill=False, **line))
        ax.add_patch(Rectangle((sx * 52.5 - (5.5 if sx > 0 else 0), -9.16), 5.5, 18.32,
                               fill=False, **line))
    if ip.tri is not None:
        ax.triplot(ip.tri, color="#d0e8d0", lw=0.5, alpha=0.7, zorder=2)
    ax.plot(ip.balls[:, 0], ip.balls[:, 1], ".", color="#e0f0e0", ms=3, zorder=3)
    pos = ip.positions(args.ball)
    for u in range(ff.PLAYERS):
        ax.plot(*pos[u], "o", color="gold" if f.roles[u] == "G" else "#2050d0", ms=13,
                mec="black", zorder=5)
        ax.text(pos[u][0], pos[u][1], str(u + 1), ha="center", va="center", color="white",
                fontsize=7, zorder=6)
        ax.text(pos[u][0], pos[u][1] + 2.3, f.roles[u], ha="center", va="center", color="white",
                fontsize=6, zorder=6)
    ax.plot(*args.ball, "o", color="white", mec="black", ms=7, zorder=7)
    ax.set_xlim(-56, 56)
    ax.set_ylim(37, -37)  # y down, as the monitor draws it
    ax.set_aspect("equal")
    ax.set_title(f"{f.name}: ball ({args.ball[0]:g}, {args.ball[1]:g}); attack ->")
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print(f"wrote {args.out}")
    return 0


def _positions_arg(args, f):
    from formation import interp
    if args.interpolate:
        return [tuple(p) for p in interp.Interpolator(f).positions(args.ball)]
    if args.positions_file:
        with open(args.positions_file, encoding="utf-8") as fh:
            rows = [r.split("#", 1)[0].split() for r in fh]
        rows = [r for r in rows if r]
        if len(rows) != ff.PLAYERS or any(len(r) != 2 for r in rows):
            sys.exit(f"{args.positions_file}: need 11 lines 'X Y'")
        return [(float(r[0]), float(r[1])) for r in rows]
    parts = [p for p in args.positions.split(";") if p.strip()]
    if len(parts) != ff.PLAYERS:
        sys.exit(f"--positions: need 11 'x,y' separated by ';', got {len(parts)}")
    return [point(p) for p in parts]


def cmd_add(args):
    f = load(args.file)
    if f.symmetric and args.ball[1] > 0:
        sys.exit("symmetric formation: add the mirror ball (y <= 0); the other half is mirrored")
    players = _positions_arg(args, f)
    for s in args.set or []:
        try:
            u, xy = s.split("=", 1)
            players[int(u) - 1] = point(xy)
        except (ValueError, IndexError, argparse.ArgumentTypeError):
            sys.exit(f"--set: expected U=X,Y with U in 1..11, got '{s}'")
    players = [(round(x, 2) + 0.0, round(y, 2) + 0.0) for x, y in players]
    f.samples.append(ff.Sample(args.ball, players))
    save(f, args.out or args.file)
    return 0


def cmd_remove(args):
    f = load(args.file)
    keep = [s for s in f.samples if math.dist(s.ball, args.ball) >= 0.005]
    if len(keep) == len(f.samples):
        sys.exit(f"no sample with ball ({args.ball[0]:g}, {args.ball[1]:g})")
    f.samples = keep
    save(f, args.out or args.file)
    return 0


def cmd_mirror(args):
    f = load(args.file)
    if args.expand:
        # Explicit file with both halves; the symmetric flag is dropped.
        f.samples = [ff.Sample(s.ball, s.players) for s in f.all_samples()]
        f.symmetric = False
    elif f.symmetric:
        sys.exit("a symmetric formation is its own mirror image; use --expand for an explicit copy")
    else:
        f.samples = [ff.mirror_sample(s, f.mirror) for s in f.samples]
    save(f, args.out)
    return 0


def cmd_generate(args):
    from formation import interp, rules
    names = sorted(rules.SITUATIONS) if args.name == "all" else [args.name]
    bad = 0
    for name in names:
        if name not in rules.SITUATIONS:
            sys.exit(f"unknown situation '{name}' (try 'list')")
        f = rules.generate(name)
        path = os.path.join(args.dir, name + ".conf")
        text = ff.write(f)
        problems = interp.check(f)
        for p in problems:
            print(f"{name}: {p}")
        bad += bool(problems)
        if args.check:
            try:
                with open(path, encoding="utf-8") as fh:
                    same = fh.read() == text
            except OSError:
                same = False
            print(f"{path}: {'up to date' if same else 'DIFFERS from the rules'}")
            bad += not same
        else:
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(text)
            print(f"wrote {path} ({len(f.samples)} samples)")
    return 1 if bad else 0


def cmd_list(args):
    from formation import rules
    for name, sit in sorted(rules.SITUATIONS.items()):
        print(f"{name:24} {sit.about}")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)

    p = sub.add_parser("check", help="parse, triangulate and grid-check files")
    p.add_argument("files", nargs="+")
    p.add_argument("--spacing", type=float, default=3.0, help="minimum distance between players")
    p.set_defaults(run=cmd_check)

    p = sub.add_parser("plot", help="draw the field, triangulation and players for a ball")
    p.add_argument("file")
    p.add_argument("--ball", type=point, required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--dpi", type=int, default=100)
    p.set_defaults(run=cmd_plot)

    p = sub.add_parser("add", help="add a sample")
    p.add_argument("file")
    p.add_argument("--ball", type=point, required=True)
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--interpolate", action="store_true",
                     help="start from the current interpolated positions")
    src.add_argument("--positions", help="11 'x,y' separated by ';'")
    src.add_argument("--positions-file", help="file of 11 lines 'X Y'")
    p.add_argument("--set", action="append", metavar="U=X,Y", help="override one player")
    p.add_argument("--out", help="write here instead of FILE")
    p.set_defaults(run=cmd_add)

    p = sub.add_parser("remove", help="remove the sample at a ball position")
    p.add_argument("file")
    p.add_argument("--ball", type=point, required=True)
    p.add_argument("--out")
    p.set_defaults(run=cmd_remove)

    p = sub.add_parser("mirror", help="reflect across y = 0 (partners swapped)")
    p.add_argument("file")
    p.add_argument("--out", required=True)
    p.add_argument("--expand", action="store_true",
                   help="write a symmetric formation out explicitly (both halves)")
    p.set_defaults(run=cmd_mirror)

    p = sub.add_parser("generate", help="write formations from scripts/formation/rules.py")
    p.add_argument("name", help="a situation (see 'list') or 'all'")
    p.add_argument("--dir", default=os.path.normpath(DEFAULT_DIR))
    p.add_argument("--check", action="store_true",
                   help="compare with the files instead of writing them")
    p.set_defaults(run=cmd_generate)

    p = sub.add_parser("list", help="situations the generator knows")
    p.set_defaults(run=cmd_list)

    args = ap.parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
