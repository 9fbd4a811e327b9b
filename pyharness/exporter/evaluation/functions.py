"""User functions (section 12): specialisation by argument sizes, inlining of
one-assignment functions, compilation of the others into statement IR, and their calls
(into temporaries before the statement, or where the value is used).

A part of :class:`..evaluator.Evaluator` (which combines them).
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from .. import ast as A
from .. import statements as S
from ..errors import ModelError
from ..flatmodel import Block, FlatVar, FunctionDef
from ..instance import Ctx
from .common import LocalVar, Storage, _assigned_names, _calls, _refs, _walk, is_arr, shape

__all__ = ["Functions"]


class Functions:
    # -------------------------------------------------------- user functions
    def function_def(self, fcls, arg_shapes, node, ctx, args=None):
        """The FunctionDef of ``fcls`` for arguments of these shapes (and, for the scalar
        inputs that size its results or locals, these values: one C function per value)."""
        fcls = self.fl.function_class(fcls)
        ins, outs, locs = [], [], []
        fctx = Ctx(None, fcls, {})
        if getattr(fcls, "external", False):
            if fcls.external_call is None:
                raise self.unsupported("external function", node, ctx)
            self.fl.check_external(fcls)
        # resolve inheritance of functions (rare): only direct components
        if fcls.extends:
            raise self.unsupported("function with extends", node, ctx)
        for comp in fcls.components:
            base, _, tpref, tdims = self.fl.resolve_type(comp.type_name, fcls, comp.line)
            if not isinstance(base, str) or base not in ("Real", "Integer", "Boolean"):
                raise self.unsupported(f"function variable of type {comp.type_name.dotted}",
                                       comp, fctx)
            prefixes = comp.prefixes | tpref
            role = "in" if "input" in prefixes else "out" if "output" in prefixes else "local"
            dims_ast = comp.dims + tdims        # C[n] x[m] is x[m, n] (section 10.1)
            entry = [comp.name, dims_ast, comp]
            (ins if role == "in" else outs if role == "out" else locs).append(entry)
        if len(arg_shapes) > len(ins):
            raise self.err(f"too many arguments for {fcls.full_name}", node, ctx)
        # scalar inputs named in the sizes of outputs or locals: their values must be known
        # at export (parameters then become structural), and they specialise the function
        in_sizes = set()
        for group in (ins, outs, locs):
            for _, dims_ast, _ in group:
                for d in dims_ast:
                    in_sizes |= {r.parts[0][0] for r in _refs(d)}
        size_vals = {}
        for k, (name, _, comp) in enumerate(ins):
            if name not in in_sizes or k >= len(arg_shapes) or arg_shapes[k] != ():
                continue
            a = args[k] if args is not None else None
            try:
                val = self.const_number(a, node, ctx)
            except (ModelError, TypeError, ValueError):
                raise self.unsupported(
                    f"array size in function {fcls.full_name} given by the argument '{name}'"
                    f" = {a}, which is not known when the model is exported", node, ctx,
                    "pass a constant or a parameter")
            if val != int(val):
                raise self.err(f"argument '{name}' of {fcls.full_name} sizes an array but is "
                               f"{val}, not an integer", node, ctx)
            size_vals[name] = int(val)
        key = (fcls.full_name, tuple(arg_shapes)) + \
            ((tuple(sorted(size_vals.items())),) if size_vals else ())
        if key in self.fm.functions:
            return self.fm.functions[key]
        # a call met while compiling a function: recursion
        stack = self.__dict__.setdefault("_fstack", [])
        for k, (skey, sfd) in enumerate(stack):
            if skey == key:
                if k != len(stack) - 1:
                    cycle = " -> ".join(n for (n, *_), _ in stack[k:]) + f" -> {fcls.full_name}"
                    raise self.unsupported(f"mutually recursive functions ({cycle})", node, ctx,
                                           "a function may call itself, not a function "
                                           "that calls it back")
                return sfd
            if skey[0] == fcls.full_name:
                raise self.unsupported(f"recursive call of {fcls.full_name} with argument "
                                       "sizes or size arguments other than its caller's",
                                       node, ctx)
        env = {}
        c_name = "f_" + fcls.full_name.replace(".", "_") + \
            f"_{len(self.fm.functions) + len(stack)}"
        while any(f.c_name == c_name for f in self.fm.functions.values()):
            c_name += "x"
        fd = FunctionDef(fcls, fcls.full_name, c_name, [], [], [])
        # sizes: input sizes come from the call; others may use size(input, k) and the
        # values of scalar size inputs
        for k, (name, dims_ast, comp) in enumerate(ins):
            dims = arg_shapes[k] if k < len(arg_shapes) else ()
            env[name] = sp.Integer(size_vals[name]) if name in size_vals \
                else self._local(name, dims)
            fd.inputs.append((name, dims))
        old = self.mode
        self.mode = "func"
        try:
            for k, (name, dims_ast, comp) in enumerate(ins):
                dims = arg_shapes[k] if k < len(arg_shapes) else ()
                if len(dims_ast) != len(dims):
                    raise self.err(f"argument '{name}' of {fcls.full_name} has "
                                   f"{len(dims)} dimensions, the function declares "
                                   f"{len(dims_ast)}", node, ctx)
                for j, d in enumerate(dims_ast):
                    if isinstance(d, A.Colon):
                        continue
                    want = int(self.const_number(self.scalar(d, Ctx(None, fcls, env)),
                                                 comp, fctx))
                    if want != dims[j]:
                        raise self.err(f"argument '{name}' of {fcls.full_name} has size "
                                       f"{dims[j]} in dimension {j + 1}, the function "
                                       f"declares {want}", node, ctx)
            for group, lst in ((outs, fd.outputs), (locs, fd.locals)):
                for name, dims_ast, comp in group:
                    dims = []
                    for d in dims_ast:
                        if isinstance(d, A.Colon):
                            raise self.unsupported("function variable of flexible size "
                                                   f"'{name}[:]'", comp, fctx)
                        n = self.const_number(self.scalar(d, Ctx(None, fcls, env)), comp,
                                              fctx)
                        if n != int(n) or n < 0:
                            raise self.err(f"size {n} of '{name}' is not a non-negative "
                                           "integer", comp, fctx)
                        dims.append(int(n))
                    dims = tuple(dims)
                    env[name] = self._local(name, dims)
                    lst.append((name, dims))
        finally:
            self.mode = old
        fd.env = env
        # inline single-assignment functions (keeps der() and solving symbolic), unless
        # recursive
        if (len(fcls.algorithms) == 1 and len(fcls.algorithms[0]) == 1 and len(outs) == 1
                and not locs and isinstance(fcls.algorithms[0][0], A.Assign)
                and isinstance(fcls.algorithms[0][0].target, A.Ref)
                and fcls.algorithms[0][0].target.simple
                and fcls.algorithms[0][0].target.dotted == outs[0][0]
                and (outs[0][2].mod is None or outs[0][2].mod.value is None)
                and not self._recursive(fcls)):
            fd.inline_expr = fcls.algorithms[0][0].value
        elif (not fcls.algorithms and len(outs) == 1 and not locs and outs[0][2].mod is not None
              and outs[0][2].mod.value is not None and not self._recursive(fcls)):
            fd.inline_expr = outs[0][2].mod.value      # output y = e, no algorithm
        else:
            stack.append((key, fd))
            try:
                self.compile_function(fd, fcls, ins, outs, locs, env)
            finally:
                stack.pop()
        self.fm.functions[key] = fd
        return fd

    def _recursive(self, fcls):
        """Does ``fcls`` call itself, directly or through other functions?"""
        seen = set()

        def calls(c):
            nodes = list(c.algorithms) + [comp.mod for comp in c.components if comp.mod]
            for call in _calls(nodes):
                try:
                    g = self.lib.lookup(call.func, c, call.line, c.file, call=True)
                except ModelError:
                    continue
                if isinstance(g, A.ClassDef) and g.kind == "function":
                    yield g

        todo = list(calls(fcls))
        while todo:
            g = todo.pop()
            if g is fcls:
                return True
            if id(g) not in seen:
                seen.add(id(g))
                todo.extend(calls(g))
        return False

    def _local(self, name, dims):
        base = sp.IndexedBase(f"L_{name}")
        n = int(np.prod(dims)) if dims else 1
        elems = np.empty(dims or (), dtype=object)
        if dims:
            flat = elems.reshape(-1)
            for k in range(n):
                flat[k] = sp.Indexed(base, k)
        else:
            elems = np.array(sp.Indexed(base, 0), dtype=object)
        return LocalVar(name, dims, elems, Storage(base, 0, dims))

    def compile_function(self, fd, fcls, ins, outs, locs, env):
        # a function body is compiled once for every caller: the loop depth and the
        # if-branch guards of the place that first calls it are not part of it
        saved_depth, self.loop_depth = self.loop_depth, 0
        saved_guards, self.guards = self.guards, []
        try:
            return self._compile_function(fd, fcls, ins, outs, locs, env)
        finally:
            self.loop_depth = saved_depth
            self.guards = saved_guards

    def _compile_function(self, fd, fcls, ins, outs, locs, env):
        saved = (self.mode, self.body, self.reads, self.writes, self.no_event,
                 self.static_locals)
        self.mode, self.body, self.reads, self.writes = "func", [], None, None
        self.static_locals = {}
        ctx = Ctx(None, fcls, dict(env))
        try:
            # 12.4.4: bindings of outputs and locals run first, each after the bindings of
            # the variables it uses
            bound = {name: comp for name, _, comp in outs + locs
                     if comp.mod is not None and comp.mod.value is not None}
            pending = dict(bound)
            while pending:
                ready = [n for n, comp in pending.items()
                         if not {r.parts[0][0] for r in _refs(comp.mod.value)} & set(pending)]
                if not ready:
                    raise self.err("the bindings of " + ", ".join(pending) + " in "
                                   f"{fcls.full_name} depend on each other",
                                   next(iter(pending.values())), ctx)
                assigned = _assigned_names(fcls.algorithms)
                for name in ready:
                    comp = pending.pop(name)
                    val = self.value(comp.mod.value, ctx)
                    self.assign_values(env[name].elements, val, comp, ctx)
                    # a scalar local bound to a value known here (e.g. size(a, 1) of an
                    # input, 12.4.5) and never assigned: a size expression may use it
                    if name not in assigned and not is_arr(val) and \
                            not sp.sympify(val).free_symbols and \
                            isinstance(env[name].elements, np.ndarray) and \
                            env[name].elements.ndim == 0:
                        self.static_locals[env[name].elements.item()] = sp.sympify(val)
            if fcls.external_call is not None:      # external "C" (12.9)
                self.body.append(self.fl.external_call(fcls, ins, outs))
                fd.body = self.body
                return
            if len(fcls.algorithms) > 1:
                raise self.unsupported("function with several algorithm sections", fcls, ctx)
            inputs = {name for name, _, _ in ins}
            for st in _walk(fcls.algorithms):
                targets = [] if not isinstance(st, A.Assign) else \
                    st.target.elements if isinstance(st.target, A.Tuple) else [st.target]
                for t in targets:
                    if isinstance(t, A.Ref) and t.parts[0][0] in inputs:
                        raise self.err(f"assignment to the input '{t.parts[0][0]}' of "
                                       f"{fcls.full_name} (inputs are read-only, 12.2)", st,
                                       ctx)
            for st in (fcls.algorithms[0] if fcls.algorithms else []):
                self.statement(st, ctx)
            fd.body = self.body
        finally:
            (self.mode, self.body, self.reads, self.writes,
             self.no_event, self.static_locals) = saved

    def call_function(self, fcls, e, ctx, first_only=False):
        """Evaluate a call; returns the list of output values (only the first when
        ``first_only``: a call inside an expression)."""
        # 12.4.1: slots for the inputs in declaration order, filled by the positional, then
        # the named arguments, then the default values (which may use other inputs)
        fcls = self.fl.function_class(fcls)
        inputs = [c for c in fcls.components
                  if "input" in (c.prefixes | self.fl.resolve_type(c.type_name, fcls,
                                                                    c.line)[2])]
        names = [c.name for c in inputs]
        if len(e.args) > len(inputs):
            raise self.err(f"{len(e.args)} arguments for {fcls.full_name}, which has "
                           f"{len(inputs)} inputs", e, ctx)
        slots = [None] * len(inputs)
        for k, a in enumerate(e.args):
            slots[k] = self.value(a, ctx)
        for kname, kexpr in e.kwargs.items():
            if kname not in names:
                raise self.err(f"function {fcls.full_name} has no input '{kname}'", e, ctx)
            pos = names.index(kname)
            if slots[pos] is not None:
                raise self.err(f"argument '{kname}' of {fcls.full_name} is given twice", e, ctx)
            slots[pos] = self.value(kexpr, ctx)
        missing = [k for k, a in enumerate(slots) if a is None]
        while missing:
            progress = False
            for k in list(missing):
                c = inputs[k]
                if c.mod is None or c.mod.value is None:
                    raise self.err(f"missing argument '{c.name}' for {fcls.full_name}", e, ctx)
                deps = {r.parts[0][0] for r in _refs(c.mod.value)} & set(names)
                if any(slots[names.index(d)] is None for d in deps):
                    continue
                env = {n: a for n, a in zip(names, slots) if a is not None}
                slots[k] = self.value(c.mod.value, Ctx(None, fcls, env))
                missing.remove(k)
                progress = True
            if not progress:
                raise self.err(f"the default values of {', '.join(names[k] for k in missing)} "
                               f"in {fcls.full_name} depend on each other", e, ctx)
        args = slots
        declared = []
        for c in inputs:
            _, _, _, tdims = self.fl.resolve_type(c.type_name, fcls, c.line)
            declared.append(len(tdims + c.dims))
        # 12.4.6: an argument with more dimensions than its input is a foreach argument;
        # the function is applied to its elements (leading dimensions)
        lead = [shape(a)[:len(shape(a)) - nd] for a, nd in zip(args, declared)
                if len(shape(a)) > nd]
        if lead:
            if any(s != lead[0] for s in lead):
                raise self.err(f"vectorised call of {fcls.full_name}: the array arguments "
                               f"differ in size ({', '.join(map(str, lead))})", e, ctx)
            shp = lead[0]
            items = {}
            for idx in np.ndindex(*shp):
                sub = [a[idx] if len(shape(a)) > nd else a for a, nd in zip(args, declared)]
                items[idx] = self.call_scalarised(fcls, sub, e, ctx, first_only=True)[0]
            first = next(iter(items.values()), None)
            out = np.empty(tuple(shp) + shape(first), dtype=object)
            for idx, v in items.items():
                out[idx] = v
            return [out]
        return self.call_scalarised(fcls, args, e, ctx, first_only)

    def call_scalarised(self, fcls, args, e, ctx, first_only=False):
        fd = self.function_def(fcls, [shape(a) for a in args], e, ctx, args)
        if fd.inline_expr is not None:
            env = {name: a for (name, _), a in zip(fd.inputs, args)}
            saved_mode = self.mode
            try:
                val = self.value(fd.inline_expr, Ctx(None, fcls, env))
            finally:
                self.mode = saved_mode
            return [val]
        return self.hoist_call(fd, args, e, ctx, first_only)

    def call_block(self, fd, args, e, ctx, *, event):
        """The block that runs a call of ``fd`` in the continuous system, or with
        ``event`` in the event system (a call inside a when-equation: run only when its
        branch fires, its outputs discrete variables); the outputs' symbols."""
        blocks = self.fm.event_blocks if event else self.fm.blocks
        outs = []
        for name, dims in fd.outputs:
            self.tmp_counter += 1
            v = FlatVar(f"{'_ecall' if event else '_call'}{len(blocks)}_{self.tmp_counter}"
                        f".{name}", "Real", dims, "discrete" if event else "continuous",
                        "local", hidden=True, file=ctx.cls.file, line=e.line)
            self.fm.add_var(v)
            outs.append(v.symbols if dims else v.symbols.item())
        reads = set()
        for a in args:
            for x in (a.reshape(-1) if is_arr(a) else [a]):
                reads |= {s for s in sp.sympify(x).free_symbols if s in self.fm.sym_info}
        writes = []
        for o in outs:
            writes.extend(o.reshape(-1) if is_arr(o) else [o])
        guard = self.current_guard()
        if guard is not None:
            reads |= {s for s in sp.sympify(guard).free_symbols if s in self.fm.sym_info}
        blocks.append(Block("call", reads, writes, call=(fd, args, outs),
                            file=ctx.cls.file, line=e.line, guard=guard))
        return outs

    def hoist_call(self, fd, args, e, ctx, first_only=False):
        """A call that cannot be inlined: run it as a C function before its use."""
        if self.quiet:
            raise self.unsupported(f"call of function {fd.name} evaluated when exporting (in "
                                   "an array size or a structural parameter)", e, ctx,
                                   "only functions whose body is one assignment are "
                                   "evaluated at export")
        if self.mode == "when_eq":
            return self.call_block(fd, args, e, ctx, event=True)
        if self.mode == "eq":
            return self.call_block(fd, args, e, ctx, event=False)
        recursive = self.mode == "func" and any(
            sfd is fd for _, sfd in self.__dict__.get("_fstack", ()))
        guard = getattr(self, "current_guard", lambda: None)()
        if recursive or (first_only and self.mode in ("func", "alg", "when")
                         and not fd.outputs[0][1] and guard is None):
            # evaluated where it is used: right in if-expression branches and in
            # while-conditions, which a call hoisted before the statement is not
            return self.lazy_call(fd, args, first_only)
        # algorithm / function / when: the call into temporaries, before the statement
        ins, outs_ir = [], []
        for (name, dims), a in zip(fd.inputs, args):
            self.tmp_counter += 1
            ins.append((f"_t{self.tmp_counter}", list(a.reshape(-1)) if is_arr(a) else [a]))
        outs = []
        for name, dims in fd.outputs:
            self.tmp_counter += 1
            t = f"_t{self.tmp_counter}"
            n = int(np.prod(dims)) if dims else 1
            outs_ir.append((t, n))
            base = sp.IndexedBase(t)
            if dims:
                arr = np.empty(dims, dtype=object)
                flat = arr.reshape(-1)
                for k in range(n):
                    flat[k] = sp.Indexed(base, k)
                outs.append(arr)
            else:
                outs.append(sp.Indexed(base, 0))
        guard = self.current_guard() if self.mode != "when_eq" else None
        if guard is not None:
            self.track_read(guard)
        self.body.append(S.Call(fd, ins, outs_ir, guard))
        return outs

    def lazy_call(self, fd, args, first_only=False):
        """A call evaluated where its value is used (:class:`statements.LazyCall`): a call
        in an untaken branch of an if-expression is not made (which recursion needs), and a
        call in a while-condition is made at every test."""
        self.tmp_counter += 1
        tag = self.tmp_counter
        single = (len(fd.outputs) == 1 or first_only) and not fd.outputs[0][1]
        ins = [(f"_in{tag}_{k}", list(a.reshape(-1)) if is_arr(a) else [a])
               for k, a in enumerate(args[:len(fd.inputs)])]
        outs_ir = [(f"_out{tag}_{k}", int(np.prod(dims)) if dims else 1)
                   for k, (name, dims) in enumerate(fd.outputs)]
        call = S.LazyCall(fd, ins, outs_ir, single, f"_done{tag}")
        if not single:
            self.body.append(S.LazyDeclare(call))
        outs = []
        for j, (name, dims) in enumerate(fd.outputs):
            if single and outs:
                break           # an expression uses the first output only
            n = outs_ir[j][1]
            elems = []
            for k in range(n):
                self.tmp_counter += 1
                sym = sp.Symbol(f"_lazy{self.tmp_counter}", real=True)
                self.fm.runtime_values[sym] = S.LazyValue(call, j, k)
                elems.append(sym)
            if dims:
                arr = np.empty(n, dtype=object)
                for k, x in enumerate(elems):
                    arr[k] = x
                outs.append(arr.reshape(dims))
            else:
                outs.append(elems[0])
        return outs
