"""Problems and shaping rules written in Python: registered once, named by run(), Optimizer and
study() like built-in ones; their exceptions come back as themselves."""

import traceback

import numpy as np
import pytest

import moshape


class Schaffer:
    """Schaffer's N.1 on [-10, 10]^d (two objectives), evaluated on a batch; it counts calls."""

    senses = ["min", "min"]
    objective_names = ["square", "shifted"]
    reference_point = [120.0, 120.0]

    def __init__(self, d=2, shift=2.0):
        self.bounds = (np.full(d, -10.0), np.full(d, 10.0))
        self.shift = shift
        self.batches = []

    def evaluate(self, X):
        self.batches.append(len(X))
        return np.stack([(X ** 2).mean(axis=1), ((X - self.shift) ** 2).mean(axis=1)], axis=1)


SCHAFFER = Schaffer()
moshape.register_problem("py-schaffer", SCHAFFER, summary="Schaffer N.1")
moshape.register_problem("py-schaffer-sized", Schaffer, parameters={"d": 2, "shift": 2.0})


class Walk:
    """A problem with behaviours: each genome traces a 5-step path of 2-D points."""

    bounds = (np.zeros(4), np.ones(4))
    senses = ["max", "min"]
    reference_point = [-1.0, 5.0]

    def evaluate(self, X):
        steps = np.linspace(0.0, 1.0, 5)[None, :, None]
        paths = X[:, None, :2] + steps * X[:, None, 2:]
        return np.stack([X.sum(axis=1), (X ** 2).sum(axis=1)], axis=1), paths


moshape.register_problem("py-walk", Walk())


class Identity:
    """A shaping rule that changes nothing (so the run equals shaping none) and keeps what it saw."""

    views = []

    def shape(self, view):
        Identity.views.append(view)
        return view.raw


class Penalty:
    """Adds `weight` times the squared genome norm to every objective."""

    def __init__(self, weight=1.0, power=2):
        self.weight = weight
        self.power = power

    def shape(self, view):
        return view.raw + self.weight * (np.abs(view.genomes) ** self.power).sum(axis=1)[:, None]


moshape.register_shaping("py-identity", Identity())
moshape.register_shaping("py-penalty", Penalty, parameters={"weight": 1.0, "power": 2})


def test_a_python_problem_runs_and_its_values_are_its_own():
    SCHAFFER.batches.clear()
    result = moshape.run(problem="py-schaffer", population=20, generations=10, seed=3)
    np.testing.assert_array_equal(result.objectives, Schaffer().evaluate(result.genomes))
    assert result.objective_names == ["square", "shifted"]
    assert SCHAFFER.batches == [20] * 11  # one batch per generation
    assert result.hypervolume > 0  # the reference point came from the class
    again = moshape.run(problem="py-schaffer", population=20, generations=10, seed=3)
    np.testing.assert_array_equal(result.objectives, again.objectives)


def test_problem_parameters_reach_the_class():
    result = moshape.run(problem="py-schaffer-sized:d=3,shift=4", population=12, generations=2)
    assert result.genomes.shape == (12, 3)
    np.testing.assert_allclose(result.objectives, Schaffer(3, 4.0).evaluate(result.genomes))
    assert "py-schaffer-sized" in moshape.problems()


def test_behaviours_and_senses_of_a_python_problem():
    result = moshape.run(problem="py-walk", shaping="entropy-bonus:beta=0.05,k=2",
                         population=16, generations=5, seed=1)
    assert result.behaviours[0].shape == (5, 2)
    assert result.senses == ["max", "min"]
    values, paths = Walk().evaluate(result.genomes)
    np.testing.assert_array_equal(result.objectives, values)
    np.testing.assert_array_equal(result.behaviours[3], paths[3])
    assert np.isfinite(result.generations["entropy"].iloc[-1])


def test_a_python_rule_that_changes_nothing_gives_the_run_without_shaping():
    Identity.views.clear()
    shaped = moshape.run(problem="zdt2", shaping="py-identity", population=16, generations=8)
    plain = moshape.run(problem="zdt2", shaping="none", population=16, generations=8)
    np.testing.assert_array_equal(shaped.objectives, plain.objectives)
    views = Identity.views
    assert [v.generation for v in views] == list(range(9))
    first = views[0]
    assert first.raw.shape == (16, 2) and first.genomes.shape == (16, 30)
    assert first.senses == ["min", "min"] and first.progress == 0.0
    assert len(first.behaviours) == 16 and first.behaviours[0].shape == (1, 30)
    assert sorted(first.ids) == list(range(16)) and list(first.ages) == [0] * 16
    assert views[1].raw.shape == (32, 2)  # parents and offspring together
    assert 0 < views[4].progress < views[8].progress <= 1


def test_rule_parameters_reach_the_class_and_change_the_run():
    heavy = moshape.run(problem="zdt1", shaping="py-penalty:weight=5,power=1", population=16,
                        generations=10)
    none = moshape.run(problem="zdt1", shaping="py-penalty:weight=0", population=16,
                       generations=10)
    plain = moshape.run(problem="zdt1", population=16, generations=10)
    np.testing.assert_array_equal(none.objectives, plain.objectives)
    assert not np.array_equal(heavy.objectives, plain.objectives)
    assert "shaping: py-penalty:weight=5,power=1" in heavy.config
    with pytest.raises(ValueError, match=r"power = '1.5' is invalid; expected an integer"):
        moshape.run(problem="zdt1", shaping="py-penalty:power=1.5")


