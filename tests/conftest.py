"""Fixtures of the whole suite."""
import pytest

from pyharness.fmu import restore_log_proxy


@pytest.fixture(autouse=True)
def fmpy_log_proxy_guard():
    """fmpy formats FMU messages in a native proxy with ONE global pointer to the Python
    logger registered last; a test that simulates with its own ``logger=`` callback leaves
    it pointing at freed memory once that callback is gone, and the next FMU that logs in
    the same process (a later test, or another test on the same worker) would crash the
    run. Before and after every test the proxy points at the harness's process-wide logger."""
    restore_log_proxy()
    yield
    restore_log_proxy()
