"""Fixtures of this folder; the helpers live in cosim_helpers.py (a unique module name,
so test folders do not shadow each other's helpers)."""

from cosim_helpers import *  # noqa: F401,F403  (fixtures are found through this module)
