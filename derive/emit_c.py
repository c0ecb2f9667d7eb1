"""C99 emitter: generated/c/attitude.h (both precisions), generated/c/attitude_f64.c,
generated/c/attitude_f32.c (one precision each, so firmware can build only one) and
generated/opcount.json.

Every kernel becomes `void att_NAME_f64(const double in[N], ..., double out[M])`
and the same in float (`_f32`).  A function first loads the input elements it
uses into const locals (so an output may alias an input), then runs the
lowered Program (derive/lower.py) statement by statement, then stores the
outputs.  Expressions print in the operation-counted form of derive/opcount.py.
"""
import json
import re
import textwrap
from dataclasses import dataclass, replace
from pathlib import Path

import mpmath
import numpy as np
import sympy as sp
from sympy.printing.c import C99CodePrinter

from . import opcount
from .emit_common import ProgramWalker, comment_lines, constant_base, constants, describe, render
from .hoist import Hoisted
from .lower import lower_all
from .registry import PRECISIONS

DEFAULT_CONVENTIONS = (
    "Conventions (docs/conventions.md): Hamilton quaternions, scalar first",
    "q = [w, x, y, z]; active DCM R = C_b^n (v_n = R v_b), stored row-major",
    "(R[3*i + j] = R_ij); rotation vector phi = theta * axis; Euler angles in",
    "sequence order of the intrinsic rotation.")

CTYPE = {"f64": "double", "f32": "float"}
BITS = {"f64": 53, "f32": 24}


def _shortest_f32(x):
    """The shortest decimal that reads back as float32 x: positional (4194304.0)
    unless scientific is shorter (3.3087225e-24)."""
    x = np.float32(x)
    pos = np.format_float_positional(x, unique=True, trim="0")
    sci = np.format_float_scientific(x, unique=True, trim="0").replace(".0e", "e")
    return pos if len(pos) <= len(sci) else sci


SHORTEST = {"f64": lambda x: repr(float(x)), "f32": _shortest_f32}   # round-trip forms
FLOAT_RANGE = {"f64": (2.0**-1022, 1.7976931348623157e308), "f32": (2.0**-126, 3.4028234663852886e38)}
MATH_NAMES = set("""acos asin atan atan2 cos sin tan cosh sinh tanh acosh asinh atanh exp exp2 expm1
    log log10 log1p log2 logb ilogb frexp ldexp modf scalbn scalbln cbrt fabs hypot pow sqrt erf erfc
    lgamma tgamma ceil floor nearbyint rint lrint llrint round lround llround trunc fmod remainder
    remquo copysign nan nextafter nexttoward fdim fmax fmin fma j0 j1 jn y0 y1 yn gamma signgam
    isnan isinf isfinite isnormal signbit fpclassify float_t double_t errno""".split())
FUNCS = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "exp", "log"}
OWN = {"sin", "cos", "atan2"}     # printed as the library's own att__NAME_PREC


def literal(value, precision):
    """A C literal of the nearest `precision` float to the exact `value`: the
    shortest decimal that rounds back to it (repr of the double; NumPy's
    shortest float32 form), F suffix for float.  Checked to round back."""
    with mpmath.workprec(256):
        if isinstance(value, sp.Rational):
            exact = mpmath.mpf(int(value.p)) / int(value.q)
        elif isinstance(value, sp.Float):
            exact = mpmath.mpf(value._mpf_)
        else:
            exact = mpmath.mpf(sp.N(value, 80))
    with mpmath.workprec(BITS[precision]):
        nearest = +exact
    lo, hi = FLOAT_RANGE[precision]
    if nearest != 0 and not lo <= abs(nearest) <= hi:
        raise ValueError(f"{value} is not a normal {CTYPE[precision]}")
    text = SHORTEST[precision](float(nearest))
    if "e" not in text and "." not in text and "inf" not in text:
        text += ".0"
    with mpmath.workprec(256):
        parsed = mpmath.mpf(text)
    with mpmath.workprec(BITS[precision]):
        if +parsed != nearest:
            raise AssertionError(f"literal {text} does not round to the nearest {precision} of {value}")
    return text + ("F" if precision == "f32" else "")


