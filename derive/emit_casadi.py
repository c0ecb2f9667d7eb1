"""CasADi emitter: generated/python/attitude/casadi.py (readable Python source
calling casadi functions) and generated/python/attitude/casadi_functions/NAME.casadi
(serialised SX Functions built from that module; package data of attitude).

Selects become casadi.if_else chains in which every arm is evaluated; each
arm's `safe` symbols are replaced by if_else(taken, symbol, safe value) inside
that arm, so an untaken arm is always finite and first and second derivatives
are exact at the singular points.  A Cases may name the arms CasADi emits
(`casadi_arms`, e.g. only the rescaled arm of derive/scaling.py, which is
right for every input it supports: evaluating the fast arms too would only
add instructions).  CallK inlines the callee's scalar body:
on SX this is the same graph a Function call would expand to (MX arguments
call the whole kernel's SX Function instead: one call node).

Function.save of an SX Function is a pure function of the graph (no
timestamps or addresses): the .casadi files are byte-for-byte reproducible;
tests/test_casadi.py checks this across processes and hash seeds.
"""
import keyword
import re
from dataclasses import replace
from pathlib import Path

import sympy as sp
from sympy.printing.str import StrPrinter

from . import sourceload
from .emit_common import (OrderedTerms, ProgramWalker, comment_lines, constant_base, constants, describe,
                          render as render_template, runtime)
from .lower import lower_all

PRECISION = "f64"
RUNTIME = "casadi/_runtime.py"   # static runtime, copied into casadi.py
FUNCS = {"sin": "sin", "cos": "cos", "tan": "tan", "asin": "asin", "acos": "acos", "atan": "atan",
         "atan2": "atan2", "exp": "exp", "log": "log", "Abs": "fabs", "sign": "sign"}
RESERVED = {"ca", "np", "sys", "resources", "lru_cache"}   # module-level names of the output
GENERATED = re.compile(r"^(cond|taken)\d+_\d+$|_safe\d+_\d+$")  # names _select_lines makes


class CasadiPrinter(OrderedTerms, StrPrinter):
    """SymPy -> Python source over casadi scalars (SX, MX or DM elements);
    thresholds print as their module constants (const_name)."""

    constants = frozenset()     # threshold Symbols of the program being printed

    def _print_Symbol(self, e):
        return const_name(e) if e in self.constants else super()._print_Symbol(e)

    def _print_Function(self, e):
        name = type(e).__name__
        if name not in FUNCS:
            raise NotImplementedError(f"no casadi function for {name}")
        return f"ca.{FUNCS[name]}({self.stringify(e.args, ', ')})"

    _print_Abs = _print_Function

    def _print_Max(self, e):
        out = self._print(e.args[-1])
        for a in reversed(e.args[:-1]):
            out = f"ca.fmax({self._print(a)}, {out})"
        return out

    def _print_Pow(self, e, rational=False):
        if e.exp == sp.S.Half:
            return f"ca.sqrt({self._print(e.base)})"
        if e.exp == -sp.S.Half:
            return f"1/ca.sqrt({self._print(e.base)})"
        return super()._print_Pow(e, rational)

    def _print_Float(self, e):
        return repr(float(e))

    def _print_Pi(self, e):
        return "ca.pi"

    def _print_NaN(self, e):
        return "float(\"nan\")"

    def _print_NumberSymbol(self, e):
        raise NotImplementedError(f"constant {e}")

    def _print_Relational(self, e):
        return f"({self._print(e.lhs)} {e.rel_op} {self._print(e.rhs)})"

    def _logic(self, op, args):
        out = self._print(args[-1])
        for a in reversed(args[:-1]):
            out = f"ca.{op}({self._print(a)}, {out})"
        return out

    def _print_And(self, e):
        return self._logic("logic_and", e.args)

    def _print_Or(self, e):
        return self._logic("logic_or", e.args)

    def _print_Not(self, e):
        return f"ca.logic_not({self._print(e.args[0])})"

    def _print_BooleanTrue(self, e):
        return "True"

    def _print_BooleanFalse(self, e):
        return "False"


def const_name(symbol):
    """The module constant of a threshold: THR_rotvec_small -> _ROTVEC_SMALL_F64."""
    return f"_{constant_base(symbol)}_{PRECISION.upper()}"


def switch_point_lines(registry, lowered):
    """Module constants of every threshold (f64), each after its one-line origin."""
    return [line for c in constants(registry, lowered, PRECISION)
            for line in (*comment_lines(c.origin, "# "), f"{const_name(c.symbol)} = {c.value!r}")]


def _any(conds):
    out = conds[-1]
    for c in reversed(conds[:-1]):
        out = f"ca.logic_or({c}, {out})"
    return out


def _taken(i, conds, n_arms):
    """Source of 'arm i is taken': its condition and no earlier one."""
    if i == 0:
        return conds[0] if conds else "True"
    none_before = f"ca.logic_not({_any(conds[:i])})"
    return none_before if i == n_arms - 1 else f"ca.logic_and({conds[i]}, {none_before})"


