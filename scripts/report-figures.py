#!/usr/bin/env python3
"""Draw the figures of a moshape study report as PNG files.

Usage: report-figures.py FIGURES.json --out-dir DIR [--check-layout]

FIGURES.json is what `moshape report` writes (reports/src/report_figures.cpp): a list of figures,
each with its file name, kind, title, axis labels and every number it plots. Statistics (means,
standard-error bands, attainment surfaces, EAF differences) are computed by moshape in C++; this
script only draws them. Kinds:
  bands    series of x, y (mean), lower and upper (the shaded band)
  box      series of values and box = [low whisker, q1, median, q3, high whisker]: a box per
           series (drawn from those numbers, not recomputed) and every value as a point
  lines    series of x, y polylines (attainment surfaces)
  eafdiff  rectangles [left, bottom, right, top, difference] coloured by difference, plus lines
  cd       Demsar's critical-difference diagram: ranks (label, rank; best first), k, cd and
           groups ([low rank, high rank] of variants the test does not tell apart)
Each series has a label and a colour index, so a variant has the same colour in every figure.
Each PNG is written under a temporary name and renamed into place, cropped to everything drawn
(bbox_inches="tight"), so no title, label or legend is cut at the edge; legends stand outside the
plotting area, where they cover no data.
With --check-layout every figure is also checked as drawn (check_layout): each text inside the
saved image, and no legend over the plotting area; a figure that fails is named on stderr and the
exit status is 1 (the tests run it so).
Needs only python3 and matplotlib (Debian: python3-matplotlib).
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

COLOURS = plt.get_cmap("tab10").colors


def colour(series):
    return COLOURS[series.get("colour", 0) % len(COLOURS)]


def draw_bands(ax, figure):
    for s in figure["series"]:
        c = colour(s)
        ax.plot(s["x"], s["y"], color=c, linewidth=1.5, label=s["label"])
        ax.fill_between(s["x"], s["lower"], s["upper"], color=c, alpha=0.25, linewidth=0)
    outside_legend(ax, title="variant (mean ± s.e.)", title_fontsize=8)


def draw_box(ax, figure):
    series = figure["series"]
    boxes = [{"whislo": s["box"][0], "q1": s["box"][1], "med": s["box"][2], "q3": s["box"][3],
              "whishi": s["box"][4], "label": s["label"]} for s in series]
    ax.bxp(boxes, widths=0.5, showfliers=False, medianprops={"color": "black"})
    for i, s in enumerate(series, start=1):
        n = len(s["values"])
        offsets = [0.0] if n == 1 else [-0.15 + 0.3 * k / (n - 1) for k in range(n)]
        ax.scatter([i + o for o in offsets], s["values"], color=colour(s), s=14, zorder=3,
                   label="%s (%d trials)" % (s["label"], n))
    ax.set_xticks(range(1, len(series) + 1))
    ax.set_xticklabels([s["label"] for s in series], rotation=30, ha="right", fontsize=8)
    outside_legend(ax)


def outside_legend(ax, **options):
    """A legend to the right of the plotting area, where it covers no box, line or median."""
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
              **options)


def draw_cd(fig, ax, figure):
    ranks = figure["ranks"]
    k = figure["k"]
    cd = figure["cd"]
    groups = figure["groups"]
    left = ranks[:(len(ranks) + 1) // 2]
    right = ranks[(len(ranks) + 1) // 2:]
    rows = max(len(left), len(right))
    fig.set_size_inches(7, 1.4 + 0.28 * rows + 0.12 * len(groups))
    ax.axis("off")
    ax.plot([1, k], [0, 0], color="black", linewidth=1)
    for tick in range(1, k + 1):
        ax.plot([tick, tick], [0, 0.1], color="black", linewidth=1)
        ax.text(tick, 0.15, str(tick), ha="center", va="bottom", fontsize=8)
    ax.plot([1, 1 + cd], [0.65, 0.65], color="black", linewidth=1.5)
    ax.text(1 + cd / 2, 0.7, "CD = %.3g" % cd, ha="center", va="bottom", fontsize=8)
    for g, (low, high) in enumerate(groups):
        y = -0.15 - 0.12 * g
        ax.plot([low - 0.03, high + 0.03], [y, y], color="black", linewidth=3,
                solid_capstyle="round")
    top = -0.25 - 0.12 * len(groups)
    for i, r in enumerate(left):
        y = top - 0.28 * i
        ax.plot([r["rank"], r["rank"], 0.8], [0, y, y], color=colour(r), linewidth=1)
        ax.text(0.75, y, "%s (%.2f)" % (r["label"], r["rank"]), ha="right", va="center",
                fontsize=8)
    for i, r in enumerate(reversed(right)):
        y = top - 0.28 * i
        ax.plot([r["rank"], r["rank"], k + 0.2], [0, y, y], color=colour(r), linewidth=1)
        ax.text(k + 0.25, y, "(%.2f) %s" % (r["rank"], r["label"]), ha="left", va="center",
                fontsize=8)
    ax.set_xlim(0.8, k + 0.2)
    ax.set_ylim(top - 0.28 * rows, 1.0)


# Line styles in turn, so a surface that coincides with another still shows (dashes over a line).
STYLES = ["-", "--", ":", "-."]


def draw_lines(ax, figure):
    for i, s in enumerate(figure["series"]):
        ax.plot(s["x"], s["y"], color=colour(s), linewidth=1.5, label=s["label"],
                linestyle=STYLES[i % len(STYLES)])
    outside_legend(ax)


def draw_eafdiff(fig, ax, figure):
    patches = []
    values = []
    for left, bottom, right, top, difference in figure["rectangles"]:
        patches.append(Rectangle((left, bottom), right - left, top - bottom))
        values.append(difference)
    collection = PatchCollection(patches, cmap="RdBu_r", linewidth=0)
    collection.set_array(values)
    collection.set_clim(-1, 1)
    ax.add_collection(collection)
    fig.colorbar(collection, ax=ax, label=figure["colorbar"])
    for i, s in enumerate(figure["series"]):
        ax.plot(s["x"], s["y"], color=colour(s), linewidth=1.5, label=s["label"],
                linestyle=STYLES[i % len(STYLES)])
    ax.autoscale_view()
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(0.0, -0.2), borderaxespad=0.0)


def check_layout(fig):
    """What is wrong with the layout of a drawn figure, as sentences; [] when nothing.

    Every visible text (titles, labels, ticks, legends) must lie inside the image savefig writes
    (the tight box, plus its padding), and no legend may overlap an axes' plotting area, where
    it would cover data (a box's median, a curve)."""
    from matplotlib.text import Text
    fig.canvas.draw()  # the layout as savefig will draw it
    renderer = fig.canvas.get_renderer()
    saved = fig.get_tightbbox(renderer).padded(0.1)  # inches, as savefig(bbox_inches="tight")
    box = [v * fig.dpi for v in (saved.x0, saved.y0, saved.x1, saved.y1)]
    # Tick labels count only where their tick is drawn (inside the axis' view interval).
    ticks, drawn = set(), []
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            low, high = sorted(axis.get_view_interval())
            span = (high - low) * 1e-9
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                for label in (tick.label1, tick.label2):
                    ticks.add(id(label))
                    if low - span <= tick.get_loc() <= high + span:
                        drawn.append(label)
    texts = [t for t in fig.findobj(Text) if id(t) not in ticks] + drawn
    problems = []
    for text in texts:
        if not text.get_visible() or not text.get_text().strip():
            continue
        e = text.get_window_extent(renderer)
        if e.x0 < box[0] - 1 or e.y0 < box[1] - 1 or e.x1 > box[2] + 1 or e.y1 > box[3] + 1:
            problems.append("text %r reaches outside the image" % text.get_text()[:40])
    for ax in fig.axes:
        if not ax.axison:
            continue
        area = ax.get_window_extent(renderer)
        for other in fig.axes:
            legend = other.get_legend()
            if legend is not None and legend.get_window_extent(renderer).overlaps(area):
                problems.append("a legend covers the plotting area")
    return problems


def draw(figure, out_dir, check=False):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    kind = figure["kind"]
    if kind == "bands":
        draw_bands(ax, figure)
    elif kind == "box":
        draw_box(ax, figure)
    elif kind == "lines":
        draw_lines(ax, figure)
    elif kind == "eafdiff":
        draw_eafdiff(fig, ax, figure)
    elif kind == "cd":
        draw_cd(fig, ax, figure)
    else:
        raise ValueError("unknown figure kind %r" % kind)
    ax.set_title(figure["title"], fontsize=10)
    if kind == "cd":
        ax.text((1 + figure["k"]) / 2, 0.95, figure["xlabel"], ha="center", va="bottom",
                fontsize=8)
    else:
        ax.set_xlabel(figure["xlabel"])
        ax.set_ylabel(figure["ylabel"])
        ax.grid(alpha=0.3)
    problems = check_layout(fig) if check else []
    path = os.path.join(out_dir, figure["file"])
    temporary = "%s.tmp-%d" % (path, os.getpid())
    fig.savefig(temporary, dpi=120, format="png", bbox_inches="tight", pad_inches=0.1)
    plt.close(fig)
    os.replace(temporary, path)
    if problems:
        raise ValueError("layout: " + "; ".join(problems))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("figures")
    parser.add_argument("--out-dir", required=True)
    parser.add_argument("--check-layout", action="store_true")
    args = parser.parse_args(argv)
    with open(args.figures) as f:
        figures = json.load(f)["figures"]
    failed = 0
    for figure in figures:
        try:
            draw(figure, args.out_dir, args.check_layout)
        except Exception as error:  # one bad figure must not cost the others
            print("%s: %s" % (figure.get("file", "?"), error), file=sys.stderr)
            failed += 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
