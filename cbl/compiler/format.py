"""Canonical text of the AST: ASCII (the canonical form), Unicode (the thesis's Greek letters),
LaTeX (for papers), and the token sequence over the alphabet Xi that patterns match (eq. 3.33).

Parenthesisation follows precedence: ``&`` < ``<|`` < ``+-`` < ``+ -`` < ``* /`` < unary minus,
so a subject-to list nested in another is printed in parentheses and ``A <| B <| C`` is not.
"""

from __future__ import annotations

import re

from cbl.compiler import ast, layout
from cbl.compiler.expand import Expansion

ASCII, UNICODE, LATEX = "ascii", "unicode", "latex"

_PREC = {ast.Conj: 0, ast.SubjectTo: 1, ast.PlusMinus: 2}
_BIN_PREC = {"+": 3, "-": 3, "*": 4, "/": 4}

_UNICODE_PREFIX = (("phi_", "φ_"), ("sigma_", "σ_"), ("tau_", "τ_"), ("pi_", "π_"))
_UNICODE_WORDS = {"theta": "θ", "kappa": "κ", "Xi": "Ξ"}
_SUBSCRIPT_WORDS = (("theta", "θ"), ("kappa", "κ"))
_LATEX_PREFIX = {"phi": r"\phi", "sigma": r"\sigma", "tau": r"\tau", "pi": r"\pi",
                 "kappa": r"\kappa", "theta": r"\theta", "gamma": r"\gamma"}


def number_text(v: float, integer: bool = False) -> str:
    """Shortest text that reads back as the same float: ``0.55``, ``2.0``, ``1e-06``; a number
    written as an integer stays one (``pi / 2``)."""
    if integer and float(v).is_integer() and abs(v) < 1e15:
        return str(int(v))
    return repr(float(v))


def fmt(node, style: str = ASCII) -> str:
    """Canonical text of an expression or statement.

    >>> from cbl.compiler.parse import parse_expr
    >>> fmt(parse_expr("φ_p | τ_p(r1) ^ σ_p(r1) ( [0.55,-0.25, 0.12] )"))
    'phi_p|tau_p(r1)^sigma_p(r1)([0.55, -0.25, 0.12])'
    """
    return _Printer(style).stmt(node) if _is_statement(node) else _Printer(style).expr(node, 0)


def fmt_module(module: ast.Module, style: str = ASCII) -> str:
    """The whole file in canonical form: statements wrapped at ``layout.WIDTH`` columns, every
    comment kept next to the token it follows (``cbl.compiler.layout``), single blank lines
    between statements kept.

    >>> from cbl.compiler.parse import parse
    >>> print(fmt_module(parse("const k =   # gain\\n  2.0  # [1]\\n")), end="")
    const k =  # gain
        2.0  # [1]
    """
    p = _Printer(style)
    src = module.source
    lines: list[str] = []
    pos = 0
    for st in module.statements:
        lines += _gap_lines(src[pos:st.span.start], at_start=pos == 0, at_end=False)
        end = st.span.end
        rest = src[end:].split("\n", 1)[0]
        if re.match(r"[ \t]*#", rest):
            end += len(rest)  # the comment trailing the statement's last line is its own
        if isinstance(st, ast.SchemaDecl):  # a block: one entry a line (schema_lines)
            lines += schema_lines(p, st, src, rest.strip() if end > st.span.end else None)
            pos = end
            continue
        text = p.stmt(st)
        is_class = isinstance(st, ast.ClassDecl)
        atomic_src = (st.pattern_span.start, st.pattern_span.end) if is_class else None
        atomic_out = (len(text) - len(st.pattern), len(text)) if is_class else None
        src_toks, comments = layout.lex(src, st.span.start, end, atomic_src)
        out_toks, _ = layout.lex(text, 0, len(text), atomic_out)
        attached = layout.attach(src, src_toks, comments, out_toks)
        lines += layout.layout(text, out_toks, attached, wrap=not is_class)
        pos = end
    lines += _gap_lines(src[pos:], at_start=pos == 0, at_end=True)
    out = "\n".join(lines).strip("\n")
    return out + "\n" if out else ""