class AttitudeCPrinter(C99CodePrinter):
    """C99 printer of one function: symbols by the function's name table,
    literals in the function's precision, no pow(), float functions for f32."""

    def __init__(self, precision, names, double_as_add=False):
        super().__init__({"strict": False})
        self.precision, self.names, self.double_as_add = precision, names, double_as_add
        self.suffix = "f" if precision == "f32" else ""
        self.printed = set()      # symbols that occur in the printed text
        self.hoisted = {}         # expression -> the symbol holding its value (derive/hoist.py)
        self.vector = False       # sin / cos as the branch-free cores (the extension's twins)

    def _print(self, expr, **kw):
        if expr in self.hoisted:
            return self._print(self.hoisted[expr])
        if expr is sp.nan:                # <math.h> NAN is a float constant expression (C99 7.12)
            return "NAN" if self.precision == "f32" else "(double)NAN"
        if opcount.is_literal(expr):
            return literal(expr, self.precision)
        return super()._print(expr, **kw)

    def _print_Symbol(self, expr):
        self.printed.add(expr)
        try:
            return self.names[expr]
        except KeyError:
            raise KeyError(f"symbol {expr} has no C name in this function") from None

    def _print_Add(self, expr, order=None):
        s = opcount.c_sum(expr)
        return " ".join([self._print(s.lead)] + [f"{sign} {self._print(t)}" for sign, t in s.rest])

    def _factor(self, f):
        text = self._print(f)
        return f"({text})" if isinstance(f, sp.Add) or text.startswith("-") else text

    def _print_Mul(self, expr):
        p = opcount.c_product(expr, self.double_as_add)
        if p.doubled:
            s = self._print(p.num[0])
            return f"({s} + {s})"
        if isinstance(expr, sp.Pow) and expr.exp == sp.S.Half:
            return f"sqrt{self.suffix}({self._print(expr.base)})"
        factors = [self._factor(f) for f in p.num]
        negate = p.coeff == -1 and bool(factors)
        if not factors:
            factors = [literal(p.coeff, self.precision)]
        elif abs(p.coeff) != 1:
            factors.insert(0, literal(p.coeff, self.precision))
        text = "*".join(factors)
        if p.den:
            den = [self._factor(f) for f in p.den]
            text += "/" + (den[0] if len(den) == 1 else "(" + "*".join(den) + ")")
        return "-" + text if negate else text

    _print_Pow = _print_Mul

    def _print_Function(self, expr):
        name = expr.func.__name__
        if name not in FUNCS:
            raise ValueError(f"no C function for {expr}")
        if name in OWN:                   # ours: libm-independent, vectorises (templates/c/elementary.c.j2)
            name += "v" if self.vector and name in ("sin", "cos") else ""
            return f"att__{name}_{self.precision}({', '.join(self._print(a) for a in expr.args)})"
        return f"{name}{self.suffix}({', '.join(self._print(a) for a in expr.args)})"

    def _print_Abs(self, expr):
        return f"fabs{self.suffix}({self._print(expr.args[0])})"

    def _print_Max(self, expr):
        args = [self._print(a) for a in expr.args]
        out = args[-1]
        for a in reversed(args[:-1]):
            out = f"fmax{self.suffix}({a}, {out})"
        return out

    _print_sin = _print_cos = _print_tan = _print_asin = _print_acos = _print_Function
    _print_atan = _print_atan2 = _print_exp = _print_log = _print_Function

    def _print_Relational(self, expr):
        return f"{self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)}"

    def _junction(self, expr, op):
        parts = [self._print(a) for a in expr.args]
        return f" {op} ".join(f"({p})" if not isinstance(a, sp.Symbol) else p
                              for a, p in zip(expr.args, parts))

    def _print_And(self, expr):
        return self._junction(expr, "&&")

    def _print_Or(self, expr):
        return self._junction(expr, "||")

    def _print_Not(self, expr):
        return f"!({self._print(expr.args[0])})"


