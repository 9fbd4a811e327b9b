"""Printing the flat model's expressions and statements as C.

The only place (with :mod:`codegen`) where C text is made: :class:`ModelPrinter` prints
sympy expressions over the model's storage, :class:`StatementPrinter` the statement IR of
algorithm sections, when-statements and function bodies (:mod:`statements`)."""

from __future__ import annotations

import sympy as sp
from sympy.printing.c import C99CodePrinter

from .statements import CheckedIndex

__all__ = ["ModelPrinter", "StatementPrinter", "c_literal"]

_REL_C = {"<": "<", "<=": "<=", ">": ">", ">=": ">="}


class ModelPrinter(C99CodePrinter):
    """Maps model symbols to their storage: ``r[vr]``, ``pre[vr]``, relations."""

    def __init__(self, fm, in_function=False):
        super().__init__({"strict": False})
        self.fm = fm
        self.in_function = in_function    # printing a function body (failures return 1)

    def _print_Symbol(self, expr):
        fm = self.fm
        rv = fm.runtime_values.get(expr)
        if rv is not None:
            return self.runtime_value(rv)
        if expr.name == "time":
            return "m->time"
        if expr.name == "INITIAL":
            return "m->initializing"
        if expr in fm.sym_info:
            return f"r[{fm.vr_of(expr)}]"
        name = expr.name
        if name.startswith("REL") and name[3:].isdigit():
            k = int(name[3:])
            rel = fm.relations[k]
            op = rel.op
            if rel.time_event:
                # time relations switch exactly at their time event
                op = {">": ">=", "<=": "<"}.get(op, op)
            return (f"model_rel(m, {k}, ({self._print(rel.lhs)}) {_REL_C[op]} "
                    f"({self._print(rel.rhs)}))")
        if name.startswith("pre(") and name.endswith(")"):
            # by equality, not identity: sympy's symbol cache is bounded, so an equal pre
            # symbol rebuilt after many models in one process is another object
            s = fm.pre_of.get(expr)
            if s is not None:
                return f"pre[{fm.vr_of(s)}]"
        if getattr(expr, "is_integer", False) or name.startswith("i_"):
            return name
        raise KeyError(f"no storage for symbol {name}")

    def _print_Indexed(self, expr):
        base = str(expr.base.label)
        i = expr.indices[0]
        idx = self._print(i)
        # an index read from storage (a double: an Integer input or variable) is cast;
        # loop counters are C ints already
        if not i.is_Integer and (i.atoms(sp.Indexed) or any(
                not (s.name.startswith("i_") and s not in self.fm.sym_info)
                for s in i.free_symbols)):
            return f"{base}[(int)({idx})]"
        return f"{base}[{idx}]"

    def _print_BooleanTrue(self, expr):
        return "1"

    def _print_BooleanFalse(self, expr):
        return "0"

    def _print_Piecewise(self, expr):
        # nested ternaries, always (the default printer refuses some forms)
        out = None
        for e, c in reversed(expr.args):
            if out is None:
                if c == sp.true:
                    out = f"({self._print(e)})"
                    continue
                out = "NAN"
            out = f"(({self._print(c)}) ? ({self._print(e)}) : {out})"
        return out

    def _print_And(self, expr):
        return "(" + " && ".join(f"({self._print(a)})" for a in expr.args) + ")"

    def _print_Or(self, expr):
        return "(" + " || ".join(f"({self._print(a)})" for a in expr.args) + ")"

    def _print_Not(self, expr):
        return f"(!({self._print(expr.args[0])}))"

    def _print_Relational(self, expr):
        op = {"==": "==", "!=": "!=", "<": "<", "<=": "<=", ">": ">", ">=": ">="}[expr.rel_op]
        return f"(({self._print(expr.lhs)}) {op} ({self._print(expr.rhs)}))"

    def _print_sign(self, expr):
        a = self._print(expr.args[0])
        return f"(((({a}) > 0) - (({a}) < 0)))"

    def _print_floor(self, expr):
        return f"floor({self._print(expr.args[0])})"

    def _print_ceiling(self, expr):
        return f"ceil({self._print(expr.args[0])})"

    def _print_Pow(self, expr):
        b, e = expr.args
        if e == 2:
            s = self._print(b)
            return f"(({s})*({s}))"
        if e == -1:
            return f"(1.0/({self._print(b)}))"
        if e == sp.Rational(1, 2):
            return f"sqrt({self._print(b)})"
        return f"pow({self._print(b)}, {self._print(e)})"

    def _print_Integer(self, expr):
        return f"{int(expr)}"

    def _print_Rational(self, expr):
        return f"({int(expr.p)}.0/{int(expr.q)}.0)"

    def _print_Float(self, expr):
        return repr(float(expr))

    def c(self, expr) -> str:
        return self._print(sp.sympify(expr))

    # ------------------------------------------------------------ run-time values
    def failure(self, msg_literal):
        """C that fails with the message: to the caller in a function, else the model."""
        if self.in_function:
            return f"{{ fn_error = {msg_literal}; return 1; }}"
        return f"return rt_fail(m, {msg_literal});"

    def call_failure(self, fd):
        """C run when a called function fails."""
        if self.in_function:
            return "return 1;"
        return f'return rt_fail_call(m, "function {fd.name} failed");'

    def runtime_value(self, rv):
        """A GNU C statement expression computing a :class:`statements.LazyValue` or
        :class:`statements.CheckedIndex`."""
        if isinstance(rv, CheckedIndex):
            k = f"_k{rv.tag}"
            fail = self.failure(f'"{rv.message}"')
            return (f"({{ int {k} = (int)({self.c(rv.value)}); "
                    f"if ({k} < 1 || {k} > {rv.n}) {fail} {k}; }})")
        lc = rv.call
        setup, names = [], []
        for t, vals in lc.inputs:
            setup.append(f"double {t}[{max(len(vals), 1)}];")
            setup.extend(f"{t}[{k}] = {self.c(x)};" for k, x in enumerate(vals))
            names.append(t)
        for t, size in lc.outputs:
            if lc.single:   # self-contained: also right in a while-condition
                setup.append(f"double {t}[{size}];")
            names.append(t)
        call = f"if ({lc.function.c_name}({', '.join(names)})) {self.call_failure(lc.function)}"
        call = f"{' '.join(setup)} {call}" if lc.single else \
            f"if (!{lc.done}) {{ {' '.join(setup)} {call} {lc.done} = 1; }}"
        return f"({{ {call} {lc.outputs[rv.output][0]}[{rv.element}]; }})"