def _gap_lines(gap: str, at_start: bool, at_end: bool) -> list[str]:
    """Comment lines and collapsed blank lines of the text between two statements."""
    pieces = gap.split("\n")
    if at_end:
        full = pieces if at_start else pieces[1:]
    else:
        full = pieces[:-1] if at_start else pieces[1:-1]
    out: list[str] = []
    for line in full:
        s = line.strip()
        if s.startswith("#"):
            out.append(s)
        elif out and out[-1] != "":
            out.append("")
        elif not out and not at_start:
            out.append("")
    while out and out[-1] == "" and at_end:
        out.pop()
    while out and out[0] == "" and at_start:
        out.pop(0)
    return out


def _is_statement(node) -> bool:
    return type(node).__name__ in _STATEMENT_NAMES


_STATEMENT_NAMES = {"Use", "UseFile", "SceneDecl", "ConstDecl", "ContactDecl", "DefDecl", "ClassDecl",
                    "ObjectiveDecl", "RunStep", "KindDecl", "SpaceDecl", "ResourceDecl", "SetDecl",
                    "PotentialDecl", "SensorDecl", "EffectorDecl", "SchemaDecl"}


class _Printer:
    def __init__(self, style: str):
        self.style = style

    # names -----------------------------------------------------------------------------------
    def name(self, name: str) -> str:
        if self.style == UNICODE:
            return _unicode_name(name)
        if self.style == LATEX:
            return _latex_name(name)
        return name

    def resource(self, name: str) -> str:
        if self.style == LATEX:
            if name.startswith("gamma_"):
                sub = _latex_escape(name[6:])
                return r"\gamma_%s" % sub if len(sub) == 1 else r"\gamma_{%s}" % sub
            return r"\gamma_{%s}" % _latex_escape(name)
        return name

    def op(self, text: str) -> str:
        if self.style == UNICODE:
            return {"<|": "◁", "+-": "±", "&": "∧"}.get(text, text)
        if self.style == LATEX:
            return {"<|": r"\triangleleft", "+-": r"\pm", "&": r"\wedge", "*": r"\,"}.get(text, text)
        return text

    # expressions -----------------------------------------------------------------------------
    def expr(self, e, need: int) -> str:
        text, prec = self._expr(e)
        return f"({text})" if prec < need else text

    def _expr(self, e) -> tuple[str, int]:
        if isinstance(e, Expansion):
            return self._expr(e.call)
        if isinstance(e, ast.Conj):
            return f" {self.op('&')} ".join(self.expr(t, 1) for t in e.terms), 0
        if isinstance(e, ast.SubjectTo):
            return f" {self.op('<|')} ".join(self.expr(t, 2) for t in e.terms), 1
        if isinstance(e, ast.PlusMinus):
            return f"{self.expr(e.center, 3)} {self.op('+-')} {self.expr(e.offset, 3)}", 2
        if isinstance(e, ast.BinOp):
            p = _BIN_PREC[e.op]
            return f"{self.expr(e.left, p)} {self.op(e.op)} {self.expr(e.right, p + 1)}", p
        if isinstance(e, ast.Neg):
            return "-" + self.expr(e.operand, 5), 5
        if isinstance(e, ast.Number):
            return number_text(e.value, e.integer), 6
        if isinstance(e, ast.Vector):
            inner = ", ".join(self.expr(x, 1) for x in e.items)
            return (r"\left[%s\right]" % inner if self.style == LATEX else f"[{inner}]"), 6
        if isinstance(e, ast.RefSet):
            inner = ", ".join(self.expr(x, 1) for x in e.members)
            return (r"\{%s\}" % inner if self.style == LATEX else "{" + inner + "}"), 6
        if isinstance(e, ast.Name):
            return self.name(e.name), 6
        if isinstance(e, ast.Func):
            fname = r"\mathrm{%s}" % e.name if self.style == LATEX else e.name
            return f"{fname}({', '.join(self.expr(a, 1) for a in e.args)})", 6
        if isinstance(e, ast.Transform):
            return self.transform(e), 6
        if isinstance(e, ast.Primitive):
            return self.primitive(e), 6
        if isinstance(e, ast.Call):
            return self.call(e), 6
        raise TypeError(f"cannot format {type(e).__name__}")

    def resources(self, items) -> str:
        return ", ".join(self.res_arg(r) for r in items)

    def res_arg(self, r) -> str:
        if isinstance(r, ast.VirtualContact):
            inner = self.resources(r.members)
            return r"\{%s\}" % inner if self.style == LATEX else "{" + inner + "}"
        return self.resource(r.name)

    def transform(self, t: ast.Transform) -> str:
        if t.inputs:
            return f"{self.name(t.name)}({', '.join(self.transform(x) for x in t.inputs)})"
        return f"{self.name(t.name)}({self.resources(t.resources)})"

    def refs(self, refs) -> str:
        return "(" + ", ".join(self.expr(r, 1) for r in refs) + ")" if refs else ""

    def primitive(self, p: ast.Primitive) -> str:
        sub = self.transform(p.effector) if p.effector else None
        sup = self.transform(p.sensor) if p.sensor else None
        return self.name(p.potential) + self.scripts(sub, sup, latex_bar=True) + self.refs(p.references)

    def scripts(self, sub: str | None, sup: str | None, latex_bar: bool = False) -> str:
        """The bar and hat: ``|sub^sup``, or ``|_{sub}^{sup}`` in LaTeX (eq. 3.6)."""
        if self.style == LATEX:
            text = "|" if (latex_bar or sub is not None) else ""
            return text + ("_{%s}" % sub if sub is not None else "") + ("^{%s}" % sup if sup is not None else "")
        return ("|" + sub if sub is not None else "") + ("^" + sup if sup is not None else "")

    def group(self, g: ast.ResourceGroup | None) -> str:
        if g is None:
            return ""
        if self.style == LATEX:
            return self.resources(g.items)
        if not g.parenthesized and len(g.items) == 1 and isinstance(g.items[0], ast.ResourceName):
            return self.resource(g.items[0].name)
        return f"({self.resources(g.items)})"

    def call(self, c: ast.Call) -> str:
        hat = c.hat if c.hat is not None and c.bar is not None and c.hat.items != c.bar.items else None
        sub = self.group(c.bar) if c.bar is not None else None
        sup = self.group(hat) if hat is not None else None
        return self.name(c.name) + self.scripts(sub, sup) + self.refs(c.references)

    # statements ------------------------------------------------------------------------------
    def stmt(self, st) -> str:
        e = lambda x: self.expr(x, 0)  # noqa: E731
        k = type(st).__name__
        if k == "Use":
            return f"use {st.name}"
        if k == "UseFile":
            return f'use "{st.path}"'
        if k == "SceneDecl":
            return f'scene "{st.path}"'
        if k == "ConstDecl":
            return f"const {self.name(st.name)} = {e(st.value)}"
        if k == "ContactDecl":
            return f"contact {st.name} = {{{self.resources(st.members)}}}"
        if k == "DefDecl":
            head = self.name(st.name)
            if st.bar:
                head += f"|{st.bar}"
            if st.hat:
                head += f"^{st.hat}"
            if st.params:
                head += "(" + ", ".join(self.name(p) for p in st.params) + ")"
            return f"def {head} = {e(st.body)}"
        if k == "ClassDecl":
            return f"class {st.name} = {st.pattern}"
        if k == "ObjectiveDecl":
            return f"objective {st.name} = {e(st.objective)}"
        if k == "RunStep":
            text = f"run {self.expr(st.controller, 1)}"
            if st.until is not None:
                text += " until " + e(st.until)
            if st.holding is not None:
                text += " while " + e(st.holding)
            if st.timeout_s is not None:
                text += f" timeout {number_text(st.timeout_s, True)}"
            if st.duration_s is not None:
                text += f" for {number_text(st.duration_s, True)}"
            return text
        if k == "KindDecl":
            return " ".join(("kind", st.name) + st.flags)
        if k == "SpaceDecl":
            text = f"space {st.name}({st.dim})"
            if st.actuator:
                text += " actuator"
            if st.tangent_of:
                text += f" tangent {st.tangent_of}"
            return text
        if k == "ResourceDecl":
            items = [n if d is None else f"{n}({d})" for n, d in zip(st.names, st.dims)]
            return f"resource {st.kind} " + " ".join(items)
        if k == "SetDecl":
            return f"set {st.name} = {{{self.resources(st.members)}}}"
        if k == "PotentialDecl":
            return f"potential {self.name(st.name)} : " + " | ".join(st.domains)
        if k == "SensorDecl":
            return f"sensor {self.name(st.name)}({_params(st.params)}) -> {_space(st.range)}"
        if k == "EffectorDecl":
            return f"effector {self.name(st.name)}({_params(st.params)}) : {_space(st.rows)} -> {_space(st.output)}"
        if k == "SchemaDecl":
            inner = ["    " + self.schema_entry(x) for x in st.entries]
            return "\n".join([f"schema {st.name} {{", *inner, "}"])
        raise TypeError(f"cannot format {k}")

    # action schemas (eq. 6.1): one entry a line ----------------------------------------------
    def arrow(self, text: str) -> str:
        if self.style == UNICODE:
            return {"->": "→", "<-": "←", "in": "∈"}[text]
        return text

    def run_clauses(self, st: ast.RunStep) -> str:
        """A step as ``run`` prints it, without the keyword (an instantiation's step)."""
        return self.stmt(st)[len("run "):]

    def schema_entry(self, en) -> str:
        e = lambda x: self.expr(x, 1)  # noqa: E731
        if isinstance(en, ast.SchemaClasses):
            return "classes " + ", ".join(n.name for n in en.names)
        if isinstance(en, ast.SchemaPolicy):
            return "policy " + ", ".join(f"{r.state.bits} {self.arrow('->')} {r.cls.name}" for r in en.rules)
        if isinstance(en, ast.SchemaAbsorbing):
            return "absorbing " + ", ".join(b.bits for b in en.states)
        if isinstance(en, ast.SchemaStart):
            return f"start {en.state.bits}"
        if isinstance(en, ast.SchemaContext):
            feats = [f"{self.name(f.name)} = {e(f.sensor)}" + ("" if f.scale is None else f" scale {number_text(f.scale)}")
                     for f in en.features]
            return "context " + ", ".join(feats)
        if isinstance(en, ast.SchemaGraded):
            return f"graded {en.cls.name} {number_text(en.e0)}"
        if isinstance(en, ast.SchemaInstance):
            text = f"{en.cls.name} {self.arrow('<-')} " + (f"{self.name(en.label)}: " if en.label else "")
            text += " then ".join(self.run_clauses(st) for st in en.steps)
            if en.params:
                text += " with " + ", ".join(f"{self.name(r.name)} {self.arrow('in')} [{self.expr(r.low, 1)}, "
                                             f"{self.expr(r.high, 1)}]" for r in en.params)
            return text
        raise TypeError(f"cannot format {type(en).__name__}")


