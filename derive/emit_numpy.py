"""NumPy emitter: generated/python/attitude/{__init__.py, _numpy.py, _orthonormalize.py, _coning.py}.

Every kernel becomes a public function `NAME(...)` (validation, batching over
leading dimensions, dtype policy) plus private flat implementations printed
from the lowered Program:

* `_NAME_f64` / `_NAME_f32`: one (n,) NumPy array per input element; a Select
  evaluates each arm only on the rows that take it (gather, compute,
  scatter), so an untaken arm never sees the inputs it is unsafe for;
* `_NAME_py`: the same program over Python floats (if / elif / else, `math`),
  the fast path for a single float64 rotation;
* `_NAME_py32`: the f32 program over np.float32 scalars, the fast path for a
  single float32 rotation: every + - * / is a float32 operation, every
  literal a float32 constant `_K_...`, every `math` call rounded once to
  float32, so it takes the branches of `_NAME_f32` and C `_f32`.

The printers are in derive/numpy_printers.py.  CallK calls the callee's
flat implementation of the same kind.  An f32 implementation that prints
exactly like the f64 one (no thresholds) is an alias of it; so is `_NAME_py`
when it prints like `_NAME_f64` (and `_NAME_py32` when it prints like an
earlier one: no literal, no function).
"""
import re
import textwrap
from pathlib import Path

import numpy as np
import sympy as sp

from . import sourceload
from .emit_common import (TEMPLATES, ProgramWalker, comment_lines, constant_base, constants, describe,
                          render as render_template, runtime)
from .lower import Assign, lower_all
from .numpy_printers import (ArrayPrinter, Float32ArrayPrinter, Float32ScalarPrinter, ScalarPrinter,
                             fold, check_float32_source)

GATHERED = "_s"        # suffix of an arm's gathered copy of an outer variable
RUNTIME = "python/_runtime.py"   # static runtime, copied into _numpy.py
_RT = sourceload.load_module(TEMPLATES / RUNTIME, "_attitude_numpy_runtime")
F64_TOL, F32_TOL = (_RT._ROTATION_TOL[np.dtype(t)] for t in (np.float64, np.float32))  # ||R^T R - I||_F
UNIT_TOL = _RT._UNIT_TOL        # default ||q| - 1| accepted (and normalised): 3-decimal data
ROUNDING = {p: _RT._ROUNDING[np.dtype(t)] for p, t in (("f64", np.float64), ("f32", np.float32))}
RUNTIME_ONLY = ("coning_rotvec",)   # public NumPy functions that are not registry kernels
# (dcm_orthonormalize is a kernel whose public NumPy function is the wrapper of
# templates/python/orthonormalize.py.j2, imported last in __init__.py)
# the package docstring's Conventions section (a configured library renders its own: emit(conventions=))
PACKAGE_CONVENTIONS = (
    '* Quaternions: Hamilton algebra, scalar first q = [w, x, y, z]; q and -q are',
    '  the same rotation; dcm_to_quat returns w >= 0.',
    '* DCMs: active rotations R = C_b^n (v_n = R v_b), shape (..., 3, 3).',
    '* Rotation vectors: phi = theta * axis; returned with |phi| <= pi.',
    '* Euler angles: intrinsic sequences a1 a2 a3, R = R_a1(alpha1) R_a2(alpha2)',
    '  R_a3(alpha3), angles in sequence order; returned first/third angles in',
    '  (-pi, pi], middle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler);',
    '  at gimbal lock the third angle is 0.',
    '* rpy = [roll, pitch, yaw], R = Rz(yaw) Ry(pitch) Rx(roll) (seed eq. 34);',
    '  att = [pitch, roll, yaw], R = Rz(psi) Rx(theta) Ry(gamma) (seed eq. 35).',
)


