"""Taylor switch points (issue 9 item 5): the truncation error below each switch
is at most half an ulp of the value (mpmath), and the evaluation form above it
is free of cancellation with the tabulated rounding bound; both measured in
floating point (NumPy for each coefficient, the compiled C for rotvec_to_quat)
against mpmath."""
import ctypes
from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp

from derive import cbuild, rounding, series
from derive.series import ALL, COSC, HALF_COS, t, u

DTYPE = {"f64": np.float64, "f32": np.float32}
ROOT = Path(__file__).resolve().parents[1]


def _errors_ulp(coef, expr, xs, prec):
    """|fl(expr)(x) - f(x)| / ulp(f(x)) with expr evaluated by NumPy in `prec`."""
    fn = sp.lambdify(u, expr, "numpy")
    out = []
    for x in xs:
        arg = np.array([x], dtype=DTYPE[prec])     # arrays keep float32 under NumPy 1 and 2 casting
        got = fn(arg)
        assert got.dtype == DTYPE[prec]
        got, exact = got[0], coef.value(float(arg[0]))
        out.append(abs(mpmath.mpf(float(got)) - exact) / rounding.ulp(exact, prec))
    return np.array([float(e) for e in out])


def _below(coef, prec, n=400):
    u_s = coef.thresholds[prec]
    return np.random.default_rng(1).uniform(0.8 * u_s, u_s, n)


def _above(coef, prec, n=400):
    u_s = coef.thresholds[prec]
    return np.random.default_rng(2).uniform(u_s, 1.25 * u_s, n)


@pytest.mark.parametrize("coef", ALL, ids=lambda c: c.name)
@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_truncation_at_switch_is_half_an_ulp_of_the_value(coef, prec):
    """Regression: the old criterion (2^-p |f(0)|, the binade above) gave about
    one ulp of the value here; at twice the switch the bound no longer holds."""
    u_s = coef.thresholds[prec]
    for x in (u_s, u_s / 3):
        assert coef.truncation_error(x) <= rounding.half_ulp(coef.value(x), prec)
    assert coef.truncation_error(2 * u_s) > rounding.half_ulp(coef.value(2 * u_s), prec)
    assert coef.bounds(prec).truncation <= 0.5


@pytest.mark.parametrize("coef", ALL, ids=lambda c: c.name)
@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_measured_errors_within_the_derived_bounds(coef, prec):
    b = coef.bounds(prec)
    below = _errors_ulp(coef, coef.poly(u), _below(coef, prec), prec)
    above = _errors_ulp(coef, coef.closed_in(u), _above(coef, prec), prec)
    assert below.max() <= b.truncation + b.poly
    assert above.max() <= b.form
    assert b.amplification <= rounding.CANCELLATION_LIMIT


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_closed_one_minus_cos_cancels_and_is_not_used(prec):
    """(1 - cos t)/t^2 just above the switch: the measured error is of the size
    of the derived cancellation bound (f64: thousands of ulps), so the kernels'
    form is the proven-equal 2 sin^2(t/2)/t^2."""
    b = COSC.bounds(prec)
    closed = _errors_ulp(COSC, COSC.closed.subs(t, sp.sqrt(u)), _above(COSC, prec, 2000), prec)
    assert b.closed_amplification > rounding.CANCELLATION_LIMIT
    assert b.closed / 8 <= closed.max() <= b.closed
    if prec == "f64":
        assert closed.max() > 1000
    assert COSC.closed_in(u) != COSC.closed.subs(t, sp.sqrt(u))
    x = sp.Rational(3, 10)
    assert abs(float(sp.N(COSC.closed_in(u).subs(u, x) - COSC.closed.subs(t, sp.sqrt(x)), 30))) < 1e-25


def test_cancellation_prone_form_is_rejected():
    bad = series.safe_coefficient("(1-cos(t))/t^2 closed", (1 - sp.cos(t)) / t**2)
    ledger = type("L", (), {"step": lambda *a: None})()
    old = series.ALL
    try:
        series.ALL = (bad,)
        with pytest.raises(series.DerivationError, match="cancellation"):
            series.record(ledger, lambda *a, **k: True)
    finally:
        series.ALL = old


@pytest.fixture(scope="module")
def clib(tmp_path_factory):
    if cbuild.find_compiler() is None:
        pytest.skip("no C compiler (cc, gcc, clang or the ziglang wheel)")
    return ctypes.CDLL(str(cbuild.compile_shared(ROOT / "generated", tmp_path_factory.mktemp("series"))))


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_compiled_rotvec_to_quat_near_its_switch(clib, registry, prec):
    """w = cos(|phi|/2) of the compiled C: Taylor just below the kernel's switch
    within truncation + Horner bound, closed form just above within its bound."""
    kernel = registry["rotvec_to_quat"]
    thr = next(iter(kernel.thresholds.values()))[prec]
    assert thr == min(HALF_COS.thresholds[prec], series.HALF_SINC.thresholds[prec])
    fn = cbuild.CFunction(clib, kernel, prec)
    b = HALF_COS.bounds(prec)
    rng = np.random.default_rng(3)
    for lo, hi, bound in ((0.8 * thr, thr, b.truncation + b.poly), (thr, 1.25 * thr, b.form)):
        worst = 0.0
        for x in rng.uniform(lo, hi, 300):
            phi = np.array([np.sqrt(x), 0, 0], dtype=DTYPE[prec])
            w = fn(phi)["q"][0]
            exact = HALF_COS.value(mpmath.mpf(float(phi[0])) ** 2)
            worst = max(worst, float(abs(mpmath.mpf(float(w)) - exact) / rounding.ulp(exact, prec)))
        assert worst <= bound