@dataclass(frozen=True)
class CStyle:
    """How the library is named and laid out (python -m derive --config); the
    default is generated/c/ as it has always been."""
    prefix: str = "att_"                 # symbol prefix; constants take it upper-cased
    precisions: tuple = PRECISIONS
    header_only: bool = False            # static inline definitions in the header, no .c files
    files_prefix: str = ""               # file names: {files_prefix}attitude.h, ..._f64.c
    conventions: tuple = DEFAULT_CONVENTIONS    # the header's Conventions paragraph (lines)

    @property
    def header(self):
        return f"{self.files_prefix}attitude.h"

    @property
    def guard(self):
        return re.sub(r"\W", "_", self.header).upper()

    def source(self, precision):
        return f"{self.files_prefix}{source_name(precision)}"


DEFAULT = CStyle()


def source_name(precision):
    """The generated C file of one precision."""
    return f"attitude_{precision}.c"


def c_name(kernel_name, precision, style=None):
    return f"{(style or DEFAULT).prefix}{kernel_name}_{precision}"


def const_name(symbol, precision, style=None):
    """The #define of a threshold: THR_rotvec_small -> ATT_ROTVEC_SMALL_F64."""
    return f"{(style or DEFAULT).prefix.upper()}{constant_base(symbol)}_{precision.upper()}"


def switch_point_defines(registry, lowered, precision, style=None):
    """The #define lines (each after its one-line origin) of every threshold."""
    lines = []
    for c in constants(registry, lowered, precision):
        text = comment_lines(_comment(c.origin), " * ")
        text[0] = "/*" + text[0][2:]
        text[-1] += " */"
        lines += [*text, f"#define {const_name(c.symbol, precision, style)} {literal(sp.Float(c.value), precision)}"]
    return lines


def _comment(text):
    """Text safe inside a C block comment."""
    return str(text).replace("*/", "* /").replace("/*", "/ *")


def _shape_doc(arg, precision):
    t = CTYPE[precision]
    if not arg.shape:
        return t
    if len(arg.shape) == 2:
        r, c = arg.shape
        if getattr(arg, "layout", "row_major") == "column_major":
            return f"{t}[{r * c}], element (i, j) at [i + {r}*j]"
        return f"{t}[{r * c}], element (i, j) at [{c}*i + j]"
    return f"{t}[{arg.shape[0]}]"


def _wrap(line, width=96):
    """Wrap one comment line; @param continuations align with the description."""
    if len(line) <= width:
        return [line]
    m = re.match(r"(@param\[\w+\]\s+\w+\s+)", line)
    indent = " " * len(m.group(1)) if m else ""
    return textwrap.wrap(line, width, subsequent_indent=indent, break_on_hyphens=False)


def signature(kernel, precision, style=None, name=None):
    t = CTYPE[precision]
    params = [f"const {t} {a.name}[{a.size}]" if a.shape else f"{t} {a.name}" for a in kernel.inputs]
    params += [f"{t} {a.name}[{a.size}]" if a.shape else f"{t} *{a.name}" for a in kernel.outputs]
    static = "static inline " if style is not None and style.header_only else ""
    return f"{static}void {name or c_name(kernel.name, precision, style)}({', '.join(params)})"


