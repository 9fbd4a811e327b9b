"""Fixtures of the conformance suite; helpers live in conformance_helpers.py."""

from conformance_helpers import *  # noqa: F401,F403  (fixtures are found through this module)