def schema_lines(p: "_Printer", st: ast.SchemaDecl, src: str, trailing: str | None) -> list[str]:
    """A schema block for ``cbl fmt``: ``schema NAME {``, each entry on its own line indented
    ``layout.INDENT`` (wrapped and with its comments, as a statement is), ``}``. Comments between
    entries stay where they were; ``trailing`` is the comment after the closing brace."""
    pad = " " * layout.INDENT
    brace = src.index("{", st.name_span.end)
    head = f"schema {p.name(st.name)} {{"
    # comments written between ``schema`` and ``{`` follow the brace: the first on its line, the
    # others on their own lines at the top of the block
    before = re.findall(r"#[^\n]*", src[st.span.start:brace])
    pos = brace + 1
    rest = src[pos:].split("\n", 1)[0]
    if re.match(r"[ \t]*#", rest) and (not st.entries or st.entries[0].span.start > pos + len(rest)):
        before.append(rest.strip())
        pos += len(rest)
    if before:
        head += "  " + before[0]
    out = [head] + [pad + c for c in before[1:]]
    for i, en in enumerate(st.entries):
        out += [pad + g if g else g for g in _gap_lines(src[pos:en.span.start], at_start=i == 0, at_end=False)]
        text = p.schema_entry(en)
        end = en.span.end
        rest = src[end:].split("\n", 1)[0]
        if re.match(r"[ \t]*#", rest):
            end += len(rest)
        src_toks, comments = layout.lex(src, en.span.start, end)
        out_toks, _ = layout.lex(text, 0, len(text))
        attached = layout.attach(src, src_toks, comments, out_toks)
        out += [pad + g if g else g for g in layout.layout(text, out_toks, attached, base=len(pad))]
        pos = end
    closing = st.span.end - 1
    out += [pad + g if g else g for g in _gap_lines(src[pos:closing], at_start=not st.entries, at_end=True)]
    out.append("}" + (f"  {trailing}" if trailing else ""))
    return out