# ---------------------------------------------------------------- program -> source
class _Body(ProgramWalker):
    """Prints one lowered Program as the body of a flat implementation (the
    hooks append to `lines`)."""

    def __init__(self, kernel, kind, impl_name, array_ref, consts, precision, constants):
        self.kind = kind                      # "array", "array32", "scalar" or "scalar32"
        self.impl_name = impl_name            # callee name -> implementation name
        self.ref = array_ref                  # an input column: shape and dtype of every array
        p = {"array": ArrayPrinter, "array32": Float32ArrayPrinter, "scalar": ScalarPrinter}.get(kind)
        p = p() if p else Float32ScalarPrinter(consts)
        p.double_as_add = kernel.double_as_add
        p.constants = {s: const_name(s, precision) for s in constants}
        self.printer = p
        self.lines = []

    def expr(self, e):
        return self.printer.doprint(fold(e))

    def assign(self, st, ind):
        self.lines.append(f"{ind}{st.target} = {self.expr(st.expr)}")

    def call(self, st, ind):
        targets = ", ".join(map(str, st.targets)) + ("," if len(st.targets) == 1 else "")
        args = ", ".join(self.expr(a) for a in st.args)
        self.lines.append(f"{ind}{targets} = {self.impl_name(st.kernel)}({args})")

    def select(self, st, ind):
        (self._select_array if self.kind.startswith("array") else self._select_scalar)(st, ind)

    def _select_scalar(self, st, ind):
        for i, arm in enumerate(st.arms):
            last = i == len(st.arms) - 1
            head = "else:" if last else f"{'if' if i == 0 else 'elif'} {self.expr(arm.cond)}:"
            self.lines.append(f"{ind}{head}" + (f"  # {arm.label}" if arm.label else ""))
            self.statements(arm.body, ind + "    ")
            for t, v in zip(st.targets, arm.values):
                self.lines.append(f"{ind}    {t} = {self.expr(v)}")

    def _select_array(self, st, ind):
        conds = ", ".join(self.expr(a.cond) for a in st.arms[:-1])
        labels = " | ".join(a.label or "-" for a in st.arms)
        self.lines.append(f"{ind}# {', '.join(map(str, st.targets))}: {labels}")
        self.lines.append(f"{ind}_arm = _arms({conds},)")
        for t in st.targets:
            self.lines.append(f"{ind}{t} = np.empty_like({self.ref})")
        for i, arm in enumerate(st.arms):
            local = {a.target for a in arm.body}
            used = set().union(*(sp.sympify(e).free_symbols for e in
                                 [*(a.expr for a in arm.body), *arm.values]))
            outer = sorted(used - local - set(self.printer.constants), key=str)
            ren = {s: sp.Symbol(f"{s}{GATHERED}", real=True) for s in outer}
            self.lines.append(f"{ind}_m = _arm[{i}]" + (f"  # {arm.label}" if arm.label else ""))
            self.lines.append(f"{ind}if _m is not None:")
            for s in outer:
                self.lines.append(f"{ind}    {ren[s]} = {s}[_m]")
            body = [Assign(a.target, sp.sympify(a.expr).xreplace(ren)) for a in arm.body]
            self.statements(body, ind + "    ")
            for t, v in zip(st.targets, arm.values):
                self.lines.append(f"{ind}    {t}[_m] = {self.expr(sp.sympify(v).xreplace(ren))}")

    def outputs(self, outputs, ind):
        vals = []
        for exprs in outputs.values():
            for e in exprs:
                s = self.expr(e)
                if self.kind.startswith("array") and not sp.sympify(e).free_symbols:
                    s = f"np.full_like({self.ref}, {s})"
                vals.append(s)
        return vals


def _function(kernel, program, kind, suffix, impl_name, consts):
    args = [str(s) for s in kernel.input_symbols()]
    body = _Body(kernel, kind, impl_name, args[0], consts, program.precision, program.constants)
    _, outs = body.walk(program, "    ")
    names = {str(s) for s in kernel.bound_symbols()}
    if any(n.endswith(GATHERED) for n in names):
        raise ValueError(f"{kernel.name}: a symbol name ends in {GATHERED!r}")
    ret = f"    return ({', '.join(outs)},)"
    if len(ret) > 100:
        ret = "\n".join(["    return (", *(f"        {o}," for o in outs), "    )"])
    lines = [f"def _{kernel.name}_{suffix}({', '.join(args)}):", *body.lines, ret]
    return "\n".join(lines)


IMPLEMENTATIONS = (("f64", "array", "f64"), ("f32", "array32", "f32"), ("py", "scalar", "f64"),
                   ("py32", "scalar32", "f32"))


