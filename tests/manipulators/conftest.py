"""Fixtures of this folder; the helpers live in manipulators_helpers.py (a unique module name,
so test folders do not shadow each other's helpers)."""

from manipulators_helpers import *  # noqa: F401,F403  (fixtures are found through this module)