def _params(params) -> str:
    return ", ".join("|".join(p.kinds) + p.quantifier for p in params)


def _space(s) -> str:
    return s.name + (" each" if s.each else "")


def _latex_escape(s: str) -> str:
    return s.replace("_", r"\_")


def _unicode_name(name: str) -> str:
    """The Greek spelling of a name, by whole tokens only: the category prefix (``pi_`` -> ``π_``),
    a subscript's final ``theta``/``kappa`` (``pi_gtheta`` -> ``π_gθ``, as the thesis writes
    it), and ``_``-separated parts that are exactly ``theta``, ``kappa`` or ``Xi``
    (``kappa_f`` -> ``κ_f``); ``epitheta`` stays as it is.

    >>> _unicode_name("pi_rgtheta"), _unicode_name("kappa_f"), _unicode_name("epitheta")
    ('π_rgθ', 'κ_f', 'epitheta')
    """
    for a, u in _UNICODE_PREFIX:
        if name.startswith(a) and len(name) > len(a):
            return u + _subscript(name[len(a):], _SUBSCRIPT_WORDS)
    return "_".join(_UNICODE_WORDS.get(part, part) for part in name.split("_"))


def _subscript(sub: str, words) -> str:
    for a, u in words:
        if sub.endswith(a):
            return sub[:-len(a)] + u
    return sub


