"""C code generation: the model.c that implements runtime/model_interface.h."""

from __future__ import annotations

import uuid

import numpy as np
import sympy as sp

from . import statements as S
from .cprint import ModelPrinter, StatementPrinter, c_literal
from .flatmodel import TIME, FlatModel
from .structure import Analysis

__all__ = ["generate_c"]


def _cstr(s: str, limit: int = 300) -> str:
    """A C string literal; long messages are shortened to fit the model's error buffer."""
    if len(s) > limit:
        s = s[: limit - 3] + "..."
    return c_literal(s)


class CodeGen:
    def __init__(self, fm: FlatModel, an: Analysis, identifier: str, guid: str, values):
        self.fm, self.an, self.identifier, self.guid = fm, an, identifier, guid
        self.values = values          # start values per vr (numbers)
        self.p = ModelPrinter(fm)
        self.out = []
        self.helpers = []             # residual functions for Newton blocks
        self.n_newton = 0
        self.n_memo = 0               # call sites of pure functions with a last-call memo

    def c(self, e):
        return self.p.c(e)

    def w(self, line=""):
        self.out.append(line)

    # ------------------------------------------------------------------
    def generate(self, computed):
        fm, an = self.fm, self.an
        self.w("/* Generated from the Modelica model " + fm.name + ". Do not edit. */")
        self.w("#include <math.h>")
        self.w("#include <string.h>")
        self.w("#include <stdio.h>")
        self.w('#include "model_interface.h"')
        self.w("")
        self.w(f"const size_t model_n_vars = {max(fm.n_slots, 1)};")
        self.w(f"const size_t model_n_states = {len(an.states)};")
        self.w(f"const size_t model_n_relations = {len(fm.relations)};")
        self.w(f"const size_t model_n_samples = {len(fm.samples)};")
        svr = ", ".join(str(fm.vr_of(s)) for s in an.states) or "0"
        dvr = ", ".join(str(fm.vr_of(d)) for d in an.derivatives) or "0"
        self.w(f"const unsigned int model_state_vr[] = {{{svr}}};")
        self.w(f"const unsigned int model_deriv_vr[] = {{{dvr}}};")
        self.w(f"const char *model_guid = {_cstr(self.guid)};")
        self.w(f"const char *model_identifier = {_cstr(self.identifier)};")
        # the tolerance of fmi2SetupExperiment when the importer defines none: the model's
        # experiment(Tolerance = ...), as written in its DefaultExperiment (FMI 2.0 2.1.6)
        self.w(f"const double model_default_tolerance = "
               f"{float(fm.experiment.get('Tolerance', 1e-6))!r};")
        self.w("")
        self.w("static int rt_fail(ModelData *m, const char *msg) {")
        self.w("    snprintf(m->error, sizeof m->error, \"t = %.17g: %s\", m->time, msg);")
        self.w("    return 1;")
        self.w("}")
        self.w("")
        self.w("/* the instance being evaluated (warnings of asserts inside functions) and the")
        self.w("   message of an assert that failed inside a function */")
        self.w("static _Thread_local ModelData *rt_current;")
        self.w("static _Thread_local const char *fn_error;")
        self.w("static int rt_fail_call(ModelData *m, const char *what) {")
        self.w("    const char *msg = fn_error ? fn_error : what;")
        self.w("    fn_error = 0;")
        self.w("    return rt_fail(m, msg);")
        self.w("}")
        self.w("")
        self.w("static int model_rel(ModelData *m, int k, int actual) {")
        self.w("    if (m->initializing || m->event_mode) m->rel[k] = actual;")
        self.w("    return m->rel[k];")
        self.w("}")
        self.w("")
        for inc in fm.external_includes:        # Include code of external "C" functions
            self.out.extend(inc.splitlines())
            self.w("")
        for fd in fm.functions.values():
            if fd.inline_expr is not None:
                continue
            params = [f"const double *L_{n}" for n, _ in fd.inputs] + \
                     [f"double *L_{n}" for n, _ in fd.outputs]
            self.w(f"static int {fd.c_name}({', '.join(params)}) {{")
            for name, dims in fd.locals:
                self.w(f"    double L_{name}[{int(np.prod(dims)) if dims else 1}] = {{0}};")
            self.out.extend(StatementPrinter(fm, in_function=True).lines(fd.body, 1))
            self.w("    return 0;")
            self.w("}")
            self.w("")
        body_eval = self.steps(an.continuous.steps, "eval")
        body_init = self.steps(an.init.steps, "init")
        body_event = self.steps(an.event.steps, "event")
        self.out.extend(self.helpers)
        self.start_values()
        self.w("static void apply_aliases(ModelData *m) {")
        self.w("    double *r = m->r; (void)r;")
        for s, expr in an.aliases:
            self.w(f"    r[{fm.vr_of(s)}] = {self.c(expr)};")
        self.w("}")
        self.w("")
        self.check_asserts()
        self.w("int model_eval(ModelData *m) {")
        self.w("    double *r = m->r; double *pre = m->pre; (void)r; (void)pre;")
        self.w("    rt_current = m;")
        self.out.extend(body_eval)
        self.w("    apply_aliases(m);")
        self.w("    return check_asserts(m, 0);")
        self.w("}")
        self.w("")
        self.w("/* at an event instant: the continuous equations, the when-conditions and the")
        self.w("   equations of the when-clauses, sorted together */")
        self.w("static int model_eval_event(ModelData *m, int *terminate) {")
        self.w("    double *r = m->r; double *pre = m->pre; (void)r; (void)pre; (void)terminate;")
        self.w("    rt_current = m;")
        self.out.extend(body_event)
        self.w("    apply_aliases(m);")
        self.w("    return check_asserts(m, 0);")
        self.w("}")
        self.w("")
        self.zero_crossings()
        self.relations_update()
        self.initialize(computed, body_init)
        self.event_update()
        return "\n".join(self.out) + "\n"

    # ------------------------------------------------------------------
    def start_values(self):
        self.w("void model_set_start_values(ModelData *m) {")
        self.w("    double *r = m->r;")
        for k, val in enumerate(self.values):
            if val != 0.0:
                self.w(f"    r[{k}] = {repr(float(val))};")
        self.w("}")
        self.w("")

    def steps(self, steps, tag):
        lines = []
        for st in steps:
            if st.kind == "explicit":
                v = st.unknowns[0]
                lines.append(f"    r[{self.fm.vr_of(v)}] = {self.c(st.solution)};")
                if self.fm.sym_info[v][0].type == "Real":
                    lines.append(f"    if (!isfinite(r[{self.fm.vr_of(v)}])) return rt_fail(m, "
                                 f"{_cstr('cannot evaluate ' + v.name + ' (' + _where(st) + ')')});")
            elif st.kind == "linear":
                J, b = st.solution
                n = len(st.unknowns)
                lines.append("    {")
                lines.append(f"        double A[{n * n}], b[{n}];")
                for i in range(n):
                    for j in range(n):
                        lines.append(f"        A[{i * n + j}] = {self.c(J[i, j])};")
                    lines.append(f"        b[{i}] = {self.c(b[i])};")
                names = ", ".join(v.name for v in st.unknowns)
                lines.append(f"        if (rt_solve_linear({n}, A, b)) return rt_fail(m, "
                             f"{_cstr('singular linear system for ' + names + ' (' + _where(st) + ')')});")
                for i, v in enumerate(st.unknowns):
                    lines.append(f"        r[{self.fm.vr_of(v)}] = b[{i}];")
                lines.append("    }")
            elif st.kind == "newton":
                k = self.n_newton
                self.n_newton += 1
                n = len(st.unknowns)
                fn = f"residual_{tag}_{k}"
                h = [f"static int {fn}(void *ctx, const double *x, double *F) {{",
                     "    ModelData *m = (ModelData *)ctx;",
                     "    double *r = m->r; double *pre = m->pre; (void)pre;"]
                for i, v in enumerate(st.unknowns):
                    h.append(f"    r[{self.fm.vr_of(v)}] = x[{i}];")
                for i, e in enumerate(st.equations):
                    h.append(f"    F[{i}] = {self.c(e.residual)};")
                h += ["    return 0;", "}", ""]
                self.helpers.extend(h)
                names = ", ".join(v.name for v in st.unknowns)
                lines.append("    {")
                lines.append(f"        double x[{n}];")
                for i, v in enumerate(st.unknowns):
                    lines.append(f"        x[{i}] = r[{self.fm.vr_of(v)}];")
                lines.append(f"        if (rt_solve_nonlinear({n}, x, {fn}, m, 1e-10, 50)) "
                             f"return rt_fail(m, {_cstr('no solution found for ' + names + ' (' + _where(st) + ')')});")
                for i, v in enumerate(st.unknowns):
                    lines.append(f"        r[{self.fm.vr_of(v)}] = x[{i}];")
                lines.append("    }")
            elif st.kind == "block":
                b = st.block
                if b.kind == "algorithm":
                    lines.append("    {")
                    lines.extend(StatementPrinter(self.fm).lines(b.body, 2))
                    lines.append("    }")
                elif b.kind == "when":
                    lines.extend(self.when_block(b))
                else:
                    fd, args, outs = b.call
                    lines.append("    {" if b.guard is None else f"    if ({self.c(b.guard)}) {{")
                    names = []
                    for k, a in enumerate(args):
                        vals = a.reshape(-1) if isinstance(a, np.ndarray) else [a]
                        lines.append(f"        double in{k}[{max(len(vals), 1)}];")
                        for j, x in enumerate(vals):
                            lines.append(f"        in{k}[{j}] = {self.c(x)};")
                        names.append(f"in{k}")
                    outs_flat = []
                    for k, o in enumerate(outs):
                        vals = o.reshape(-1) if isinstance(o, np.ndarray) else [o]
                        lines.append(f"        double out{k}[{len(vals)}];")
                        names.append(f"out{k}")
                        outs_flat.append(vals)
                    lines.extend(self.call_lines(fd, names, args, outs_flat))
                    for k, vals in enumerate(outs_flat):
                        for j, x in enumerate(vals):
                            lines.append(f"        r[{self.fm.vr_of(x)}] = out{k}[{j}];")
                    lines.append("    }")
        return lines

    def call_lines(self, fd, names, args, outs_flat):
        """The call of a function block; a pure function with loops remembers, per call
        site and thread, its last two inputs and outputs and is not run again on the same
        inputs (bit for bit): the solver's Jacobian columns, the evaluations after an
        event and the re-evaluation of a step's end after a time event the step passed
        repeat the arguments of a recent call (a network trained at every evaluation)."""
        call = (f"{fd.c_name}({', '.join(names)})) return rt_fail_call(m, "
                f"{_cstr('function ' + fd.name + ' failed')});")
        prefixes = getattr(fd.cls, "prefixes", None) or set()
        # only functions with loops: for a few arithmetic lines the comparison costs as
        # much as the call
        looping = any(isinstance(st, (S.While, S.ForInt, S.ForReal, S.ForValues))
                      for st in S.walk(fd.body or []))
        if "impure" in prefixes or getattr(fd.cls, "external", False) or not looping:
            return [f"        if ({call}"]
        n_in = [len(a.reshape(-1)) if isinstance(a, np.ndarray) else 1 for a in args]
        n_out = [len(v) for v in outs_flat]
        nin, nout = sum(n_in), sum(n_out)
        if nin == 0 or nout == 0:
            return [f"        if ({call}"]
        self.n_memo += 1
        k = self.n_memo
        # two entries, the one used least recently replaced: the evaluations around a
        # time event a step passes alternate between the event's time and the step's end
        lines = [f"        static _Thread_local double memo{k}_in[2][{nin}], "
                 f"memo{k}_out[2][{nout}];",
                 f"        static _Thread_local int memo{k}_ok[2], memo{k}_next;",
                 f"        double memo{k}_key[{nin}];",
                 f"        int memo{k}_hit = -1;"]
        off = 0
        for j, n in enumerate(n_in):
            lines.append(f"        memcpy(memo{k}_key + {off}, in{j}, {n} * sizeof(double));")
            off += n
        lines += [f"        if (rt_function_memo) for (int s = 0; s < 2; s++)",
                  f"            if (memo{k}_ok[s] && memcmp(memo{k}_key, memo{k}_in[s], "
                  f"sizeof memo{k}_key) == 0) {{ memo{k}_hit = s; break; }}",
                  f"        if (memo{k}_hit >= 0) {{",
                  f"            memo{k}_next = 1 - memo{k}_hit;"]
        off = 0
        for j, n in enumerate(n_out):
            lines.append(f"            memcpy(out{j}, memo{k}_out[memo{k}_hit] + {off}, "
                         f"{n} * sizeof(double));")
            off += n
        lines += ["        } else {",
                  f"            int s = memo{k}_next;",
                  f"            memo{k}_ok[s] = 0;",
                  f"            if ({call}"]
        lines.append(f"            memcpy(memo{k}_in[s], memo{k}_key, sizeof memo{k}_key);")
        off = 0
        for j, n in enumerate(n_out):
            lines.append(f"            memcpy(memo{k}_out[s] + {off}, out{j}, {n} * sizeof(double));")
            off += n
        lines += [f"            memo{k}_ok[s] = 1;", f"            memo{k}_next = 1 - s;", "        }"]
        return lines

    def zero_crossings(self):
        self.w("void model_zero_crossings(ModelData *m, double *z) {")
        self.w("    double *r = m->r; double *pre = m->pre; (void)r; (void)pre; (void)z;")
        for k, rel in enumerate(self.fm.relations):
            if rel.time_event:
                self.w(f"    z[{k}] = 1.0;  /* time event */")
                continue
            a, b = self.c(rel.lhs), self.c(rel.rhs)
            hi, lo = (a, b) if rel.op in (">", ">=") else (b, a)
            # hysteresis: the indicator crosses zero a little past the relation's switching
            # point, so the relation evaluated at the located event has its new value
            # (an importer's root finder may stop on either side of the exact crossing)
            self.w(f"    {{ double za = {hi}, zb = {lo}, eps = 1e-10 * (1.0 + fabs(za) + fabs(zb));")
            self.w(f"      z[{k}] = (za - zb) + (m->rel[{k}] ? eps : -eps); }}")
        self.w("}")
        self.w("")

    def relations_update(self):
        self.w("static int update_relations(ModelData *m) {")
        self.w("    double *r = m->r; double *pre = m->pre; (void)r; (void)pre;")
        self.w("    int changed = 0, v;")
        for k, rel in enumerate(self.fm.relations):
            op = rel.op
            if rel.time_event:
                op = {">": ">=", "<=": "<"}.get(op, op)
            self.w(f"    v = (({self.c(rel.lhs)}) {op} ({self.c(rel.rhs)}));")
            self.w(f"    if (v != m->rel[{k}]) {{ m->rel[{k}] = v; changed = 1; }}")
        self.w("    (void)v;")
        self.w("    return changed;")
        self.w("}")
        self.w("")
        self.w("static int eval_consistent(ModelData *m) {")
        self.w("    for (int it = 0; it < 20; it++) {")
        self.w("        if (model_eval(m)) return 1;")
        self.w("        if (!update_relations(m)) return 0;")
        self.w("    }")
        self.w('    return rt_fail(m, "relations did not settle at an event (chattering)");')
        self.w("}")
        self.w("")

    def initialize(self, computed, body_init):
        fm = self.fm
        self.w("int model_initialize(ModelData *m) {")
        self.w("    double *r = m->r; double *pre = m->pre; (void)r; (void)pre;")
        self.w("    m->initializing = 1;")
        self.w("    rt_current = m;")
        for vr, e in computed:         # calculated parameters and start values
            self.w(f"    r[{vr}] = {self.c(e)};")
        # pre(v) during initialization: the start values (section 8.6)
        self.w(f"    memcpy(pre, r, {max(fm.n_slots, 1)} * sizeof(double));")
        # relations start from their actual values, found by evaluating twice
        self.w("    for (int it = 0; ; it++) {")
        self.w("        if (it > 0 && !update_relations(m)) break;")
        self.w("        if (it == 20) return rt_fail(m, \"relations did not settle during "
               "initialization (chattering)\");")
        self.w("        {")
        self.out.extend("    " + l for l in body_init)
        self.w("        }")
        self.w("    }")
        self.w("    apply_aliases(m);")
        # the when-conditions start from their values at initialization: a condition that
        # is true there does not fire at the first event iteration
        for w in fm.whens:
            for t in w.triggers:
                if t.kind == "bool":
                    self.w(f"    r[{t.flag.vr}] = ({self.c(t.cond)}) ? 1.0 : 0.0;")
        for s, (t0, dt) in enumerate(fm.samples):
            self.w(f"    {{ double t0 = {self.c(t0)}, dt = {self.c(dt)};")
            self.w("      if (!(dt > 0)) return rt_fail(m, \"sample interval must be positive\");")
            self.w(f"      m->sample_next[{s}] = t0 >= m->time ? t0 : "
                   f"t0 + ceil((m->time - t0) / dt - 1e-9) * dt; }}")
        self.w("    if (model_eval(m)) return 1;")
        self.w("    if (check_asserts(m, 1)) return 1;")
        self.w(f"    memcpy(pre, r, {max(fm.n_slots, 1)} * sizeof(double));")
        self.w("    m->initializing = 0;")
        self.w("    return 0;")
        self.w("}")
        self.w("")

    def when_block(self, b):
        """An algorithm of when-statements (section 11.1.2): the variables it assigns start
        from pre(v); each when-statement runs when its first firing branch fires."""
        fm = self.fm
        lines = ["    {"]
        for s in b.writes:
            lines.append(f"        r[{fm.vr_of(s)}] = pre[{fm.vr_of(s)}];")
        for w in b.whens:
            for k, br in enumerate(w.branches):
                own = sp.Or(*[fm.trigger_fires(t) for t in br.triggers])
                kw = "if" if k == 0 else "} else if"
                lines.append(f"        {kw} ({self.c(own)}) {{")
                lines.extend(StatementPrinter(fm).lines(br.body, 3))
            lines.append("        }")
        lines.append("    }")
        return lines

    def assert_lines(self, a, pad, guard=None):
        text = f"assert failed: {a.message} ({a.file.rsplit('/', 1)[-1]}:{a.line})"
        cond = f"!({self.c(a.cond)})"
        if guard is not None:
            cond = f"({self.c(guard)}) && {cond}"
        if a.level == "warning":
            return [f"{pad}if ({cond}) rt_log_warning(m, {_cstr(text)});"]
        return [f"{pad}if ({cond}) return rt_fail(m, {_cstr(text)});"]

    def check_asserts(self):
        """assert(...) of the equation sections (section 8.3.7); the initial ones only at
        initialization."""
        self.w("static int check_asserts(ModelData *m, int initial) {")
        self.w("    double *r = m->r; double *pre = m->pre; (void)r; (void)pre; (void)initial;")
        for a in self.fm.asserts:
            if a.initial:
                self.w("    if (initial) {")
                self.out.extend(self.assert_lines(a, "        "))
                self.w("    }")
            else:
                self.out.extend(self.assert_lines(a, "    "))
        self.w("    return 0;")
        self.w("}")
        self.w("")

    def event_update(self):
        fm = self.fm
        n = max(fm.n_slots, 1)
        self.w("static int eval_event_consistent(ModelData *m, int *terminate) {")
        self.w("    for (int it = 0; it < 20; it++) {")
        self.w("        if (model_eval_event(m, terminate)) return 1;")
        self.w("        if (!update_relations(m)) return 0;")
        self.w("    }")
        self.w('    return rt_fail(m, "relations did not settle at an event (chattering)");')
        self.w("}")
        self.w("")
        self.w("int model_event_update(ModelData *m, int *again, int *terminate, double *next_time) {")
        self.w("    double *r = m->r; double *pre = m->pre; (void)r; (void)pre;")
        self.w(f"    memcpy(pre, r, {n} * sizeof(double));")
        self.w("    *again = 0; *terminate = 0;")
        self.w("    m->event_mode = 1;")
        ticks = {}
        for w in fm.whens:
            for t in w.triggers:
                if t.kind == "sample":
                    ticks[t.sample] = t.flag
        ns = len(fm.samples)
        if ns:
            # a clock ticks in the first event iteration at its instant only (section 3.7.5)
            self.w(f"    int tick[{ns}];")
            self.w(f"    for (int s = 0; s < {ns}; s++) tick[s] = m->time >= m->sample_next[s] - "
                   "1e-10 * (1.0 + fabs(m->time));")
            for k, v in sorted(ticks.items()):
                self.w(f"    r[{v.vr}] = tick[{k}] ? 1.0 : 0.0;")
        self.w("    if (eval_event_consistent(m, terminate)) { m->event_mode = 0; return 1; }")
        # reinit, terminate and the asserts of when-equations, from the solved system;
        # reinit assigns at the end of the event iteration step (section 8.3.6)
        reinits = []
        for w in fm.whens:
            if w.kind != "equation":
                continue
            for k, br in enumerate(w.branches):
                fire = fm.branch_fires(w, k)
                for x, e in br.reinits:
                    reinits.append((fire, x, e))
                for a in br.asserts:
                    self.out.extend(self.assert_lines(a, "    ", guard=fire))
                if br.terminate:
                    self.w(f"    if ({self.c(fire)}) *terminate = 1;")
        if reinits:
            self.w(f"    {{ double rv[{len(reinits)}]; int rf[{len(reinits)}];")
            for j, (fire, x, e) in enumerate(reinits):
                self.w(f"      rf[{j}] = ({self.c(fire)}) ? 1 : 0;")
                self.w(f"      rv[{j}] = rf[{j}] ? ({self.c(e)}) : 0.0;")
            for j, (fire, x, e) in enumerate(reinits):
                self.w(f"      if (rf[{j}]) {{ r[{fm.vr_of(x)}] = rv[{j}]; *again = 1; }}")
            self.w("    }")
        for s, (t0, dt) in enumerate(fm.samples):
            self.w(f"    if (tick[{s}]) {{ double t0 = {self.c(t0)}, dt = {self.c(dt)};")
            self.w(f"        double k = floor((m->sample_next[{s}] - t0) / dt + 0.5);")
            self.w(f"        m->sample_next[{s}] = t0 + (k + 1.0) * dt; }}")
        tick_vrs = {v.vr for v in ticks.values()}
        disc = sorted({fm.vr_of(s) for s in self.an.discrete} - tick_vrs)
        if disc:
            self.w(f"    static const int disc_vr[{len(disc)}] = {{{', '.join(map(str, disc))}}};")
            self.w(f"    for (int k = 0; k < {len(disc)}; k++) if (r[disc_vr[k]] != pre[disc_vr[k]]) *again = 1;")
        for v in ticks.values():
            self.w(f"    r[{v.vr}] = 0.0;")
        self.w("    m->event_mode = 0;")
        self.w("    double nt = 1e300;")
        if ns:
            self.w(f"    for (int s = 0; s < {ns}; s++) if (m->sample_next[s] < nt) nt = m->sample_next[s];")
        for k, rel in enumerate(fm.relations):
            if rel.time_event:
                other = rel.rhs if rel.lhs == TIME else rel.lhs
                self.w(f"    {{ double te = {self.c(other)}; if (te > m->time + 1e-12 * (1.0 + fabs(m->time)) && te < nt) nt = te; }}")
        self.w("    *next_time = nt;")
        self.w("    return 0;")
        self.w("}")


def _where(st):
    if st.equations:
        e = st.equations[0]
        return f"{e.file.rsplit('/', 1)[-1]}:{e.line}"
    return ""


def generate_c(fm, an, identifier):
    """The model.c of ``fm`` analysed as ``an``: returns (GUID, C text). The GUID is a hash
    of the C text (which names it), so an FMU changes GUID exactly when its code does."""
    values = an.values
    guid_src = f"{fm.name}|{fm.n_slots}|{len(an.states)}|{[v.name for v in fm.vars]}"
    guid = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, guid_src + str(values.values))) + "}"
    c_text = CodeGen(fm, an, identifier, guid, values.values).generate(values.computed)
    guid = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, c_text)) + "}"
    c_text = c_text.replace(_guid_line(c_text), f'const char *model_guid = "{guid}";')
    return guid, c_text


def _guid_line(c_text):
    for line in c_text.splitlines():
        if line.startswith("const char *model_guid"):
            return line
    raise AssertionError("generated code lacks a GUID line")
