"""Structural analysis: aliases, index reduction, matching and sorting.

From the flat equations this module decides which variables are states,
reduces the index where constraints tie states together (Pantelides'
algorithm, then Mattsson–Söderlind dummy derivatives), matches every
equation to the unknown it determines and sorts the system into strongly
connected blocks (Tarjan), each solved explicitly, as a linear system, or by
Newton's method at run time.
"""

from __future__ import annotations

import random
import sys
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp

from .errors import ModelError, UnsupportedConstruct
from .flatmodel import INITIAL, TIME, Equation, FlatModel

__all__ = ["analyse", "System", "SolveStep"]


@dataclass
class SolveStep:
    kind: str                 # explicit | linear | newton | block
    unknowns: list
    equations: list = field(default_factory=list)
    solution: object = None   # explicit: expression
    block: object = None


@dataclass
class System:
    steps: list
    unknowns: list
    states: list
    derivatives: list


@dataclass
class Analysis:
    continuous: System
    init: System
    aliases: list             # (eliminated symbol, sign, kept symbol)
    states: list
    derivatives: list
    discrete: set
    n_differentiated: int = 0
    dummies: list = field(default_factory=list)
    freed: list = field(default_factory=list)   # states/parameters set by initial equations
    event: System = None      # solved at event instants (when-clauses active)
    values: Any = None        # values.ValueTable: start values and parameter kinds


def _fixed_attr(v):
    """True/False when the variable declares fixed=true/false, None otherwise."""
    f = v.attrs.get("fixed")
    if f is None:
        return None
    from .ast import Bool
    return f[0].value if isinstance(f[0], Bool) else None


def _start_rank(v):
    """Variables whose start values matter most rank highest (kept as states/aliases)."""
    return (_fixed_attr(v) is True and "start" in v.attrs, "start" in v.attrs)


def _moving(fm, s):
    if s in fm.der_of:
        return False
    if s in fm.sym_info:
        v, _ = fm.sym_info[s]
        return v.variability == "continuous" and not (v.causality == "input" and v.top_level)
    return False


def classify(fm: FlatModel):
    """Discrete-time variables (section 3.8.4): those assigned in when-clauses, declared
    discrete, and every Integer and Boolean variable."""
    discrete = set()
    for w in fm.whens:
        for s in w.writes:
            discrete.add(s)
    for b in fm.event_blocks:
        discrete.update(b.writes)
    for s in list(discrete):
        v, _ = fm.sym_info[s]
        if v.variability == "continuous":
            v.variability = "discrete"
    for v in fm.vars:
        # a variable declared discrete that no when-clause assigns is given by an ordinary
        # equation: solved like any unknown (it can only change at events)
        if (v.variability == "discrete" and not v.hidden and
                not any(s in discrete for s in v.symbols.reshape(-1))):
            v.variability = "continuous"
            discrete.update(v.symbols.reshape(-1))
    for v in fm.vars:
        if v.variability == "discrete" or (v.type != "Real" and
                                           v.variability not in ("parameter", "constant")):
            discrete.update(v.symbols.reshape(-1))
    return discrete


