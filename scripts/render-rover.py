#!/usr/bin/env python3
"""Render a rover scenario and (optionally) trajectories onto its map as a PNG.

Usage: render-rover.py GEOMETRY.json [--trajectories trajectories.csv] [--members 0,3] --out map.png

GEOMETRY.json is what moshape::rover::scenario_geometry_json() writes. trajectories.csv has the
header `member,step,rover,x,y` (one row per front member, step 0..T and rover; step 0 = start).
When a front.csv lies beside it (a run directory), the legend gives each member's objectives.
The legend beside the map explains every mark. Needs only python3 and matplotlib (Debian:
python3-matplotlib).

Any failure comes out as one line on stderr, `render-rover.py: <what failed>`, with exit status 1
(moshape render passes that line on), never a traceback.
"""
import argparse
import csv
import io
import json
import os
import sys


def fail(message):
    """Print `message` as the script's one line of error and return the exit status."""
    text = " ".join(str(message).split("\n"))
    print("%s: %s" % (os.path.basename(sys.argv[0]), text), file=sys.stderr)
    return 1


try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle
except ImportError as error:
    sys.exit(fail("needs matplotlib (Debian: python3-matplotlib): %s" % error))

GROUP_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
MAX_MEMBER_ENTRIES = 8  # more members: the first and last few, with "..." between


class InputError(Exception):
    """A problem with one of the script's inputs or its output, already worded for the user."""


