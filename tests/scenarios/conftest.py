"""Session-wide cache of scenario runs: each (scenario, interface, overrides)
is simulated once, through the scenario files and the harness's runner
(``pyharness.thesis_table.simulate``)."""

import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


class Runs:
    def __init__(self):
        self.cache = {}

    def __call__(self, name, interface="cs", **overrides):
        from pyharness.thesis_table import simulate
        key = (name, interface, tuple(sorted(overrides.items())))
        if key not in self.cache:
            try:
                self.cache[key] = simulate(name, interface=interface,
                                           overrides=overrides or None)
            except FileNotFoundError as exc:
                pytest.fail(str(exc))
        return self.cache[key]


@pytest.fixture(scope="session")
def runs():
    return Runs()
