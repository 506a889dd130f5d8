"""Indicators on numpy arrays: values (moocore's own test cases, numpy brute force, the CLI on
the same inputs), reading in place, the GIL, and the errors."""

import itertools
import threading
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

import moshape

# moocore's input1.dat, sets 1 and 2 (moocore's tests: hypervolume 90.46272765 and
# 53.969708954 at reference (10, 10)).
INPUT1_SET1 = np.array([
    [8.075596533325871, 2.407025535604223], [8.660944458216182, 3.640501439918415],
    [0.20816431319298268, 4.6227546908596], [4.881432799420187, 9.094731372977776],
    [0.22997366985771173, 1.11772205048885], [1.516436358882681, 3.079337313149435],
    [6.081528410951497, 4.587438533417284], [2.3530968030921873, 0.79055172368896],
    [8.747545403381238, 1.715758619635774], [0.587994749876203, 0.738911812540355]])
INPUT1_SET2 = np.array([
    [8.588487717331967, 3.697813130763315], [1.5964887994915449, 5.98825094023213],
    [5.281236703887404, 3.478009688558058], [2.1631595210668535, 4.73944349565763],
    [9.579301384819974, 5.792432363411047], [2.858913413972806, 4.49240941089634],
    [0.9746867640001433, 7.65893643549851], [6.476482371060755, 2.812416196675602],
    [5.8451856377290525, 6.09190964383117], [0.5317308719460216, 9.73244829021451]])


def brute_force_hypervolume(points, reference):
    """Inclusion-exclusion over the boxes [p, reference] of the points inside (tiny sets)."""
    inside = [p for p in points if np.all(p < reference)]
    total = 0.0
    for size in range(1, len(inside) + 1):
        for subset in itertools.combinations(inside, size):
            corner = np.max(subset, axis=0)
            total += (-1) ** (size + 1) * np.prod(reference - corner)
    return total


def dominates(a, b):
    return np.all(a <= b) and np.any(a < b)


def test_moocore_values():
    assert moshape.hypervolume(INPUT1_SET1, [10, 10]) == pytest.approx(90.46272765, rel=1e-9)
    assert moshape.hypervolume(INPUT1_SET2, [10, 10]) == pytest.approx(53.969708954, rel=1e-9)
    duplicated = np.loadtxt(Path(__file__).parent / "data" / "moocore-duplicated3.inp")
    reference = [-14324, -14906, -14500, -14654, -14232, -14093]
    assert moshape.hypervolume(duplicated, reference) == pytest.approx(1.52890128312393e20,
                                                                       rel=1e-12)
    assert moshape.hypervolume([[1, 0, 1], [0, 1, 0]], [2, 2, 2]) == 5.0
    assert moshape.hypervolume([[1, 0, 1], [0, -1, 0]], np.array([2, -2, 2.0]),
                               maximise=[False, True, False]) == 5.0
    assert moshape.hypervolume([[-1, 0, -1], [0, -1, 0]], [-2, -2, -2], maximise=True) == 5.0


@pytest.mark.parametrize("m", [2, 3, 4, 5, 6])
def test_hypervolume_and_contributions_against_brute_force(m):
    rng = np.random.default_rng(m)
    reference = np.full(m, 1.1)
    for _ in range(5):
        points = rng.random((7, m))
        points[3] = points[1]  # a duplicate
        expected = brute_force_hypervolume(points, reference)
        assert moshape.hypervolume(points, reference) == pytest.approx(expected, rel=1e-12)
        contributions = moshape.hypervolume_contributions(points, reference)
        for i in range(len(points)):
            rest = np.delete(points, i, axis=0)
            exclusive = expected - brute_force_hypervolume(rest, reference)
            assert contributions[i] == pytest.approx(exclusive, rel=1e-9, abs=1e-12)