def _select_lines(idx, st, pr):
    arms, lines = st.arms, []
    if st.casadi_arms:
        arms = tuple(arms[i] for i in st.casadi_arms)
        if len(arms) == 1:          # always taken: no condition, no safe values
            arms = (replace(arms[0], safe=()),)
    lines.append(f"# select {', '.join(map(str, st.targets))}: " + " | ".join(a.label for a in arms))
    conds = []
    for i, arm in enumerate(arms[:-1]):
        conds.append(f"cond{idx}_{i}")
        lines.append(f"{conds[-1]} = {pr.doprint(arm.cond)}  # {arm.label}")
    values = []
    for i, arm in enumerate(arms):
        sub = {}
        if arm.safe:
            taken = _taken(i, conds, len(arms))
            if i > 0:
                lines.append(f"taken{idx}_{i} = {taken}  # {arm.label}")
                taken = f"taken{idx}_{i}"
            for sym, val in arm.safe:
                safe = sp.Symbol(f"{sym}_safe{idx}_{i}", real=True)
                lines.append(f"{safe} = ca.if_else({taken}, {sym}, {pr.doprint(val)})")
                sub[sym] = safe
        for a in arm.body:
            lines.append(f"{a.target} = {pr.doprint(a.expr.xreplace(sub))}")
        values.append([pr.doprint(sp.sympify(v).xreplace(sub)) for v in arm.values])
    for j, t in enumerate(st.targets):
        src = values[-1][j]
        for i in reversed(range(len(arms) - 1)):
            src = f"ca.if_else({conds[i]}, {values[i][j]}, {src})"
        lines.append(f"{t} = {src}")
    return lines


def _targets(items):
    return ", ".join(map(str, items)) + ("," if len(items) == 1 else "")


class _Body(ProgramWalker):
    """Python statements of the scalar body of a lowered Program."""

    def __init__(self, pr):
        self.pr, self.lines, self.n_select = pr, [], 0

    def assign(self, st):
        self.lines.append(f"{st.target} = {self.pr.doprint(st.expr)}")

    def call(self, st):
        args = ", ".join(self.pr.doprint(a) for a in st.args)
        self.lines.append(f"{_targets(st.targets)} = _{st.kernel}({args})")

    def select(self, st):
        self.lines.extend(_select_lines(self.n_select, st, self.pr))
        self.n_select += 1

    def outputs(self, outputs):
        outs = [self.pr.doprint(e) for exprs in outputs.values() for e in exprs]
        return self.lines + [f"return ({_targets(outs)})"]


def body_lines(prog, pr=None):
    """Python statements of the scalar body of a lowered Program."""
    pr = pr or CasadiPrinter()
    pr.constants = frozenset(prog.constants)
    return _Body(pr).walk(prog)[1]


def _shape(arg):
    """CasADi shape: scalars 1x1, vectors n x 1 columns, matrices as they are."""
    if not arg.shape:
        return (1, 1)
    return (arg.shape[0], 1) if len(arg.shape) == 1 else tuple(arg.shape)


def _shape_doc(arg):
    r, c = _shape(arg)
    kind = "scalar" if (r, c) == (1, 1) else "column vector" if c == 1 else "matrix, row-major semantics"
    return f"{r}x{c} {kind}"


def _check_names(kernel):
    """Kernel symbols become Python locals: they must not shadow anything."""
    bad = sorted(n for n in map(str, kernel.bound_symbols())
                 if not n.isidentifier() or keyword.iskeyword(n) or n.startswith("_")
                 or n in RESERVED or GENERATED.search(n))
    if bad:
        raise ValueError(f"{kernel.name}: symbol names unusable as Python locals: {bad}")


def _context(kernel, prog):
    _check_names(kernel)
    d = describe(kernel, PRECISION)
    for text in (d.brief, d.domain, d.seed_eq, d.convention):
        if '"""' in text:
            raise ValueError(f"{kernel.name}: docstring text contains triple quotes")
    return {
        "name": kernel.name,
        "params": ", ".join(str(s) for s in kernel.input_symbols()),
        "args": ", ".join(a.name for a in d.inputs),
        "body": body_lines(prog),
        "doc": d.brief,
        "convention": d.convention,
        "domain": d.domain,
        "seed_eq": d.seed_eq,
        "inputs": [{"name": a.name, "shape": _shape(a), "shape_doc": _shape_doc(a), "doc": a.doc}
                   for a in d.inputs],
        "outputs": [{"name": a.name, "shape": _shape(a), "shape_doc": _shape_doc(a), "doc": a.doc}
                    for a in d.outputs],
    }


# the module docstring's conventions (a configured library renders its own: emit(conventions=))
CONVENTIONS = ("Conventions: Hamilton quaternions [w, x, y, z]; active DCM R = C_b^n (v_n = R v_b);",
               "rotation vector phi = theta * axis.")


def render(registry, lowered=None, conventions=CONVENTIONS):
    lowered = lowered or lower_all(registry, (PRECISION,))
    kernels = [_context(k, lowered[(k.name, PRECISION)]) for k in registry]
    return render_template("casadi/module.py.j2", kernels=kernels, precision=PRECISION, conventions=conventions,
                           runtime=runtime(RUNTIME), switch_points=switch_point_lines(registry, lowered))


def emit(registry, out_dir, lowered=None, package="attitude", conventions=CONVENTIONS):
    """Write casadi.py and the saved Functions; returns the files written (relative)."""
    out_dir = Path(out_dir)
    py = out_dir / "python" / package / "casadi.py"
    py.parent.mkdir(parents=True, exist_ok=True)
    py.write_text(render(registry, lowered, conventions))
    mod = sourceload.load_module(py, "_attitude_casadi_emitted")   # no __pycache__ in out_dir
    fdir = py.parent / mod.FUNCTIONS_DIR
    fdir.mkdir(parents=True, exist_ok=True)
    files, sizes = [py], {}
    for k in registry:
        f = mod.build_function(k.name)
        files.append(fdir / f"{k.name}.casadi")
        f.save(str(files[-1]))
        sizes[k.name] = f.n_instructions()
    return {"module": str(py.relative_to(out_dir)), "functions": len(sizes),
            "files": [p.relative_to(out_dir).as_posix() for p in files], "n_instructions": sizes}