class FunctionBody(ProgramWalker):
    """C statements of one lowered Program (hooks return lists of lines)."""

    def __init__(self, kernel, program, registry, precision, style=None):
        self.k, self.prog, self.reg, self.precision = kernel, program, registry, precision
        self.style = style or DEFAULT
        self.t = CTYPE[precision]
        self.names = {}
        self.taken = {a.name for a in (*kernel.inputs, *kernel.outputs)}
        self.arrays = {}          # tuple of element symbols -> C array name
        self.used_arrays = set()   # input arrays passed on to a call
        self.printer = AttitudeCPrinter(precision, self.names, kernel.double_as_add)
        self.names.update({s: const_name(s, precision, self.style) for s in program.constants})

    def local(self, sym):
        """Bind `sym` to a fresh C identifier: its own name unless that is
        taken, reserved or a <math.h> name (then with trailing '_')."""
        name = re.sub(r"\W", "_", str(sym))
        while name in self.taken or name in MATH_NAMES or name in self.printer.reserved_words:
            name += "_"
        self.taken.add(name)
        self.bind(sym, name)
        return name

    def bind(self, sym, text):
        if sym in self.names:
            raise ValueError(f"{self.k.name}: {sym} assigned twice")
        self.names[sym] = text

    def fresh(self, base):
        name = base
        i = 2
        while name in self.taken:
            name, i = f"{base}{i}", i + 1
        self.taken.add(name)
        return name

    def expr(self, e):
        """A statement's right-hand side (no parentheses around a whole s + s)."""
        e = sp.sympify(e)
        text = self.printer._print(e)
        if isinstance(e, sp.Mul) and opcount.c_product(e, self.k.double_as_add).doubled:
            text = text[1:-1]
        return text

    def build(self):
        loads = []
        for a in self.k.inputs:
            syms = a.symbols()
            if not a.shape:
                self.bind(syms[0], a.name)
                continue
            self.arrays[tuple(syms)] = a.name
            loads.extend((s, self.local(s), a.name, i) for i, s in enumerate(syms))
        stmts, stores = self.walk(self.prog)
        body = [line for lines in stmts for line in lines] + stores
        printed = self.printer.printed
        head = [f"const {self.t} {name} = {arr}[{i}];" for s, name, arr, i in loads if s in printed]
        self.used_arrays.update(arr for s, _, arr, _ in loads if s in printed)
        unused = [a.name for a in self.k.inputs
                  if (a.name not in self.used_arrays if a.shape else a.symbols()[0] not in printed)]
        return [f"(void){n};" for n in unused] + head + body

    def assign(self, st, indent=""):
        rhs = self.expr(st.expr)
        return [f"{indent}const {self.t} {self.local(st.target)} = {rhs};"]

    def outputs(self, outputs):
        lines = []
        for a in self.k.outputs:
            exprs = outputs[a.name]
            if not a.shape:
                lines.append(f"*{a.name} = {self.expr(exprs[0])};")
            else:
                lines.extend(f"{a.name}[{i}] = {self.expr(e)};" for i, e in enumerate(exprs))
        return lines

    def select(self, st):
        out = [f"{self.t} {self.local(s)};" for s in st.targets]
        for i, arm in enumerate(st.arms):
            out.append(self.arm_head(i, arm))
            for a in arm.body:
                out.extend(self.statement(a, "    "))
            out.extend(f"    {self.names[t]} = {self.expr(v)};" for t, v in zip(st.targets, arm.values))
        out.append("}")
        return out

    def call(self, st):
        callee = self.reg[st.kernel]
        out, args, i = [], [], 0
        for a in callee.inputs:
            chunk = tuple(st.args[i:i + a.size])
            i += a.size
            if not a.shape:
                args.append(self.expr(chunk[0]))
            elif chunk in self.arrays:
                args.append(self.arrays[chunk])
                self.used_arrays.add(self.arrays[chunk])
            else:
                name = self.fresh(f"in_{a.name}")
                out.append(f"const {self.t} {name}[{a.size}] = {{{', '.join(self.expr(e) for e in chunk)}}};")
                args.append(name)
        i = 0
        for a in callee.outputs:
            chunk = tuple(st.targets[i:i + a.size])
            i += a.size
            name = self.fresh(f"out_{a.name}")
            if not a.shape:
                out.append(f"{self.t} {name};")
                self.bind(chunk[0], name)
                args.append(f"&{name}")
                continue
            out.append(f"{self.t} {name}[{a.size}];")
            for j, s in enumerate(chunk):
                self.bind(s, f"{name}[{j}]")
            self.arrays[chunk] = name
            args.append(name)
        out.append(f"{self.callee_name(callee.name)}({', '.join(args)});")
        return out

    def callee_name(self, name):
        return c_name(name, self.precision, self.style)

    def arm_head(self, i, arm):
        """`if (cond) {`, `} else if (cond) {` or `} else {` of arm i, with its label."""
        label = f"  /* {_comment(arm.label)} */" if arm.label else ""
        if arm.cond is sp.true:
            return ("} else {" if i else "{") + label
        return f"{'} else ' if i else ''}if ({self.expr(arm.cond)}) {{" + label


