#!/usr/bin/env python3
"""Where in an archive over behaviour cells the far-POI members sit, per run directory.

Usage: archive-cells.py RUN_DIR [RUN_DIR ...] [--cells 3,9,10] [--csv OUT.csv]

Each RUN_DIR is a run (or a study trial) of an archive algorithm (MOME) on a rover scenario
with far POIs: it holds archive.csv (member,cell,descriptor...,objectives...), centroids.csv and
far-pois.csv (member,in_front,far_paid). Prints one row per run: archive members, filled cells,
members paid by a far POI (and how many of them are on the front), the best sum of objectives
of a far-POI member and of a front member (rover rewards: the team's total), the cells holding
a far-POI member, with their centroids, and, with --cells, how many of the listed cells are
filled. With --csv, writes the same rows there. Needs only python3.

Any failure comes out as one line on stderr, `archive-cells.py: <what failed>`, with exit
status 1, never a traceback.
"""
import argparse
import csv
import os
import sys


def fail(message):
    """Print `message` as the script's one line of error and return the exit status."""
    print("%s: %s" % (os.path.basename(sys.argv[0]), message), file=sys.stderr)
    return 1


def read_rows(path, first_columns):
    """The rows of a CSV file whose header starts with `first_columns`, as dicts."""
    try:
        with open(path, newline="") as file:
            rows = list(csv.reader(file))
    except OSError as error:
        raise ValueError("cannot read %s: %s" % (path, error.strerror))
    if not rows or rows[0][: len(first_columns)] != first_columns:
        raise ValueError("%s: expected a header starting %s" % (path, ",".join(first_columns)))
    return rows[0], rows[1:]


def summarise(directory, listed):
    """One run's numbers: see the module's docstring."""
    header, archive = read_rows(os.path.join(directory, "archive.csv"), ["member", "cell"])
    _, far = read_rows(os.path.join(directory, "far-pois.csv"), ["member", "in_front", "far_paid"])
    centroid_header, centroids = read_rows(os.path.join(directory, "centroids.csv"), ["cell"])
    if len(far) != len(archive):
        raise ValueError("%s: far-pois.csv has %d members, archive.csv %d"
                         % (directory, len(far), len(archive)))
    cell_of = {int(row[0]): int(row[1]) for row in archive}
    paid = [int(row[0]) for row in far if row[2] == "1"]
    front = [int(row[0]) for row in far if row[1] == "1"]
    first_objective = 2 + len(centroid_header) - 1  # member, cell, the descriptor's values
    total = {int(row[0]): sum(float(v) for v in row[first_objective:]) for row in archive}

    def best(members):
        return "%.17g" % max(total[m] for m in members) if members else ""

    far_cells = sorted({cell_of[member] for member in paid})
    centres = {int(row[0]): row[1:] for row in centroids}
    return {
        "run": directory,
        "members": len(archive),
        "filled_cells": len({cell for cell in cell_of.values()}),
        "cells": len(centroids),
        "far_members": len(paid),
        "far_in_front": sum(1 for row in far if row[1] == "1" and row[2] == "1"),
        "far_best_total": best(paid),
        "front_best_total": best(front),
        "listed_filled": len(set(listed) & set(cell_of.values())) if listed else "",
        "far_cells": " ".join(str(cell) for cell in far_cells),
        "far_centroids": " ".join(
            "(" + ", ".join("%s=%.3g" % (name, float(value))
                            for name, value in zip(centroid_header[1:], centres[cell])) + ")"
            for cell in far_cells),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+", help="run directories holding archive.csv")
    parser.add_argument("--cells", default="",
                        help="comma-separated cells whose filling to count (listed_filled)")
    parser.add_argument("--csv", help="also write the rows to this CSV file")
    args = parser.parse_args()
    try:
        listed = [int(cell) for cell in args.cells.split(",") if cell.strip()]
    except ValueError:
        return fail("--cells = '%s' is invalid; expected cell numbers separated by commas"
                    % args.cells)
    try:
        rows = [summarise(directory, listed) for directory in args.runs]
    except ValueError as error:
        return fail(error)
    columns = ["run", "members", "filled_cells", "cells", "far_members", "far_in_front",
               "far_best_total", "front_best_total", "listed_filled", "far_cells",
               "far_centroids"]
    writer = csv.DictWriter(sys.stdout, columns)
    writer.writeheader()
    writer.writerows(rows)
    if args.csv:
        try:
            with open(args.csv, "w", newline="") as file:
                out = csv.DictWriter(file, columns)
                out.writeheader()
                out.writerows(rows)
        except OSError as error:
            return fail("cannot write %s: %s" % (args.csv, error.strerror))
    return 0


if __name__ == "__main__":
    sys.exit(main())