def test_maximise_per_objective_equals_negated_minimisation():
    rng = np.random.default_rng(7)
    points = rng.random((40, 3))
    flags = [True, False, True]
    reference = np.array([-0.1, 1.1, -0.1])
    negated = points * np.where(flags, -1.0, 1.0)
    assert moshape.hypervolume(points, reference, maximise=flags) == moshape.hypervolume(
        negated, reference * np.where(flags, -1.0, 1.0))
    np.testing.assert_array_equal(
        moshape.non_domination_ranks(points, maximise=flags),
        moshape.non_domination_ranks(negated))


def test_the_cli_gives_the_same_values(cli, tmp_path):
    points = moshape.generate("sphere", 200, 4, seed=3)
    text = "\n".join(" ".join(repr(v) for v in row) for row in points) + "\n"
    assert float(cli("hv", "-r", "1.1 1.1 1.1 1.1", stdin=text)) == moshape.hypervolume(
        points, [1.1] * 4)
    contributions = [float(v) for v in cli("hv", "-r", "1.1 1.1 1.1 1.1", "--contributions",
                                           stdin=text).split()]
    np.testing.assert_array_equal(contributions,
                                  moshape.hypervolume_contributions(points, [1.1] * 4))
    samples = moshape.generate("uniform", 25, 4, seed=5)
    sample_text = "\n".join(" ".join(repr(v) for v in row) for row in samples) + "\n"
    assert float(cli("entropy", "-k", "5", stdin=sample_text)) == moshape.entropy(samples, k=5)
    assert float(cli("entropy", "--estimator", "kl", "-k", "3", stdin=sample_text)) == \
        moshape.entropy(samples, k=3, estimator="kl")


def test_cli_maximise_takes_one_flag_per_objective(cli):
    text = "1 0 1\n0 -1 0\n"
    assert float(cli("hv", "-r", "2 -2 2", "--maximise=0,1,0", stdin=text)) == 5.0
    assert float(cli("hv", "-r", "-2 -2 -2", "--maximise", stdin="-1 0 -1\n0 -1 0\n")) == 5.0


@pytest.mark.parametrize("kind", ["sphere", "gaussian", "uniform"])
def test_generate_matches_the_cli(cli, kind):
    points = moshape.generate(kind, 30, 3, seed=11)
    from_cli = np.array([[float(v) for v in line.split()]
                         for line in cli("generate", "--kind", kind, "-n", 30, "-m", 3,
                                         "--seed", 11).splitlines() if line.strip()])
    np.testing.assert_array_equal(points, from_cli)


def brute_force_knn_proxy(samples, k, floor=1e-12):
    distances = np.sqrt(((samples[:, None, :] - samples[None, :, :]) ** 2).sum(-1))
    np.fill_diagonal(distances, np.inf)
    kth = np.sort(distances, axis=1)[:, k - 1]
    return np.mean(np.log(kth + floor))


def test_entropy_against_brute_force_and_batches():
    rng = np.random.default_rng(3)
    batch = rng.random((75, 25, 4))
    estimates = moshape.entropy(batch, k=5)
    assert estimates.shape == (75,)
    for s in range(75):
        assert estimates[s] == moshape.entropy(batch[s], k=5)
        assert estimates[s] == pytest.approx(brute_force_knn_proxy(batch[s], 5), rel=1e-12)
    assert moshape.entropy(rng.random((5, 2)), k=5) == 0.0  # N <= k


def test_non_dominated_sorting_against_brute_force():
    rng = np.random.default_rng(4)
    points = rng.integers(0, 6, size=(60, 3)).astype(float)
    ranks = moshape.non_domination_ranks(points)
    fronts = moshape.non_dominated_sort(points)
    remaining = set(range(len(points)))
    for rank, front in enumerate(fronts):
        expected = sorted(i for i in remaining
                          if not any(dominates(points[j], points[i]) for j in remaining))
        assert list(front) == expected
        assert all(ranks[i] == rank for i in front)
        remaining -= set(expected)
    assert not remaining
    np.testing.assert_array_equal(moshape.non_dominated_indices(points), fronts[0])


