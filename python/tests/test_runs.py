"""run() and Optimizer: the same runs as `moshape run`, in memory or in a run directory, the
stepping interface, settings errors and Ctrl-C."""

import csv
import os
import signal
import threading
import time

import numpy as np
import pytest

import moshape

SETTINGS = dict(problem="zdt1", algorithm="nsga2", shaping="none", population=24,
                generations=30, seed=5)


def read_front(directory):
    with open(directory / "front.csv", newline="") as file:
        rows = list(csv.reader(file))
    return rows[0], np.array([[float(v) for v in row[1:-1]] for row in rows[1:]])


def test_a_run_in_memory_equals_the_run_directory_and_the_cli(cli, tmp_path):
    in_memory = moshape.run(**SETTINGS)
    written = moshape.run(out=tmp_path / "python", **SETTINGS)
    cli("run", "--problem", "zdt1", "--algorithm", "nsga2", "--shaping", "none",
        "--population", 24, "--generations", 30, "--seed", 5, "--out", tmp_path / "cli")
    header, python_front = read_front(tmp_path / "python")
    _, cli_front = read_front(tmp_path / "cli")
    assert header == ["member", "f1", "f2", "count"]
    np.testing.assert_array_equal(python_front, cli_front)
    np.testing.assert_array_equal(in_memory.objectives[in_memory.front], cli_front)
    np.testing.assert_array_equal(in_memory.objectives, written.objectives)
    assert in_memory.identity == written.identity
    assert written.directory == str(tmp_path / "python") and in_memory.directory is None
    assert not (tmp_path / "python.checkpoint").exists()


def test_the_result_holds_the_population_and_the_log():
    result = moshape.run(**SETTINGS)
    assert result.genomes.shape == (24, 30) and result.objectives.shape == (24, 2)
    assert len(result.behaviours) == 24 and result.behaviours[0].shape == (1, 30)
    assert result.evaluations == 24 * 31
    assert result.objective_names == ["f1", "f2"] and result.senses == ["min", "min"]
    log = result.generations
    assert list(log["generation"]) == list(range(31))
    assert {"hypervolume", "entropy", "igd_plus"} <= set(log.columns)
    assert log["hypervolume"].iloc[-1] == result.hypervolume
    assert "problem: zdt1" in result.config and "seed: 5" in result.config


def test_an_archive_run_gives_every_members_cell_as_archive_csv_has_it(tmp_path):
    mome = dict(SETTINGS, algorithm="mome:cells=6,front=4,batch=12,cvt_samples=300",
                population=12)
    result = moshape.run(out=tmp_path / "mome", **mome)
    archive = result.archive
    assert archive["descriptor"] == "first-two-variables"
    assert archive["components"] == ["x1", "x2"]
    assert archive["centroids"].shape == (6, 2)
    np.testing.assert_array_equal(archive["descriptors"], result.genomes[:, :2])
    nearest = np.argmin(((archive["descriptors"][:, None, :] -
                          archive["centroids"][None, :, :]) ** 2).sum(axis=2), axis=1)
    np.testing.assert_array_equal(archive["cells"], nearest)
    with open(tmp_path / "mome" / "archive.csv", newline="") as file:
        rows = list(csv.reader(file))
    assert rows[0] == ["member", "cell", "x1", "x2", "f1", "f2"]
    np.testing.assert_array_equal(np.array([[float(v) for v in row] for row in rows[1:]]),
                                  np.column_stack([np.arange(len(result.genomes)),
                                                   archive["cells"], archive["descriptors"],
                                                   result.objectives]))
    assert moshape.run(**SETTINGS).archive is None


def test_maximised_objectives_are_reported_in_their_own_sense(source):
    result = moshape.run(scenario=str(source / "problems/rover/scenarios/exp1-wall.yaml"),
                         generations=3, population=8, seed=2)
    assert result.senses == ["max", "max"]
    assert np.all(result.objectives >= 0)


def test_the_callback_sees_every_generation():
    seen = []
    moshape.run(callback=seen.append, **SETTINGS)
    assert [s["generation"] for s in seen] == list(range(31))
    assert seen[-1]["evaluations"] == 24 * 31


def test_the_optimizer_steps_through_the_same_run():
    optimizer = moshape.Optimizer(**SETTINGS)
    assert optimizer.generation == 0 and not optimizer.done
    while not optimizer.done:
        optimizer.step()
    assert optimizer.generation == 30
    np.testing.assert_array_equal(optimizer.population["objectives"],
                                  moshape.run(**SETTINGS).objectives)
    assert optimizer.stats["evaluations"] == 24 * 31
    assert len(set(optimizer.population["ids"])) == 24
    with pytest.raises(ValueError, match=r"Optimizer.step: the run is done"):
        optimizer.step()


@pytest.mark.parametrize("settings, error, message", [
    (dict(problme="zdt1"), TypeError, r"run\(\) got an unknown setting 'problme'; expected one of:"),
    (dict(population="many"), ValueError, r"population = 'many' is invalid"),
    (dict(problem="zdt9"), ValueError, r"zdt9"),
    (dict(shaping="entropy-bonus:beta=-1"), ValueError, r"beta = '-1' is invalid"),
    (dict(algorithm="nsga2:population=10", population=12), ValueError,
     r"both set population"),
])
def test_bad_settings_are_refused_by_name(settings, error, message):
    with pytest.raises(error, match=message):
        moshape.run(**settings)


def interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_keyboard_interrupt_stops_a_run_and_the_same_call_resumes_it(tmp_path):
    settings = dict(problem="zdt1", population=100, generations=3000, seed=4)
    uninterrupted = moshape.run(**settings)
    started = time.monotonic()
    timer = interrupt_after(0.5)
    try:
        with pytest.raises(KeyboardInterrupt):
            moshape.run(out=tmp_path / "run", **settings)
    finally:
        timer.cancel()
    assert time.monotonic() - started < 2.5  # stopped well before the end
    assert not (tmp_path / "run").exists()  # nothing half-written
    assert sorted(os.listdir(tmp_path)) == ["run.checkpoint"]
    resumed = moshape.run(out=tmp_path / "run", **settings)
    np.testing.assert_array_equal(resumed.objectives, uninterrupted.objectives)
    assert sorted(os.listdir(tmp_path)) == ["run"]


def test_keyboard_interrupt_stops_a_run_in_memory():
    timer = interrupt_after(0.3)
    try:
        with pytest.raises(KeyboardInterrupt):
            moshape.run(problem="zdt1", population=100, generations=1_000_000)
    finally:
        timer.cancel()
