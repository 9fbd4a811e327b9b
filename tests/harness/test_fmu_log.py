"""FMU log messages reach their own instance, and fmpy's logging proxy never points at a
freed logger (which crashes the process at the next FMU that logs).

The crash is reproduced in a child process, so it cannot take the test run with it."""
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from pyharness.exporter import build_fmu
from pyharness.fmu import FMUInstance, read_fmu

ROOT = Path(__file__).resolve().parents[2]
WARNING_MODEL = '''
model LogsWarning "logs a warning once x passes 0.5"
  parameter Real limit = 0.5;
  Real x(start = 0, fixed = true);
equation
  der(x) = 1;
  assert(x < limit, "x above its limit", AssertionLevel.warning);
  annotation(experiment(StopTime = 1));
end LogsWarning;
'''


@pytest.fixture(scope="module")
def warning_fmu(tmp_path_factory):
    d = tmp_path_factory.mktemp("log_fmu")
    (d / "LogsWarning.mo").write_text(WARNING_MODEL)
    return build_fmu(d / "LogsWarning.mo", "LogsWarning", d)


def _child(code):
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)


# a logger= run of fmpy's, its instance freed, then an FMU on fmpy's default callbacks logs
_FREED_LOGGER = '''
    import gc, fmpy
    fmpy.simulate_fmu(PATH, logger=lambda *a: None, stop_time=1.0)
    gc.collect()
    {repair}
    fmpy.simulate_fmu(PATH, stop_time=1.0)
    print("survived")
'''


def test_a_freed_fmpy_logger_crashes_without_the_repair(warning_fmu):
    """The hazard itself (so the next test shows the repair, not luck)."""
    r = _child(f"PATH = {str(warning_fmu)!r}\n" + textwrap.dedent(_FREED_LOGGER.format(repair="")))
    assert r.returncode != 0 and "survived" not in r.stdout


def test_restore_log_proxy_repairs_a_freed_fmpy_logger(warning_fmu):
    repair = "from pyharness.fmu import restore_log_proxy; restore_log_proxy()"
    r = _child(f"PATH = {str(warning_fmu)!r}\n"
               + textwrap.dedent(_FREED_LOGGER.format(repair=repair)))
    assert r.returncode == 0, r.stderr
    assert "survived" in r.stdout
    assert "x above its limit" in r.stdout    # printed, as fmpy's default logger does


def test_after_a_harness_run_fmpy_default_callbacks_still_log(warning_fmu):
    """run_scenario, then a plain fmpy run in the same process (a notebook's order)."""
    r = _child(f'''
        import fmpy
        from pyharness.fmu import FMUInstance, read_fmu
        inst = FMUInstance(read_fmu({str(warning_fmu)!r}), "ModelExchange")
        inst.close()
        fmpy.simulate_fmu({str(warning_fmu)!r}, stop_time=1.0)
        print("survived")
    ''')
    assert r.returncode == 0, r.stderr
    assert "survived" in r.stdout


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_instances_alive_at_once_keep_their_own_messages(warning_fmu, fmi_type):
    """Two instances, one crossing its limit and one not: each log holds only its own."""
    import fmpy
    info = read_fmu(warning_fmu)
    a = FMUInstance(info, fmi_type, instance_name="a")
    b = FMUInstance(info, fmi_type, instance_name="b")
    try:
        b.set_values({"limit": 10.0})
        for inst in (a, b):
            fmpy.simulate_fmu(inst.unzipdir, stop_time=1.0, fmi_type=fmi_type,
                              fmu_instance=inst.fmu, model_description=info.model_description)
        # a logger= run of fmpy's in between does not take the messages away
        fmpy.simulate_fmu(str(warning_fmu), logger=lambda *x: None, stop_time=1.0)
        a.reset()
        fmpy.simulate_fmu(a.unzipdir, stop_time=1.0, fmi_type=fmi_type, fmu_instance=a.fmu,
                          model_description=info.model_description)
    finally:
        a.close()
        b.close()
    assert sum("x above its limit" in m for m in a.log.messages) == 2, a.log.messages
    assert not any("x above its limit" in m for m in b.log.messages), b.log.messages