def read_front(path):
    """{member: (objective names, values)} from a run's front.csv, or {} if it is not there."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError:
        return {}, []
    if not rows or rows[0][:1] != ["member"]:
        return {}, []
    names = rows[0][1:]
    width = len(names)
    if names and names[-1] == "count":  # members sharing the point, not an objective
        names = names[:-1]
        width -= 1
    return {int(r[0]): r[1:1 + width] for r in rows[1:] if r}, names


def read_trajectories(path, members):
    paths = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        for row in reader:
            try:
                member = int(row["member"])
                if members is not None and member not in members:
                    continue
                key = (member, int(row["rover"]))
                point = (int(row["step"]), float(row["x"]), float(row["y"]))
            except (KeyError, TypeError, ValueError) as error:
                raise InputError("%s:%d: %s; expected a row of member,step,rover,x,y numbers"
                                 % (path, reader.line_num, describe(error)))
            paths.setdefault(key, []).append(point)
    return {key: sorted(points) for key, points in paths.items()}


def describe(error):
    """A parse error in words: a missing column is named as one."""
    if isinstance(error, KeyError):
        return "no column %s" % error
    if isinstance(error, TypeError):
        return "too few fields"
    return str(error)


def legend_handles(geometry, members, colour_of, front, names):
    """Proxy artists for the legend: paths, rover line styles, marks, POI groups, labels."""
    handles = []

    def entry(label, **style):
        style.setdefault("color", "black")
        style.setdefault("linestyle", "none")
        handles.append(Line2D([], [], label=label, **style))

    if members:
        shown = members
        if len(members) > MAX_MEMBER_ENTRIES:
            half = MAX_MEMBER_ENTRIES // 2
            shown = members[:half] + [None] + members[-half:]
        # Paths without a front.csv beside them (e.g. an archive's) are not called front members.
        heading = "front member (" + ", ".join(names) + ")" if front else "member"
        entry(heading, linestyle="none", marker="none")
        for member in shown:
            if member is None:
                entry("...", marker="none")
                continue
            values = front.get(member)
            label = "#%d" % member + (" (" + ", ".join(values) + ")" if values else "")
            entry(label, color=colour_of(member), linestyle="-", linewidth=2)
        rovers = len(geometry["rovers"])
        entry("even rover (R0%s)" % (", R2, ..." if rovers > 2 else ""), linestyle="-")
        if rovers > 1:
            entry("odd rover (R1%s)" % (", R3, ..." if rovers > 3 else ""), linestyle="--")
        entry("last position", marker="x")
    entry("start", marker="s", markersize=6)
    groups = sorted({poi["group"] for poi in geometry["pois"]})
    for group in groups:
        entry("POI group %d (radius shaded)" % group, marker="o", markersize=8,
              color=GROUP_COLOURS[group % len(GROUP_COLOURS)])
    if any(poi["repeat"] for poi in geometry["pois"]):
        entry("star: pays every step", marker="*", markersize=10, color="grey")
    if not all(poi["repeat"] for poi in geometry["pois"]):
        entry("dot: pays once", marker="o", markersize=8, color="grey")
    if any(poi["coupling"] != 1 for poi in geometry["pois"]):
        entry("r ×c: reward r, c rovers at once", marker="$r$", markersize=7)
    else:
        entry("r: reward r", marker="$r$", markersize=7)
    return handles


def render(geometry, trajectories, out, title=None, front=None, names=None):
    width, height = geometry["world"]
    fig, ax = plt.subplots(figsize=(8.6, 6 * height / width))
    ax.set_xlim(0, width)
    ax.set_ylim(0, height)
    ax.set_aspect("equal")
    ax.set_title(title or geometry.get("name", "rover scenario"))
    for (a, b) in geometry["walls"]:
        ax.plot([a[0], b[0]], [a[1], b[1]], color="black", linewidth=3, solid_capstyle="round")
    for poi in geometry["pois"]:
        colour = GROUP_COLOURS[poi["group"] % len(GROUP_COLOURS)]
        x, y = poi["location"]
        ax.add_patch(Circle((x, y), poi["radius"], color=colour, alpha=0.25))
        ax.plot(x, y, marker="*" if poi["repeat"] else "o", color=colour, markersize=10)
        label = "%g" % poi["reward"] + ("" if poi["coupling"] == 1 else " ×%d" % poi["coupling"])
        ax.annotate(label, (x, y), textcoords="offset points", xytext=(6, 6), fontsize=8)
    for i, rover in enumerate(geometry["rovers"]):
        x, y = rover["start"]
        ax.plot(x, y, marker="s", color="black", markersize=6)
        ax.annotate("R%d" % i, (x, y), textcoords="offset points", xytext=(-14, -12), fontsize=8)
    cmap = plt.get_cmap("viridis")
    members = sorted({m for (m, _) in trajectories})

    def colour_of(member):
        return cmap(members.index(member) / max(1, len(members) - 1))

    for (member, rover), points in sorted(trajectories.items()):
        colour = colour_of(member)
        xs = [p[1] for p in points]
        ys = [p[2] for p in points]
        ax.plot(xs, ys, color=colour, linewidth=1.2, alpha=0.8,
                linestyle="-" if rover % 2 == 0 else "--")
        ax.plot(xs[-1], ys[-1], marker="x", color=colour)
    ax.grid(alpha=0.2)
    ax.legend(handles=legend_handles(geometry, members, colour_of, front or {}, names or []),
              loc="upper left", bbox_to_anchor=(1.02, 1), fontsize=8, frameon=False,
              borderaxespad=0, handlelength=2.2)
    fig.tight_layout()
    # Drawn in memory and written here: matplotlib would not report a failed final flush (a
    # full disk).
    picture = io.BytesIO()
    fig.savefig(picture, format=os.path.splitext(out)[1][1:].lower() or "png", dpi=120,
                bbox_inches="tight")
    plt.close(fig)
    try:
        with open(out, "wb") as f:
            f.write(picture.getvalue())
    except OSError as error:
        raise InputError("%s: cannot write the picture: %s" % (out, error.strerror or error))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("geometry")
    parser.add_argument("--trajectories")
    parser.add_argument("--members", help="comma-separated front members to draw (default: all)")
    parser.add_argument("--title")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    with open(args.geometry) as f:
        try:
            geometry = json.load(f)
        except ValueError as error:
            raise InputError("%s: not a geometry JSON file: %s" % (args.geometry, error))
    members = None if not args.members else {int(m) for m in args.members.split(",")}
    trajectories = read_trajectories(args.trajectories, members) if args.trajectories else {}
    front, names = {}, []
    if args.trajectories:
        front, names = read_front(os.path.join(os.path.dirname(args.trajectories), "front.csv"))
    render(geometry, trajectories, args.out, args.title, front, names)
    return 0


def run(argv):
    """main(argv), with every failure turned into one line on stderr and exit status 1."""
    try:
        return main(argv)
    except InputError as error:
        return fail(error)
    except OSError as error:
        return fail("%s: %s" % (error.filename, error.strerror) if error.filename else error)
    except Exception as error:  # a bug or an input nobody foresaw: still one line
        return fail("%s: %s" % (type(error).__name__, error))


if __name__ == "__main__":
    sys.exit(run(sys.argv[1:]))
