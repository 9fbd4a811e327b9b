"""The one schema check every TOML loader runs (pyharness.tomlfile.check_keys)."""

import pytest

from pyharness.errors import SweepError, ToleranceConfigError
from pyharness.tomlfile import INTEGER, NUMBER, check_keys, merge_problems

SCHEMA = {"stop_time": NUMBER, "samples": INTEGER, "name": str, "signals": (list, dict),
          "online": bool}


def test_a_table_that_fits_has_no_problems():
    assert check_keys({"stop_time": 1, "samples": 3, "name": "a", "signals": {},
                       "online": False}, SCHEMA) == []


@pytest.mark.parametrize("data, expected", [
    ({"stoptime": 1.0}, "key 'stoptime': unknown key (did you mean 'stop_time'?)"),
    ({"zzz": 1}, "key 'zzz': unknown key (allowed: name, online, samples, signals, stop_time)"),
    ({"stop_time": True}, "key 'stop_time': expected a finite number, got boolean True"),
    ({"stop_time": float("inf")}, "key 'stop_time': expected a finite number, got float inf"),
    ({"samples": 2.5}, "key 'samples': expected an integer, got float 2.5"),
    ({"samples": True}, "key 'samples': expected an integer, got boolean True"),
    ({"name": 3}, "key 'name': expected a string, got integer 3"),
    ({"online": 1}, "key 'online': expected a boolean, got integer 1"),
    ({"signals": "q1"}, "key 'signals': expected an array or a table, got string 'q1'"),
])
def test_each_problem_is_one_line_naming_the_key(data, expected):
    assert check_keys(data, SCHEMA) == [expected]


def test_nested_tables_are_named_by_their_dotted_path():
    assert check_keys({"atoll": 1}, {"atol": NUMBER}, "scenarios.arm_pd") == [
        "key 'scenarios.arm_pd.atoll': unknown key (did you mean 'atol'?)"]


def test_a_key_flagged_by_the_schema_is_not_reported_twice():
    merged = merge_problems(["key 'a': expected a string, got integer 1"],
                            ["key 'a': must be one of x, y", "key 'b': must be > 0"])
    assert merged == ["key 'a': expected a string, got integer 1", "key 'b': must be > 0"]


def test_tolerance_file_unknown_key_names_file_key_and_close_match(tmp_path):
    from pyharness.tube import load_config
    p = tmp_path / "tolerances.toml"
    p.write_text('[defaults]\natol = 1e-6\nrtoll = 1e-3\n')
    with pytest.raises(ToleranceConfigError) as info:
        load_config(p)
    msg = str(info.value)
    assert str(p) in msg and "key 'defaults.rtoll': unknown key (did you mean 'rtol'" in msg
    assert "\n" not in msg


def test_tolerance_exception_of_the_wrong_type(tmp_path):
    from pyharness.tube import load_config
    p = tmp_path / "tolerances.toml"
    p.write_text('[scenarios.a]\nsignals = ["x"]\n'
                 '[[scenarios.a.exceptions]]\nsignals = ["x"]\natol = "big"\ncomment = "c"\n')
    with pytest.raises(ToleranceConfigError,
                       match=r"key 'scenarios.a.exceptions\[0\].atol': expected a finite number"):
        load_config(p)


def test_parameter_set_file_unknown_key(tmp_path):
    from pyharness.errors import SchemaError
    from pyharness.scenarios import load_parameter_sets
    (tmp_path / "parameter_sets.toml").write_text('[s]\nvalus = { a = 1 }\n')
    with pytest.raises(SchemaError, match=r"key 's.valus': unknown key \(did you mean 'values'"):
        load_parameter_sets(tmp_path)


def test_sweep_key_of_the_wrong_type(tmp_path):
    from pyharness.sweep_design import load_sweep
    p = tmp_path / "s.toml"
    p.write_text('scenario = "arm_pd"\nsamples = "many"\n[parameters]\nplant_R = "10%"\n')
    with pytest.raises(SweepError, match=r"key 'samples': expected an integer, got string"):
        load_sweep(p)
