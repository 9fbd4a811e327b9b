"""Specification section 8.3.5 (when-equations), 8.5 (events and synchronization), 3.7.5
(pre, edge, change, sample, initial) and 11.1.2 (when-statements): at an event instant the
active equations of every when-clause are solved together with the rest of the model, in
whatever order the source gives them; pre(v) is the only way to read the value from before
the event. References: event-by-event NumPy loops and closed-form event times."""
import numpy as np
import pytest

from conformance_helpers import BOTH, at, export, line_in, simulate
from pyharness.exporter.errors import ModelError

MO = "WhenEvents.mo"


def pi_reference(Ts=0.1, kp=2.0, ki=0.5, stop=1.0):
    """integ_k = integ_{k-1} + Ts*e(t_k), u_k = kp*e(t_k) + ki*integ_k at t_k = k*Ts."""
    out, integ = [], 0.0
    for k in range(int(round(stop / Ts)) + 1):
        e = 1 - 0.5 * k * Ts
        integ += Ts * e
        out.append((k * Ts, integ, kp * e + ki * integ))
    return out


@BOTH
@pytest.mark.parametrize("cls", ["PIInOrder", "PIReversed"])
def test_clause_equations_read_new_values(cfmu, fmi_type, cls):
    r = simulate(cfmu(MO, f"WhenEvents.{cls}"), ["integ", "u"], stop=1.0, dt=0.05,
                 fmi_type=fmi_type)
    for tk, integ, u in pi_reference()[:-1]:
        tm = tk + 0.05                       # midway between ticks
        assert at(r, tm, "integ") == pytest.approx(integ, abs=1e-12), tm
        assert at(r, tm, "u") == pytest.approx(u, abs=1e-12), tm


@BOTH
def test_two_clocks_share_a_tick(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.TwoClocks"), ["fast", "slow", "slowFirst"], stop=1.0,
                 dt=0.05, fmi_type=fmi_type)
    T = 0.2
    for k in range(5):
        tm = k * T + 0.05                    # after the shared tick k*T, before (k+1/2)*T
        assert at(r, tm, "fast") == 2 * k + 1, tm
        assert at(r, tm, "slow") == 2 * k + 1, tm       # the fast clause's new value
        assert at(r, tm, "slowFirst") == 2 * k + 1, tm  # whatever the source order


@BOTH
def test_clauses_linked_through_a_continuous_equation(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.ThroughContinuous"), ["a", "b", "c"], stop=1.0, dt=0.05,
                 fmi_type=fmi_type)
    for k in range(10):
        tm = 0.1 * k + 0.05
        assert at(r, tm, "a") == k + 1
        assert at(r, tm, "c") == pytest.approx(2 * (k + 1), abs=1e-12)
        assert at(r, tm, "b") == pytest.approx(2 * (k + 1) + 0.5, abs=1e-12), tm


@BOTH
def test_relation_triggered_chain(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.RelationChain"), ["n", "m", "t1", "t2"], stop=2.5,
                 dt=0.01, fmi_type=fmi_type)
    crossings = [1 / 12 + k for k in range(3)]         # sin(2 pi t) = 0.5, rising
    for k, tc in enumerate(crossings):
        tm = round(tc + 0.2, 2)
        assert at(r, tm, "n") == k + 1
        assert at(r, tm, "m") == 10 * (k + 1)
        assert at(r, tm, "t1") == pytest.approx(tc, abs=1e-6)
        assert at(r, tm, "t2") == pytest.approx(tc + 1, abs=1e-6)
    assert at(r, 0.05, "n") == 0


@BOTH
def test_fir_delay_chain_in_one_clause(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.FIR"), ["y", "d1", "d2", "d3"], stop=1.0, dt=0.05,
                 fmi_type=fmi_type)
    a, b, c, Ts = 0.5, 0.3, 0.2, 0.1
    d = [0.0, 0.0, 0.0]
    for k in range(10):
        t = k * Ts
        d = [np.sin(3 * t) + t, d[0], d[1]]
        y = a * d[0] + b * d[1] + c * d[2]
        assert at(r, t + 0.05, "y") == pytest.approx(y, abs=1e-12), t
        assert at(r, t + 0.05, "d3") == pytest.approx(d[2], abs=1e-12)


@BOTH
def test_elsewhen_priority(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.ElseWhen"), ["k", "close"], stop=1.0, dt=0.05,
                 fmi_type=fmi_type)
    # k = 1 at t = 0, 3 at 0.2 (both branches' conditions become true: the first wins),
    # 5 at 0.4 (only the elsewhen's), 6 at 0.5 (the first again)
    expect = {0.05: 0, 0.15: 0, 0.25: 1, 0.35: 1, 0.45: 0, 0.55: 1, 0.95: 1}
    for t, v in expect.items():
        assert at(r, t, "close") == v, t


