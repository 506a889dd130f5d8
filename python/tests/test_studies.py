"""study(), report() and load_study(): the same study as `moshape study`, resumed, interrupted
and reported."""

import os
import signal
import threading

import numpy as np
import pytest

import moshape

SPEC = {"name": "python-study",
        "problems": [{"name": "zdt1", "problem": "zdt1"}, {"name": "dtlz2", "problem": "dtlz2"}],
        "shaping": ["none", "entropy-bonus:beta=[0.05],k=5"],
        "budget": {"generations": 15}, "settings": {"population": 12}, "seeds": "1..3",
        "baseline": "none"}


def write_spec(path, spec):
    import json
    path.write_text(json.dumps(spec))
    return path


def test_a_dict_spec_runs_the_study_the_cli_runs(cli, tmp_path):
    outcome = moshape.study(SPEC, tmp_path / "python", jobs=2, progress=False)
    assert outcome == {"trials": 12, "finished_before": 0, "ran": 12, "failed": 0,
                       "cancelled": 0, "directory": str(tmp_path / "python")}
    cli("study", write_spec(tmp_path / "spec.yaml", SPEC), "--out", tmp_path / "cli",
        "--jobs", 1)
    python = moshape.load_study(tmp_path / "python").sort_values(["problem", "variant", "seed"])
    from_cli = moshape.load_study(tmp_path / "cli").sort_values(["problem", "variant", "seed"])
    assert len(python) == 12
    np.testing.assert_array_equal(python["hypervolume"].to_numpy(),
                                  from_cli["hypervolume"].to_numpy())
    assert not list(tmp_path.glob(".moshape-study-*")) and not list(
        os.path.basename(p) for p in os.listdir(".") if p.startswith(".moshape-study-"))


def test_rerunning_resumes_and_reports(tmp_path):
    moshape.study(SPEC, tmp_path / "study", progress=False)
    again = moshape.study(SPEC, tmp_path / "study", progress=False)
    assert again["ran"] == 0 and again["finished_before"] == 12
    report = moshape.report(tmp_path / "study", latex=True)
    text = open(report["report"]).read()
    # The variant is labelled by its rule (the one spec of it), its spec shown beside it.
    assert "| entropy-bonus |" in text and "entropy-bonus:beta=0.05" in text and "Wilcoxon" in text
    assert report["figures"] and all(os.path.isfile(f) for f in report["figures"])
    assert os.path.isfile(report["html"]) and os.path.isfile(report["latex"])
    with pytest.raises(ValueError, match=r"baseline = 'nothing' is invalid"):
        moshape.report(tmp_path / "study", baseline="nothing", figures=False)


def test_relative_paths_of_a_dict_spec_are_taken_from_the_working_directory(source, tmp_path,
                                                                            monkeypatch):
    monkeypatch.chdir(source)
    spec = {"name": "rover", "problems": [
        {"name": "exp1", "scenario": "problems/rover/scenarios/exp1-wall.yaml",
         "reference_point": [-1, -1]}],
        "shaping": ["none"], "budget": {"generations": 2}, "settings": {"population": 8},
        "seeds": "1..2"}
    outcome = moshape.study(spec, tmp_path / "rover", progress=False)
    assert outcome["ran"] == 2
    assert not [p for p in os.listdir(source) if p.startswith(".moshape-study-")]


def test_keyboard_interrupt_stops_a_study_and_the_next_call_resumes_it(tmp_path):
    spec = dict(SPEC, problems=[{"name": "zdt1", "problem": "zdt1"}], shaping=["none"],
                budget={"generations": 200_000}, seeds="1..2", checkpoint_every=1000)
    spec.pop("baseline")
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            moshape.study(spec, tmp_path / "long", jobs=2, progress=False)
    finally:
        timer.cancel()
    checkpoints = list((tmp_path / "long").glob("trials/*/seed-*.checkpoint"))
    assert len(checkpoints) == 2
    assert not list((tmp_path / "long").glob("trials/*/seed-1"))  # no trial finished
    dry = moshape.study(spec, tmp_path / "long", dry_run=True, progress=False)
    assert dry["finished_before"] == 0


def test_load_study_refuses_a_directory_without_a_summary(tmp_path):
    with pytest.raises(ValueError, match=r"summary.csv does not exist; expected a study directory"):
        moshape.load_study(tmp_path)