def _implementations(registry, consts, lowered):
    """name -> source blocks (a definition or an alias each) of _NAME_f64,
    _NAME_f32, _NAME_py, _NAME_py32; the float32 literals go into `consts`."""
    resolved = {}                      # (name, suffix) -> suffix of the defined function
    out = {}
    for k in registry:
        blocks = []
        texts = {}
        for suffix, kind, prec in IMPLEMENTATIONS:
            prog = lowered[(k.name, prec)]
            impl = lambda callee, s=suffix: f"_{callee}_{resolved[(callee, s)]}"
            text = _function(k, prog, kind, "@", impl, consts)
            if kind == "scalar32":
                check_float32_source(k.name, text)
            alias = next((s for s, t in texts.items() if t == text), None)
            texts[suffix] = text
            if alias is not None:
                resolved[(k.name, suffix)] = resolved[(k.name, alias)]
                blocks.append(f"_{k.name}_{suffix} = _{k.name}_{resolved[(k.name, alias)]}")
            else:
                resolved[(k.name, suffix)] = suffix
                blocks.append(text.replace("_@(", f"_{suffix}(", 1))
        out[k.name] = blocks
    return out


# ---------------------------------------------------------------- domain checks
def _domain(k):
    """(domain text, nonzero, unit, rotation input indices), from the typed Domain."""
    index = lambda names: [i for i, a in enumerate(k.inputs) if a.name in names]
    return (k.domain.text, index(k.domain.nonzero_names), index(k.domain.unit_names),
            index(k.domain.rotation_names))


# ---------------------------------------------------------------- docstrings
_shape_text = _RT._shape_text     # the runtime's, for the same texts in docs and errors


def _fill(text, indent=""):
    return textwrap.fill(text, width=84, initial_indent=indent, subsequent_indent=indent,
                         break_long_words=False, break_on_hyphens=False)


def _docstring(k, domain, nonzero, unit, rotation):
    d = describe(k, "f64")
    ins = [(f"{a.name} : array_like, shape {_shape_text(a.shape)}", a.doc) for a in d.inputs]
    for i in unit:
        x = k.inputs[i].name
        ins.append(("tol : float, optional", f"largest accepted ||{x}| - 1|, 0 <= tol < 1 (default "
                    f"{UNIT_TOL:g}); an accepted {x} is used as {x} / |{x}|."))
    for i in rotation:
        x = k.inputs[i].name
        ins.append(("tol : float, optional", f"largest accepted ||{x}^T {x} - I||_F, 0 <= tol < 1 "
                    f"(default {F64_TOL:g} for float64, {F32_TOL:g} for float32 inputs); an "
                    f"accepted {x} is used as it is (dcm_orthonormalize gives the nearest rotation)."))
    outs = [(f"{a.name} : ndarray, shape {_shape_text(a.shape)}", a.doc) for a in d.outputs]
    bad = ["wrong trailing shape, leading shapes that do not broadcast, non-finite values"
           " (naming the first bad row)"]
    if unit or rotation:
        bad.append("tol not in [0, 1)")
    bad += [f"zero {k.inputs[i].name} (all entries 0)" for i in nonzero]
    bad += [f"{k.inputs[i].name} not of unit norm (||{k.inputs[i].name}| - 1| > tol)" for i in unit]
    bad += [f"{k.inputs[i].name} not a rotation (det {k.inputs[i].name} <= 0 or "
            f"||{k.inputs[i].name}^T {k.inputs[i].name} - I|| > tol)" for i in rotation]
    raises = [("TypeError", "an input is not real-valued numeric, or a masked array"
                            + ("; tol is not a real number." if unit or rotation else ".")),
              ("ValueError", "; ".join(bad) + ".")]
    if nonzero or unit or rotation:
        what = ([f"{k.inputs[i].name} != 0" for i in nonzero] + [f"||{k.inputs[i].name}| - 1| <= tol, then normalised" for i in unit]
                + [f"{k.inputs[i].name} a rotation, to tol" for i in rotation])
        domain += f" ({', '.join(what)} checked)"
    elif not domain.startswith("all"):
        domain += " (assumed, not checked)"
    section = lambda title, items: [title, "-" * len(title)] + [
        ln for head, body in items for ln in (head, _fill(body, "    "))]
    text = "\n".join([
        _fill(d.brief), "",
        _fill(f"Convention: {d.convention}."),
        _fill(f"Domain: {domain}."),
        _fill(f"Seed equation: {d.seed_eq}."),
        "",
        "Batched over leading dimensions (broadcast between inputs), C-contiguous",
        "results; float32 inputs give float32 results (float32 arithmetic and switch",
        "points, batched or single, as C _f32), any other input float64.", "",
        *section("Parameters", ins), "",
        *section("Returns", outs), "",
        *section("Raises", raises),
    ])
    text = text.replace("\\", "\\\\").replace('"""', '\\"\\"\\"')
    return "\n".join(("    " + ln).rstrip() if ln else "" for ln in text.splitlines())


