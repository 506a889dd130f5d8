"""The Python tutorial's code (docs/tutorials/python.md), run by ctest (label docs).

It writes into the directory given as its only argument (a temporary one by default).
"""
import sys
import tempfile
from pathlib import Path

# [tutorial:indicators]
import numpy as np
import moshape

front = moshape.generate("sphere", 1000, 3, seed=1)    # (1000, 3) float64, C order
print(moshape.hypervolume(front, [1.1, 1.1, 1.1]))     # read in place, no copy
rewards = np.array([[1.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
print(moshape.hypervolume(rewards, [2, -2, 2], maximise=[False, True, False]))
contributions = moshape.hypervolume_contributions(front, [1.1, 1.1, 1.1])
print(contributions.argmin(), contributions.min())
trajectories = np.random.default_rng(1).random((75, 25, 4))  # 75 sets of 25 samples
print(moshape.entropy(trajectories, k=5)[:3])           # one estimate per set
print(moshape.non_domination_ranks(np.array([[1, 2], [2, 1], [2, 2]])))
# [tutorial:indicators]

# [tutorial:run]
result = moshape.run(problem="zdt1", algorithm="nsga2", shaping="none",
                     population=40, generations=100, seed=1)
print(result.hypervolume, len(result.front))
print(result.objectives[result.front][:2])              # front.csv's first rows
print(result.generations[["generation", "hypervolume", "igd_plus"]].tail(2))
# [tutorial:run]

# [tutorial:optimizer]
optimizer = moshape.Optimizer(problem="zdt1", population=40, generations=100, seed=1)
while not optimizer.done:
    optimizer.step()
    if optimizer.generation % 50 == 0:
        print(optimizer.generation, optimizer.stats["hypervolume"])
assert np.array_equal(optimizer.population["objectives"], result.objectives)
# [tutorial:optimizer]


# [tutorial:problem]
class Fonseca:
    """Fonseca and Fleming's problem: two objectives on [-4, 4]^d, a concave front."""

    senses = ["min", "min"]
    reference_point = [1.1, 1.1]

    def __init__(self, d=3):
        self.bounds = (np.full(d, -4.0), np.full(d, 4.0))

    def evaluate(self, X):                     # X: (n, d), the whole population at once
        shift = 1 / np.sqrt(X.shape[1])
        f1 = 1 - np.exp(-((X - shift) ** 2).sum(axis=1))
        f2 = 1 - np.exp(-((X + shift) ** 2).sum(axis=1))
        return np.stack([f1, f2], axis=1)      # (n, 2), in the problem's own sense


moshape.register_problem("fonseca", Fonseca, parameters={"d": 3})
result = moshape.run(problem="fonseca:d=5", population=40, generations=50, seed=2)
print(result.genomes.shape, result.hypervolume)
# [tutorial:problem]


# [tutorial:rule]
class SpreadBonus:
    """Rewards members far from the others in objective space: each objective minus `weight`
    times the distance to the nearest other member."""

    def __init__(self, weight=0.1):
        self.weight = weight

    def shape(self, view):                     # view.raw: (n, m), every objective minimised
        distances = np.linalg.norm(view.raw[:, None, :] - view.raw[None, :, :], axis=2)
        np.fill_diagonal(distances, np.inf)
        return view.raw - self.weight * distances.min(axis=1)[:, None]


moshape.register_shaping("spread-bonus", SpreadBonus, parameters={"weight": 0.1})
# [tutorial:rule]

out = Path(sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp())

# [tutorial:study]
spec = {
    "name": "spread-bonus",
    "problems": [{"name": "fonseca", "problem": "fonseca"}, {"name": "zdt1", "problem": "zdt1"}],
    "shaping": ["none", "spread-bonus:weight=0.1"],
    "budget": {"generations": 60},
    "settings": {"population": 40},
    "seeds": "1..6",
    "baseline": "none",
}
moshape.study(spec, out / "study", jobs=1, progress=False)  # rerun: it resumes
summary = moshape.load_study(out / "study")             # summary.csv as a DataFrame
print(summary.groupby(["problem", "variant"])["hypervolume"].mean().round(4))
written = moshape.report(out / "study")                 # report.md, stats.csv, index.html
print(Path(written["report"]).name, len(written["figures"]), "figures")
# [tutorial:study]