TWIN_PREFIX = "attv_"


class TwinBody(FunctionBody):
    """The body of a kernel's vectorised twin attv_NAME_PREC (the extension's block
    loops): the Program after derive/hoist.py, calling twins, sin / cos the cores."""

    def __init__(self, *args, **kw):
        super().__init__(*args, **kw)
        self.printer.vector = True

    def callee_name(self, name):
        return f"{TWIN_PREFIX}{name}_{self.precision}"

    def select(self, st):
        """A Select whose arms left out (Arm.nan) give NaN: the other arms as a Select
        (the last one its else), then each target blended with NaN by a bit mask where a
        left-out arm is taken (an if / else with constants in an arm does not vectorise)."""
        if not any(a.nan for a in st.arms):
            return super().select(st)
        kept = [a for a in st.arms if not a.nan]      # one at least: a rare arm is never the only one
        out = super().select(replace(st, arms=(*kept[:-1], replace(kept[-1], cond=sp.true))))
        flag = self.fresh("left_out")
        out.append(f"const int {flag} = {' | '.join(self.left_out(st.arms, i) for i, a in enumerate(st.arms) if a.nan)};")
        return out + [f"{self.names[t]} = att__nan_if_{self.precision}({flag}, {self.names[t]});" for t in st.targets]

    def left_out(self, arms, i):
        """C condition (ints, no short circuit) of `if / else if` arm i being taken."""
        conds = [f"!({self.expr(a.cond)})" for a in arms[:i]]
        conds += [] if arms[i].cond is sp.true else [f"({self.expr(arms[i].cond)})"]
        return "(" + " & ".join(conds or ["1"]) + ")"

    def statement(self, st, *ctx):
        if isinstance(st, Hoisted):
            return self.hoisted(st)
        return super().statement(st, *ctx)

    def hoisted(self, st):
        out, arms = [], st.select.arms
        for stage in st.stages:
            zero = literal(0, self.precision)     # a carried value is set by its own arm only
            out += [f"{self.t} {self.local(s)} = {zero};" for s in stage.carried]
            out += [f"{self.t} {self.local(s)};" for s in stage.args]
            for i, (arm, (body, values)) in enumerate(zip(arms, stage.pre)):
                self.printer.hoisted = st.replaced[i]
                out.append(self.arm_head(i, arm))
                for a in body:
                    if a.target in stage.carried:
                        out.append(f"    {self.names[a.target]} = {self.expr(a.expr)};")
                    else:
                        out.extend(self.assign(a, "    "))
                out.extend(f"    {self.names[s]} = {self.expr(v)};" for s, v in zip(stage.args, values))
            self.printer.hoisted = {}
            out.append("}")
            out += [f"const {self.t} {self.local(h)} = {self.expr(call)};" for h, call in stage.calls]
        out += [f"{self.t} {self.local(s)};" for s in st.select.targets]
        for i, (arm, body) in enumerate(zip(arms, st.post)):
            self.printer.hoisted = st.replaced[i]
            out.append(self.arm_head(i, arm))
            for a in body:
                out.extend(self.assign(a, "    "))
            out.extend(f"    {self.names[t]} = {self.expr(v)};" for t, v in zip(st.select.targets, arm.values))
        self.printer.hoisted = {}
        out.append("}")
        return out


def twins(registry, hoisted, precision, names):
    """[{name, signature, body}] of the twins attv_NAME_PREC of the kernels `names`
    (`hoisted`: {(name, precision): Program after derive/hoist.py})."""
    out = []
    for k in registry:
        if k.name in names:
            prog = hoisted[(k.name, precision)]
            name = f"{TWIN_PREFIX}{k.name}_{precision}"
            out.append({"name": name, "signature": signature(k, precision, name=name),
                        "body": TwinBody(k, prog, registry, precision).build()})
    return out


