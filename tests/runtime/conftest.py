"""Fixtures: the hand-written test models built into FMUs once per session."""
import pytest

from runtime_fmu_helper import MODELS_DIR, Var, build_fmu, model_description

P = dict(causality="parameter", variability="fixed", initial="exact")
STATE = dict(causality="local", variability="continuous", initial="exact")
CALC = dict(causality="local", variability="continuous", initial="calculated")

MODELS = {
    "DCMotor": dict(
        source="dcmotor.c", guid="{6a0d3c1e-0b7e-4d55-9a61-dcm0t0r00001}",
        n_z=1, stop=1.0, step=1e-3,
        variables=[
            Var("i", 0, start=0.0, **STATE),
            Var("w", 1, start=0.0, **STATE),
            Var("theta", 2, start=0.0, **STATE),
            Var("der(i)", 3, derivative_of="i", **CALC),
            Var("der(w)", 4, derivative_of="w", **CALC),
            Var("der(theta)", 5, derivative_of="theta", **CALC),
            Var("tauL", 6, **CALC),
            Var("V", 7, start=1.0, **P),
            Var("R", 8, start=3.5, **P),
            Var("L", 9, start=1.3e-3, **P),
            Var("Kb", 10, start=0.047, **P),
            Var("Km", 11, start=0.047, **P),
            Var("Jm", 12, start=3.3e-6, **P),
            Var("Bm", 13, start=1e-4, **P),
            Var("tau_step", 14, start=0.01, **P),
            Var("t_step", 15, start=0.5, **P),
            Var("speed", 16, causality="output", variability="continuous",
                initial="calculated"),
        ]),
    "BouncingBall": dict(
        source="ball.c", guid="{0b1c2d3e-4f50-4a6b-8c7d-ba11ba11ba11}",
        n_z=1, stop=1.5, step=1e-2,
        variables=[
            Var("h", 0, start=1.0, **STATE),
            Var("v", 1, start=0.0, **STATE),
            Var("der(h)", 2, derivative_of="h", **CALC),
            Var("der(v)", 3, derivative_of="v", **CALC),
            Var("g", 4, start=9.81, **P),
            Var("e", 5, start=0.8, **P),
            Var("n_bounce", 6, type="Integer", causality="output",
                variability="discrete", initial="calculated"),
            Var("t_bounce", 7, causality="output", variability="discrete",
                initial="calculated"),
        ]),
    "SampleCounter": dict(
        source="counter.c", guid="{c0a7e500-1111-4222-8333-5a3p1ec10c00}",
        n_z=0, stop=1.05, step=1e-2,
        variables=[
            Var("x", 0, start=0.0, **STATE),
            Var("der(x)", 1, derivative_of="x", **CALC),
            Var("count", 2, type="Integer", causality="output",
                variability="discrete", initial="calculated"),
            Var("period", 3, start=0.1, **P),
            Var("stop_count", 4, type="Integer", start=0, **P),
        ]),
    "DivZero": dict(
        source="divzero.c", guid="{d1v0d1v0-0000-4000-8000-000000000000}",
        n_z=0, stop=2.0, step=1e-2,
        variables=[
            Var("x", 0, start=1.0, **STATE),
            Var("der(x)", 1, derivative_of="x", **CALC),
            Var("y", 2, causality="output", variability="continuous",
                initial="calculated"),
        ]),
}


@pytest.fixture(scope="session")
def fmus(tmp_path_factory):
    """identifier -> path of the built FMU."""
    out = {}
    root = tmp_path_factory.mktemp("runtime_fmus")
    for ident, spec in MODELS.items():
        xml = model_description(ident, spec["guid"], spec["variables"], spec["n_z"],
                                stop_time=spec["stop"], step_size=spec["step"])
        out[ident] = build_fmu(MODELS_DIR / spec["source"], ident, xml, root / ident)
    return out
