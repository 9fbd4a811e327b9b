"""Recursive-descent parser for the Modelica subset the exporter translates.

It follows the grammar of the Modelica Language Specification 3.x
(appendix A) closely enough to read ordinary library code; constructs the
later stages cannot translate are still parsed where that is cheap, so that
the error names the construct instead of a confusing syntax error.
"""

from __future__ import annotations

import re
from pathlib import Path

from . import ast as A
from .errors import ModelError, ModelicaSyntaxError, UnsupportedConstruct

__all__ = ["parse_file", "parse_string"]

KEYWORDS = {
    "algorithm", "and", "annotation", "block", "break", "class", "connect",
    "connector", "constant", "constrainedby", "der", "discrete", "each", "else",
    "elseif", "elsewhen", "encapsulated", "end", "enumeration", "equation",
    "expandable", "extends", "external", "false", "final", "flow", "for",
    "function", "if", "import", "impure", "in", "initial", "inner", "input",
    "loop", "model", "not", "operator", "or", "outer", "output", "package",
    "parameter", "partial", "protected", "public", "pure", "record",
    "redeclare", "replaceable", "return", "stream", "then", "true", "type",
    "when", "while", "within",
}

_TOKEN_RE = re.compile(r"""
    (?P<ws>[ \t\r\f\v]+) |
    (?P<nl>\n) |
    (?P<lcomment>//[^\n]*) |
    (?P<bcomment>/\*.*?\*/) |
    (?P<string>"(?:[^"\\]|\\.)*") |
    (?P<number>(?:\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)) |
    (?P<qident>'(?:[^'\\]|\\.)+') |
    (?P<ident>[A-Za-z_][A-Za-z_0-9]*) |
    (?P<op>\.\^|\.\*|\./|\.\+|\.-|<=|>=|==|<>|:=|[-+*/^<>=(){}\[\],;:.])
""", re.VERBOSE | re.DOTALL)


class Token:
    __slots__ = ("kind", "text", "line")

    def __init__(self, kind, text, line):
        self.kind, self.text, self.line = kind, text, line

    def __repr__(self):
        return f"Token({self.kind}, {self.text!r}, {self.line})"


def tokenize(src: str, file: str):
    pos, line, out = 0, 1, []
    n = len(src)
    while pos < n:
        m = _TOKEN_RE.match(src, pos)
        if not m:
            raise ModelicaSyntaxError(f"unexpected character {src[pos]!r}", file, line)
        kind = m.lastgroup
        text = m.group()
        if kind in ("ws", "lcomment"):
            pass
        elif kind == "nl":
            line += 1
        elif kind == "bcomment":
            line += text.count("\n")
        else:
            if kind == "ident" and text in KEYWORDS:
                kind = "kw"
            elif kind == "qident":
                kind = "ident"
            out.append(Token(kind, text, line))
            if kind == "string":
                line += text.count("\n")
        pos = m.end()
    out.append(Token("eof", "", line))
    return out


def _unescape(s: str) -> str:
    body = s[1:-1]
    return (body.replace('\\"', '"').replace("\\n", "\n").replace("\\t", "\t")
            .replace("\\\\", "\\"))


