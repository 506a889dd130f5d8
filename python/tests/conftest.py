"""Shared fixtures: the `moshape` program built beside the package, for side-by-side checks."""

import os
import subprocess
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def cli():
    """Runs the moshape program with arguments; returns its stdout (the run must succeed)."""
    program = os.environ.get("MOSHAPE_CLI")
    if not program:
        pytest.fail("MOSHAPE_CLI is not set: run these tests through ctest (label python)")

    def call(*args, stdin=None):
        done = subprocess.run([program, *map(str, args)], input=stdin, capture_output=True,
                              text=True, check=False)
        assert done.returncode == 0, done.stderr
        return done.stdout

    return call


@pytest.fixture(scope="session")
def source():
    """The source tree (scenarios, specs)."""
    return Path(os.environ.get("MOSHAPE_SOURCE", Path(__file__).resolve().parents[2]))
