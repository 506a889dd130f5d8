#!/usr/bin/env python3
"""Render a rover scenario and (optionally) trajectories onto its map as a PNG.

Usage: render-rover.py GEOMETRY.json [--trajectories trajectories.csv] [--members 0,3] --out map.png

GEOMETRY.json is what moshape::rover::scenario_geometry_json() writes. trajectories.csv has the
header `member,step,rover,x,y` (one row per front member, step 0..T and rover; step 0 = start).
Needs only python3 and matplotlib (Debian: python3-matplotlib).
"""
import argparse
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

GROUP_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]


def read_trajectories(path, members):
    paths = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            member = int(row["member"])
            if members is not None and member not in members:
                continue
            key = (member, int(row["rover"]))
            paths.setdefault(key, []).append((int(row["step"]), float(row["x"]), float(row["y"])))
    return {key: sorted(points) for key, points in paths.items()}


def render(geometry, trajectories, out, title=None):
    width, height = geometry["world"]
    fig, ax = plt.subplots(figsize=(6, 6 * height / width))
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
    for (member, rover), points in sorted(trajectories.items()):
        colour = cmap(members.index(member) / max(1, len(members) - 1))
        xs = [p[1] for p in points]
        ys = [p[2] for p in points]
        ax.plot(xs, ys, color=colour, linewidth=1.2, alpha=0.8,
                linestyle="-" if rover % 2 == 0 else "--")
        ax.plot(xs[-1], ys[-1], marker="x", color=colour)
    ax.grid(alpha=0.2)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("geometry")
    parser.add_argument("--trajectories")
    parser.add_argument("--members", help="comma-separated front members to draw (default: all)")
    parser.add_argument("--title")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    with open(args.geometry) as f:
        geometry = json.load(f)
    members = None if not args.members else {int(m) for m in args.members.split(",")}
    trajectories = read_trajectories(args.trajectories, members) if args.trajectories else {}
    render(geometry, trajectories, args.out, args.title)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