class Parser:
    def __init__(self, src: str, file: str = "<source>"):
        self.file = file
        self.toks = tokenize(src, file)
        self.i = 0

    # ---------------------------------------------------------- token helpers
    @property
    def tok(self):
        return self.toks[self.i]

    def peek(self, k=1):
        return self.toks[min(self.i + k, len(self.toks) - 1)]

    def at(self, text, kind=None):
        t = self.tok
        return t.text == text and (kind is None or t.kind == kind) and t.kind != "string"

    def at_kw(self, *words):
        return self.tok.kind == "kw" and self.tok.text in words

    def advance(self):
        t = self.tok
        self.i += 1
        return t

    def accept(self, text):
        if self.at(text):
            return self.advance()
        return None

    def expect(self, text):
        if not self.at(text):
            self.error(f"expected '{text}' but found '{self.tok.text or 'end of file'}'")
        return self.advance()

    def expect_ident(self):
        if self.tok.kind != "ident":
            self.error(f"expected an identifier but found '{self.tok.text or 'end of file'}'")
        return self.advance().text

    def error(self, msg):
        raise ModelicaSyntaxError(msg, self.file, self.tok.line)

    def unsupported(self, construct, hint=""):
        raise UnsupportedConstruct(construct, self.file, self.tok.line, hint)

    # ------------------------------------------------------ stored definition
    def stored_definition(self):
        within = None
        line = self.tok.line
        if self.at_kw("within"):
            self.advance()
            within = "" if self.at(";") else self.name_text()
            self.expect(";")
        classes = []
        while self.tok.kind != "eof":
            self.accept("final")
            classes.append(self.class_definition())
            self.expect(";")
        return A.StoredDefinition(within, classes, file=self.file, line=line)

    def name_text(self):
        parts = [self.expect_ident()]
        while self.at(".") and self.peek().kind == "ident":
            self.advance()
            parts.append(self.expect_ident())
        return ".".join(parts)

    # ------------------------------------------------------ class definitions
    def class_definition(self):
        line = self.tok.line
        prefixes = set()
        while self.at_kw("encapsulated", "partial", "expandable", "pure", "impure", "operator"):
            prefixes.add(self.advance().text)
        if "operator" in prefixes and self.tok.kind == "ident":
            kind = "operator"       # 'operator' as a class kind: operator '+' ... end '+' (14)
        elif not self.at_kw("class", "model", "record", "block", "connector", "type",
                            "package", "function"):
            self.error(f"expected a class definition but found '{self.tok.text}'")
        else:
            kind = self.advance().text
        record_line = self.tok.line
        if self.at_kw("extends"):
            return self.class_extends(kind, prefixes, line)
        name = self.expect_ident()
        cls = A.ClassDef(name=name, kind=kind, prefixes=prefixes, file=self.file, line=line)
        if self.accept("="):
            if self.at_kw("enumeration"):
                return self.enumeration(cls)
            if self.at_kw("der"):
                self.unsupported("'der' short class definition")
            sp = set()
            while self.at_kw("input", "output", "flow", "stream", "parameter",
                             "constant", "discrete"):
                sp.add(self.advance().text)
            cls.short_base = self.type_specifier()
            cls.short_prefixes = sp
            if self.at("["):
                cls.short_dims = self.array_subscripts()
            if self.at("("):
                cls.short_mod = self.class_modification()
            cls.description, cls.annotation = self.comment()
            return cls
        cls.description = self.string_comment()
        self.composition(cls)
        self.expect("end")
        end_name = self.expect_ident()
        if end_name != name:
            self.error(f"class '{name}' is closed by 'end {end_name}'")
        if kind == "record":
            self.record_restrictions(cls, record_line)
        if kind in ("record", "connector"):
            for comp in cls.components:
                if {"inner", "outer"} & comp.prefixes:
                    p = sorted({"inner", "outer"} & comp.prefixes)[0]
                    raise ModelError(f"{kind} {cls.name}: the element {comp.name} is declared "
                                     f"'{p}', which elements of a {kind} shall not be (MLS 4.7 "
                                     "Specialized Classes)", self.file, comp.line)
        return cls

    def enumeration(self, cls):
        """``type E = enumeration(a "text", b, c) "text";`` (section 4.9.5): the literals, in
        order, become ``cls.enum_literals`` [(name, description)]. Two literals of one name
        and the names of the attributes (quantity, min, max, start, fixed) are errors."""
        self.advance()      # 'enumeration'
        self.expect("(")
        if self.at(":"):
            self.unsupported("unspecified enumeration 'enumeration(:)'")
        lits = []
        while not self.at(")"):
            line = self.tok.line
            name = self.expect_ident()
            if name in ("quantity", "min", "max", "start", "fixed"):
                raise ModelError(f"enumeration literal '{name}' of {cls.name} is the name of an "
                                 "attribute of enumeration types (MLS 4.9.5 Enumeration Types)",
                                 self.file, line)
            if any(n == name for n, _ in lits):
                raise ModelError(f"enumeration literal '{name}' appears twice in {cls.name} "
                                 "(MLS 4.9.5 Enumeration Types)", self.file, line)
            desc, _ = self.comment()
            lits.append((name, desc))
            if not self.accept(","):
                break
        self.expect(")")
        if cls.kind != "type":
            self.error(f"{cls.kind} {cls.name} = enumeration(...): an enumeration is a type")
        cls.enum_literals = lits
        cls.description, cls.annotation = self.comment()
        return cls

    def class_extends(self, kind, prefixes, line):
        """``model extends B(mods) ... end B`` (7.3.1): a class B that extends the class B
        inherited by the enclosing class (flatten.py finds it), with the modifications."""
        self.advance()  # 'extends'
        name = self.expect_ident()
        cls = A.ClassDef(name=name, kind=kind, prefixes=prefixes, file=self.file, line=line,
                         class_extends=True)
        mod = self.class_modification() if self.at("(") else None
        cls.extends.append(A.Extends(A.Ref([(name, [])], line=line), mod, line=line))
        cls.description = self.string_comment()
        self.composition(cls)
        self.expect("end")
        end_name = self.expect_ident()
        if end_name != name:
            self.error(f"class '{name}' is closed by 'end {end_name}'")
        return cls

    def external_clause(self, cls):
        """``external ["C"] [out =] name(args) [annotation(...)];`` (12.9)."""
        line = self.advance().line  # 'external'
        lang = _unescape(self.advance().text) if self.tok.kind == "string" else "C"
        out = fname = None
        args = []
        if self.tok.kind == "ident":
            first = self.component_ref()
            if self.accept("="):
                out = first
                fname = self.expect_ident()
            else:
                fname = first.dotted
            self.expect("(")
            if not self.at(")"):
                while True:
                    args.append(self.expression())
                    if not self.accept(","):
                        break
            self.expect(")")
        ann = self.annotation() if self.at_kw("annotation") else None
        self.expect(";")
        cls.external = True
        cls.external_call = (lang, out, fname, args, ann, line)

    def constraining_clause(self):
        """``constrainedby A(mods)`` after a replaceable declaration: (Ref, Modification)."""
        self.advance()  # 'constrainedby'
        ref = self.type_specifier()
        mod = self.class_modification() if self.at("(") else None
        return ref, mod

    def record_restrictions(self, cls, line):
        """A record that breaks the rules of a record (4.7) is refused."""
        why = "(MLS 4.7 Specialized Classes)"
        sections = cls.equations + cls.initial_equations + [
            s for part in (cls.algorithms, cls.initial_algorithms) for stmts in part for s in stmts]
        if sections or cls.algorithms or cls.initial_algorithms:
            raise ModelError(f"record {cls.name} has an equation or algorithm section: a record "
                             f"may only have public declarations {why}", self.file,
                             sections[0].line if sections else cls.line)
        if cls.protected_names:
            comp = next((c for c in cls.components if c.name in cls.protected_names), None)
            raise ModelError(f"record {cls.name} has a protected section: a record may only "
                             f"have public declarations {why}", self.file,
                             comp.line if comp else cls.line)
        for comp in cls.components:
            bad = sorted(comp.prefixes & {"input", "output", "flow", "stream"})
            if bad:
                raise ModelError(f"record {cls.name}: the element {comp.name} has the prefix "
                                 f"'{bad[0]}', which record elements shall not have {why}",
                                 self.file, comp.line)

    def composition(self, cls):
        protected = False
        self.element_list(cls, protected)
        while True:
            if self.at_kw("public"):
                self.advance()
                protected = False
                self.element_list(cls, protected)
            elif self.at_kw("protected"):
                self.advance()
                protected = True
                self.element_list(cls, protected)
            elif self.at_kw("initial") and self.peek().text in ("equation", "algorithm"):
                self.advance()
                if self.at_kw("equation"):
                    self.advance()
                    cls.initial_equations.extend(self.equation_list())
                else:
                    self.advance()
                    cls.initial_algorithms.append(self.statement_list())
            elif self.at_kw("equation"):
                self.advance()
                cls.equations.extend(self.equation_list())
            elif self.at_kw("algorithm"):
                self.advance()
                cls.algorithms.append(self.statement_list())
            elif self.at_kw("external"):
                self.external_clause(cls)
            else:
                break
        if self.at_kw("annotation"):
            cls.annotation = self.annotation()
            self.expect(";")

    def element_list(self, cls, protected):
        while True:
            if self.at_kw("import"):
                cls.imports.extend(self.import_clause(protected))
                self.expect(";")
                continue
            if self.at_kw("end", "public", "protected", "equation", "algorithm", "external",
                          "annotation") or (self.at_kw("initial") and
                                            self.peek().text in ("equation", "algorithm")):
                return
            if self.tok.kind == "eof":
                return
            self.element(cls, protected)
            self.expect(";")

    def import_clause(self, protected):
        """The forms of section 13.2: ``import A.B.C;``, ``import D = A.B.C;``,
        ``import A.B.*;`` and ``import A.B.{C, D};`` (one Import per imported name)."""
        line = self.advance().line      # 'import'
        short = None
        if self.tok.kind == "ident" and self.peek().text == "=":
            short = self.advance().text
            self.advance()
        path = [self.expect_ident()]
        while True:
            if self.at(".*"):
                self.advance()
                if short is not None:
                    self.error("a renaming import cannot import '.*'")
                return [A.Import(None, path, True, protected, line=line)]
            if not self.at("."):
                break
            self.advance()
            if self.at("*"):
                self.advance()
                if short is not None:
                    self.error("a renaming import cannot import '.*'")
                return [A.Import(None, path, True, protected, line=line)]
            if self.at("{"):
                if short is not None:
                    self.error("a renaming import cannot import a list of definitions")
                self.advance()
                names = [self.expect_ident()]
                while self.accept(","):
                    names.append(self.expect_ident())
                self.expect("}")
                return [A.Import(n, path + [n], False, protected, line=line) for n in names]
            path.append(self.expect_ident())
        self.comment()
        return [A.Import(short or path[-1], path, False, protected, line=line)]

    def element(self, cls, protected):
        line = self.tok.line
        redeclare = bool(self.accept("redeclare"))
        final = bool(self.accept("final"))
        scope = set()           # inner / outer (5.4)
        while self.at_kw("inner", "outer"):
            scope.add(self.advance().text)
        replaceable = bool(self.accept("replaceable"))
        if redeclare or replaceable or scope:
            n = len(cls.components)
            names = set(cls.classes)
            self.element_rest(cls, protected, line, final)
            new = [c for c in cls.components[n:]] + \
                [c for k, c in cls.classes.items() if k not in names]
            constraint = None
            if self.at_kw("constrainedby"):
                constraint = self.constraining_clause()
                desc, _ = self.comment()
                for c in new:
                    c.description = c.description or desc
            for c in new:
                c.redeclare, c.replaceable, c.constraint = redeclare, replaceable, constraint
                if isinstance(c, A.Component):
                    c.prefixes |= scope
                else:
                    c.prefixes = c.prefixes | scope
                    if final:
                        c.prefixes.add("final")
            return
        self.element_rest(cls, protected, line, final)

    def element_rest(self, cls, protected, line, final):
        if self.at_kw("extends"):
            self.advance()
            name = self.type_specifier()
            mod = self.class_modification() if self.at("(") else None
            if self.at_kw("annotation"):
                self.annotation()
            cls.extends.append(A.Extends(name, mod, protected=protected, line=line))
            return
        if self.at_kw("class", "model", "record", "block", "connector", "type", "package",
                      "function", "encapsulated", "partial", "expandable", "pure",
                      "impure", "operator"):
            sub = self.class_definition()
            sub.parent = cls
            if sub.name in cls.classes:
                raise ModelError(f"class {sub.name} is declared twice in {cls.name} (MLS 4.2 "
                                 "Double Declaration not Allowed)", self.file, sub.line)
            cls.classes[sub.name] = sub
            if protected:
                cls.protected_names.add(sub.name)
            return
        prefixes = set()
        if final:
            prefixes.add("final")
        while self.at_kw("flow", "stream", "discrete", "parameter", "constant", "input",
                         "output"):
            prefixes.add(self.advance().text)
        if "stream" in prefixes:
            self.unsupported("stream connector")
        type_name = self.type_specifier()
        type_dims = self.array_subscripts() if self.at("[") else []
        while True:
            cline = self.tok.line
            name = self.expect_ident()
            dims = self.array_subscripts() if self.at("[") else []
            mod = self.modification() if (self.at("(") or self.at("=") or self.at(":=")) else None
            cond = None
            if self.at_kw("if"):
                self.advance()
                cond = self.expression()
            desc, ann = self.comment()
            # Real[3, 2] x[4, 5] has type Real[4, 5, 3, 2]: the component's own dimensions
            # come first (section 10.1)
            comp = A.Component(type_name, name, dims + type_dims, mod, set(prefixes), desc,
                               ann, type_dims=type_dims, condition=cond, line=cline)
            cls.components.append(comp)
            if protected:
                cls.protected_names.add(name)
            if not self.accept(","):
                break

    # ----------------------------------------------------------- modifiers
    def modification(self):
        line = self.tok.line
        if self.at("("):
            m = self.class_modification()
            if self.accept("="):
                m.value = self.expression()
            elif self.at(":="):
                self.advance()
                m.value = self.expression()
            return m
        if self.accept("=") or self.accept(":="):
            return A.Modification([], self.expression(), line=line)
        self.error("expected a modification")

    def class_modification(self):
        line = self.tok.line
        self.expect("(")
        args = []
        if not self.at(")"):
            while True:
                args.append(self.argument())
                if not self.accept(","):
                    break
        self.expect(")")
        return A.Modification(args, None, line=line)

    def argument(self):
        line = self.tok.line
        redeclare = bool(self.accept("redeclare"))
        each = bool(self.accept("each"))
        final = bool(self.accept("final"))
        if redeclare or self.at_kw("replaceable"):
            return self.element_redeclaration(line, each, final)
        path = [self.expect_ident()]
        while self.accept("."):
            path.append(self.expect_ident())
        mod = None
        if self.at("(") or self.at("=") or self.at(":="):
            mod = self.modification()
        desc = self.string_comment()
        return A.ElementMod(path, mod, each, final, desc, line=line)

    def element_redeclaration(self, line, each, final):
        """``redeclare [replaceable] B b(mods)`` or ``redeclare model M = B(mods)`` inside a
        modification (7.3; 'replaceable' alone is seen as a redeclare): an ElementMod whose
        ``redeclare`` is the new declaration."""
        replaceable = bool(self.accept("replaceable"))
        if self.at_kw("class", "model", "record", "block", "connector", "type", "package",
                      "function", "encapsulated", "partial", "expandable", "pure", "impure",
                      "operator"):
            new = self.class_definition()
        else:
            prefixes = {"final"} if final else set()
            while self.at_kw("flow", "stream", "discrete", "parameter", "constant", "input",
                             "output"):
                prefixes.add(self.advance().text)
            type_name = self.type_specifier()
            type_dims = self.array_subscripts() if self.at("[") else []
            cline = self.tok.line
            name = self.expect_ident()
            dims = self.array_subscripts() if self.at("[") else []
            mod = self.modification() if (self.at("(") or self.at("=") or self.at(":=")) \
                else None
            desc, ann = self.comment()
            new = A.Component(type_name, name, dims + type_dims, mod, prefixes, desc, ann,
                              type_dims=type_dims, line=cline)
        new.redeclare, new.replaceable = True, replaceable
        if final and isinstance(new, A.ClassDef):
            new.prefixes = new.prefixes | {"final"}
        if self.at_kw("constrainedby"):
            new.constraint = self.constraining_clause()
            self.comment()
        return A.ElementMod([new.name], None, each, final, "", redeclare=new, line=line)

    def string_comment(self):
        parts = []
        while self.tok.kind == "string":
            parts.append(_unescape(self.advance().text))
            # "a" + "b" is one string; "a" + String(x) is an expression (the '+' stays)
            if not (self.at("+") and self.peek().kind == "string"):
                break
            self.advance()
        return "".join(parts)

    def annotation(self):
        self.advance()  # 'annotation'
        return self.class_modification()

    def comment(self):
        desc = self.string_comment()
        ann = self.annotation() if self.at_kw("annotation") else None
        return desc, ann

    # ------------------------------------------------------------ equations
    def equation_list(self, stop=("end", "equation", "algorithm", "public", "protected",
                                  "initial", "external", "annotation")):
        eqs = []
        while not (self.at_kw(*stop) or self.tok.kind == "eof"):
            if self.at_kw("initial") and self.peek().text != "(":
                break
            if self.at_kw("annotation"):
                break
            eqs.append(self.equation())
            self.expect(";")
        return eqs

    def _eq_block(self, stops):
        eqs = []
        while not self.at_kw(*stops):
            if self.tok.kind == "eof":
                self.error("unexpected end of file inside an equation block")
            eqs.append(self.equation())
            self.expect(";")
        return eqs

    def equation(self):
        line = self.tok.line
        if self.at_kw("connect"):
            self.advance()
            self.expect("(")
            a = self.component_ref()
            self.expect(",")
            b = self.component_ref()
            self.expect(")")
            self.comment()
            return A.EqConnect(a, b, line=line)
        if self.at_kw("for"):
            self.advance()
            its = self.for_indices()
            self.expect("loop")
            body = self._eq_block(("end",))
            self.expect("end")
            self.expect("for")
            self.comment()
            return A.EqFor(its, body, line=line)
        if self.at_kw("if"):
            self.advance()
            branches, else_ = [], []
            cond = self.expression()
            self.expect("then")
            branches.append((cond, self._eq_block(("elseif", "else", "end"))))
            while self.at_kw("elseif"):
                self.advance()
                cond = self.expression()
                self.expect("then")
                branches.append((cond, self._eq_block(("elseif", "else", "end"))))
            if self.accept("else"):
                else_ = self._eq_block(("end",))
            self.expect("end")
            self.expect("if")
            self.comment()
            return A.EqIf(branches, else_, line=line)
        if self.at_kw("when"):
            self.advance()
            branches = []
            cond = self.expression()
            self.expect("then")
            branches.append((cond, self._eq_block(("elsewhen", "end"))))
            while self.at_kw("elsewhen"):
                self.advance()
                cond = self.expression()
                self.expect("then")
                branches.append((cond, self._eq_block(("elsewhen", "end"))))
            self.expect("end")
            self.expect("when")
            self.comment()
            return A.EqWhen(branches, line=line)
        lhs = self.simple_expression()
        if self.accept("="):
            rhs = self.expression()
            self.comment()
            return A.EqSimple(lhs, rhs, line=line)
        if isinstance(lhs, A.Call):
            self.comment()
            return A.EqCall(lhs, line=line)
        self.error("expected '=' in equation")

    def for_indices(self):
        its = []
        while True:
            name = self.expect_ident()
            rng = None
            if self.accept("in"):
                rng = self.expression()     # without 'in': deduced from subscripts (11.2.2.2)
            its.append((name, rng))
            if not self.accept(","):
                break
        return its

    # ----------------------------------------------------------- statements
    def statement_list(self):
        stmts = []
        while not (self.at_kw("end", "equation", "algorithm", "public", "protected",
                              "external", "annotation") or self.tok.kind == "eof"):
            if self.at_kw("initial") and self.peek().text != "(":
                break
            stmts.append(self.statement())
            self.expect(";")
        return stmts

    def _stmt_block(self, stops):
        out = []
        while not self.at_kw(*stops):
            if self.tok.kind == "eof":
                self.error("unexpected end of file inside a statement block")
            out.append(self.statement())
            self.expect(";")
        return out

    def statement(self):
        line = self.tok.line
        if self.at_kw("break"):
            self.advance()
            return A.Break(line=line)
        if self.at_kw("return"):
            self.advance()
            return A.Return(line=line)
        if self.at_kw("for"):
            self.advance()
            its = self.for_indices()
            self.expect("loop")
            body = self._stmt_block(("end",))
            self.expect("end")
            self.expect("for")
            return A.ForStmt(its, body, line=line)
        if self.at_kw("while"):
            self.advance()
            cond = self.expression()
            self.expect("loop")
            body = self._stmt_block(("end",))
            self.expect("end")
            self.expect("while")
            return A.WhileStmt(cond, body, line=line)
        if self.at_kw("if"):
            self.advance()
            branches, else_ = [], []
            cond = self.expression()
            self.expect("then")
            branches.append((cond, self._stmt_block(("elseif", "else", "end"))))
            while self.at_kw("elseif"):
                self.advance()
                cond = self.expression()
                self.expect("then")
                branches.append((cond, self._stmt_block(("elseif", "else", "end"))))
            if self.accept("else"):
                else_ = self._stmt_block(("end",))
            self.expect("end")
            self.expect("if")
            return A.IfStmt(branches, else_, line=line)
        if self.at_kw("when"):
            self.advance()
            branches = []
            cond = self.expression()
            self.expect("then")
            branches.append((cond, self._stmt_block(("elsewhen", "end"))))
            while self.at_kw("elsewhen"):
                self.advance()
                cond = self.expression()
                self.expect("then")
                branches.append((cond, self._stmt_block(("elsewhen", "end"))))
            self.expect("end")
            self.expect("when")
            return A.WhenStmt(branches, line=line)
        if self.at("("):
            # (a, b) := f(x)
            self.advance()
            elems = []
            while True:
                elems.append(None if self.at(",") or self.at(")") else self.component_ref())
                if not self.accept(","):
                    break
            self.expect(")")
            self.expect(":=")
            value = self.expression()
            self.comment()
            return A.Assign(A.Tuple(elems, line=line), value, line=line)
        target = self.primary()
        if self.at(":="):
            self.advance()
            value = self.expression()
            self.comment()
            return A.Assign(target, value, line=line)
        if isinstance(target, A.Call):
            self.comment()
            return A.CallStmt(target, line=line)
        if self.at("="):
            self.error("'=' in an algorithm section: use ':=' for assignment")
        self.error("expected ':=' in statement")

    # ---------------------------------------------------------- expressions
    def expression(self):
        line = self.tok.line
        if self.at_kw("if"):
            self.advance()
            branches = []
            cond = self.expression()
            self.expect("then")
            val = self.expression()
            branches.append((cond, val))
            while self.at_kw("elseif"):
                self.advance()
                cond = self.expression()
                self.expect("then")
                branches.append((cond, self.expression()))
            self.expect("else")
            else_ = self.expression()
            return A.IfExpr(branches, else_, line=line)
        return self.simple_expression()

    def simple_expression(self):
        line = self.tok.line
        e = self.logical_expression()
        if self.at(":"):
            self.advance()
            e2 = self.logical_expression()
            if self.at(":"):
                self.advance()
                e3 = self.logical_expression()
                return A.Range(e, e2, e3, line=line)
            return A.Range(e, None, e2, line=line)
        return e

    def logical_expression(self):
        e = self.logical_term()
        while self.at_kw("or"):
            line = self.advance().line
            e = A.BinOp("or", e, self.logical_term(), line=line)
        return e

    def logical_term(self):
        e = self.logical_factor()
        while self.at_kw("and"):
            line = self.advance().line
            e = A.BinOp("and", e, self.logical_factor(), line=line)
        return e

    def logical_factor(self):
        if self.at_kw("not"):
            line = self.advance().line
            return A.UnOp("not", self.relation(), line=line)
        return self.relation()

    def relation(self):
        e = self.arithmetic_expression()
        if self.tok.kind == "op" and self.tok.text in ("<", "<=", ">", ">=", "==", "<>"):
            t = self.advance()
            e = A.BinOp(t.text, e, self.arithmetic_expression(), line=t.line)
        return e

    def arithmetic_expression(self):
        line = self.tok.line
        if self.tok.kind == "op" and self.tok.text in ("+", "-", ".+", ".-"):
            op = self.advance().text.lstrip(".")
            e = self.term()
            if op == "-":
                e = A.UnOp("-", e, line=line)
        else:
            e = self.term()
        while self.tok.kind == "op" and self.tok.text in ("+", "-", ".+", ".-"):
            t = self.advance()
            e = A.BinOp(t.text, e, self.term(), line=t.line)
        return e

    def term(self):
        e = self.factor()
        while self.tok.kind == "op" and self.tok.text in ("*", "/", ".*", "./"):
            t = self.advance()
            e = A.BinOp(t.text, e, self.factor(), line=t.line)
        return e

    def factor(self):
        e = self.primary()
        if self.tok.kind == "op" and self.tok.text in ("^", ".^"):
            t = self.advance()
            # Modelica: '^' is not associative; a^b^c is a syntax error. Unary minus
            # binds looser than '^', so -a^2 = -(a^2) (handled in arithmetic_expression).
            e = A.BinOp(t.text, e, self.primary(), line=t.line)
        return e

    def primary(self):
        t = self.tok
        line = t.line
        if t.kind == "number":
            self.advance()
            is_int = re.fullmatch(r"\d+", t.text) is not None
            return A.Num(float(t.text), is_int, line=line)
        if t.kind == "string":
            return A.Str(self.string_comment(), line=line)
        if t.kind == "kw":
            if t.text in ("true", "false"):
                self.advance()
                return A.Bool(t.text == "true", line=line)
            if t.text in ("der", "initial", "pure"):
                self.advance()
                func = A.Ref([(t.text, [])], line=line)
                return self.function_call(func)
            if t.text == "end":
                self.advance()
                return A.End(line=line)
        if t.kind == "ident" or self.at("."):
            ref = self.component_ref()
            if self.at("("):
                return self.function_call(ref)
            return ref
        if self.at("("):
            # output-expression-list: ( [expression] { , [expression] } ); an empty place
            # discards a function output, (a, , c) = f(x) (section 12.4.3)
            self.advance()
            elems = []
            while True:
                elems.append(None if self.at(",") or self.at(")") else self.expression())
                if not self.accept(","):
                    break
            if len(elems) == 1 and elems[0] is None:
                self.error("unexpected ')' in expression")
            self.expect(")")
            inner = elems[0] if len(elems) == 1 else A.Tuple(elems, line=line)
            # "(" output-expression-list ")" [ array-subscripts | "." IDENT ]: the draft
            # after Modelica 3.6 indexes a general expression so (section 10.5; 3.6 and
            # earlier have no subscripts there); valid only when the list is one expression
            if self.at("["):
                if len(elems) != 1:
                    self.error("a subscript on a parenthesised list: only a single "
                               "expression in parentheses can be indexed")
                return A.Subscripted(inner, self.array_subscripts(), line=line)
            if self.at(".") and self.peek().kind == "ident":
                self.unsupported("member access on a parenthesised expression, (e).name")
            return inner
        if self.at("["):
            self.advance()
            rows = [[self.expression()]]
            while True:
                if self.accept(","):
                    rows[-1].append(self.expression())
                elif self.accept(";"):
                    rows.append([self.expression()])
                else:
                    break
            self.expect("]")
            return A.MatrixCons(rows, line=line)
        if self.at("{"):
            self.advance()
            if self.at("}"):
                self.advance()
                return A.ArrayCons([], line=line)
            first = self.expression()
            if self.at_kw("for"):
                self.advance()
                its = self.for_indices()
                self.expect("}")
                return A.ArrayComp(first, its, line=line)
            elems = [first]
            while self.accept(","):
                elems.append(self.expression())
            self.expect("}")
            return A.ArrayCons(elems, line=line)
        self.error(f"unexpected '{t.text or 'end of file'}' in expression")

    def function_call(self, func):
        line = self.tok.line
        self.expect("(")
        args, kwargs = [], {}
        if not self.at(")"):
            first = True
            while True:
                if self.tok.kind == "ident" and self.peek().text == "=" and self.peek().kind == "op":
                    name = self.advance().text
                    self.advance()
                    kwargs[name] = self.expression()
                else:
                    if self.at_kw("function"):
                        self.unsupported("function partial application")
                    e = self.expression()
                    if first and self.at_kw("for"):
                        self.advance()
                        its = self.for_indices()
                        self.expect(")")
                        return A.Call(func, [A.ArrayComp(e, its, line=line)], {}, line=line)
                    args.append(e)
                first = False
                if not self.accept(","):
                    break
        self.expect(")")
        return A.Call(func, args, kwargs, line=line)

    def type_specifier(self):
        """``[.] name``: a class name, without subscripts (those of ``Real[2] x`` belong to
        the declaration)."""
        line = self.tok.line
        glob = bool(self.accept("."))
        parts = [(self.expect_ident(), [])]
        while self.at(".") and self.peek().kind == "ident":
            self.advance()
            parts.append((self.expect_ident(), []))
        return A.Ref(parts, glob, line=line)

    def component_ref(self):
        line = self.tok.line
        glob = bool(self.accept("."))
        parts = []
        while True:
            name = self.expect_ident()
            subs = self.array_subscripts() if self.at("[") else []
            parts.append((name, subs))
            if self.at(".") and self.peek().kind == "ident":
                self.advance()
                continue
            break
        return A.Ref(parts, glob, line=line)

    def array_subscripts(self):
        self.expect("[")
        subs = []
        while True:
            if self.at(":") and self.peek().text in (",", "]"):
                line = self.advance().line
                subs.append(A.Colon(line=line))
            else:
                subs.append(self.expression())
            if not self.accept(","):
                break
        self.expect("]")
        return subs


def parse_string(src: str, file: str = "<source>") -> A.StoredDefinition:
    """Parse Modelica source text into a :class:`StoredDefinition`."""
    return Parser(src, file).stored_definition()


def parse_file(path) -> A.StoredDefinition:
    """Parse one ``.mo`` file."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")    # a byte order mark is allowed
    except OSError as exc:
        raise ModelicaSyntaxError(f"cannot read file: {exc.strerror}", str(path)) from exc
    except UnicodeDecodeError as exc:
        # "each Modelica file in the file system is stored in UTF-8 format" (MLS 13.4):
        # say where the first byte that is not is
        raw = path.read_bytes()
        line = raw[:exc.start].count(b"\n") + 1
        raise ModelicaSyntaxError(f"not UTF-8: byte 0x{raw[exc.start]:02x} at offset "
                                  f"{exc.start} (Modelica files are UTF-8)", str(path),
                                  line) from None
    return parse_string(text, str(path))
