"""``python -m pyharness``: see :mod:`pyharness.cli`."""

from pyharness.cli import main

raise SystemExit(main())
