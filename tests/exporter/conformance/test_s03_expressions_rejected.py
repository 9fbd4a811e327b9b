"""Specification chapter 3 (operators and expressions): arithmetic only on numbers (3.4),
logical operators on Booleans, no '==' on time-varying Reals outside functions (3.5),
Boolean if-expression conditions (3.6.5), 'time' only in models and blocks (3.6.7), the
argument types and domains of built-ins (3.7.3, 3.7.4), parameter arguments of sample
(3.7.5) and the variability rules of 3.8 (a binding or equation is at most as variable as
the variable it gives; Boolean and Integer equations are discrete-time). Each invalid model
is refused with file:line and the rule; its valid neighbour is built."""
import numpy as np
from conformance_helpers import simulate
from rejected_helpers import assert_rejected, cases

MO, PKG = "RejectedExpressions.mo", "RejectedExpressions"


@cases(
    ("BooleanArithmetic", "IntegerArithmetic", ["'+' applied to a Boolean", "MLS 3.4"]),
    ("NotOfReal", "NotOfRelation", ["'not' applied to a Real", "MLS 3.5"]),
    ("RealIfExpressionCondition", "BooleanIfExpressionCondition",
     ["condition is a Real", "MLS 3.6.5"]),
    ("RealEquality", "RealOrderedRelation", ["'=='", "Real", "MLS 3.5"]),
    ("TimeInFunction", "TimeAsArgument", ["time", "function clock", "MLS 3.6.7"]),
    ("TimeInConnector", "TimeInModifier", ["time", "connector TimedPin", "MLS 3.6.7"]),
    ("DerOfInteger", "DerOfReal", ["der() takes a Real", "Integer", "MLS 3.7"]),
    ("DerOfDiscrete", "DiscreteRead", ["der(d)", "discrete-time", "MLS 4.5.3"]),
    ("SampleStartNotParameter", "SampleStartParameter",
     ["sample()", "start", "continuous-time", "parameter expression", "MLS 3.7.5"]),
    ("AsinOutOfDomain", "AsinInDomain", ["asin(2)", "domain", "MLS 3.7.3"]),
    ("ParameterBoundToTime", "ParameterBoundToParameter",
     ["parameter Real p", "continuous-time", "MLS 3.8"]),
    ("ConstantBoundToParameter", "ConstantBoundToConstant",
     ["constant Real c", "parameter expression", "MLS 3.8"]),
    ("BooleanBoundToNoEvent", "BooleanBoundToRelation",
     ["discrete-time Boolean b", "continuous-time", "MLS 3.8"]),
    ("DiscreteValuedEquation", "DiscreteValuedEquationEvent",
     ["Boolean", "discrete-time", "MLS 3.8.5"]),
    ("IntegerOfContinuousFunction", "IntegerOfDiscreteFunction",
     ["Integer y", "continuous-time", "MLS 3.8"]),
    ("StartNotParameter", "StartParameter", ["attribute start of x", "parameter expressions",
                                             "MLS 3.8"]),
)
def test_expression_rule_rejected_and_neighbour_built(cfmu, tmp_path, bad, good, words):
    assert_rejected(MO, PKG, bad, words, tmp_path)
    assert cfmu(MO, f"{PKG}.{good}").endswith(".fmu")


def test_booleans_are_ordered_false_before_true(cfmu):
    """3.5: 'For operands of type Boolean, false < true' -- a valid relation."""
    r = simulate(cfmu(MO, f"{PKG}.BooleanOrder"), ["a", "lt", "ge"], stop=1.0, dt=0.25)
    a = r["a"].astype(bool)
    assert list(r["lt"].astype(bool)) == list(~a)       # a < true  <=>  a == false
    assert list(r["ge"].astype(bool)) == list(a)
    assert np.any(a) and not np.all(a)
