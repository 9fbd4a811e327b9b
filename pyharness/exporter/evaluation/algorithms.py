"""Algorithm sections and statements (section 11): when-statements and the statements of
functions become statement IR (:mod:`..statements`); nothing here prints C.

A part of :class:`..evaluator.Evaluator` (which combines them).
"""

from __future__ import annotations

import sympy as sp

from .. import ast as A
from .. import statements as S
from ..errors import ModelError
from ..flatmodel import Block, WhenBranch, WhenClause
from .common import _range_count, _walk, is_arr, shape

__all__ = ["Algorithms"]


class Algorithms:
    # ============================================================ algorithms
    def model_algorithm(self, stmts, ctx):
        whens = [s for s in stmts if isinstance(s, A.WhenStmt)]
        if whens and len(whens) != len(stmts):
            raise self.unsupported("algorithm mixing when-statements with other statements",
                                   whens[0], ctx, "put the when-statements in an algorithm "
                                   "section of their own")
        if whens:
            clauses = [self.when_statement(w, ctx) for w in whens]
            writes = set().union(*[wc.writes for wc in clauses])
            for s in self.fm.ordered(writes):
                other = self.fm.when_writer.get(s)
                if other is not None and other not in clauses:
                    raise ModelError(f"{s.name} is assigned in two when-clauses (lines "
                                     f"{other.line} and {clauses[0].line}); the single "
                                     "assignment rule (section 8.3.5.3) allows one",
                                     ctx.cls.file, clauses[0].line)
                self.fm.when_writer[s] = clauses[0]
            reads = set().union(*[wc.reads for wc in clauses])
            reads |= {t.flag.symbols.item() for wc in clauses for t in wc.triggers
                      if t.kind == "bool"}
            blk = Block("when", reads - writes, sorted(writes, key=self.fm.vr_of),
                        file=ctx.cls.file, line=whens[0].line, whens=clauses)
            self.fm.whens.extend(clauses)
            self.fm.event_blocks.append(blk)
            return
        saved = (self.mode, self.body, self.reads, self.writes)
        self.mode, self.body, self.reads, self.writes = "alg", [], set(), set()
        try:
            for st in stmts:
                self.statement(st, ctx)
            reads = {s for s in self.reads if not isinstance(s, tuple)} - self.writes
            blk = Block("algorithm", reads, sorted(self.writes, key=self.fm.vr_of),
                        body=self.body, file=ctx.cls.file, line=stmts[0].line if stmts else 0)
            self.fm.blocks.append(blk)
        finally:
            self.mode, self.body, self.reads, self.writes = saved

    def when_statement(self, w, ctx):
        """A when-statement with its elsewhen branches: statements per branch, run in
        order."""
        wc = WhenClause("statement", [], file=ctx.cls.file, line=w.line)
        saved = (self.mode, self.body, self.reads, self.writes)
        try:
            writes, reads = set(), set()
            for cond, body in w.branches:
                # conditions are event-generating: evaluate them outside 'when' mode
                self.mode, self.body, self.reads, self.writes = saved
                br = WhenBranch(self.when_triggers(cond, ctx, w), line=w.line)
                self.mode, self.body, self.reads, self.writes = "when", [], set(), set()
                for st in body:
                    self.statement(st, ctx)
                br.body = self.body
                writes |= self.writes
                reads |= {x for x in self.reads if not isinstance(x, tuple)}
                wc.branches.append(br)
            wc.writes, wc.reads = writes, reads
        finally:
            self.mode, self.body, self.reads, self.writes = saved
        return wc

    def emit(self, st):
        self.body.append(st)

    def nested(self, fn, *args):
        """The statements that ``fn(*args)`` emits, as a body of their own."""
        saved, self.body = self.body, []
        try:
            fn(*args)
            return self.body
        finally:
            self.body = saved

    def assert_statement(self, st, ctx):
        """assert in an algorithm or a function: an error stops the evaluation with the
        message, a warning is logged (section 8.3.7)."""
        a = self.assertion(st.call, ctx, st)
        self.track_read(a.cond)
        self.emit(S.Assert(a.cond, a.message, a.level, a.file, a.line))

    def lvalue(self, target, ctx):
        if not isinstance(target, A.Ref):
            raise self.err("assignment target must be a variable", target, ctx)
        saved = self.reads
        self.reads = None
        try:
            val = self.reference(target, ctx, lvalue=True)
        finally:
            self.reads = saved
        if self.writes is not None:
            for x in (val.reshape(-1) if is_arr(val) else [val]):
                x = sp.sympify(x)
                if x in self.fm.sym_info:
                    self.writes.add(x)
                elif isinstance(x, sp.Indexed) and str(x.base.label) == "r":
                    # run-time subscript: the whole variable is written
                    v = self._var_of_target(target, ctx)
                    self.writes.update(v.symbols.reshape(-1))
        return val

    def _var_of_target(self, target, ctx):
        obj = ctx.inst
        for name, _ in target.parts:
            obj = obj.members[name]
        return obj

    def assign_values(self, targets, values, node, ctx):
        ts = targets.reshape(-1) if is_arr(targets) else [targets]
        vs = values.reshape(-1) if is_arr(values) else [values]
        if shape(targets) != shape(values):
            if is_arr(values) and values.size == len(ts) and len(ts) > 0:
                pass
            elif not is_arr(values) and len(ts) == 1:
                pass
            else:
                raise self.err(f"assignment of size {shape(values)} to size {shape(targets)}",
                               node, ctx)
        for t in ts:
            t = sp.sympify(t)
            if not (t in self.fm.sym_info or isinstance(t, sp.Indexed)):
                raise self.err("cannot assign to an expression", node, ctx)
        if len(ts) == 1:
            self.emit(S.Assign([ts[0]], [vs[0]]))
            return
        # through temporaries: the right side may read the target (x := A*x)
        self.tmp_counter += 1
        self.emit(S.Assign(list(ts), list(vs), f"_a{self.tmp_counter}"))

    def statement(self, st, ctx):
        if isinstance(st, A.Assign):
            if isinstance(st.target, A.Tuple):
                if not isinstance(st.value, A.Call):
                    raise self.err("a parenthesised list needs a function call on the right",
                                   st, ctx)
                fcls = self.lib.lookup(st.value.func, ctx.cls, st.line, ctx.cls.file,
                                       call=True)
                outs = self.call_function(fcls, st.value, ctx)
                if len(st.target.elements) > len(outs):
                    raise self.err(f"{len(st.target.elements)} receivers for the "
                                   f"{len(outs)} outputs of {fcls.full_name} (section 12.4.3)",
                                   st, ctx)
                for el, val in zip(st.target.elements, outs):
                    if el is not None:
                        self.assign_values(self.lvalue(el, ctx), val, st, ctx)
                return
            val = self.value(st.value, ctx)
            self.track_read(val)
            self.assign_values(self.lvalue(st.target, ctx), val, st, ctx)
        elif isinstance(st, A.ForStmt):
            self.for_statement(st, ctx, 0)
        elif isinstance(st, A.IfStmt):
            self.if_statement(st.branches, st.else_, ctx)
        elif isinstance(st, A.WhileStmt):
            saved, self.body = self.body, []
            try:
                cond = self.condition(st.cond, ctx)
                pre = self.body
            finally:
                self.body = saved
            self.track_read(cond)
            self.loop_depth += 1
            try:
                body = self.nested(self.statements, st.body, ctx)
            finally:
                self.loop_depth -= 1
            if pre:
                # the condition needs statements (a call into temporaries): they run before
                # every test of the condition (11.2.3), at the top of the loop
                body = pre + [S.If([(sp.Not(cond), [S.Break()])])] + body
                cond = sp.true
            self.emit(S.While(cond, body))
        elif isinstance(st, A.Break):
            if not self.loop_depth:
                raise self.err("break outside a for- or while-loop (section 11.2.4)", st, ctx)
            self.emit(S.Break())
        elif isinstance(st, A.Return):
            if self.mode != "func":
                raise self.unsupported("return outside a function", st, ctx)
            self.emit(S.Return())
        elif isinstance(st, A.CallStmt):
            name = st.call.func.dotted
            if name == "assert":
                self.assert_statement(st, ctx)
                return
            if name == "terminate" and self.mode == "when":
                self.emit(S.Terminate())
                return
            if name == "reinit" and self.mode == "when":
                x = self.value(st.call.args[0], ctx)
                v = self.value(st.call.args[1], ctx)
                self.emit(S.Reinit(x, v))
                return
            raise self.unsupported(f"call statement {name}()", st, ctx)
        elif isinstance(st, A.WhenStmt):
            raise self.unsupported("nested when-statement", st, ctx)
        else:
            raise self.unsupported(type(st).__name__, st, ctx)

    def statements(self, stmts, ctx):
        for s in stmts:
            self.statement(s, ctx)

    def if_statement(self, branches, else_, ctx):
        """``if ... elseif ... else``: an elseif whose condition needs statements before it
        (a call into temporaries) becomes an if-statement in the else-branch, so that those
        statements run only when the earlier conditions are false."""
        out = []
        for k, (c, body) in enumerate(branches):
            saved, self.body = self.body, []
            try:
                cond = self.condition(c, ctx)
                pre = self.body
            finally:
                self.body = saved
            if pre and out:
                self.emit(S.If(out, pre + self.nested(self._if_rest, cond, branches[k:],
                                                      else_, ctx)))
                return
            self.body.extend(pre)
            self.track_read(cond)
            out.append((cond, self.nested(self.statements, body, ctx)))
        self.emit(S.If(out, self.nested(self.statements, else_, ctx) if else_ else None))

    def _if_rest(self, cond, branches, else_, ctx):
        """The branches from an elseif on, its condition ``cond`` already evaluated."""
        self.track_read(cond)
        first = (cond, self.nested(self.statements, branches[0][1], ctx))
        if len(branches) > 1:
            rest = self.nested(self.if_statement, branches[1:], else_, ctx)
            self.emit(S.If([first], rest))
        else:
            self.emit(S.If([first], self.nested(self.statements, else_, ctx) if else_
                           else None))

    def for_statement(self, st, ctx, k):
        self.loop_depth += 1
        try:
            return self._for_statement(st, ctx, k)
        finally:
            self.loop_depth -= 1

    def _for_statement(self, st, ctx, k):
        """A loop (section 11.2.2). The range is evaluated once, before the loop: j:d:k
        of Integer j, d, k loops over ints; a Real range over the Real values j + i*d,
        i = 0..floor((k-j)/d); a vector whose elements are known at export over a table
        of them. The step must be known at export."""
        name, rng = st.iterators[k]
        if rng is None:
            rng = self.implicit_range(name, st.body, st, ctx)
        self.tmp_counter += 1
        n = self.tmp_counter
        if not isinstance(rng, A.Range) or self.is_boolean_range(rng, ctx):
            vals = self.value(rng, ctx)
            if not is_arr(vals) or vals.ndim != 1:
                raise self.err("the range of a for-loop must be a vector", st, ctx)
            vals = [sp.sympify(x) for x in vals]
            if vals and all(x in (sp.true, sp.false) for x in vals) and not any(
                    isinstance(x, A.Break) for x in _walk(st.body)):
                # over Boolean values (false:true, Boolean): the body once per value
                for x in vals:
                    self.emit(S.Scope(self._for_body(st, ctx, k, name, x)))
                return
            if any(x in (sp.true, sp.false) or not x.is_number for x in vals):
                raise self.unsupported("for-loop over a vector whose elements change at run "
                                       "time", st, ctx, "use a range a:b")
            integer = all(x.is_Integer for x in vals)
            iv = sp.Symbol(f"i_{name}_{n}", integer=True) if integer else \
                sp.Symbol(f"i_{name}_{n}", real=True)
            self.emit(S.ForValues(iv, vals, integer, n, self._for_body(st, ctx, k, name, iv)))
            return
        start = self.scalar(rng.start, ctx)
        step = self.scalar(rng.step, ctx) if rng.step is not None else sp.Integer(1)
        stop = self.scalar(rng.stop, ctx)
        integer = all(self.integer_valued(x, ctx) for x in (start, step, stop))
        try:
            stepv = self.const_number(step, st, ctx)
        except ModelError:
            raise self.unsupported("for-loop step that changes at run time", st, ctx)
        if stepv == 0:
            raise self.err("for-loop range step is zero", st, ctx)
        if integer:
            iv = sp.Symbol(f"i_{name}_{n}", integer=True)
            self.emit(S.ForInt(iv, start, stop, int(stepv), n,
                               self._for_body(st, ctx, k, name, iv)))
            return
        iv = sp.Symbol(f"i_{name}_{n}", real=True)
        count = None
        if sp.sympify(start).is_number and sp.sympify(stop).is_number:
            count = _range_count(float(start), stepv, float(stop))
        # else the same count as _range_count, at run time
        self.emit(S.ForReal(iv, start, stop, float(stepv), count, n,
                            self._for_body(st, ctx, k, name, iv)))

    def _for_body(self, st, ctx, k, name, iv):
        """The statements of the loop body with the loop variable ``name`` bound to
        ``iv`` (the next iterator's loop, for several iterators)."""
        c2 = ctx.with_env(**{name: iv})
        if k + 1 < len(st.iterators):
            return self.nested(self.for_statement, st, c2, k + 1)
        return self.nested(self.statements, st.body, c2)
