"""att__atan2, att__sin, att__cos (_f64 / _f32), the library's own elementary
functions in the generated C (templates/c/elementary.c.j2): error in ulps against
mpmath over the whole range (subnormal results, the reduction's worst cases),
special values bit for bit, libm's answer beyond the own range, and the
constants reproduced by tools/fit_elementary.py."""
import ctypes
import ctypes.util
import importlib.util
import math
import re
import subprocess
from pathlib import Path

import mpmath
import numpy as np
import pytest

from c_harness import C_DIR, CFLAGS, find_compiler

ROOT = Path(__file__).resolve().parents[1]
DT = {"f64": np.float64, "f32": np.float32}
CT = {"f64": ctypes.c_double, "f32": ctypes.c_float}
BOUND_ULP = 0.67          # atan2, stated in the function's comment (measured 0.661 / 0.656 on 2e6 pairs)
SINCOS_BOUND_ULP = 0.75   # sin, cos (measured 0.681 / 0.667 f64, 0.674 / 0.694 f32 on 4e4 angles)

HARNESS = """#include <stddef.h>
#include "attitude_{p}.c"
void t_atan2(const {t} *y, const {t} *x, {t} *out, size_t n)
{{
    for (size_t i = 0; i < n; i++) out[i] = att__atan2_{p}(y[i], x[i]);
}}
void t_sin(const {t} *x, {t} *out, size_t n) {{ for (size_t i = 0; i < n; i++) out[i] = att__sin_{p}(x[i]); }}
void t_cos(const {t} *x, {t} *out, size_t n) {{ for (size_t i = 0; i < n; i++) out[i] = att__cos_{p}(x[i]); }}
void t_core(const {t} *x, {t} *s, {t} *c, size_t n)
{{
    for (size_t i = 0; i < n; i++) att__sincos_core_{p}(x[i], &s[i], &c[i]);
}}
"""
LIMIT = {"f64": 2.0 ** 25, "f32": 4096.0}     # own range of sin / cos: |x| <= LIMIT


@pytest.fixture(scope="module", params=["f64", "f32"])
def harness(request, tmp_path_factory):
    """(library of the harness above, precision), built with the library's strict flags."""
    p = request.param
    out = tmp_path_factory.mktemp(f"elementary_{p}")
    src = out / "harness.c"
    src.write_text(HARNESS.format(p=p, t="double" if p == "f64" else "float"))
    lib = out / "libt.so"
    subprocess.run([*find_compiler(), *CFLAGS, "-I", str(C_DIR), "-o", str(lib), str(src), "-lm"], check=True)
    return ctypes.CDLL(str(lib)), p


def _vectorised(fn, p, n_in, n_out):
    ptr = ctypes.POINTER(CT[p])
    fn.argtypes = [ptr] * (n_in + n_out) + [ctypes.c_size_t]

    def call(*args):
        args = [np.ascontiguousarray(a, DT[p]) for a in args]
        outs = [np.empty_like(args[0]) for _ in range(n_out)]
        fn(*(a.ctypes.data_as(ptr) for a in args + outs), args[0].size)
        return outs[0] if n_out == 1 else outs
    return call


@pytest.fixture(scope="module")
def atan2(harness):
    lib, p = harness
    return _vectorised(lib.t_atan2, p, 2, 1), p


@pytest.fixture(scope="module")
def sincos(harness):
    """(sin, cos, core, precision) of the harness."""
    lib, p = harness
    return _vectorised(lib.t_sin, p, 1, 1), _vectorised(lib.t_cos, p, 1, 1), _vectorised(lib.t_core, p, 1, 2), p


def _ulp(v, dt):
    """ulp of the exact value v (mpf): 2^(exponent - p + 1), not below the subnormal spacing."""
    fi = np.finfo(dt)
    e = max(int(mpmath.floor(mpmath.log(abs(v), 2))), fi.minexp) if v != 0 else fi.minexp
    return mpmath.mpf(2) ** (e - fi.nmant)


def ulp_errors(y, x, r, dt):
    """|r - atan2(y, x)| / ulp(atan2(y, x)), exact atan2 at 200 bits (finite nonzero pairs)."""
    out = []
    with mpmath.workprec(200):
        for yi, xi, ri in zip(y.tolist(), x.tolist(), r.tolist()):
            exact = mpmath.atan2(mpmath.mpf(yi), mpmath.mpf(xi))
            out.append(float(abs(mpmath.mpf(ri) - exact) / _ulp(exact, dt)))
    return np.array(out)


