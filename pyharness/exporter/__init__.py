"""The built-in Modelica → FMI 2.0 exporter.

Pipeline: :mod:`parser` (source → AST) → :mod:`flatten` / :mod:`evaluator`
(instances, modifiers, connections, arrays → scalar equations in sympy) →
:mod:`structure` (aliases, index reduction, matching, sorting) →
:mod:`codegen` (C implementing ``runtime/model_interface.h``) → :mod:`fmu`
(modelDescription.xml, compile against the shared FMI runtime, zip, validate).
"""

from .errors import (CompilerFailure, ExportError, ModelError, ModelicaSyntaxError,
                     UnsupportedConstruct, ValidationFailure)
from .fmu import build_fmu

__all__ = ["build_fmu", "ExportError", "ModelicaSyntaxError", "UnsupportedConstruct",
           "ModelError", "CompilerFailure", "ValidationFailure"]
