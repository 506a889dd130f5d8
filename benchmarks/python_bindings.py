#!/usr/bin/env python3
"""The Python package's speed against the C++ kernels and scipy, in one run on the same inputs.

Four cases, each with its target:
  hv-100x2     hypervolume of 100 points in 2-D: the Python call's time above the same call
               timed inside C++ (no Python between calls): <= 2 us
  hv-1e6x2     hypervolume of 10^6 points in 2-D from numpy / inside C++: <= 1.05
  entropy-batch  75 trajectories of 25 x 4 (one generation of the paper's rover runs) in one
               call: the Python rate / the C++ rate: >= 0.90
  knn-1e5x3    kNN proxy entropy of 10^5 samples in 3-D, k = 5: moshape.entropy / (scipy's
               cKDTree build + query of the 6 nearest, itself included): <= 0.5
Each figure is the median over --rounds rounds; the Python side is timed with
time.perf_counter around `--calls` calls. Pin to one core (taskset -c 1) on a shared machine.

Usage: python_bindings.py [--rounds R] [--calls C] [--json FILE] [--check]
--check exits with status 1 when a target is missed.
"""
import argparse
import json
import statistics
import sys
import time

import numpy as np

import moshape
from moshape import _moshape


def median_seconds(call, rounds, calls):
    times = []
    for _ in range(rounds):
        start = time.perf_counter()
        for _ in range(calls):
            call()
        times.append((time.perf_counter() - start) / calls)
    return statistics.median(times)


def hv_small(rounds, calls):
    points = moshape.generate("sphere", 100, 2, seed=1)
    reference = np.array([1.1, 1.1])
    python = median_seconds(lambda: moshape.hypervolume(points, reference), rounds, calls)
    native = _moshape._time_hypervolume(points, reference, rounds, calls)
    return {"python_us": python * 1e6, "cpp_us": native * 1e6,
            "overhead_us": (python - native) * 1e6, "target": "overhead_us <= 2",
            "met": python - native <= 2e-6}


def hv_large(rounds, calls):
    points = moshape.generate("sphere", 1_000_000, 2, seed=2)
    reference = np.array([1.1, 1.1])
    calls = max(1, calls // 1000)
    python = median_seconds(lambda: moshape.hypervolume(points, reference), rounds, calls)
    native = _moshape._time_hypervolume(points, reference, rounds, calls)
    return {"python_ms": python * 1e3, "cpp_ms": native * 1e3, "ratio": python / native,
            "target": "ratio <= 1.05", "met": python / native <= 1.05}


def entropy_batch(rounds, calls):
    trajectories = np.random.default_rng(3).random((75, 25, 4))
    calls = max(1, calls // 10)
    python = median_seconds(lambda: moshape.entropy(trajectories, k=5), rounds, calls)
    native = _moshape._time_entropy(trajectories, 5, rounds, calls)
    rate = native / python  # the Python rate over the C++ rate
    return {"python_us": python * 1e6, "cpp_us": native * 1e6, "rate_ratio": rate,
            "target": "rate_ratio >= 0.90", "met": rate >= 0.90}


def knn_large(rounds, _calls):
    from scipy.spatial import cKDTree
    samples = moshape.generate("gaussian", 100_000, 3, seed=4)

    def scipy_proxy():
        distances, _ = cKDTree(samples).query(samples, k=6)
        return np.mean(np.log(distances[:, 5] + 1e-12))

    assert abs(scipy_proxy() - moshape.entropy(samples, k=5)) < 1e-9
    ours = median_seconds(lambda: moshape.entropy(samples, k=5), rounds, 1)
    theirs = median_seconds(scipy_proxy, rounds, 1)
    return {"moshape_ms": ours * 1e3, "scipy_ms": theirs * 1e3, "ratio": ours / theirs,
            "target": "ratio <= 0.5", "met": ours / theirs <= 0.5}


CASES = {"hv-100x2": hv_small, "hv-1e6x2": hv_large, "entropy-batch": entropy_batch,
         "knn-1e5x3": knn_large}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=7, help="rounds per case (median)")
    parser.add_argument("--calls", type=int, default=20000, help="calls per round (small cases)")
    parser.add_argument("--json", help="also write the figures to this file")
    parser.add_argument("--check", action="store_true", help="status 1 when a target is missed")
    options = parser.parse_args()
    if options.rounds < 1 or options.calls < 1:
        parser.error(f"--rounds {options.rounds} and --calls {options.calls}: expected >= 1")
    results = {}
    for name, case in CASES.items():
        results[name] = case(options.rounds, options.calls)
        figures = ", ".join(f"{k} {v:.4g}" for k, v in results[name].items()
                            if isinstance(v, float))
        print(f"{name:14s} {figures}  [{results[name]['target']}: "
              f"{'met' if results[name]['met'] else 'MISSED'}]")
    if options.json:
        with open(options.json, "w") as file:
            json.dump({"rounds": options.rounds, "calls": options.calls, "cases": results},
                      file, indent=2)
    if options.check and not all(r["met"] for r in results.values()):
        sys.exit(1)


if __name__ == "__main__":
    main()