class Alternating:
    """A rule with memory: every other call it adds a tenth of the other objective."""

    restored = 0  # copies made by unpickling (copy.deepcopy too takes this path)

    def __init__(self):
        self.calls = 0

    def __setstate__(self, state):
        Alternating.restored += 1
        self.__dict__.update(state)

    def shape(self, view):
        self.calls += 1
        return view.raw + (self.calls % 2) * 0.1 * view.raw[:, ::-1]


moshape.register_shaping("py-alternating", Alternating)


def test_a_python_rule_is_checkpointed_with_its_memory(tmp_path):
    settings = dict(problem="zdt1", shaping="py-alternating", population=12, generations=20,
                    seed=6, checkpoint_every=5)

    def fail_at_twelve(stats):
        if stats["generation"] == 12:
            raise RuntimeError("stop at 12")

    with pytest.raises(RuntimeError, match="stop at 12"):
        moshape.run(out=tmp_path / "run", callback=fail_at_twelve, **settings)
    assert (tmp_path / "run.checkpoint").exists() and not (tmp_path / "run").exists()
    Alternating.restored = 0
    resumed = moshape.run(out=tmp_path / "run", **settings)  # from generation 10
    copies_resuming = Alternating.restored
    Alternating.restored = 0
    uninterrupted = moshape.run(out=tmp_path / "fresh", **settings)
    assert copies_resuming == Alternating.restored + 1  # the checkpoint's rule, unpickled
    np.testing.assert_array_equal(resumed.objectives, uninterrupted.objectives)
    flat = dict(settings, shaping="none")
    assert not np.array_equal(moshape.run(**flat).objectives, uninterrupted.objectives)


def test_objects_may_be_given_instead_of_names():
    problem = Schaffer(d=3)
    result = moshape.run(problem=problem, shaping=Penalty(weight=0.0), population=8,
                         generations=2)
    assert "problem: py-schaffer-" in result.config and "shaping: py-penalty-" in result.config
    np.testing.assert_array_equal(result.objectives, Schaffer(3).evaluate(result.genomes))
    again = moshape.run(problem=problem, population=8, generations=2)
    assert again.config.split("problem: ")[1].split()[0] == \
        result.config.split("problem: ")[1].split()[0]  # registered once
    optimizer = moshape.Optimizer(problem=Walk, population=8, generations=1)
    optimizer.step()
    assert optimizer.done and "problem: py-walk-" in optimizer.config


def test_the_optimizer_takes_python_components():
    optimizer = moshape.Optimizer(problem="py-schaffer", shaping="py-penalty:weight=0.1",
                                  population=8, generations=3)
    while not optimizer.done:
        optimizer.step()
    assert optimizer.population["objectives"].shape == (8, 2)


class Failing:
    bounds = (np.zeros(2), np.ones(2))
    senses = ["min", "min"]
    reference_point = [2.0, 2.0]

    def evaluate(self, X):
        return self.divide(X)

    def divide(self, X):
        return X / 0 if len(X) < 0 else 1 // 0


class WrongShape(Failing):
    def evaluate(self, X):
        return X[:, :1]


class FailingRule:
    def shape(self, view):
        if view.generation == 2:
            raise KeyError("generation two")
        return view.raw


moshape.register_problem("py-failing", Failing())
moshape.register_problem("py-wrong-shape", WrongShape())
moshape.register_shaping("py-failing-rule", FailingRule())


def test_exceptions_in_user_code_come_back_as_themselves_with_their_traceback():
    with pytest.raises(ZeroDivisionError) as raised:
        moshape.run(problem="py-failing", population=4, generations=2)
    assert "divide" in "".join(traceback.format_tb(raised.value.__traceback__))
    with pytest.raises(KeyError, match="generation two"):
        moshape.run(problem="zdt1", shaping="py-failing-rule", population=4, generations=5)
    with pytest.raises(ValueError, match=r"problem 'py-wrong-shape': evaluate returned F of "
                                         r"shape \(4, 1\); expected \(4, 2\)"):
        moshape.run(problem="py-wrong-shape", population=4, generations=2)
    # the module still works afterwards
    assert moshape.run(problem="py-schaffer", population=4, generations=1).objectives.shape == (4, 2)


def test_registration_errors_name_the_problem():
    with pytest.raises(ValueError, match=r"name is taken|already"):
        moshape.register_problem("zdt1", Failing())
    with pytest.raises(ValueError, match=r"parameter x has default 'a'; expected an int or a float"):
        moshape.register_shaping("py-bad-parameters", Penalty, parameters={"x": "a"})

    class NoSenses:
        bounds = (np.zeros(2), np.ones(2))

        def evaluate(self, X):
            return X

    moshape.register_problem("py-no-senses", NoSenses())
    with pytest.raises(ValueError, match=r"problem 'py-no-senses': the object has no `senses`"):
        moshape.run(problem="py-no-senses")


def test_a_study_with_python_components_runs_its_trials_one_at_a_time(tmp_path):
    spec = {"name": "python-components",
            "problems": [{"name": "schaffer", "problem": "py-schaffer"}],
            "shaping": ["none", "py-penalty:weight=0.5"],
            "budget": {"generations": 5}, "settings": {"population": 8}, "seeds": "1..2",
            "baseline": "none"}
    with pytest.warns(UserWarning, match=r"components written in Python \(py-penalty, "
                                         r"py-schaffer\).*one at a time \(jobs = 1 instead of 2\)"):
        outcome = moshape.study(spec, tmp_path / "study", jobs=2, progress=False)
    assert outcome["ran"] == 4 and outcome["failed"] == 0
    summary = moshape.load_study(tmp_path / "study")
    assert len(summary) == 4
    report = moshape.report(tmp_path / "study", figures=False)
    assert "schaffer" in open(report["report"]).read()
