"""SO(3) Jacobians (issue 12 item 2), symbolic side: the derived Jr, Jl and
inverses against an independent 50-digit matrix series, the proofs failing for
a wrong Jacobian, the new Taylor coefficients (switch at half an ulp, term
counts minimal without cancellation), and the lowering fix the new kernels
needed (CSE temporaries of consecutive Lets in dependency order)."""
import mpmath
import numpy as np
import pytest
import sympy as sp

from derive import lower, rounding, series
from derive import so3_jacobians as SJ
from derive.proof import DerivationError
from derive.registry import Arg, Kernel, Kind, Domain, let


@pytest.fixture(autouse=True)
def _digits():
    """The mpmath references at 50 digits, locally (not mpmath's global precision at import)."""
    with mpmath.workdps(50):
        yield


def _skew(v):
    return mpmath.matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def series_jacobian(phi, sign, terms=80):
    """sum_n (sign [phi]x)^n / (n+1)!, summed term by term in mpmath."""
    P, acc, term = sign * _skew(phi), mpmath.eye(3), mpmath.eye(3)
    for n in range(1, terms):
        term = term * P / (n + 1)
        acc += term
    return acc


def _evaluate(mat, phi):
    th = mpmath.sqrt(sum(mpmath.mpf(x) ** 2 for x in phi))
    sub = {**dict(zip(SJ.phi, phi)), SJ.theta: th}
    f = sp.lambdify([*SJ.phi, SJ.theta], mat, "mpmath")
    return mpmath.matrix(f(*phi, th).tolist())


@pytest.fixture(scope="module")
def derived():
    return SJ.derive()


PHIS = [[0.3, -0.2, 0.5], [1.0, 2.0, -0.5], [-2.9, 0.4, 0.9], [1e-3, 2e-3, -1e-3]]


@pytest.mark.parametrize("phi", PHIS)
def test_derived_jacobians_equal_the_matrix_series(derived, phi):
    phi = [mpmath.mpf(x) for x in phi]
    for name, sign in (("Jr", -1), ("Jl", 1)):
        ref = series_jacobian(phi, sign)
        assert mpmath.mnorm(_evaluate(derived.__dict__[name][2], phi) - ref, 1) < mpmath.mpf(10) ** -40
        inv = _evaluate(derived.__dict__[name + "_inv"][2], phi)
        assert mpmath.mnorm(inv - mpmath.inverse(ref), 1) < mpmath.mpf(10) ** -40


def test_exp_first_order_proof_fails_for_the_left_jacobian(derived):
    """The first-order identity pins down Jr: Jl (the other side) must not pass."""
    with pytest.raises(DerivationError, match="exp"):
        SJ.prove_exp_first_order(derived.Jl[2])


def test_jacobian_coefficient_closed_forms(derived):
    th = sp.Symbol("theta", real=True)
    vals = {th: sp.Rational(7, 5)}
    for got, want in ((derived.Jr[0], -(1 - sp.cos(th)) / th**2), (derived.Jr[1], (th - sp.sin(th)) / th**3),
                      (derived.Jr_inv[1], 1 / th**2 - (1 + sp.cos(th)) / (2 * th * sp.sin(th)))):
        assert abs(sp.N((got - want).subs(vals), 40)) < 1e-35


@pytest.mark.parametrize("coef", SJ.COEFFICIENTS, ids=lambda c: c.name)
@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_switch_is_half_an_ulp_and_form_without_cancellation(coef, prec):
    u_s = coef.thresholds[prec]
    for x in (u_s, u_s / 3):
        assert coef.truncation_error(x) <= rounding.half_ulp(coef.value(x), prec)
    b = coef.bounds(prec)
    assert b.amplification <= rounding.CANCELLATION_LIMIT and b.truncation <= 0.5


@pytest.mark.parametrize("coef,n", [(SJ.TSINC3, SJ.N_TSINC3), (SJ.COTC, SJ.N_COTC)], ids=["tsinc3", "cotc"])
def test_term_counts_are_the_smallest_without_cancellation(coef, n):
    fewer = series.safe_coefficient(coef.name, coef.closed, form=coef.form, n_terms=n - 1)
    assert max(fewer.bounds(p).amplification for p in ("f64", "f32")) > rounding.CANCELLATION_LIMIT


def test_cot_series_switch_settles_below_the_first_omitted_term():
    """Regression: the series of (1 - (t/2)cot(t/2))/t^2 has a same-sign tail, so at
    the point where the first omitted term is half an ulp the truncation is more;
    switch_threshold used to raise a DerivationError here."""
    c = series.safe_coefficient("cotc 6", SJ.COTC.closed, n_terms=6)
    for p in ("f64", "f32"):
        assert c.truncation_error(c.thresholds[p]) <= rounding.half_ulp(c.value(c.thresholds[p]), p)


def test_consecutive_lets_lowered_in_dependency_order():
    """Regression: a CSE temporary over an earlier Let's target (here 1/m) was
    printed before that target was assigned."""
    a = Arg("a", (3,), Kind.VECTOR, "vector")
    x = a.symbols()
    st1, (m,) = let(["m"], [sum(sp.Abs(v) for v in x)])
    st2, s = let(["s0", "s1", "s2"], [v / m for v in x])
    k = Kernel(name="t", inputs=[a], outputs=[Arg("o", (3,), Kind.VECTOR)], steps=[st1, st2],
               results={"o": [v * 2 for v in s]}, doc="", seed_eq="-", domain=Domain.of("any", "a"))
    bound = set(x)
    for st in lower.lower(k, "f64").stmts:
        assert st.expr.free_symbols <= bound, st
        bound.add(st.target)