def c_literal(s: str) -> str:
    """A C string literal of ``s`` (one line)."""
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ") + '"'


class StatementPrinter:
    """Prints statement IR (:mod:`statements`) as C lines.

    ``in_function``: the statements are a function body, where a failure sets the message
    and returns 1 to the caller; elsewhere (algorithm sections, when-statements) a failure
    fails the model evaluation."""

    def __init__(self, fm, in_function=False):
        self.fm = fm
        self.p = ModelPrinter(fm, in_function=in_function)
        self.in_function = in_function
        self.out = []

    def c(self, e):
        return self.p.c(e)

    def lines(self, body, indent):
        self.out = []
        self.block(body, indent)
        return self.out

    def emit(self, indent, line):
        self.out.append("    " * indent + line)

    def block(self, body, indent):
        for st in body:
            getattr(self, "_" + type(st).__name__)(st, indent)

    # ------------------------------------------------------------------
    def _Assign(self, st, n):
        if len(st.targets) == 1:
            self.emit(n, f"{self.c(st.targets[0])} = {self.c(st.values[0])};")
            return
        t = st.tmp
        self.emit(n, f"{{ double {t}[{len(st.targets)}];")
        for k, v in enumerate(st.values):
            self.emit(n, f"  {t}[{k}] = {self.c(v)};")
        for k, x in enumerate(st.targets):
            self.emit(n, f"  {self.c(x)} = {t}[{k}];")
        self.emit(n, "}")

    def _If(self, st, n):
        for k, (cond, body) in enumerate(st.branches):
            kw = "if" if k == 0 else "} else if"
            self.emit(n, f"{kw} ({self.c(cond)}) {{")
            self.block(body, n + 1)
        if st.else_:
            self.emit(n, "} else {")
            self.block(st.else_, n + 1)
        self.emit(n, "}")

    def _While(self, st, n):
        self.emit(n, f"while ({self.c(st.cond)}) {{")
        self.block(st.body, n + 1)
        self.emit(n, "}")

    def _ForInt(self, st, n):
        k, iv = st.tag, st.var.name
        cmp = "<=" if st.step > 0 else ">="
        self.emit(n, f"{{ const int _lo{k} = (int)({self.c(st.start)}), "
                     f"_hi{k} = (int)({self.c(st.stop)});")
        self.emit(n, f"for (int {iv} = _lo{k}; {iv} {cmp} _hi{k}; {iv} += {st.step}) {{")
        self.block(st.body, n + 1)
        self.emit(n, "}")
        self.emit(n, "}")

    def _ForReal(self, st, n):
        k, iv = st.tag, st.var.name
        if st.count is not None:
            count = str(st.count)
        else:       # floor((stop - start)/step), nudged as at export (flatten's ranges)
            count = f"(int)floor((({self.c(st.stop)}) - _lo{k}) / {st.step!r} + 1e-9)"
        self.emit(n, f"{{ const double _lo{k} = {self.c(st.start)};")
        self.emit(n, f"for (int _k{k} = 0; _k{k} <= {count}; _k{k}++) {{")
        self.emit(n, f"    const double {iv} = _lo{k} + _k{k} * {st.step!r};")
        self.block(st.body, n + 1)
        self.emit(n, "}")
        self.emit(n, "}")

    def _ForValues(self, st, n):
        k, iv = st.tag, st.var.name
        ctype = "int" if st.integer else "double"
        table = ", ".join(self.c(x) for x in st.values) or "0"
        self.emit(n, f"for (int _k{k} = 0; _k{k} < {len(st.values)}; _k{k}++) {{")
        self.emit(n, f"    static const {ctype} _v{k}[] = {{{table}}};")
        self.emit(n, f"    const {ctype} {iv} = _v{k}[_k{k}];")
        self.block(st.body, n + 1)
        self.emit(n, "}")

    def _Scope(self, st, n):
        self.emit(n, "{")
        self.block(st.body, n + 1)
        self.emit(n, "}")

    def _Break(self, st, n):
        self.emit(n, "break;")

    def _Return(self, st, n):
        self.emit(n, "return 0;")

    def _Terminate(self, st, n):
        self.emit(n, "*terminate = 1;")

    def _Reinit(self, st, n):
        self.emit(n, f"{self.c(st.target)} = {self.c(st.value)};")

    def _Assert(self, st, n):
        text = f"assert failed: {st.message} ({st.file.rsplit('/', 1)[-1]}:{st.line})"
        lit = c_literal(text)
        cond = self.c(st.cond)
        if st.level == "warning":
            self.emit(n, f"if (!({cond})) rt_log_warning(rt_current, {lit});")
        elif self.in_function:
            self.emit(n, f"if (!({cond})) {{ fn_error = {lit}; return 1; }}")
        else:
            self.emit(n, f"if (!({cond})) return rt_fail(m, {lit});")

    def _Call(self, st, n):
        names = []
        for t, vals in st.inputs:
            self.emit(n, f"double {t}[{max(len(vals), 1)}];")
            for k, x in enumerate(vals):
                self.emit(n, f"{t}[{k}] = {self.c(x)};")
            names.append(t)
        for t, size in st.outputs:
            self.emit(n, f"double {t}[{size}];")
            names.append(t)
        call = f"{st.function.c_name}({', '.join(names)})"
        if st.guard is not None:
            call = f"({self.c(st.guard)}) && {call}"
        self.emit(n, f"if ({call}) {self.p.call_failure(st.function)}")

    def _LazyDeclare(self, st, n):
        self.emit(n, f"int {st.call.done} = 0;")
        for t, size in st.call.outputs:
            self.emit(n, f"double {t}[{size}];")

    def _ExternalCall(self, st, n):
        ctype = {"Real": "double", "Integer": "int", "Boolean": "int"}
        cargs, after = [], []
        for name, kind, is_out in st.args:
            if is_out:
                self.emit(n, f"{ctype[kind]} X_{name} = 0;")
                cargs.append(f"&X_{name}")
                after.append(f"L_{name}[0] = (double)X_{name};")
            else:
                cargs.append(f"L_{name}[0]" if kind == "Real" else f"({ctype[kind]})L_{name}[0]")
        call = f"{st.c_name}({', '.join(cargs)})"
        self.emit(n, f"L_{st.result}[0] = (double){call};" if st.result is not None
                  else f"{call};")
        for line in after:
            self.emit(n, line)
