"""Stage 'check' of python -m derive: what was just emitted, before anything is
installed, must agree with the 40-digit mpmath interpretation of the registry
at random points of each function's domain:

* the NumPy package (imported from the staging tree, no byte-code written),
  plus an independent construction (quaternion sandwich product);
* the C: every generated/c/*.c compiled with strict flags (derive/cbuild.py)
  into a shared library, each att_NAME_f64 and att_NAME_f32 called through
  ctypes (f32 against the reference at the float32-rounded inputs and the
  float switch points);
* the CasADi module and every saved Function it loads (function(name)).
Fails naming the target and function."""
import importlib
import sys
import tempfile

import numpy as np

from . import jacobian_metrics as JM
from . import kinds, sourceload
from .cbuild import CFunction, compile_shared
from .evaluate import Interpreter
from .proof import DerivationError

TOL_EPS = 64        # generous: this is a smoke check; the tests state tight bounds
N_POINTS = 3
EPS = {"f64": np.finfo(np.float64).eps, "f32": float(np.finfo(np.float32).eps)}
PKG = "_attitude_selfcheck"


def load_package(gen_dir):
    """Import gen_dir/python/attitude as a fresh, uniquely named module."""
    for name in [m for m in sys.modules if m == PKG or m.startswith(PKG + ".")]:
        del sys.modules[name]
    return sourceload.load_package(gen_dir / "python" / "attitude" / "__init__.py", PKG)


def _reference(registry, rng):
    """{name: [(inputs f64, ref f64, inputs f32, ref f32), ...]}"""
    ref = {p: Interpreter(registry, p, dps=40) for p in EPS}
    out = {}
    for k in registry:
        rows = []
        for _ in range(N_POINTS):
            x64 = [kinds.sample(k, a, rng) for a in k.inputs]
            x32 = [np.float32(x) if np.ndim(x) == 0 else np.asarray(x, np.float32) for x in x64]
            rows.append((x64, _run(ref["f64"], k, x64), x32, _run(ref["f32"], k, x32)))
        out[k.name] = rows
    return out


def _run(interp, k, xs):
    flat = [np.ravel(x).astype(float) if np.ndim(x) else float(x) for x in xs]
    res = interp.run(k.name, *flat)
    return np.array([float(v) for a in k.outputs for v in res[a.name]])


def _scale(registry, k, exp):
    """Per entry: max(1, |exp|); a Jacobian's entries relative to the largest of
    their block, the rows of one output of the differentiated function (the
    Kind.JACOBIAN metric of derive/jacobian_metrics.py: an entry that cancels
    block-sized terms carries the block's rounding; the error is then divided by
    the primal's conditioning, JM.judged)."""
    if not k.jacobian_of:
        return np.maximum(1.0, np.abs(exp))
    m, n = k.outputs[0].shape
    base = registry[k.jacobian_of[0]].outputs if k.jacobian_of[0] in registry else []
    sizes = [a.size for a in base] if sum(a.size for a in base) == m else [m]   # (a subset without the base)
    scale, r0 = np.empty_like(exp), 0
    for size in sizes:
        block = slice(r0 * n, (r0 + size) * n)
        scale[block] = np.max(np.abs(exp[block])) or 1.0
        r0 += size
    return scale


def _compare(target, k, xs, got, exp, precision, worst, registry):
    name = k.name
    got = np.ravel(np.asarray(got, dtype=float))
    err = float(np.max(np.abs(got - exp) / _scale(registry, k, exp)) / EPS[precision]) \
        if got.shape == exp.shape else np.inf
    if k.jacobian_of and np.isfinite(err):      # in the units of the primal's conditioning
        err = JM.judged(k.jacobian_of[0], err, xs)
    worst[(target, name)] = max(worst.get((target, name), 0.0), err)
    if not np.all(np.isfinite(got)) or not err <= TOL_EPS:
        raise DerivationError(f"check {target} '{name}' at {[np.asarray(x).tolist() for x in xs]}: "
                              f"got {got.tolist()}, mpmath {exp.tolist()} ({err:.1f} eps > {TOL_EPS})")


