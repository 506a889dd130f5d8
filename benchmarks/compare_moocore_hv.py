#!/usr/bin/env python3
"""Times moshape's hypervolume (or contributions) against moocore's `hv` tool, side by side.

moocore is not a Debian package, so it is no dependency of anything here: build its `hv` by
hand in a temporary directory (see docs/results/performance.md) and pass its path. For each
(n, m) cell both programs read the same file, written by `moshape generate --kind sphere
--seed 1`, reference 1.1, and both report processor time of the computation alone (moocore's
`# Time`, moshape's `cpu_seconds`). Two protocols:
  one call  - a fresh process computing the set once (first-call costs such as fresh memory
              pages included);
  per set   - a file holding the set `--copies` times, total time divided by the copies
              (buffers warm after the first set, for both programs).
The programs alternate within each of `--rounds` rounds; the table gives medians and the ratio
moshape / moocore. `--cpu N` runs both on processor N only: on a VM whose processors run at
different speeds, a process landing on either one makes the ratio of medians wander.

`--whole-process` times something else: each program's whole launch (wall time from start to
exit: start-up, parsing, the computation and the output) on one file of `--sets` distinct sets
(`moshape generate --sets S --seed 1`), what a script calling the tool once per file waits for.
Every value of both programs must agree to 1e-12 relative. The table gives the median and the
best of the rounds; `--baseline PATH` times another moshape build in the same rounds.

usage: compare_moocore_hv.py --moocore-hv PATH [--moshape build/release/cli/moshape]
                             [--cells 1000x4,1000x5] [--contributions] [--rounds 5] [--cpu N]
                             [--whole-process [--sets 300] [--baseline PATH]]
"""

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time


def run(command, stdin_text=None):
    done = subprocess.run(command, input=stdin_text, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"compare_moocore_hv: {' '.join(command)} failed: {done.stderr.strip()}")
    return done


def moocore_seconds(hv, reference, path, contributions):
    command = [hv, "-v", "-r", reference] + (["-c"] if contributions else []) + [path]
    done = run(command)
    times = re.findall(r"# Time: ([0-9.e+-]+)", done.stdout + done.stderr)
    if not times:
        sys.exit(f"compare_moocore_hv: no '# Time' line from {' '.join(command)}")
    return sum(float(t) for t in times)


def moshape_seconds(moshape, reference, path, options=()):
    """Processor seconds of `moshape hv --time OPTIONS PATH` (e.g. ["--algorithm", "wfg"])."""
    command = [moshape, "hv", "-r", reference, "--time", *options, path]
    found = re.search(r"cpu_seconds: ([0-9.e+-]+)", run(command).stderr)
    if not found:
        sys.exit(f"compare_moocore_hv: no 'cpu_seconds' line from {' '.join(command)}")
    return float(found.group(1))


def launch_seconds(command):
    """Wall seconds of one whole launch, and its standard output."""
    start = time.perf_counter()
    done = run(command)
    return time.perf_counter() - start, done.stdout


def agree(theirs, ours, label):
    a = [float(v) for v in theirs.split()]
    b = [float(v) for v in ours.split()]
    if len(a) != len(b) or any(abs(x - y) > 1e-12 * abs(x) for x, y in zip(a, b)):
        sys.exit(f"compare_moocore_hv: {label}: the values differ from moocore's beyond 1e-12 relative")


def whole_process(args, cells, scratch):
    programs = [("moshape", args.moshape)] + ([("baseline", args.baseline)] if args.baseline else [])
    header = "| n, m | moocore median (best) |" + "".join(f" {name} median (best) | {name} / moocore |"
                                                        for name, _ in programs)
    print(header)
    print("|---|---|" + "---|---|" * len(programs))
    for n, m in cells:
        reference = " ".join(["1.1"] * m)
        path = os.path.join(scratch, f"sphere_{n}_{m}_sets.txt")
        with open(path, "w") as out:
            out.write(run([args.moshape, "generate", "--kind", "sphere", "-n", str(n), "-m", str(m),
                           "--sets", str(args.sets), "--seed", "1"]).stdout)
        samples = {"moocore": []} | {name: [] for name, _ in programs}
        for _ in range(args.rounds):
            seconds, theirs = launch_seconds([args.moocore_hv, "-r", reference, path])
            samples["moocore"].append(seconds)
            for name, program in programs:
                seconds, ours = launch_seconds([program, "hv", "-r", reference, path])
                samples[name].append(seconds)
                agree(theirs, ours, f"{name} on ({n}, {m})")
        theirs = statistics.median(samples["moocore"])
        row = f"| {n}, {m} | {theirs * 1e3:.3g} ms ({min(samples['moocore']) * 1e3:.3g}) |"
        for name, _ in programs:
            ours = statistics.median(samples[name])
            row += f" {ours * 1e3:.3g} ms ({min(samples[name]) * 1e3:.3g}) | {ours / theirs:.2f} |"
        print(row, flush=True)


