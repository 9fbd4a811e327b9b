"""Fixtures of the plot tests."""
import pytest

from pyharness import animation


@pytest.fixture(autouse=True)
def few_gif_frames(monkeypatch):
    """GIFs of 12 frames (2 per second of animation) instead of 72: what the tests check
    of an animation (size, frames > 10, what each frame shows) does not need more, and
    every frame is a full figure drawn and saved."""
    defaults = dict(animation.animate_arm.__kwdefaults__)
    defaults["fps"] = 2
    monkeypatch.setattr(animation.animate_arm, "__kwdefaults__", defaults)
