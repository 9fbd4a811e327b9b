"""Errors raised by the exporter.

Every error that concerns the Modelica source names the file, the line and
the construct, so a user can go straight to it.
"""

__all__ = ["ExportError", "ModelicaSyntaxError", "UnsupportedConstruct",
           "ModelError", "CompilerFailure", "ValidationFailure"]


class ExportError(Exception):
    """Base class of every exporter error."""


class _Located(ExportError):
    def __init__(self, message, file=None, line=None):
        self.file, self.line, self.message = file, line, message
        where = f"{file or '<source>'}:{line}" if line else (file or "<source>")
        super().__init__(f"{where}: {message}")


class ModelicaSyntaxError(_Located):
    """The source is not valid Modelica (as far as the parser can tell)."""


class UnsupportedConstruct(_Located):
    """Valid Modelica that this exporter does not translate.

    Raised instead of producing an FMU that would compute something else.
    """

    def __init__(self, construct, file=None, line=None, hint=""):
        self.construct = construct
        msg = f"unsupported construct: {construct}"
        if hint:
            msg += f" ({hint})"
        super().__init__(msg, file, line)


class ModelError(_Located):
    """The model is not well posed: unknown names, wrong sizes, singular systems."""


class CompilerFailure(ExportError):
    """The C compiler rejected generated code."""

    def __init__(self, source_path, compiler_output):
        self.source_path, self.compiler_output = source_path, compiler_output
        super().__init__(f"C compilation failed for {source_path}:\n{compiler_output}")


class ValidationFailure(ExportError):
    """fmpy's validator found problems in a built FMU."""

    def __init__(self, fmu_path, problems):
        self.fmu_path, self.problems = fmu_path, list(problems)
        lines = "\n".join(f"  - {p}" for p in self.problems)
        super().__init__(f"{fmu_path} failed validation:\n{lines}")