# ================================================================ aliases
def eliminate_aliases(fm, eqs, protected):
    """Remove ``a = b`` and ``a = -b`` between continuous unknowns."""
    subs, aliases, kept_eqs = {}, [], []

    def rep(s):
        sign = 1
        while s in subs:
            sg, s = subs[s]
            sign *= sg
        return sign, s

    def score(s):
        v, _ = fm.sym_info[s]
        # keep the variable carrying a (fixed) start value, then top-level names and states
        return (*_start_rank(v), v.top_level, s in fm.der_syms, s in protected, -v.vr)

    for eq in eqs:
        r = sp.expand(eq.residual) if isinstance(eq.residual, sp.Add) else eq.residual
        pair = None
        if isinstance(r, sp.Add) and len(r.args) == 2:
            a, b = r.args
            ca, sa = a.as_coeff_Mul()
            cb, sb = b.as_coeff_Mul()
            if (sa in fm.sym_info and sb in fm.sym_info and abs(ca) == 1 and abs(cb) == 1
                    and _moving(fm, sa) and _moving(fm, sb)
                    and fm.sym_info[sa][0].type == "Real" and fm.sym_info[sb][0].type == "Real"):
                pair = (sa, sb, -int(ca) * int(cb))
        if pair is None:
            kept_eqs.append(eq)
            continue
        sa, sb, sign = pair      # sa = sign * sb
        ga, ra = rep(sa)
        gb, rb = rep(sb)
        if ra == rb:
            if ga == sign * gb:
                continue          # redundant alias already known
            kept_eqs.append(eq)
            continue
        # ra = ga*sa ... sa = sign*sb  =>  ra = ga*sign*gb*rb
        s_total = ga * sign * gb
        if ra in protected and rb in protected:
            kept_eqs.append(eq)
            continue
        elim, keep = (ra, rb) if score(ra) < score(rb) or rb in protected else (rb, ra)
        if elim in protected:
            elim, keep = keep, elim
        if elim in fm.der_syms and keep not in fm.der_syms and keep in protected:
            kept_eqs.append(eq)
            continue
        subs[elim] = (s_total, keep)
    mapping = {}
    for s in subs:
        g, k = rep(s)
        mapping[s] = g * k
        aliases.append((s, g * k))
    # der(a) of an eliminated a is the derivative of what it is an alias of
    for s, expr in list(aliases):
        if s in fm.der_syms:
            g, k = rep(s)
            mapping[fm.der_syms[s]] = g * fm.der(k)
            aliases.append((fm.der_syms[s], g * fm.der(k)))
    out = []
    for eq in kept_eqs:
        e = Equation(eq.lhs.xreplace(mapping), eq.rhs.xreplace(mapping), eq.file, eq.line,
                     explicit=eq.explicit if eq.explicit not in mapping else None,
                     label=eq.label)
        out.append(e)
    return out, aliases, mapping


# ============================================================== matching
def _augment(i, adj, match_v, colored_e, colored_v, active):
    colored_e.add(i)
    for v in adj(i):
        if active(v) and v not in match_v:
            match_v[v] = i
            return True
    for v in adj(i):
        if active(v) and v not in colored_v:
            colored_v.add(v)
            if _augment(match_v[v], adj, match_v, colored_e, colored_v, active):
                match_v[v] = i
                return True
    return False


def max_matching(n_eq, adj, active=lambda v: True):
    match_v = {}
    sys.setrecursionlimit(max(10000, sys.getrecursionlimit()))
    for i in range(n_eq):
        _augment(i, adj, match_v, set(), set(), active)
    return match_v