def _latex_name(name: str) -> str:
    head, _, sub = name.partition("_")
    if head in _LATEX_PREFIX and sub:
        sub = _subscript(sub, ((("theta", r"\theta"), ("kappa", r"\kappa"))))
        return "%s_{%s}" % (_LATEX_PREFIX[head], sub) if len(sub) > 1 else f"{_LATEX_PREFIX[head]}_{sub}"
    if name in _LATEX_PREFIX:
        return _LATEX_PREFIX[name]
    return r"\mathit{%s}" % _latex_escape(name) if len(name) > 1 else name


_TT_ESCAPES = {"\\": r"\textbackslash{}", "_": r"\_", "^": r"\^{}", "{": r"\{", "}": r"\}", "&": r"\&",
               "#": r"\#", "$": r"\$", "%": r"\%", "~": r"\textasciitilde{}", "<": r"\textless{}",
               ">": r"\textgreater{}", "|": r"\textbar{}"}


def fmt_latex_statement(st) -> str | None:
    r"""One statement in LaTeX for ``cbl fmt --latex``: a definition with its name and parameters
    (``\pi_{gf}|_{G} = ...``), an objective or constant as ``name = ...``, a class as its name
    and pattern text (a pattern is a regular expression over tokens, not a controller), a run
    step as its controller; None for declarations without a notation (``use``, ``scene``...)."""
    p = _Printer(LATEX)
    if isinstance(st, ast.DefDecl):
        head = p.name(st.name) + p.scripts(st.bar and p.resource(st.bar), st.hat and p.resource(st.hat))
        if st.params:
            head += "(" + ", ".join(p.name(x) for x in st.params) + ")"
        return f"{head} = {p.expr(st.body, 0)}"
    if isinstance(st, ast.ObjectiveDecl):
        return f"{p.name(st.name)} = {p.expr(st.objective, 0)}"
    if isinstance(st, ast.ConstDecl):
        return f"{p.name(st.name)} = {p.expr(st.value, 0)}"
    if isinstance(st, ast.ClassDecl):
        return r"\mathrm{class}\ %s = \texttt{%s}" % (p.name(st.name), "".join(_TT_ESCAPES.get(ch, ch)
                                                                              for ch in st.pattern))
    if isinstance(st, ast.RunStep):
        return p.expr(st.controller, 0)
    if isinstance(st, ast.SchemaDecl):
        return latex_schema(st)
    return None