@BOTH
def test_vector_condition_with_initial(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.VectorCondition"), ["held", "fired"], stop=1.0, dt=0.05,
                 fmi_type=fmi_type)
    assert at(r, 0.1, "fired") == 1 and at(r, 0.1, "held") == pytest.approx(1.0, abs=1e-12)
    assert at(r, 0.3, "fired") == 2
    assert at(r, 0.3, "held") == pytest.approx(np.exp(-0.25), rel=1e-6)
    assert at(r, 0.6, "fired") == 3
    assert at(r, 0.6, "held") == pytest.approx(np.exp(-0.5), rel=1e-6)


@BOTH
def test_initial_clause(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.InitialClause"), ["atStart", "y"], stop=1.0, dt=0.1,
                 fmi_type=fmi_type)
    np.testing.assert_allclose(r["atStart"], 6.0)
    np.testing.assert_allclose(r["y"], 6.0 + r["time"], atol=1e-12)


@BOTH
def test_hysteresis_boolean_equation(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.Hysteresis"), ["y", "rises"], stop=2.0, dt=0.01,
                 fmi_type=fmi_type)
    t = r["time"]
    up = [1 / 12, 1 + 1 / 12]                               # sin = 0.5 rising
    down = [0.5 + np.arcsin(0.2) / (2 * np.pi) + k for k in range(2)]   # sin = -0.2 falling
    expect = np.zeros_like(t, dtype=bool)
    for a, b in zip(up, down):
        expect |= (t > a + 1e-6) & (t < b - 1e-6)
    away = np.ones_like(t, dtype=bool)
    for x in up + down:
        away &= np.abs(t - x) > 2e-3
    np.testing.assert_array_equal(r["y"][away] > 0.5, expect[away])
    assert at(r, 2.0, "rises") == 2


@BOTH
def test_integer_reading_its_own_pre_edge_change(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.IntegerPre"), ["count", "changes", "high"], stop=2.0,
                 dt=0.01, fmi_type=fmi_type)
    assert at(r, 0.05, "count") == 0
    assert at(r, 0.2, "count") == 1 and at(r, 0.2, "changes") == 1
    assert at(r, 0.5, "changes") == 2
    assert at(r, 2.0, "count") == 2 and at(r, 2.0, "changes") == 4


def test_two_when_equations_for_one_variable_refused(tmp_path):
    with pytest.raises(ModelError, match=r"WhenEvents.mo:\d+: .*close.*when"):
        export(MO, "WhenEvents.SingleAssignment", tmp_path)


@BOTH
def test_when_statements_in_order(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.WhenAlgorithmOrder"), ["n", "twice"], stop=1.0, dt=0.05,
                 fmi_type=fmi_type)
    for k in range(10):
        assert at(r, 0.1 * k + 0.05, "n") == k + 1
        assert at(r, 0.1 * k + 0.05, "twice") == 2 * (k + 1)


@BOTH
def test_elsewhen_in_when_statements(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.ElseWhenStatements"), ["level", "area"], stop=1.0,
                 dt=0.05, fmi_type=fmi_type)
    # level: 3 on [0.15, 0.3), -1 on [0.3, 0.55), 3 on [0.55, 0.85), -1 after
    def area(t):
        pieces = [(0.15, 0.3, 3), (0.3, 0.55, -1), (0.55, 0.85, 3), (0.85, 10, -1)]
        return sum(v * max(0.0, min(t, b) - a) for a, b, v in pieces)
    for t in (0.1, 0.2, 0.4, 0.6, 0.8, 0.9, 1.0):
        assert at(r, t, "area") == pytest.approx(area(t), abs=1e-7), t
    assert at(r, 0.4, "level") == -1 and at(r, 0.6, "level") == 3


@BOTH
def test_assert_in_if_equation_only_in_its_branch(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.AssertInIfEquation"), ["x"], stop=1.0, dt=0.1,
                 fmi_type=fmi_type)
    assert r["time"][-1] == pytest.approx(1.0)


@BOTH
def test_if_expression_evaluates_only_the_branch_taken(cfmu, fmi_type):
    r = simulate(cfmu(MO, "WhenEvents.IfExpressionBranch"), ["y", "z"], stop=1.0, dt=0.1,
                 fmi_type=fmi_type)
    np.testing.assert_allclose(r["y"], 2 * r["time"], atol=1e-12)
    np.testing.assert_allclose(r["z"], r["time"], atol=1e-12)


def test_discrete_real_given_by_an_equation_is_an_error(tmp_path):
    """4.5.3: 'If a Real variable in a simulation model is declared with the prefix
    discrete, it must be assigned in a when-clause'; a binding equation outside one is an
    error, named at the declaration."""
    with pytest.raises(ModelError) as exc:
        export(MO, "WhenEvents.DiscreteByEquation", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_in(MO, 'discrete Real twice = 2*n;')}:" in msg, msg
    assert "when-clause" in msg and "4.5.3" in msg, msg