def test_distance_indicators_against_numpy():
    rng = np.random.default_rng(5)
    approximation = rng.random((30, 3))
    reference_set = rng.random((50, 3))
    difference = approximation[None, :, :] - reference_set[:, None, :]
    igd = np.mean(np.min(np.sqrt((difference ** 2).sum(-1)), axis=1))
    igd_plus = np.mean(np.min(np.sqrt((np.maximum(difference, 0) ** 2).sum(-1)), axis=1))
    epsilon = np.max(np.min(np.max(difference, axis=2), axis=1))
    assert moshape.igd(approximation, reference_set) == pytest.approx(igd, rel=1e-12)
    assert moshape.igd_plus(approximation, reference_set) == pytest.approx(igd_plus, rel=1e-12)
    assert moshape.additive_epsilon(approximation, reference_set) == pytest.approx(epsilon,
                                                                                  rel=1e-12)


def test_c_contiguous_float64_input_is_not_copied():
    points = moshape.generate("sphere", 400_000, 2, seed=1)  # 6.4 MB
    reference = [1.1, 1.1]
    expected = moshape.hypervolume(points, reference)

    def peak_of(call):
        tracemalloc.start()
        try:
            value = call()
            return value, tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()

    value, peak = peak_of(lambda: moshape.hypervolume(points, reference))
    assert value == expected and peak < 1_000_000
    fortran = np.asfortranarray(points)
    value, peak = peak_of(lambda: moshape.hypervolume(fortran, reference))
    assert value == expected and peak >= points.nbytes  # converted once
    value, peak = peak_of(lambda: moshape.entropy(points[:1000].copy().reshape(10, 100, 2)))
    assert peak < 100_000
    value, peak = peak_of(lambda: moshape.hypervolume(points, [-0.1, -0.1], maximise=True))
    assert peak < 1_000_000  # the negated copy is C++ memory, not numpy's


def test_the_gil_is_released_inside_kernels():
    batch = np.random.default_rng(1).random((2000, 400, 3))
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)

    worker = threading.Thread(target=count)
    worker.start()
    try:
        before = len(ticks)
        moshape.entropy(batch, k=5)  # about a second of C++
        during = len(ticks) - before
    finally:
        stop.set()
        worker.join()
    assert during > 1000


@pytest.mark.parametrize("call, message", [
    (lambda: moshape.hypervolume(np.ones(3), [1, 1]),
     r"hypervolume: points has shape \(3,\); expected a 2-D array of shape \(n points, m objectives\)"),
    (lambda: moshape.hypervolume(np.ones((2, 3)), [1, 1]),
     r"hypervolume: reference has shape \(2,\); expected shape \(m objectives,\), \(3,\) here"),
    (lambda: moshape.hypervolume(np.ones((2, 2), dtype=complex), [1, 1]),
     r"hypervolume: points has dtype complex128; expected real numbers"),
    (lambda: moshape.hypervolume([["a", "b"]], [1, 1]),
     r"points has dtype <U1; expected real numbers"),
    (lambda: moshape.hypervolume(np.ones((2, 2)), [1, 1], maximise=[True]),
     r"hypervolume: maximise is \[True\]; expected a bool, or one bool per objective \(2 here\)"),
    (lambda: moshape.hypervolume([[np.nan, 1.0]], [2, 2]),
     r"hypervolume: point 0, objective 0 is NaN"),
    (lambda: moshape.entropy(np.ones((2, 3, 4, 5))),
     r"entropy: samples has shape \(2, 3, 4, 5\); expected a 2-D array"),
    (lambda: moshape.entropy(np.ones((9, 2)), estimator="nn"),
     r"entropy estimator 'nn' is not one of: proxy, kl"),
    (lambda: moshape.igd(np.ones((2, 2)), np.ones((2, 3))),
     r"igd: reference_set has shape \(2, 3\) but approximation has 2 objectives"),
    (lambda: moshape.generate("cube", 3, 2),
     r"point set kind 'cube' is unknown; expected one of: sphere, gaussian, uniform"),
])
def test_bad_input_is_a_value_error_naming_it(call, message):
    with pytest.raises(ValueError, match=message):
        call()
