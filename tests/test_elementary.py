"""att__atan2_f64 / _f32, the atan2 of the generated C (templates/c/elementary.c.j2):
error in ulps against mpmath over the whole range (subnormal results included),
every special value of C99 F.9.1.4 bit for bit, and the constants reproduced
by tools/fit_atan2.py."""
import ctypes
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
BOUND_ULP = 0.67          # stated in the function's comment (measured 0.661 / 0.656 on 2e6 pairs)

HARNESS = """#include <stddef.h>
#include "attitude_{p}.c"
void t_atan2(const {t} *y, const {t} *x, {t} *out, size_t n)
{{
    for (size_t i = 0; i < n; i++) out[i] = att__atan2_{p}(y[i], x[i]);
}}
"""


@pytest.fixture(scope="module", params=["f64", "f32"])
def atan2(request, tmp_path_factory):
    """(vectorised call of att__atan2_PREC, precision), built with the library's strict flags."""
    p = request.param
    out = tmp_path_factory.mktemp(f"atan2_{p}")
    src = out / "harness.c"
    src.write_text(HARNESS.format(p=p, t="double" if p == "f64" else "float"))
    lib = out / "libt.so"
    subprocess.run([*find_compiler(), *CFLAGS, "-I", str(C_DIR), "-o", str(lib), str(src), "-lm"], check=True)
    fn = ctypes.CDLL(str(lib)).t_atan2
    ptr = ctypes.POINTER(CT[p])
    fn.argtypes = [ptr, ptr, ptr, ctypes.c_size_t]

    def call(y, x):
        y, x = np.ascontiguousarray(y, DT[p]), np.ascontiguousarray(x, DT[p])
        r = np.empty_like(y)
        fn(*(a.ctypes.data_as(ptr) for a in (y, x, r)), y.size)
        return r
    return call, p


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


def test_atan2_of_the_library_not_libm():
    """Every atan2 the kernels call is ours (libm-independent, vectorises)."""
    for p in ("f64", "f32"):
        text = re.sub(r"/\*.*?\*/", "", (C_DIR / f"attitude_{p}.c").read_text(), flags=re.S)
        assert text.count(f"att__atan2_{p}(") > 100
        assert "atan2(" not in text.replace(f"att__atan2_{p}(", "") and "atan2f(" not in text


def test_constants_are_those_fitted_by_the_tool():
    spec = importlib.util.spec_from_file_location("fit_atan2", ROOT / "tools" / "fit_atan2.py")
    fit = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fit)
    constants = fit.constants()
    for p in ("f64", "f32"):
        body = (C_DIR / f"attitude_{p}.c").read_text().split(f"att__atan2_{p}(", 1)[1]
        for name, (literal, _) in constants.items():
            if name.endswith(p[1:]):
                assert literal.lstrip("-") in body, f"{name} = {literal} not in att__atan2_{p}"
