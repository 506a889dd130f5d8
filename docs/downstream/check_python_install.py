"""Run by run-downstream.cmake: the installed Python package, imported from the prefix given
first, runs NSGA-II and a study in the directory given second, whose report gets its figures
(the drawing scripts come with the package)."""
import sys

import moshape

prefix_package, study_dir = sys.argv[1], sys.argv[2]
assert moshape.__file__.startswith(prefix_package), moshape.__file__
result = moshape.run(problem="zdt1", population=8, generations=3)
assert result.objectives.shape == (8, 2)
spec = {"problems": [{"name": "zdt1", "problem": "zdt1"}], "shaping": ["none"],
        "budget": {"generations": 3}, "settings": {"population": 8}, "seeds": "1..2"}
assert moshape.study(spec, study_dir, progress=False)["ran"] == 2
assert moshape.report(study_dir)["figures"]
print("the installed Python package ran a study and drew its report")