# ---------------------------------------------------------------- switch points
def const_name(symbol, precision):
    """The module constant of a threshold: THR_rotvec_small -> _ROTVEC_SMALL_F64."""
    return f"_{constant_base(symbol)}_{precision.upper()}"


def switch_point_lines(registry, lowered):
    """Module constants of every threshold, each after its one-line origin:
    float64 as a Python float, float32 as np.float32 (exact: checked)."""
    lines = []
    for c64, c32 in zip(constants(registry, lowered, "f64"), constants(registry, lowered, "f32")):
        f32 = str(np.float32(c32.value))
        if np.float32(float(f32)) != np.float32(c32.value):
            raise AssertionError(f"{c32.symbol}: {f32} does not round back to float32 {c32.value!r}")
        origin = c64.origin if c64.origin == c32.origin else f"{c64.origin}; {c32.origin}"
        lines += [*comment_lines(origin, "# "), f"{const_name(c64.symbol, 'f64')} = {c64.value!r}",
                  f"{const_name(c32.symbol, 'f32')} = _f32({f32})"]
    return lines


# ---------------------------------------------------------------- emit
def render(registry, lowered=None, package="attitude", package_conventions=PACKAGE_CONVENTIONS):
    """-> {"__init__.py": source, "_numpy.py": source, "_orthonormalize.py": source, "_coning.py": source}
    (no _coning.py / _orthonormalize.py when the registry has no coning / orthonormalize kernels)."""
    consts = {}
    lowered = lowered or lower_all(registry)
    impls = _implementations(registry, consts, lowered)
    kernels = []
    for k in registry:
        domain, nonzero, unit, rotation = _domain(k)
        kernels.append({
            "name": k.name,
            "args": [a.name for a in k.inputs],
            "tol": bool(rotation or unit),
            "inputs": repr(tuple((a.name, tuple(a.shape)) for a in k.inputs)),
            "outputs": repr(tuple((a.name, tuple(a.shape)) for a in k.outputs)),
            "nonzero": repr(tuple(nonzero)),
            "unit": repr(tuple(unit)),
            "rotation": repr(tuple(rotation)),
            "impls": impls[k.name],
            "doc": _docstring(k, domain, nonzero, unit, rotation),
        })
    conventions = sorted({k.convention for k in registry})
    names = sorted(k.name for k in registry)
    coning_ns = sorted(int(m[1]) for n in names if (m := re.fullmatch(r"coning_rotvec_n(\d+)", n)))
    runtime_only = [n for n in RUNTIME_ONLY if n != "coning_rotvec" or coning_ns]
    ctx = {"kernels": kernels, "names": names, "all_names": sorted(names + runtime_only),
           "package": package, "package_conventions": list(package_conventions),
           "conventions": conventions,
           "f64_tol": repr(F64_TOL), "f32_tol": repr(F32_TOL), "unit_tol": repr(UNIT_TOL),
           "f32_consts": sorted(consts.items(), key=lambda kv: kv[1]), "runtime": runtime(RUNTIME),
           "switch_points": switch_point_lines(registry, lowered),
           "coning_ns": coning_ns}
    files = {"__init__.py": render_template("python/init.py.j2", **ctx),
             "_numpy.py": render_template("python/numpy_module.py.j2", **ctx)}
    if "dcm_orthonormalize" in names:
        files["_orthonormalize.py"] = render_template("python/orthonormalize.py.j2", **ctx)
    if coning_ns:
        files["_coning.py"] = render_template("python/coning.py.j2", **ctx)
    return files


def emit(registry, out_dir, lowered=None, package="attitude", package_conventions=PACKAGE_CONVENTIONS):
    pkg = Path(out_dir) / "python" / package
    pkg.mkdir(parents=True, exist_ok=True)
    files = render(registry, lowered, package, package_conventions)
    for name, text in files.items():
        (pkg / name).write_text(text)
    src = files["_numpy.py"]
    return {"files": [f"python/{package}/{n}" for n in files], "functions": len(registry.names()),
            "lines": src.count("\n"), "aliases": len(re.findall(r"^_\w+ = _\w+$", src, re.M))}