def tarjan(nodes, succ):
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def strong(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in succ(v):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            out.append(comp)

    for v in nodes:
        if v not in index:
            strong(v)
    return out          # dependencies first


# ====================================================== the analysed system
class Analyser:
    def __init__(self, fm: FlatModel, start_of=None):
        self.fm = fm
        self.start_of = start_of
        self.freed = []
        self.discrete = classify(fm)

    def rel_deps(self, expr):
        """Symbols hidden behind relation symbols used by expr."""
        out = set()
        for s in expr.free_symbols:
            if s.name.startswith("REL") and s.name[3:].isdigit():
                rel = self.fm.relations[int(s.name[3:])]
                out |= sp.sympify(rel.lhs).free_symbols | sp.sympify(rel.rhs).free_symbols
        return out

    def run(self) -> Analysis:
        fm = self.fm
        protected = set()
        for b in fm.blocks:
            protected |= set(b.reads) | set(b.writes)
        # the event system reads these symbols as they are (and C code addresses them)
        for w in fm.whens:
            for br in w.branches:
                for _, e in br.assigns:
                    protected |= e.free_symbols
                for x, e in br.reinits:
                    protected |= e.free_symbols | {x}
                for a in br.asserts:
                    protected |= a.cond.free_symbols
            for t in w.triggers:
                if t.cond is not None:
                    protected |= t.cond.free_symbols
            protected |= set(w.reads) | set(w.writes)
        for b in fm.event_blocks:
            protected |= set(b.reads) | set(b.writes)
        for a in fm.asserts:
            protected |= a.cond.free_symbols
        for rel in fm.relations:
            protected |= sp.sympify(rel.lhs).free_symbols | sp.sympify(rel.rhs).free_symbols
        for eq in fm.initial_equations:
            protected |= eq.residual.free_symbols
        eqs, aliases, mapping = eliminate_aliases(fm, fm.equations, protected)
        self.aliases = aliases
        self.protected = protected
        alias_set = set(mapping)
        # unknowns: continuous variables that are not aliases, inputs or states-to-be
        cont = [s for v in fm.vars if v.variability == "continuous"
                and not (v.causality == "input" and v.top_level)
                for s in v.symbols.reshape(-1) if s not in alias_set]
        cont_set = set(cont)
        # Pantelides over equations + block slots
        self.eqs = list(eqs)
        self.slots = []          # (block, k)
        for b in fm.blocks:
            for k, w in enumerate(b.writes):
                self.slots.append((b, k))
        n_orig = len(self.eqs)
        self.parent = {}          # eq index -> index of the equation it derives from
        self.deriv_eq = {}
        self.var_deriv = {}       # symbol -> derivative symbol present in the system
        for s in cont:
            if s in fm.der_syms and fm.der_syms[s] in cont_set:
                self.var_deriv[s] = fm.der_syms[s]
        self.vars = set(cont)
        self.inc = [self.incidence(e.residual) for e in self.eqs]
        nodes = list(range(n_orig)) + [("slot", k) for k in range(len(self.slots))]
        n_nodes = len(nodes)
        unknown_count = sum(1 for s in self.vars if s not in self.var_deriv)
        if unknown_count != n_nodes:
            self.report_count(n_nodes, unknown_count)
        match_v = {}
        for i in nodes:
            depth = 0
            while True:
                ce, cv = set(), set()
                if _augment(i, self.adj, match_v, ce, cv, self.active):
                    break
                depth += 1
                if depth > 6:
                    self.singular(i, ce, cv)
                cv = fm.ordered(cv)
                if any(isinstance(e, tuple) for e in ce):
                    raise UnsupportedConstruct(
                        "index reduction through an algorithm section or function call",
                        fm.file, 0)
                for v in cv:
                    if v not in self.var_deriv:
                        d = fm.der(v)
                        self.var_deriv[v] = d
                        self.vars.add(d)
                        fm.sym_info[d][0].variability = "continuous"
                for e in sorted(ce):
                    self.differentiate(e)
                for v in cv:
                    match_v[self.var_deriv[v]] = self.deriv_eq[match_v[v]]
                i = self.deriv_eq[i]
        states, dummies = self.dummy_derivatives()
        self.dummies = dummies
        # a fixed start of a variable demoted by index reduction still holds: it becomes an
        # initial equation, so the states that remain are solved from it
        for s, d in self.var_deriv.items():
            if s in states:
                continue
            v, _ = fm.sym_info[s]
            if _fixed_attr(v) is True and "start" in v.attrs and self.start_of is not None:
                fm.initial_equations.append(Equation(s, self.start_of(s), v.file, v.line,
                                                     explicit=s, label=f"start of {s.name}"))
        unknowns = [s for s in fm.ordered(self.vars) if s not in states]
        state_list = sorted(states, key=fm.vr_of)
        deriv_list = [self.var_deriv[s] for s in state_list]
        for d in deriv_list:
            v, _ = fm.sym_info[d]
            v.hidden = False
        unknowns = self.eliminate_scaled_pairs(unknowns, set(states))
        steps = self.sort_and_solve(list(range(len(self.eqs))), unknowns, known=set(states))
        continuous = System(steps, unknowns, state_list, deriv_list)
        self.check_reinits(set(states))
        event = self.event_system(unknowns, state_list)
        init = self.initial_system(unknowns, state_list)
        return Analysis(continuous, init, self.aliases, state_list, deriv_list, self.discrete,
                        len(self.parent), dummies, freed=list(self.freed), event=event)

    # ---------------------------------------------------------- events
    def check_reinits(self, states):
        """reinit(x, e): x must be a continuous-time state (section 8.3.6)."""
        for w in self.fm.whens:
            for br in w.branches:
                for x, _ in br.reinits:
                    v, _ = self.fm.sym_info[x]
                    if x not in states:
                        kind = (v.variability if v.variability in ("parameter", "constant",
                                                                   "discrete") else
                                "not a state")
                        raise ModelError(f"reinit({v.name}, ...): {v.name} is {kind}; reinit "
                                         "applies to a continuous-time Real variable selected "
                                         "as a state (section 8.3.6)", w.file, w.line)

    def when_equations(self, clauses):
        """``v = if <branch 1 fires> then e1 elseif ... else pre(v)`` for every variable
        assigned in these when-equations (section 8.3.5.1)."""
        fm = self.fm
        eqs = []
        for w in clauses:
            if w.kind != "equation":
                continue
            for s in sorted(w.writes, key=fm.vr_of):
                pieces = [(dict(br.assigns)[s], fm.branch_fires(w, k))
                          for k, br in enumerate(w.branches)]
                rhs = sp.Piecewise(*pieces, (fm.pre(s), True))
                eqs.append(Equation(s, rhs, w.file, w.line, explicit=s,
                                    boolean=fm.sym_info[s][0].type == "Boolean",
                                    label=f"when-equation for {s.name}"))
        return eqs

    def event_system(self, unknowns, states):
        """The system solved at an event instant: the continuous equations, the conditions
        of every when-clause and the equations of the clauses (active or holding their
        values), sorted together (section 8.5)."""
        fm = self.fm
        eqs, unk = [], list(unknowns)
        for w in fm.whens:
            for t in w.triggers:
                if t.kind == "bool":
                    f = t.flag.symbols.item()
                    eqs.append(Equation(f, t.cond, w.file, w.line, explicit=f, boolean=True,
                                        label="when-condition"))
                    unk.append(f)
        wheq = self.when_equations(fm.whens)
        eqs += wheq
        unk += [e.explicit for e in wheq]
        for b in fm.event_blocks:
            unk.extend(b.writes)
        blocks = list(fm.blocks) + list(fm.event_blocks)
        try:
            steps = self.sort_and_solve(list(range(len(self.eqs))), unk, known=set(states),
                                        extra_eqs=eqs, blocks=blocks)
        except ModelError as exc:
            raise ModelError("at events: " + exc.message, exc.file, exc.line) from None
        self.check_discrete_loops(steps)
        return System(steps, unk, states, [])

    def check_discrete_loops(self, steps):
        for st in steps:
            if st.kind in ("linear", "newton") and len(st.unknowns) >= 1:
                bad = [u for u in st.unknowns if self.fm.sym_info[u][0].type != "Real"]
                if bad:
                    e = st.equations[0]
                    raise UnsupportedConstruct(
                        "algebraic loop through the Integer or Boolean variable "
                        f"{bad[0].name}", e.file, e.line, "break it with pre()")

    def initial_when_parts(self):
        """What of the when-clauses is active during initialization (section 8.6): the
        clauses with initial() among their conditions."""
        fm = self.fm
        active = [w for w in fm.whens if w.active_at_initialization]
        eqs = self.when_equations(active)
        unk = [e.explicit for e in eqs]
        blocks = []
        for b in fm.event_blocks:
            if (b.kind == "when" and any(w.active_at_initialization for w in b.whens)) or \
                    (b.guard is not None and INITIAL in sp.sympify(b.guard).free_symbols):
                blocks.append(b)
                unk.extend(b.writes)
        return eqs, unk, blocks

    def eliminate_scaled_pairs(self, unknowns, states):
        """Remove equations ``a*x + b*y = 0`` (a, b parameters or constants) between two
        unknowns, after index reduction: gears, flange torques and the differentiated
        constraints are such pairs, and without them the accelerations of a geared arm
        form one large linear system instead of a small one."""
        fm = self.fm
        unk = set(unknowns)
        fixed_syms = {s for s, (v, _) in fm.sym_info.items()
                      if v.variability in ("parameter", "constant")}
        mapping = {}
        eqs = list(self.eqs)
        changed = True
        while changed:
            changed = False
            kept = []
            for e in eqs:
                r = e.residual
                u = [x for x in r.free_symbols if x in unk]
                if (len(u) != 2 or any(x in self.protected for x in u)
                        or any(fm.sym_info[x][0].type != "Real" for x in u)):
                    kept.append(e)
                    continue
                x, y = sorted(u, key=lambda q: q.name)
                a, b = sp.diff(r, x), sp.diff(r, y)
                if (not (a.free_symbols | b.free_symbols) <= fixed_syms or a == 0
                        or sp.expand(r - a * x - b * y) != 0):
                    kept.append(e)
                    continue
                # x = -(b/a) y: eliminate x; later equations see y only
                expr = -(b / a) * y
                mapping = {k: v.xreplace({x: expr}) for k, v in mapping.items()}
                mapping[x] = expr
                unk.discard(x)
                changed = True
                rest = kept + eqs[eqs.index(e) + 1:]
                eqs = [Equation(q.lhs.xreplace({x: expr}), q.rhs.xreplace({x: expr}),
                                q.file, q.line, label=q.label, boolean=q.boolean,
                                explicit=q.explicit if q.explicit != x else None)
                       for q in rest]
                break
        if not mapping:
            return unknowns
        self.eqs = eqs
        # earlier aliases pointed at symbols that may now be eliminated themselves
        self.aliases = [(s, ex.xreplace(mapping)) for s, ex in self.aliases] + \
            [(s, ex) for s, ex in mapping.items()]
        return [s for s in unknowns if s in unk]

    # ------------------------------------------------------------ helpers
    def incidence(self, expr):
        return {s for s in expr.free_symbols if s in self.vars}

    def node_vars(self, i):
        if not isinstance(i, tuple):
            return self.inc[i]
        b, _ = self.slots[i[1]]
        return set(b.writes)

    def adj(self, i):
        if not isinstance(i, tuple):
            return sorted(self.inc[i], key=lambda s: s.name)
        b, _ = self.slots[i[1]]
        return list(b.writes)

    def active(self, v):
        return v not in self.var_deriv

    def differentiate(self, e):
        eq = self.eqs[e]
        r = eq.residual
        d = sp.diff(r, TIME)
        for s in self.fm.ordered(r.free_symbols):
            if s in self.vars:
                if s not in self.var_deriv:
                    dv = self.fm.der(s)
                    self.var_deriv[s] = dv
                    self.vars.add(dv)
                d += sp.diff(r, s) * self.var_deriv[s]
        new = Equation(d, sp.Integer(0), eq.file, eq.line, label=f"d/dt of {eq.label or 'eq'}")
        self.eqs.append(new)
        self.inc.append(self.incidence(d))
        idx = len(self.eqs) - 1
        self.parent[idx] = e
        self.deriv_eq[e] = idx
        # the matching treats nodes >= len(eqs) as block slots: keep slots after equations
        return idx

    def report_count(self, n_eq, n_unknown):
        # a maximum matching tells which variables or equations are left over
        nodes = list(range(len(self.eqs))) + [("slot", k) for k in range(len(self.slots))]
        match_v = {}
        for i in nodes:
            _augment(i, self.adj, match_v, set(), set(), self.active)
        matched_eqs = set(match_v.values())
        if n_eq < n_unknown:
            free = sorted((s for s in self.vars if self.active(s) and s not in match_v),
                          key=lambda s: s.name)

            def declared(s):        # where the undetermined variable is declared
                v = self.fm.sym_info[s][0] if s in self.fm.sym_info else None
                if v is None or not v.line:
                    return s.name
                return f"{s.name} (declared at {v.file.rsplit('/', 1)[-1]}:{v.line})"
            detail = "no equation determines " + ", ".join(declared(s) for s in free[:10]) + \
                (" ..." if len(free) > 10 else "")
        else:
            extra = [self.eqs[i] for i in nodes if not isinstance(i, tuple)
                     and i not in matched_eqs]
            detail = "equations left over: " + ", ".join(
                f"{e.file.rsplit('/', 1)[-1]}:{e.line}" for e in extra[:10])
        raise ModelError(f"the model has {n_eq} equations for {n_unknown} unknowns "
                         f"({'too many equations' if n_eq > n_unknown else 'missing equations'}"
                         f"): {detail}", self.fm.file, 0)

    def singular(self, i, ce, cv):
        names = sorted({s.name for e in ce for s in self.node_vars(e)})[:12]
        raise ModelError("structurally singular system: equations "
                         + ", ".join(f"{self.eqs[e].file.rsplit('/', 1)[-1]}:{self.eqs[e].line}"
                                     for e in sorted(e for e in ce if not isinstance(e, tuple)))
                         + f" cannot all be solved (they involve {', '.join(names)})",
                         self.fm.file, 0)

    # ---------------------------------------------------------- dummy derivatives
    def dummy_derivatives(self):
        fm = self.fm
        dummies = set()
        highest = [e for e in range(len(self.eqs)) if e in self.parent and e not in self.deriv_eq]
        H = highest
        cand = None
        while H:
            rows = [self.eqs[e].residual for e in H]
            if cand is None:
                zs = sorted({s for e in H for s in self.inc[e]
                             if s in fm.der_of and s not in self.var_deriv},
                            key=self.priority)
            else:
                zs = sorted(cand, key=self.priority)
            chosen = self.select_columns(rows, zs, len(H))
            dummies |= set(chosen)
            cand = [fm.der_of[z] for z in chosen if z in fm.der_of and fm.der_of[z] in self.vars]
            H = [self.parent[e] for e in H if self.parent[e] in self.parent]
        states = set()
        for s, d in self.var_deriv.items():
            if d not in dummies:
                states.add(s)
        return states, dummies

    def priority(self, z):
        """Order in which derivative columns are demoted to dummies."""
        base = self.fm.der_of.get(z, z)
        while base in self.fm.der_of:
            base = self.fm.der_of[base]
        v, _ = self.fm.sym_info[base]
        ss = v.attrs.get("stateSelect")
        pref = 1
        if ss is not None:
            text = getattr(ss[0], "dotted", "")
            pref = {"never": -1, "avoid": 0, "default": 1, "prefer": 2, "always": 3}.get(
                text.rsplit(".", 1)[-1], 1)
        # lower ranks are demoted first: keep states whose start values are fixed
        return (pref, *_start_rank(v), -v.vr)

    def select_columns(self, rows, zs, n):
        if len(zs) < n:
            raise ModelError("index reduction failed: not enough derivatives to select "
                             "dummy derivatives", self.fm.file, 0)
        J = sp.Matrix([[sp.diff(r, z) for z in zs] for r in rows])
        rng = random.Random(1)
        syms = sorted(J.free_symbols, key=lambda s: s.name)
        vals = {s: rng.uniform(0.3, 1.7) for s in syms}
        Jn = np.array(J.xreplace(vals).evalf(), dtype=float) if syms else np.array(J, dtype=float)
        chosen, cols = [], []
        for k, z in enumerate(zs):
            trial = cols + [k]
            if np.linalg.matrix_rank(Jn[:, trial], tol=1e-9) == len(trial):
                cols.append(k)
                chosen.append(z)
                if len(cols) == n:
                    break
        if len(cols) < n:
            raise ModelError("index reduction failed: constraint equations are singular",
                             self.fm.file, 0)
        return chosen

    # ---------------------------------------------------------- sorting
    def sort_and_solve(self, eq_ids, unknowns, known, extra_eqs=(), blocks=None):
        fm = self.fm
        blocks = fm.blocks if blocks is None else blocks
        eqs = [self.eqs[i] for i in eq_ids] + list(extra_eqs)
        unk = set(unknowns)
        inc = [{s for s in e.residual.free_symbols if s in unk} for e in eqs]
        slots = [(b, k) for b in blocks for k in range(len(b.writes))]
        n = len(eqs) + len(slots)

        def adj(i):
            if i < len(eqs):
                return sorted(inc[i], key=lambda s: s.name)
            return list(slots[i - len(eqs)][0].writes)

        if n != len(unk):
            raise ModelError(f"the model has {n} equations for {len(unk)} unknowns "
                             f"({'too many equations' if n > len(unk) else 'missing equations'})",
                             fm.file, 0)
        match_v = max_matching(n, adj)
        if len(match_v) != n:
            matched = set(match_v.values())
            bad = [eqs[i] for i in range(len(eqs)) if i not in matched][:5]
            free = [s.name for s in fm.ordered(unk) if s not in match_v][:8]
            raise ModelError("the system is structurally singular: "
                             + ", ".join(f"{e.file.rsplit('/', 1)[-1]}:{e.line}" for e in bad)
                             + f" cannot be matched; undetermined: {', '.join(free)}",
                             fm.file, 0)
        eq_var = {i: v for v, i in match_v.items()}
        # nodes: equations; each block is one node
        node_of = {}
        nodes = []
        for i in range(len(eqs)):
            node_of[i] = ("eq", i)
            nodes.append(("eq", i))
        for b in blocks:
            nodes.append(("blk", id(b)))
        blk_by_id = {id(b): b for b in blocks}
        producer = {}
        for v, i in match_v.items():
            producer[v] = ("eq", i) if i < len(eqs) else ("blk", id(slots[i - len(eqs)][0]))

        def deps(node):
            kind, key = node
            if kind == "eq":
                e = eqs[key]
                syms = e.residual.free_symbols | self.rel_deps(e.residual)
            else:
                b = blk_by_id[key]
                syms = set(b.reads)
            out = []
            for s in fm.ordered(syms):
                p = producer.get(s)
                if p is not None and p != node:
                    out.append(p)
            return out

        comps = tarjan(nodes, deps)
        steps = []
        for comp in comps:
            if any(k == "blk" for k, _ in comp):
                if len(comp) > 1:
                    b = blk_by_id[[key for k, key in comp if k == "blk"][0]]
                    raise UnsupportedConstruct("algebraic loop through an algorithm section or "
                                               "function call", b.file, b.line)
                b = blk_by_id[comp[0][1]]
                steps.append(SolveStep("block", list(b.writes), block=b))
                continue
            ids = [key for _, key in comp]
            vs = [eq_var[i] for i in ids]
            st = self.solve_step([eqs[i] for i in ids], vs)
            steps.extend(st if isinstance(st, list) else [st])
        return steps

    def solve_step(self, eqs, vs):
        fm = self.fm
        if len(eqs) == 1:
            e, v = eqs[0], vs[0]
            var, _ = fm.sym_info[v]
            if e.explicit == v and v not in e.rhs.free_symbols:
                return SolveStep("explicit", [v], [e], solution=e.rhs)
            if var.type != "Real":
                raise ModelError(f"{var.type} variable {var.name} must be given by an equation "
                                 f"'{var.name} = ...'", e.file, e.line)
            r = e.residual
            d = sp.diff(r, v)
            if v not in d.free_symbols and d != 0:
                sol = -r.xreplace({v: sp.Integer(0)}) / d
                return SolveStep("explicit", [v], [e], solution=sol)
            return SolveStep("newton", [v], [e])
        F = [e.residual for e in eqs]
        J = sp.Matrix([[sp.diff(f, v) for v in vs] for f in F])
        if not (J.free_symbols & set(vs)):
            torn = self.tear_linear(eqs, vs, J)
            if torn is not None:
                return torn
            zero = {v: sp.Integer(0) for v in vs}
            b = [-f.xreplace(zero) for f in F]
            return SolveStep("linear", vs, eqs, solution=(J, b))
        return SolveStep("newton", vs, eqs)

    def tear_linear(self, eqs, vs, J):
        """Tearing of a linear block: most unknowns follow one by one from equations whose
        coefficient is a parameter expression (never zero at run time), leaving a small
        linear system in the tearing variables. Returns a list of steps, or None."""
        fm = self.fm
        n = len(vs)
        if n < 4:
            return None
        fixed = {s for s, (v, _) in fm.sym_info.items()
                 if v.variability in ("parameter", "constant")}
        unsolved = set(vs)
        assigned, order, tear = set(), [], []
        while unsolved:
            progress = True
            while progress:
                progress = False
                for i in range(n):
                    if i in assigned:
                        continue
                    u = [vs[j] for j in range(n) if J[i, j] != 0 and vs[j] in unsolved]
                    if len(u) != 1:
                        continue
                    j = vs.index(u[0])
                    coeff = J[i, j]
                    if not coeff.free_symbols <= fixed:
                        continue
                    r = eqs[i].residual
                    order.append((eqs[i], u[0], -r.xreplace({u[0]: sp.Integer(0)}) / coeff))
                    assigned.add(i)
                    unsolved.discard(u[0])
                    progress = True
            if unsolved:
                count = {v: sum(1 for i in range(n) if i not in assigned
                                and J[i, vs.index(v)] != 0) for v in unsolved}
                v = max(sorted(unsolved, key=lambda q: q.name), key=lambda q: count[q])
                tear.append(v)
                unsolved.discard(v)
        rest = [eqs[i] for i in range(n) if i not in assigned]
        if len(tear) != len(rest) or len(tear) >= n - 1:
            return None
        sub = {}
        for _, v, sol in order:
            sub[v] = sol.xreplace(sub)
        F = [e.residual.xreplace(sub) for e in rest]
        Jt = sp.Matrix([[sp.diff(f, v) for v in tear] for f in F])
        if Jt.free_symbols & set(vs):
            return None
        zero = {v: sp.Integer(0) for v in tear}
        bt = [-f.xreplace(zero) for f in F]
        steps = [SolveStep("linear", tear, rest, solution=(Jt, bt))]
        steps += [SolveStep("explicit", [v], [e], solution=sol) for e, v, sol in order]
        return steps

    # ---------------------------------------------------------- initialization
    def initial_system(self, unknowns, states):
        try:
            return self._initial_system(unknowns, states, fm_eqs=self.fm.initial_equations)
        except ModelError:
            # fixed starts carried over from states demoted by index reduction are
            # redundant when the remaining states are fixed too: drop them and retry
            kept = [e for e in self.fm.initial_equations if not e.label.startswith("start of")]
            if len(kept) == len(self.fm.initial_equations):
                raise
            return self._initial_system(unknowns, states, fm_eqs=kept)

    def _initial_system(self, unknowns, states, fm_eqs):
        fm = self.fm
        init_eqs = []
        mapping = dict(self.aliases)
        for e in fm_eqs:
            init_eqs.append(Equation(e.lhs.xreplace(mapping), e.rhs.xreplace(mapping), e.file,
                                     e.line, explicit=e.explicit, boolean=e.boolean))
        w_eqs, w_unk, w_blocks = self.initial_when_parts()
        blocks = list(fm.blocks) + w_blocks
        base_unk = list(unknowns) + w_unk
        if not init_eqs:
            self.freed = []
            steps = self.sort_and_solve(list(range(len(self.eqs))), base_unk, set(states),
                                        extra_eqs=w_eqs, blocks=blocks)
            return System(steps, base_unk, states, [])
        # free the states the initial equations determine, keep the others at start
        cand = [s for s in states if not self.fixed(s)]
        # parameters declared fixed=false are computed by the initial equations
        cand += [s for v in fm.vars if v.variability == "parameter"
                 and (_fixed_attr(v) is False or v.name in fm.init_bound)
                 for s in v.symbols.reshape(-1)]
        # so are discrete variables of when-clauses that an initial equation determines
        in_init = set().union(*[e.residual.free_symbols for e in init_eqs])
        cand += [s for w in fm.whens for s in sorted(w.writes, key=fm.vr_of)
                 if s in in_init and s not in set(w_unk) and not self.fixed(s)]
        all_unk = base_unk + cand
        unk = set(all_unk)
        eqs = self.eqs + w_eqs + init_eqs
        inc = [{s for s in e.residual.free_symbols if s in unk} for e in eqs]
        slots = [(b, k) for b in blocks for k in range(len(b.writes))]
        n = len(eqs) + len(slots)
        cand_set = set(cand)

        def adj(i):
            if i < len(eqs):
                return sorted(inc[i], key=lambda s: (s in cand_set, s.name))
            return list(slots[i - len(eqs)][0].writes)

        match_v = max_matching(n, adj)
        if len(match_v) != n:
            raise ModelError("initial equations cannot be solved: they are more than the "
                             "free states can satisfy, or they contradict the model",
                             fm.file, init_eqs[0].line)
        freed = [s for s in cand if s in match_v]
        self.freed = [s for s in freed if s in set(states) or s in fm.sym_info and
                      fm.sym_info[s][0].variability == "parameter"]
        fixed = [s for s in states if s not in freed]
        steps = self.sort_and_solve(list(range(len(self.eqs))), base_unk + freed,
                                    set(fixed), extra_eqs=w_eqs + init_eqs, blocks=blocks)
        return System(steps, base_unk + freed, fixed, [])

    def fixed(self, s):
        v, _ = self.fm.sym_info[s]
        f = v.attrs.get("fixed")
        if f is None:
            return False
        from .ast import Bool
        return isinstance(f[0], Bool) and f[0].value


def analyse(fm: FlatModel, start_of=None) -> Analysis:
    """Analyse ``fm``; ``start_of(symbol)`` gives a start value expression when needed."""
    return Analyser(fm, start_of).run()