def parse_cells(text):
    cells = []
    for item in text.split(","):
        match = re.fullmatch(r"(\d+)x(\d+)", item.strip())
        if not match:
            sys.exit(f"compare_moocore_hv: --cells item '{item}' is invalid; expected NxM, e.g. 1000x4")
        cells.append((int(match.group(1)), int(match.group(2))))
    return cells


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moocore-hv", required=True, help="path of moocore's hand-built hv")
    parser.add_argument("--moshape", default="build/release/cli/moshape")
    parser.add_argument("--cells", default="1000x4,1000x5,100x8,100x10")
    parser.add_argument("--contributions", action="store_true")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--copies", type=int, default=10)
    parser.add_argument("--cpu", type=int, help="run both programs on this processor only")
    parser.add_argument("--whole-process", action="store_true",
                        help="time whole launches on one file of --sets distinct sets")
    parser.add_argument("--sets", type=int, default=300)
    parser.add_argument("--baseline", help="another moshape build, timed beside (--whole-process)")
    args = parser.parse_args()
    if args.sets < 1 or args.rounds < 1:
        sys.exit(f"compare_moocore_hv: --sets {args.sets} / --rounds {args.rounds} is invalid; "
                 "expected positive integers")
    if args.cpu is not None:
        try:
            os.sched_setaffinity(0, {args.cpu})  # inherited by every program started below
        except (AttributeError, OSError, OverflowError, ValueError) as error:
            sys.exit(f"compare_moocore_hv: --cpu {args.cpu}: {error}")
    for program in (args.moocore_hv, args.moshape) + ((args.baseline,) if args.baseline else ()):
        if not os.access(program, os.X_OK):
            sys.exit(f"compare_moocore_hv: '{program}' is not an executable file")
    if args.whole_process:
        with tempfile.TemporaryDirectory() as scratch:
            whole_process(args, parse_cells(args.cells), scratch)
        return
    print("| n, m | protocol | moocore | moshape | moshape / moocore |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as scratch:
        for n, m in parse_cells(args.cells):
            reference = " ".join(["1.1"] * m)
            one = os.path.join(scratch, f"sphere_{n}_{m}.txt")
            generated = run([args.moshape, "generate", "--kind", "sphere", "-n", str(n), "-m", str(m),
                             "--seed", "1"]).stdout
            with open(one, "w") as out:
                out.write(generated)
            copies = os.path.join(scratch, f"sphere_{n}_{m}_copies.txt")
            with open(copies, "w") as out:
                out.write("\n\n".join([generated.strip()] * args.copies) + "\n")
            mode = ["--contributions"] if args.contributions else []
            samples = {key: [] for key in ("moocore one", "moshape one", "moocore per", "moshape per")}
            for _ in range(args.rounds):
                samples["moocore one"].append(moocore_seconds(args.moocore_hv, reference, one, args.contributions))
                samples["moshape one"].append(moshape_seconds(args.moshape, reference, one, mode))
                samples["moocore per"].append(
                    moocore_seconds(args.moocore_hv, reference, copies, args.contributions) / args.copies)
                samples["moshape per"].append(
                    moshape_seconds(args.moshape, reference, copies, mode) / args.copies)
            for protocol, label in (("one", "one call"), ("per", f"per set of {args.copies}")):
                theirs = statistics.median(samples[f"moocore {protocol}"])
                ours = statistics.median(samples[f"moshape {protocol}"])
                print(f"| {n}, {m} | {label} | {theirs * 1e3:.3g} ms | {ours * 1e3:.3g} ms | {ours / theirs:.2f} |",
                      flush=True)


if __name__ == "__main__":
    main()
