"""moshape: multi-objective evolutionary search that compares fitness-shaping strategies.

The C++ library from Python: exact hypervolume and its contributions, kNN entropy, Pareto
sorting and distance indicators on numpy arrays (C-contiguous float64 input is read in place,
and every kernel runs with the GIL released); single runs (`run`, `Optimizer`) with the
settings of `moshape run`; problems and shaping rules written in Python (`register_problem`,
`register_shaping`); studies over seeds x variants and their reports (`study`, `report`,
`load_study`). Ctrl-C (KeyboardInterrupt) stops a run or a study at the next generation.
"""

import json
import os
import re
import sys
import tempfile
from pathlib import Path

from ._moshape import (  # noqa: F401  (the package's public names)
    Error,
    RunResult,
    __version__,
    additive_epsilon,
    algorithms,
    entropy,
    generate,
    hypervolume,
    hypervolume_contributions,
    igd,
    igd_plus,
    non_dominated_indices,
    non_dominated_sort,
    non_domination_ranks,
    problems,
    register_problem,
    register_shaping,
    shapers,
)
from . import _moshape

__all__ = [
    "Error", "Optimizer", "RunResult", "additive_epsilon", "algorithms", "entropy", "generate",
    "hypervolume", "hypervolume_contributions", "igd", "igd_plus", "load_study",
    "non_dominated_indices", "non_dominated_sort", "non_domination_ranks", "problems",
    "register_problem", "register_shaping", "report", "run", "shapers", "study",
]

_SCRIPTS = Path(__file__).resolve().parent / "scripts"


def _table(columns):
    """A dict of equally long arrays as a pandas DataFrame when pandas is installed."""
    try:
        import pandas
    except ImportError:
        return columns
    return pandas.DataFrame(columns)


def _generations(self):
    return _table(self.generations_table)


RunResult.generations = property(
    _generations,
    doc="Every generation's statistics, generations.csv's columns: a pandas DataFrame when "
        "pandas is installed, else a dict of arrays (also as `generations_table`).")


# Problem and rule objects given to run() or Optimizer instead of a spec, by id(), with the
# name each was registered under (the object is kept, so its id is not reused).
_GIVEN = {}


def _spec_of(value, register):
    """A spec string as it is; an object (or class) registered once under a generated name."""
    if isinstance(value, str):
        return value
    found = _GIVEN.get(id(value))
    if found is None:
        base = getattr(value, "__name__", None) or type(value).__name__
        name = "py-" + (re.sub(r"[^a-z0-9]+", "-", base.lower()).strip("-") or "object")
        name = f"{name}-{len(_GIVEN) + 1}"
        register(name, value)
        found = _GIVEN[id(value)] = (value, name)
    return found[1]


def _settings(settings):
    """`problem` and `shaping` given as objects become the names they are registered under."""
    settings = dict(settings)
    if "problem" in settings:
        settings["problem"] = _spec_of(settings["problem"], register_problem)
    if "shaping" in settings:
        settings["shaping"] = _spec_of(settings["shaping"], register_shaping)
    return settings


class Optimizer(_moshape.Optimizer):
    __doc__ = _moshape.Optimizer.__doc__ + """
`problem` and `shaping` may also be objects, as for run()."""

    def __init__(self, **settings):
        super().__init__(**_settings(settings))


def run(*, out=None, log_every=1, callback=None, **settings):
    """One run, as `moshape run` does it; returns a RunResult.

    settings: run.yaml's keys as keyword arguments, with `moshape run`'s defaults (the paper's
    Table 1 settings when `scenario` names a rover scenario file), e.g.
    problem="zdt1", algorithm="nsga2:survival=pruning-crowding", shaping="none", seed=1,
    generations=250, population=100, evaluations=0, reference_point=[1.1, 1.1], threads=1.
    Specs name registered components, a Python problem or rule too; `problem` and `shaping`
    may also be the objects themselves (or their classes), which are then registered once
    under a generated name such as "py-myproblem-1" (run.yaml records that name).

    out: None keeps the run in memory; a path writes the usual run directory there (front.csv,
    genomes.csv, generations.csv, run.yaml, ...), all at once when the run is complete. With
    `checkpoint_every=N` the run saves itself to OUT.checkpoint every N generations; the same
    call resumes from it.
    log_every: thins generations.csv (the result keeps every generation either way).
    callback: called with each generation's statistics (a dict) as the run goes.

    KeyboardInterrupt stops the run at the next generation. A run in memory is lost; a run into
    `out` writes OUT.checkpoint and no run directory, and the same call continues from there.
    """
    if out is not None:
        out = os.fspath(out)
    return _moshape._run(out=out, log_every=log_every, callback=callback, **_settings(settings))


def _spec_file(spec):
    """A spec path as a string, or a dict written where its relative paths keep their meaning.

    A dict's relative paths are relative to the working directory, so it is written there (as
    JSON, which YAML reads) for the call and removed afterwards.
    """
    if isinstance(spec, dict):
        handle, path = tempfile.mkstemp(prefix=".moshape-study-", suffix=".yaml", dir=os.getcwd())
        with os.fdopen(handle, "w") as file:
            json.dump(spec, file)
        return path, True
    return os.fspath(spec), False


def study(spec, out, jobs=2, progress=True, extend=False, dry_run=False):
    """Runs (or resumes, or extends) a study, as `moshape study SPEC --out OUT` does.

    spec: a study spec file, or the same content as a dict (relative paths in it are taken
    relative to the working directory). jobs: trials side by side (0 = one per core); a spec
    naming components written in Python runs its trials one at a time and warns so.
    progress: progress lines on sys.stderr. Rerunning the same call resumes; KeyboardInterrupt
    stops every trial at its next generation, leaving checkpoints the next call continues from.
    Returns a dict of counts: trials, finished_before, ran, failed, cancelled.
    """
    path, temporary = _spec_file(spec)
    try:
        return _moshape._study(path, os.fspath(out), jobs, progress, extend, dry_run)
    finally:
        if temporary:
            os.unlink(path)


def report(directory, baseline="", figures=True, latex=False, references=None):
    """Writes the report of a study directory, as `moshape report DIR` does.

    baseline: the variant the others are compared with, by label or shaping spec (default: the
    study's). figures: draw the figures (matplotlib, run by this interpreter). latex: also write
    tables.tex.
    references: {problem: reference point} recomputes that problem's final hypervolumes from the
    saved fronts. Returns a dict with the paths written (report, stats, html, latex, figures).
    """
    figures_script = str(_SCRIPTS / "report-figures.py") if figures else ""
    render_script = str(_SCRIPTS / "render-rover.py") if figures else ""
    return _moshape._report(os.fspath(directory), baseline, latex, sys.executable,
                            figures_script, render_script,
                            {k: list(v) for k, v in (references or {}).items()})


def load_study(directory):
    """A study's summary.csv (one row per finished trial): a pandas DataFrame when pandas is
    installed, else a dict of columns (numbers as floats where they parse)."""
    path = Path(directory) / "summary.csv"
    if not path.is_file():
        raise ValueError(f"load_study: {path} does not exist; expected a study directory "
                         "(made by moshape.study or `moshape study SPEC --out DIR`)")
    try:
        import pandas
    except ImportError:
        import csv
        with open(path, newline="") as file:
            rows = list(csv.DictReader(file))
        columns = {key: [row[key] for row in rows] for key in (rows[0] if rows else {})}
        for key, values in columns.items():
            try:
                columns[key] = [float(v) for v in values]
            except ValueError:
                pass
        return columns
    return pandas.read_csv(path)
