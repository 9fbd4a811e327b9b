"""Equations (section 8): simple, array, tuple, for- and if-equations; when-equations and
their triggers; assert.

A part of :class:`..evaluator.Evaluator` (which combines them).
"""

from __future__ import annotations

import sympy as sp

from .. import ast as A
from ..errors import ModelError
from ..flatmodel import Assertion, Equation, FlatVar, Trigger, WhenBranch, WhenClause
from .common import is_arr, shape

__all__ = ["Equations"]


class Equations:
    # ============================================================== equations
    def equation(self, eq, ctx, initial, sink=None):
        target = sink if sink is not None else (
            self.fm.initial_equations if initial else self.fm.equations)
        f = ctx.cls.file
        if isinstance(eq, A.EqSimple):
            if isinstance(eq.lhs, A.Tuple):
                self.tuple_equation(eq, ctx, target)
                return
            if not initial and sink is None and self.string_equation(eq, ctx):
                return
            lhs = self.value(eq.lhs, ctx)
            rhs = self.value(eq.rhs, ctx)
            self.add_array_equation(lhs, rhs, f, eq.line, ctx, initial,
                                    explicit=isinstance(eq.lhs, A.Ref), sink=target)
        elif isinstance(eq, A.EqFor):
            self.for_equation(eq, ctx, initial, target, 0)
        elif isinstance(eq, A.EqIf):
            self.if_equation(eq, ctx, initial, target)
        elif isinstance(eq, A.EqWhen):
            if initial:
                raise self.unsupported("when in an initial equation", eq, ctx)
            if sink is not None and sink is not self.fm.equations:
                raise self.unsupported("when inside an if- or for-equation", eq, ctx)
            self.when_equation(eq, ctx)
        elif isinstance(eq, A.EqCall):
            name = eq.call.func.dotted
            if name == "assert":
                a = self.assertion(eq.call, ctx, eq)
                guard = self.current_guard()
                if guard is not None:         # inside if-branches: checked when taken
                    a.cond = sp.Or(sp.Not(guard), a.cond)
                a.initial = initial
                self.fm.asserts.append(a)
                return
            raise self.unsupported(f"{name}() as an equation", eq, ctx)
        elif isinstance(eq, A.EqConnect):
            raise self.unsupported("connect inside an if-equation", eq, ctx)
        else:
            raise self.unsupported(type(eq).__name__, eq, ctx)

    def tuple_equation(self, eq, ctx, target):
        if not isinstance(eq.rhs, A.Call):
            raise self.err("a parenthesised list needs a function call on the right", eq, ctx)
        for el in eq.lhs.elements:
            if el is not None and not isinstance(el, A.Ref):
                raise self.err("the left side of (out1, out2, ...) = f(...) must list "
                               "component references (section 12.4.3)", eq, ctx)
        fcls = self.lib.lookup(eq.rhs.func, ctx.cls, eq.line, ctx.cls.file, call=True)
        if isinstance(fcls, str) or fcls.kind != "function":
            raise self.err(f"'{eq.rhs.func.dotted}' is not a function", eq, ctx)
        fcls = self.fl.function_class(fcls)
        outs = self.call_function(fcls, eq.rhs, ctx)
        if len(eq.lhs.elements) > len(outs):
            raise self.err(f"{len(eq.lhs.elements)} results received from "
                           f"{fcls.full_name}, which has {len(outs)} outputs (section "
                           "12.4.3)", eq, ctx)
        for el, val in zip(eq.lhs.elements, outs):
            if el is None:
                continue
            self.add_array_equation(self.value(el, ctx), val, ctx.cls.file, eq.line, ctx,
                                    False, explicit=True, sink=target)

    def add_array_equation(self, lhs, rhs, file, line, ctx, initial, explicit=False,
                           sink=None):
        target = sink if sink is not None else (
            self.fm.initial_equations if initial else self.fm.equations)
        if shape(lhs) != shape(rhs):
            raise ModelError(f"equation sides differ in size: {shape(lhs)} and {shape(rhs)}",
                             file, line)
        ls = lhs.reshape(-1) if is_arr(lhs) else [lhs]
        rs = rhs.reshape(-1) if is_arr(rhs) else [rhs]
        for l, r in zip(ls, rs):
            l, r = sp.sympify(l), sp.sympify(r)
            ex = l if (explicit and l in self.fm.sym_info) else None
            boolean = l in self.fm.sym_info and self.fm.sym_info[l][0].type == "Boolean"
            target.append(Equation(l, r, file, line, explicit=ex, boolean=boolean))

    def for_iterations(self, eq, ctx, body, k=0):
        """Call ``body(ctx)`` once for every combination of the values of the iterators
        of for-equation ``eq`` from the ``k``-th on (section 8.3.2: an omitted range is
        deduced from the subscripts of the body)."""
        name, rng = eq.iterators[k]
        if rng is None:
            rng = self.implicit_range(name, eq.body, eq, ctx)
        vals = self.value(rng, ctx)
        if not is_arr(vals):
            raise self.err("for-equation range must be a vector", eq, ctx)
        for v in vals.reshape(-1):
            c2 = ctx.with_env(**{name: v})
            if k + 1 < len(eq.iterators):
                self.for_iterations(eq, c2, body, k + 1)
            else:
                body(c2)

    def for_equation(self, eq, ctx, initial, target, k):
        def body(c2):
            for sub in eq.body:
                self.equation(sub, c2, initial, sink=target)
        self.for_iterations(eq, ctx, body, k)

    def if_equation(self, eq, ctx, initial, target):
        branches = [body for _, body in eq.branches]
        # conditions known at export (literals, parameters, constants: evaluable, section
        # 8.3.4) select a branch; the parameters they read become structural. The branches
        # from the first condition that changes during simulation on stay conditional.
        # Conditions are evaluated in order, and not after one that holds.
        first, c = 0, None
        while first < len(branches):
            c = self.condition(eq.branches[first][0], ctx)
            if c not in (sp.true, sp.false):
                if self.quiet or not self.fl.evaluable(c):
                    break
                c = sp.true if self.fl.param_condition(c, ctx.cls.file, eq.line) else sp.false
            if c == sp.true:
                for sub in branches[first]:
                    self.equation(sub, ctx, initial, sink=target)
                return
            first += 1
        if first == len(branches):
            for sub in eq.else_:
                self.equation(sub, ctx, initial, sink=target)
            return
        conds = [c] + [self.condition(cond, ctx) for cond, _ in eq.branches[first + 1:]]
        branches = branches[first:]
        bodies = []
        gds = self.branch_guards(conds)
        for body, g in zip(list(branches) + [eq.else_], gds):
            sink = []
            for sub in body:
                self.guarded(g, self.equation, sub, ctx, initial, sink)
            bodies.append(sink)
        counts = {len(b) for b in bodies}
        if len(counts) != 1:
            raise self.err("if-equation branches have different numbers of equations "
                           f"({', '.join(str(len(b)) for b in bodies)}) and the condition "
                           "changes during simulation (section 8.3.4: only evaluable "
                           "conditions, of parameters and constants, may select branches of "
                           "different sizes)", eq, ctx)
        for k in range(counts.pop()):
            pieces = [(b[k].residual, c) for b, c in zip(bodies[:-1], conds)]
            pieces.append((bodies[-1][k].residual, True))
            lhs_same = all(b[k].explicit is not None and b[k].explicit == bodies[0][k].explicit
                           for b in bodies)
            boolean = any(b[k].boolean for b in bodies)
            if lhs_same:
                x = bodies[0][k].explicit
                rhs = sp.Piecewise(*[(b[k].rhs, c) for b, c in zip(bodies[:-1], conds)],
                                   (bodies[-1][k].rhs, True))
                target.append(Equation(x, rhs, ctx.cls.file, eq.line, explicit=x,
                                       boolean=boolean))
            elif boolean:
                raise self.unsupported("Boolean equations with different left-hand sides in "
                                       "the branches of an if-equation whose condition "
                                       "changes during simulation", eq, ctx)
            else:
                target.append(Equation(sp.Piecewise(*pieces), sp.Integer(0), ctx.cls.file,
                                       eq.line))

    # ---------------------------------------------------------------- when
    def when_triggers(self, cond, ctx, node):
        """The triggers of a when-condition: one, or one per element of ``{c1, c2, ...}``."""
        elems = cond.elements if isinstance(cond, A.ArrayCons) else [cond]
        out = []
        for c in elems:
            if isinstance(c, A.Call) and c.func.dotted == "sample":
                if len(c.args) != 2 or c.kwargs:
                    raise self.err("sample(start, interval) takes two arguments", node, ctx)
                start = self.scalar(c.args[0], ctx)
                interval = self.scalar(c.args[1], ctx)
                self.fm.samples.append((start, interval))
                k = len(self.fm.samples) - 1
                tick = FlatVar(f"_sample{k}", "Boolean", (), "discrete", "local", hidden=True,
                               file=ctx.cls.file, line=node.line,
                               description="true in the first event iteration of a tick")
                self.fm.add_var(tick)
                out.append(Trigger("sample", sample=k, flag=tick))
                continue
            if isinstance(c, A.Call) and c.func.dotted == "initial" and not c.args:
                out.append(Trigger("initial"))
                continue
            val = self.value(c, ctx)
            for x in (val.reshape(-1) if is_arr(val) else [val]):
                x = sp.sympify(x)
                if x.is_number and x not in (sp.true, sp.false):
                    raise self.err("a when-condition must be a Boolean expression", node, ctx)
                flag = FlatVar(f"_cond{self.fm.n_triggers}", "Boolean", (), "discrete",
                               "local", hidden=True, file=ctx.cls.file, line=node.line,
                               description="value of a when-condition")
                self.fm.n_triggers += 1
                self.fm.add_var(flag)
                out.append(Trigger("bool", cond=x, flag=flag))
        return out

    def when_equation(self, eq, ctx):
        """A when-equation with its elsewhen branches (section 8.3.5): the assignments
        ``v = e`` of every branch, sorted later with the rest of the model at events."""
        wc = WhenClause("equation", [], file=ctx.cls.file, line=eq.line)
        for cond, _ in eq.branches:
            wc.branches.append(WhenBranch(self.when_triggers(cond, ctx, eq), line=eq.line))
        saved = (self.mode, self.guard)
        try:
            sets = []
            for k, ((_, body), br) in enumerate(zip(eq.branches, wc.branches)):
                # calls hoisted out of the branch run only when the branch fires
                self.mode, self.guard = "when_eq", self.fm.branch_fires(wc, k)
                self.when_body(body, ctx, br)
                sets.append({s for s, _ in br.assigns})
            if any(s != sets[0] for s in sets[1:]):
                raise self.err("the branches of a when/elsewhen-equation must assign the same "
                               "variables (section 8.3.5.2)", eq, ctx)
        finally:
            self.mode, self.guard = saved
        wc.writes = sets[0] if sets else set()
        self.register_when(wc, ctx)

    def register_when(self, wc, ctx):
        """Single assignment rule (section 8.3.5.3): one when-clause per variable."""
        for s in self.fm.ordered(wc.writes):
            other = self.fm.when_writer.get(s)
            if other is not None and other is not wc:
                raise ModelError(f"{s.name} is assigned in two when-clauses (lines {other.line} "
                                 f"and {wc.line}); the single assignment rule (section 8.3.5.3) "
                                 "allows one: use elsewhen to give one priority", wc.file,
                                 wc.line)
            self.fm.when_writer[s] = wc
        self.fm.whens.append(wc)

    def when_body(self, body, ctx, br):
        """Collect the equations of one when-branch (section 8.3.5.2)."""
        for sub in body:
            if self.string_equation(sub, ctx, in_when=True):
                continue
            if isinstance(sub, A.EqSimple) and isinstance(sub.lhs, A.Ref):
                self.when_assign(self.value(sub.lhs, ctx), self.value(sub.rhs, ctx), sub, ctx, br)
            elif (isinstance(sub, A.EqSimple) and isinstance(sub.lhs, A.Tuple)
                  and isinstance(sub.rhs, A.Call)):
                fcls = self.lib.lookup(sub.rhs.func, ctx.cls, sub.line, ctx.cls.file,
                                       call=True)
                outs = self.call_function(fcls, sub.rhs, ctx)
                for el, val in zip(sub.lhs.elements, outs):
                    if el is not None:
                        self.when_assign(self.value(el, ctx), val, sub, ctx, br)
            elif isinstance(sub, A.EqFor):
                self.when_for(sub, ctx, br, 0)
            elif isinstance(sub, A.EqIf):
                self.when_if(sub, ctx, br)
            elif isinstance(sub, A.EqCall) and sub.call.func.dotted == "reinit":
                if len(sub.call.args) != 2:
                    raise self.err("reinit(x, expr) takes two arguments", sub, ctx)
                x = self.value(sub.call.args[0], ctx)
                val = self.value(sub.call.args[1], ctx)
                if shape(x) != shape(val):
                    raise self.err("reinit: the sides differ in size", sub, ctx)
                for l, r in zip(x.reshape(-1) if is_arr(x) else [x],
                                val.reshape(-1) if is_arr(val) else [val]):
                    if l not in self.fm.sym_info:
                        raise self.err("reinit needs a variable as its first argument", sub, ctx)
                    br.reinits.append((l, sp.sympify(r)))
            elif isinstance(sub, A.EqCall) and sub.call.func.dotted == "terminate":
                br.terminate = True
            elif isinstance(sub, A.EqCall) and sub.call.func.dotted == "assert":
                br.asserts.append(self.assertion(sub.call, ctx, sub))
            elif isinstance(sub, A.EqWhen):
                raise self.err("when-equations cannot be nested (section 8.3.5.1)", sub, ctx)
            else:
                raise self.unsupported("this equation inside a when-clause", sub, ctx,
                                       "use 'variable = expression'")

    def when_assign(self, lhs, rhs, node, ctx, br):
        if shape(lhs) != shape(rhs):
            raise self.err("when-equation sides differ in size", node, ctx)
        for l, r in zip(lhs.reshape(-1) if is_arr(lhs) else [lhs],
                        rhs.reshape(-1) if is_arr(rhs) else [rhs]):
            if l not in self.fm.sym_info:
                raise self.err("the left side of a when-equation must be a variable "
                               "(section 8.3.5.2)", node, ctx)
            if any(l == s for s, _ in br.assigns):
                raise self.err(f"{l.name} is assigned twice in one when-clause", node, ctx)
            br.assigns.append((l, sp.sympify(r)))

    def when_for(self, eq, ctx, br, k):
        self.for_iterations(eq, ctx, lambda c2: self.when_body(eq.body, c2, br), k)

    def when_if(self, eq, ctx, br):
        """An if-equation inside a when-clause: each variable gets the branch's value."""
        conds = [self.condition(c, ctx) for c, _ in eq.branches]
        bodies = [body for _, body in eq.branches] + [eq.else_]
        parts = []
        for body in bodies:
            sub = WhenBranch(br.triggers, line=eq.line)
            self.when_body(body, ctx, sub)
            parts.append(sub)
        known = all(c in (sp.true, sp.false) for c in conds)
        if known:
            pick = next((p for c, p in zip(conds, parts) if c == sp.true), parts[-1])
            chosen = [pick]
            conds_used = [sp.true]
        else:
            chosen, conds_used = parts, conds + [sp.true]
            names = [{s for s, _ in p.assigns} for p in parts]
            if any(n != names[0] for n in names[1:]):
                raise self.err("the branches of an if-equation inside a when-clause must assign "
                               "the same variables (section 8.3.5.2)", eq, ctx)
        first = chosen[0]
        for s, _ in first.assigns:
            vals = [dict(p.assigns)[s] for p in chosen]
            expr = vals[0] if len(vals) == 1 else sp.Piecewise(
                *[(v, c) for v, c in zip(vals[:-1], conds_used)], (vals[-1], True))
            self.when_assign(s, expr, eq, ctx, br)
        for p, c in zip(chosen, conds_used):
            for s, e in p.reinits:
                br.reinits.append((s, e if c == sp.true else sp.Piecewise((e, c), (s, True))))
            for a in p.asserts:
                if c != sp.true:
                    a.cond = sp.Or(sp.Not(c), a.cond)
                br.asserts.append(a)
            if p.terminate:
                if c != sp.true:
                    raise self.unsupported("terminate() inside a conditional branch of a "
                                           "when-clause", eq, ctx)
                br.terminate = True

    # ------------------------------------------------------------- assert
    def assertion(self, call, ctx, node):
        """assert(condition, message[, level]) (section 8.3.7); the condition is treated
        with noEvent."""
        args = list(call.args)
        level = call.kwargs.get("level", args[2] if len(args) > 2 else None)
        if len(args) < 2 and "message" not in call.kwargs:
            raise self.err("assert(condition, message) needs a condition and a message",
                           node, ctx)
        old = self.no_event
        self.no_event = True
        try:
            cond = sp.sympify(self.scalar(args[0], ctx))
        finally:
            self.no_event = old
        msg_ast = call.kwargs.get("message", args[1] if len(args) > 1 else None)
        message = self.message_text(msg_ast)
        lvl = "error"
        if level is not None:
            text = getattr(level, "dotted", "")
            if text.rsplit(".", 1)[-1] not in ("error", "warning"):
                raise self.err("the level of assert must be AssertionLevel.error or "
                               "AssertionLevel.warning", node, ctx)
            lvl = text.rsplit(".", 1)[-1]
        file = ctx.cls.file if ctx.cls else self.fm.file
        return Assertion(cond, message, lvl, file, getattr(node, "line", 0))

    def message_text(self, e):
        """The text of a String expression: literals and their concatenation; other parts
        (e.g. String(x)) appear as '...'."""
        if isinstance(e, A.Str):
            return e.value
        if isinstance(e, A.BinOp) and e.op == "+":
            return self.message_text(e.left) + self.message_text(e.right)
        return "..."
