"""The target base shared by the emitters (C, NumPy, CasADi) and the op counter.

A target is three things:

1. a SymPy printer for its expressions (customised through `_print_X`
   methods, as SymPy's own printers are);
2. a `ProgramWalker` subclass whose hooks `assign`, `select`, `call` and
   `outputs` turn one lowered Program (derive/lower.py) into the target's
   statements; the Programs come lowered once, `lowered[(name, precision)]`
   (lower.lower_all, built by the pipeline and handed to every target);
3. a template under templates/<target>/, rendered by `render`, which puts the
   one `banner` at its top; the doc fields every function prints come from
   `describe(kernel, precision)`, and static runtime code lives in a plain
   file next to the template, copied verbatim by `runtime`.

A new target (say JAX) is then derive/emit_jax.py holding those three, its
template(s) under templates/jax/, and one `st.run("emit JAX", ...)` line in
derive/__main__.py build(); nothing else in derive/ changes.

This is a flat module beside the emitters rather than a derive/targets/
package because the emitters keep their import paths (derive.emit_c, ...,
used by tests, tools and bench): a package holding only the base would be a
half move.
"""
import functools
import textwrap
from dataclasses import dataclass
from pathlib import Path

import jinja2

from .lower import Assign, CallK, Select

ROOT = Path(__file__).resolve().parents[1]
TEMPLATES = ROOT / "templates"
RUNTIME_MARKER = "# ---- copied verbatim into the generated module below this line ----\n"


# ---------------------------------------------------------------- templates
@functools.lru_cache(maxsize=None)
def jinja_env():
    """The one Jinja environment of every target (templates/, strict undefined)."""
    return jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATES)),
                              keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                              undefined=jinja2.StrictUndefined)


def versions():
    """The generator's pinned dependencies ([derive] extra of pyproject.toml),
    read from the running interpreter."""
    import casadi
    import sympy
    return f"SymPy {sympy.__version__}, CasADi {casadi.__version__}"


def banner(template, width=76):
    """The lines (no comment markers) every generated file opens with: the
    template it comes from and the versions that printed it."""
    text = (f"GENERATED FILE: written by `python -m derive` from templates/{template} "
            f"({versions()}) and the SymPy derivations in derive/.")
    return [*textwrap.wrap(text, width, break_on_hyphens=False, break_long_words=False),
            "Do not edit; change the derivation or the template and regenerate."]


def render(template, **ctx):
    """Render templates/`template` with its banner (`banner`: list of lines)."""
    return jinja_env().get_template(template).render(banner=banner(template), **ctx)


def runtime(path):
    """The part of a static runtime file (templates/...) below its marker line,
    copied verbatim into the generated module; above the marker the file keeps
    what it needs to be importable and lintable on its own."""
    text = (TEMPLATES / path).read_text()
    head, sep, body = text.partition(RUNTIME_MARKER)
    if not sep:
        raise ValueError(f"templates/{path} has no line {RUNTIME_MARKER.strip()!r}")
    return body


# ---------------------------------------------------------------- printing
_TERMS = {}


def ordered_terms(expr):
    """expr.as_ordered_terms() (SymPy's print order of a sum), memoised: every
    target prints, and the op counter counts, the same sums of the lowered
    programs (both precisions, four NumPy kinds), and SymPy sorts them anew each
    time.  Equal keys are structurally equal sums (Floats of equal value), so
    the terms print alike."""
    terms = _TERMS.get(expr)
    if terms is None:
        terms = _TERMS[expr] = tuple(expr.as_ordered_terms())
    return terms


class OrderedTerms:
    """Printer mixin: the default term order of sums from `ordered_terms`."""

    def _as_ordered_terms(self, expr, order=None):
        if (order or self.order) is None:
            return list(ordered_terms(expr))
        return super()._as_ordered_terms(expr, order=order)


# ---------------------------------------------------------------- doc fields
@dataclass(frozen=True)
class Param:
    name: str
    shape: tuple
    size: int
    doc: str
    kind: object
    layout: str = "row_major"      # 2-D: flat storage order