def _quiet(check):
    """Run a check without writing byte-code (also for lazy imports while it runs)."""
    def run(*a):
        with sourceload.no_bytecode():
            return check(*a)
    run.__name__, run.__doc__ = check.__name__, check.__doc__
    return run


@_quiet
def check_numpy(registry, gen_dir, points, worst):
    pkg = load_package(gen_dir)
    for k in registry:
        for x64, r64, _, _ in points[k.name]:
            _compare("NumPy", k, x64, getattr(pkg, k.name)(*x64), r64, "f64", worst, registry)
    rng = np.random.default_rng(7)
    q, v = kinds.random_quats(1, 7)[0], rng.normal(size=3)       # independent: R(q) v = q (x) v (x) q*
    qv = pkg.quat_multiply(pkg.quat_multiply(q, np.r_[0.0, v]), pkg.quat_conjugate(q))[1:]
    if not np.allclose(pkg.quat_to_dcm(q) @ v, qv, atol=1e-14) or not np.allclose(pkg.quat_rotate(q, v), qv, atol=1e-14):
        raise DerivationError("check NumPy 'quat_to_dcm(q) v = q (x) v (x) q*' failed")


@_quiet
def check_c(registry, gen_dir, points, worst):
    import ctypes
    with tempfile.TemporaryDirectory(prefix="derive-cc-") as tmp:
        lib = ctypes.CDLL(str(compile_shared(gen_dir, tmp)))
        for k in registry:
            fns = {p: CFunction(lib, k, p) for p in EPS}
            for x64, r64, x32, r32 in points[k.name]:
                for p, xs, ref in (("f64", x64, r64), ("f32", x32, r32)):
                    out = fns[p](*xs)
                    _compare(f"C {p}", k, xs, np.concatenate([out[a.name] for a in k.outputs]), ref, p, worst,
                             registry)


@_quiet
def check_casadi(registry, gen_dir, points, worst):
    import casadi as ca
    load_package(gen_dir)
    mod = importlib.import_module(PKG + ".casadi")
    for k in registry:
        saved = mod.function(k.name)
        for x64, r64, _, _ in points[k.name]:
            res = saved(*[ca.DM(np.asarray(x, dtype=float)) for x in x64])
            res = res if isinstance(res, (list, tuple)) else [res]
            _compare("CasADi saved Function", k, x64, np.concatenate([np.asarray(r).ravel() for r in res]),
                     r64, "f64", worst, registry)
            _compare("CasADi", k, x64, np.asarray(getattr(mod, k.name)(*x64)), r64, "f64", worst, registry)


def _points(registry):
    return _reference(registry, np.random.default_rng(20261212))


def _unload():
    for name in [m for m in sys.modules if m == PKG or m.startswith(PKG + ".")]:
        del sys.modules[name]


def run(registry, gen_dir, stage=lambda name, fn, *a: fn(*a), written=lambda: None):
    """Every target against the mpmath reference; `written()` returns once the NumPy
    package and the CasADi module are in gen_dir (derive/__main__.py emits them beside
    the C check)."""
    points = stage("check ref", _points, registry)
    worst = {}
    try:
        stage("check C", check_c, registry, gen_dir, points, worst)
        written()
        for name, fn in (("check NumPy", check_numpy), ("check CasADi", check_casadi)):
            stage(name, fn, registry, gen_dir, points, worst)
    finally:
        _unload()
    print(f"[derive] check: {len({f for _, f in worst})} functions x {len({t for t, _ in worst})} targets vs mpmath, "
          f"worst {worst_text(worst)}")
    return worst


def worst_text(worst):
    """'X eps (NAME: every target at that error)', so a tie names them all."""
    top = max(worst.values())
    names = sorted({f for (t, f), v in worst.items() if v == top})
    return f"{top:.1f} eps (" + "; ".join(
        f"{f}: {', '.join(t for (t, g), v in worst.items() if g == f and v == top)}" for f in names) + ")"