def doc_comment(kernel, precision, counts):
    """Doxygen block of one function (header)."""
    d = describe(kernel, precision, counts)
    lines = [f"@brief {d.brief}", "",
             f"Precision: {CTYPE[precision]}" + ("; switch points derived for float." if d.switch_points
                                                 and precision == "f32" else "."),
             f"Convention: {d.convention}.",
             f"Domain: {d.domain}.",
             f"Seed equation: {d.seed_eq}.", ""]
    width = max(len(a.name) for a in (*d.inputs, *d.outputs))
    for a in d.inputs:
        lines.append(f"@param[in]  {a.name:<{width}}  {a.doc}; {_shape_doc(a, precision)}")
    for a in d.outputs:
        lines.append(f"@param[out] {a.name:<{width}}  {a.doc}; {_shape_doc(a, precision)}")
    lines += ["", f"@par Operations: {opcount.describe(d.ops)}",
              "(worst-case path, called functions included)"]
    return ["/**"] + [(" * " + w).rstrip() for x in lines for w in (_wrap(_comment(x)) or [""])] + [" */"]


def brief_comment(kernel, counts):
    """The C comment of a definition (source file): brief and operation counts."""
    lines = _wrap(_comment(kernel.doc), 94)
    lines += _wrap(f"Operations: {opcount.describe(counts)} (worst-case path, called functions included).", 94)
    return ["/*"] + [f" * {x}" for x in lines] + [" */"]


def functions(registry, lowered, style=None):
    """Per kernel and precision: signature, doc lines, body lines; and the counts."""
    style = style or DEFAULT
    counts = opcount.count_all(registry, lowered)
    out = []
    for k in registry:
        for p in style.precisions:
            out.append({"name": c_name(k.name, p, style), "signature": signature(k, p, style), "precision": p,
                        "doc": doc_comment(k, p, counts[k.name][p]), "brief": brief_comment(k, counts[k.name][p]),
                        "body": FunctionBody(k, lowered[(k.name, p)], registry, p, style).build()})
    return out, counts


def own_functions(funcs, precision):
    """The library's own elementary functions (OWN) that these function bodies call
    (a twin's att__sinv / att__cosv counted as sin / cos): only those are emitted
    (an unused static function is a warning)."""
    text = "\n".join(line for f in funcs for line in f["body"])
    return sorted(n for n in OWN if re.search(rf"\batt__{n}v?_{precision}\(", text))


def emit(registry, out_dir, lowered=None, style=None):
    style = style or DEFAULT
    out_dir = Path(out_dir)
    (out_dir / "c").mkdir(parents=True, exist_ok=True)
    lowered = lowered or lower_all(registry, style.precisions)
    funcs, counts = functions(registry, lowered, style)
    defines = {p: switch_point_defines(registry, lowered, p, style) for p in style.precisions}
    own = {p: own_functions([f for f in funcs if f["precision"] == p], p) for p in style.precisions}
    files = {style.header: render("c/attitude.h.j2", functions=funcs, style=style, ctype=CTYPE, own=own,
                                  defines=defines if style.header_only else {},
                                  sources=[style.source(p) for p in style.precisions])}
    for p in ([] if style.header_only else style.precisions):
        files[style.source(p)] = render(
            "c/attitude_prec.c.j2", functions=[f for f in funcs if f["precision"] == p], precision=p, style=style,
            ctype=CTYPE[p], file=style.source(p), defines=defines[p], own=own[p],
            other=" and ".join(style.source(o) for o in PRECISIONS if o != p))
    for name, text in files.items():
        (out_dir / "c" / name).write_text(text)
    (out_dir / "opcount.json").write_text(json.dumps(counts, sort_keys=True, indent=1) + "\n")
    return {"functions": len(funcs), "lines": sum(t.count("\n") for t in files.values())}