def _pairs(p, n=3000, seed=1):
    """Finite pairs with y != 0: attitude-like, log-uniform ratios over the range, every
    exponent, subnormals, and ratios within a few ulps of the switches tan(pi/8) and 1."""
    dt, rng = DT[p], np.random.default_rng(seed)
    fi = np.finfo(dt)
    sign = lambda: rng.choice([-1.0, 1.0], n)                                   # noqa: E731
    lim = 100 if p == "f64" else 4
    ax = 10.0 ** rng.uniform(-lim, lim, n)
    sets = [(rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)),
            (ax * 10.0 ** rng.uniform(-30, 30, n) * sign(), ax * sign())]
    emin, emax = fi.minexp - fi.nmant, fi.maxexp - 1
    sets.append(tuple(np.ldexp(rng.uniform(1, 2, n), rng.integers(emin, emax + 1, n)) * sign() for _ in "yx"))
    sub = fi.smallest_subnormal * rng.integers(1, 2 ** fi.nmant, n)
    sets.append((sub * sign(), np.ldexp(rng.uniform(1, 2, n), rng.integers(emin, -fi.minexp // 2, n)) * sign()))
    sets.append((np.ldexp(rng.uniform(1, 2, n), rng.integers(emin, 0, n)) * sign(), sub * sign()))
    xs = 10.0 ** rng.uniform(-3, 3, n).astype(dt)
    for ratio in (math.tan(math.pi / 8), 1.0):
        ys = (xs * dt(ratio)).astype(dt)
        steps = rng.integers(-8, 9, n)
        ys = np.array([np.nextafter(v, dt(np.inf) if k > 0 else dt(0)) if k else v for v, k in zip(ys, steps)])
        sets.append((ys * sign(), xs * sign()))
    y, x = (np.concatenate([s[i] for s in sets]).astype(dt) for i in (0, 1))
    keep = (y != 0) & np.isfinite(y) & np.isfinite(x)
    return y[keep], x[keep]


def test_error_within_bound_over_the_whole_range(atan2):
    call, p = atan2
    y, x = _pairs(p)
    err = ulp_errors(y, x, call(y, x), DT[p])
    assert len(err) > 15000
    worst = int(np.argmax(err))
    assert err[worst] <= BOUND_ULP, f"{p}: {err[worst]:.3f} ulp at atan2({y[worst]!r}, {x[worst]!r})"
    assert np.mean(err) < 0.3                   # correctly rounded nearly everywhere (measured mean 0.25)


def test_subnormal_results_round_onto_the_grid(atan2):
    call, p = atan2
    dt = DT[p]
    tiny = np.finfo(dt).smallest_subnormal
    y = np.array([tiny, 3 * tiny, 1e-300 if p == "f64" else 1e-40, tiny], dt)
    x = np.array([1.0, 3.0, 1e10 if p == "f64" else 1.0, 0.5], dt)
    r = call(y, x)
    err = ulp_errors(y, x, r, dt)
    assert np.all(err <= 0.5), err                # exact ratio times ~1: the nearest subnormal
    assert r[0] == tiny and r[3] == 2 * tiny


def _special_cases(dt):
    """(y, x, expected) of C99 F.9.1.4, signed zeros and infinities."""
    pi, inf, fin = dt(math.pi), dt(np.inf), (dt(1.5), dt(np.finfo(dt).tiny), dt(np.finfo(dt).max))
    cases = []
    for s in (1, -1):
        z = dt(0.0) * s
        cases += [(z, dt(-0.0), s * pi), (z, dt(0.0), z)]
        cases += [(z, -v, s * pi) for v in fin] + [(z, v, z) for v in fin]
        cases += [(-v * s, z, dt(-s) * dt(math.pi / 2)) for v in fin]
        cases += [(s * v, -inf, s * pi) for v in fin] + [(s * v, inf, dt(0.0) * s) for v in fin]
        cases += [(s * inf, v, s * dt(math.pi / 2)) for v in (*fin, dt(0.0), -fin[0])]
        cases += [(s * inf, -inf, s * dt(3 * math.pi / 4)), (s * inf, inf, s * dt(math.pi / 4))]
    return cases


def test_c99_special_values_bit_for_bit(atan2):
    call, p = atan2
    dt = DT[p]
    cases = _special_cases(dt)
    y, x, want = (np.array([c[i] for c in cases], dt) for i in range(3))
    got = call(y, x)
    bad = [(a, b, w, g) for a, b, w, g in zip(y, x, want, got) if w.tobytes() != g.tobytes()]
    assert not bad, f"{p}: (y, x, expected, got) {bad[:5]}"
    nan, inf = dt(np.nan), dt(np.inf)
    assert np.all(np.isnan(call(np.array([nan, 1, nan, inf, 0], dt), np.array([1, nan, nan, nan, nan], dt))))


def test_kernels_call_the_library_own_functions_not_libm():
    """Every atan2, sin and cos the kernels call is ours (libm-independent, vectorises);
    libm's sin / cos only in the fallback of att__sin / att__cos."""
    for p in ("f64", "f32"):
        text = re.sub(r"/\*.*?\*/", "", (C_DIR / f"attitude_{p}.c").read_text(), flags=re.S)
        kernels = text[text.index("\nvoid att_"):]
        for name in ("atan2", "sin", "cos"):
            assert kernels.count(f"att__{name}_{p}(") > 100, name
            assert not re.search(rf"(?<!att__){name}f?\(", kernels.replace(f"att__{name}_{p}(", "")), name


def test_constants_are_those_fitted_by_the_tool():
    spec = importlib.util.spec_from_file_location("fit_elementary", ROOT / "tools" / "fit_elementary.py")
    fit = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fit)
    constants = fit.constants()
    for p in ("f64", "f32"):
        text = (C_DIR / f"attitude_{p}.c").read_text()
        body = text[text.index(f"att__atan2_{p}("):text.index("\nvoid att_")]
        for name, (literal, _) in constants.items():
            if name.endswith(p[1:]):
                assert literal.lstrip("-") in body, f"{name} = {literal} not in the elementary functions"


def _angles(p, n=4000, seed=2):
    """Angles of the own range: attitude-like, every magnitude from 2^-30 to the limit,
    and the reduction's hard cases: the nearest floats to multiples of pi/2 (and a few
    ulps off), x = 252.8982... the float in [pi/4, 4096] nearest one (|r| = 2^-27.8)."""
    dt, rng = DT[p], np.random.default_rng(seed)
    lim = LIMIT[p]
    sign = rng.choice([-1.0, 1.0], n)
    k = rng.integers(1, int(lim * 2 / math.pi), n)
    near = (k * (math.pi / 2)).astype(dt)
    near = np.array([np.nextafter(v, dt(np.inf)) if s > 0 else v for v, s in zip(near, rng.integers(-1, 2, n))], dt)
    small_k = np.arange(1, 200) * (math.pi / 2)
    parts = [rng.uniform(-4 * math.pi, 4 * math.pi, n), sign * 2.0 ** rng.uniform(-30, math.log2(lim), n),
             sign * near, small_k, -small_k, np.array([252.89820861816406, lim, -lim, math.pi / 4])]
    return np.concatenate([a.astype(dt) for a in parts])


def _ulp_errors_of(fn, x, r, dt):
    out = []
    with mpmath.workprec(260):
        for xi, ri in zip(x.tolist(), r.tolist()):
            exact = fn(mpmath.mpf(xi))
            out.append(float(abs(mpmath.mpf(ri) - exact) / _ulp(exact, dt)))
    return np.array(out)


@pytest.mark.parametrize("name", ["sin", "cos"])
def test_sin_cos_error_within_bound_over_the_own_range(sincos, name):
    sin, cos, _, p = sincos
    x = _angles(p)
    fn = {"sin": (sin, mpmath.sin), "cos": (cos, mpmath.cos)}[name]
    err = _ulp_errors_of(fn[1], x, fn[0](x), DT[p])
    worst = int(np.argmax(err))
    assert err[worst] <= SINCOS_BOUND_ULP, f"{name}_{p}: {err[worst]:.3f} ulp at x = {x[worst]!r}"
    assert np.mean(err) < 0.3


def _libm(p, name):
    libm = ctypes.CDLL(ctypes.util.find_library("m"))
    fn = getattr(libm, name + ("f" if p == "f32" else ""))
    fn.restype, fn.argtypes = CT[p], [CT[p]]
    return fn


def test_sin_cos_beyond_the_own_range_are_libms(sincos):
    sin, cos, core, p = sincos
    dt = DT[p]
    x = np.array([LIMIT[p] * 1.0001, -3e7 if p == "f32" else -1e10, 1e30, -1e38, np.finfo(dt).max], dt)
    for ours, name in ((sin, "sin"), (cos, "cos")):
        libm = _libm(p, name)
        assert [v.tobytes() for v in ours(x)] == [dt(libm(v)).tobytes() for v in x.tolist()], name
    s, c = core(x)
    assert np.all(np.isnan(s)) and np.all(np.isnan(c))      # the branch-free part: NaN, block recomputed


def test_sin_cos_specials_and_core_equal_library(sincos):
    sin, cos, core, p = sincos
    dt = DT[p]
    tiny = np.finfo(dt).smallest_subnormal
    x = np.array([0.0, -0.0, tiny, -tiny, 1e-20, -1e-20], dt)
    assert [v.tobytes() for v in sin(x)] == [v.tobytes() for v in x]          # sin x = x, signed zeros kept
    assert np.all(cos(x) == 1)
    special = np.array([np.inf, -np.inf, np.nan], dt)
    assert np.all(np.isnan(sin(special))) and np.all(np.isnan(cos(special)))
    y = _angles(p, n=2000, seed=5)
    s, c = core(y)
    assert s.tobytes() == sin(y).tobytes() and c.tobytes() == cos(y).tobytes()