def latex_schema(st: ast.SchemaDecl) -> str:
    r"""A schema in the thesis's notation, one line each: the tuple (eq. 6.1, 7.25), the classes
    in bit order as the bit vector b'(s') (eq. 6.21, 7.21), pi' (eq. 7.22), the absorbing
    states, the context, and each instantiation as a member of g^{-1}(R) (eq. 6.6) with its
    parameter ranges (``	riangleright`` joins the steps of a macro action)."""
    p = _Printer(LATEX)
    sub = _latex_escape(st.name[2:] if st.name.startswith("S_") else st.name)
    cls = lambda n: r"R_{%s}" % _latex_escape(n)  # noqa: E731
    out = [r"\mathcal{S}_{%s} = \langle S', A', \pi', T' \rangle" % sub]
    for en in st.entries:
        if isinstance(en, ast.SchemaClasses):
            names = [n.name for n in en.names]
            out.append(r"R = \{%s\}, \quad b'(s') = %s" % (", ".join(cls(n) for n in names),
                                                             " ".join(r"p'(%s)" % cls(n) for n in reversed(names))))
        elif isinstance(en, ast.SchemaPolicy):
            out += [r"\pi'(%s) = %s" % (r.state.bits, cls(r.cls.name)) for r in en.rules]
        elif isinstance(en, ast.SchemaAbsorbing):
            out.append(r"\text{absorbing: } %s" % ", ".join(b.bits for b in en.states))
        elif isinstance(en, ast.SchemaStart):
            out.append(r"s'_0 = %s" % en.state.bits)
        elif isinstance(en, ast.SchemaContext):
            out.append(r"c = \langle %s \rangle" % ", ".join(p.expr(f.sensor, 1) for f in en.features))
        elif isinstance(en, ast.SchemaGraded):
            out.append(r"e_0(%s) = %s" % (cls(en.cls.name), number_text(en.e0)))
        elif isinstance(en, ast.SchemaInstance):
            body = r" \triangleright ".join(p.expr(x.controller, 1) for x in en.steps)
            ranges = ", ".join(r"%s \in [%s, %s]" % (p.name(r.name), p.expr(r.low, 1), p.expr(r.high, 1))
                               for r in en.params)
            out.append(r"%s \in g^{-1}(%s)" % (body, cls(en.cls.name)) + (r", \quad " + ranges if ranges else ""))
    return "\n".join(out)


# ---- tokens of the canonical, fully expanded form (the alphabet Xi of eq. 3.33) --------------

_TOKEN_RE = re.compile(r"<\||\+-|[A-Za-z_][A-Za-z0-9_]*|\d+\.?\d*(?:e[+-]?\d+)?|\S")


def tokens(expanded) -> list[str]:
    """The token sequence of an expanded controller: calls replaced by their bodies.

    >>> from cbl.compiler.parse import parse_expr
    >>> tokens(parse_expr("phi_p|tau_p(r1)^sigma_p(r1)"))
    ['phi_p', '|', 'tau_p', '(', 'r1', ')', '^', 'sigma_p', '(', 'r1', ')']
    """
    return _TOKEN_RE.findall(expanded_text(expanded))


def expanded_text(node) -> str:
    """Canonical ASCII text with every defined controller replaced by its body."""
    return _ExpandedPrinter(ASCII).expr(node, 0)


class _ExpandedPrinter(_Printer):
    def _expr(self, e):
        if isinstance(e, Expansion):
            return self._expr(e.body)
        return super()._expr(e)