@dataclass(frozen=True)
class SwitchPoint:
    symbol: object          # the threshold's SymPy Symbol
    value: float            # at the described precision
    origin: str             # one line: series, bound, precision ("" if not recorded)


@dataclass(frozen=True)
class KernelDoc:
    """The doc fields every target prints for one function."""
    name: str
    precision: str
    brief: str
    convention: str
    domain: str
    seed_eq: str
    inputs: tuple
    outputs: tuple
    switch_points: tuple
    ops: dict = None        # opcount.count of the worst-case path (None: not counted)


def switch_points(kernel, precision):
    """The kernel's thresholds at `precision` (a Threshold or a plain {prec: value})."""
    return tuple(SwitchPoint(s, float(t[precision]), getattr(t, "origin", ""))
                 for s, t in kernel.thresholds.items())


def describe(kernel, precision, ops=None):
    params = lambda args: tuple(Param(a.name, tuple(a.shape), a.size, a.doc, getattr(a, "kind", None),
                                      getattr(a, "layout", "row_major")) for a in args)
    return KernelDoc(kernel.name, precision, kernel.doc, kernel.convention, kernel.domain.text,
                     kernel.seed_eq, params(kernel.inputs), params(kernel.outputs),
                     switch_points(kernel, precision), ops)


def comment_lines(text, prefix, width=96):
    """`text` wrapped to `width` columns, each line after `prefix` ("# ", " * ")."""
    return [prefix + line for line in textwrap.wrap(text, width - len(prefix), break_on_hyphens=False)]


def constant_base(symbol):
    """The target-independent name of a threshold: THR_rotvec_small -> ROTVEC_SMALL
    (targets add their prefix and precision: ATT_ROTVEC_SMALL_F64, _ROTVEC_SMALL_F64)."""
    name = str(symbol)
    return (name[4:] if name.startswith("THR_") else name).upper()


def constants(registry, lowered, precision):
    """Every switch point of the lowered programs once, in registry order:
    SwitchPoints whose origin is the threshold's own (Threshold.origin) or,
    until every threshold records one, the kernels that use it.  One name,
    one value."""
    seen, users = {}, {}
    for k in registry:
        prog = lowered[(k.name, precision)]
        for sp_ in switch_points(k, precision):
            if sp_.symbol not in prog.constants:
                continue
            old = seen.setdefault(sp_.symbol, sp_)
            if old.value != sp_.value:
                raise ValueError(f"threshold {sp_.symbol}: {old.value} and {sp_.value} at {precision}")
            users.setdefault(sp_.symbol, []).append(k.name)
    out = []
    for sym, sp_ in seen.items():
        names = users[sym]
        used = ", ".join(names) if len(names) <= 2 else f"{names[0]}, {names[1]} and {len(names) - 2} more"
        out.append(SwitchPoint(sym, sp_.value, sp_.origin or f"switch point of {used}"))
    return out


# ---------------------------------------------------------------- walker
class ProgramWalker:
    """Walks a lowered Program in order: one hook per statement kind, then
    `outputs`.  Extra positional arguments of `statement` (e.g. an indent)
    pass through to the hooks, so a hook can walk nested bodies with its own."""

    def walk(self, program, *ctx):
        """-> (the hooks' results per statement, the `outputs` result)."""
        return self.statements(program.stmts, *ctx), self.outputs(program.outputs, *ctx)

    def statements(self, stmts, *ctx):
        return [self.statement(st, *ctx) for st in stmts]

    def statement(self, st, *ctx):
        if isinstance(st, Assign):
            return self.assign(st, *ctx)
        if isinstance(st, Select):
            return self.select(st, *ctx)
        if isinstance(st, CallK):
            return self.call(st, *ctx)
        raise TypeError(f"unknown statement {st!r}")

    def assign(self, st, *ctx):
        raise NotImplementedError

    def select(self, st, *ctx):
        raise NotImplementedError

    def call(self, st, *ctx):
        raise NotImplementedError

    def outputs(self, outputs, *ctx):
        """outputs: output name -> list of expressions."""
        raise NotImplementedError
