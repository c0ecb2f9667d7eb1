"""The nearest rotation in the Frobenius norm (issue 12 item 4, dcm_orthonormalize):
the orthogonal polar factor Q of R = Q H by Newton's iteration
X <- (X + X^-T) / 2 from X0 = sqrt(3) R / ||R||_F, a fixed number of steps.

Derived and proven here:
* X^-T = cof(X) / det X, cof from SymPy's adjugate: X^T cof(X) = det(X) I;
* the step commutes with rotations: cof(A B) = cof(A) cof(B), cof(R(q)) = R(q)
  for |q| = 1; so for X = U S V^T (SVD, U, V rotations when det X > 0) it acts
  on each singular value alone, s <- n(s) = (s + 1/s) / 2, and Q = U V^T is its
  fixed point; the error e = s - 1 maps to e^2 / (2 (1 + e)) (quadratic);
* the step count: X0 has singular values of RMS 1; with sigma_max / sigma_min
  <= KAPPA they lie in [s_lo, s_hi] (the extremes (s, K s, K s) and (K s, s, s));
  n is decreasing below 1 and increasing above, so n^N - 1 is largest at the
  ends: N is the smallest count with n^N(s) - 1 <= 2^-60 there (mpmath).
det R <= 0 has no nearby rotation: NaN (C, CasADi); the NumPy wrapper raises.
"""
from types import SimpleNamespace

import mpmath
import sympy as sp

from .proof import LEDGER as L, DerivationError, prove
from .so3 import vec

KAPPA = 10          # documented convergence region: condition number of R at most this
TARGET = mpmath.mpf(2) ** -60


def cofactor(X):
    """cof(X) = adj(X)^T (SymPy's adjugate): X^-T = cof(X) / det X."""
    return X.adjugate().T


def _mat(name):
    return sp.Matrix(3, 3, sp.symbols(f"{name}0:9", real=True))


def prove_step(R_hom):
    X, A, B = _mat("x"), _mat("a"), _mat("b")
    prove("X^T cof(X) = det(X) I", (X.T * cofactor(X)).applyfunc(sp.expand), X.det() * sp.eye(3))
    prove("cof(A B) = cof(A) cof(B)", cofactor(A * B).applyfunc(sp.expand), (cofactor(A) * cofactor(B)).applyfunc(sp.expand))
    q = vec("q", 4)
    Rq = R_hom.subs(dict(zip(sp.symbols("q0:4", real=True), q)), simultaneous=True)
    prove("cof(R(q)) = |q|^2 R(q) (R(q) homogeneous: a rotation for |q| = 1)", cofactor(Rq).applyfunc(sp.expand),
          (q.dot(q) * Rq).applyfunc(sp.expand))
    s = sp.symbols("s0:3", positive=True)
    S = sp.diag(*s)
    step = (S + cofactor(S) / S.det()) / 2
    prove("step of diag(s) = diag((s + 1/s) / 2)", step, sp.diag(*[(x + 1 / x) / 2 for x in s]))
    e = sp.Symbol("e", positive=True)
    prove("(1 + e + 1/(1 + e))/2 - 1 = e^2 / (2 (1 + e))", (1 + e + 1 / (1 + e)) / 2 - 1, e**2 / (2 * (1 + e)))


def step_count(kappa=KAPPA):
    """Smallest N with n^N(s) - 1 <= 2^-60 at both ends of the singular-value range."""
    with mpmath.workdps(60):
        k = mpmath.mpf(kappa)
        lo, hi = mpmath.sqrt(3 / (1 + 2 * k**2)), k * mpmath.sqrt(3 / (k**2 + 2))
        ends = [lo, hi]
        for n in range(1, 40):
            ends = [(x + 1 / x) / 2 for x in ends]
            if max(ends) - 1 <= TARGET:
                return n, float(lo), float(hi)
    raise DerivationError("Newton polar iteration: no step count found")


def derive(R_hom):
    L.section("Nearest rotation: the polar factor by Newton's iteration (issue 12)",
              "$X_{k+1} = (X_k + X_k^{-T})/2$ from $X_0 = \\sqrt3 R/\\|R\\|_F$, "
              "$X^{-T} = \\operatorname{cof}(X)/\\det X$.")
    prove_step(R_hom)
    n, lo, hi = step_count()
    L.step("-", f"Proven: $X^T\\operatorname{{cof}}X = \\det X\\,I$, $\\operatorname{{cof}}(AB) = "
                f"\\operatorname{{cof}}A\\operatorname{{cof}}B$, $\\operatorname{{cof}}R(q) = R(q)$ for $|q| = 1$: the "
                f"step maps each singular value $s \\mapsto (s + 1/s)/2$, error $e \\mapsto e^2/(2(1+e))$. For "
                f"$\\sigma_{{max}}/\\sigma_{{min}} \\le {KAPPA}$ the singular values of $X_0$ lie in [{lo:.4g}, {hi:.4g}]; "
                f"{n} steps bring both ends within $2^{{-60}}$ of 1 (mpmath)")
    return SimpleNamespace(steps=n, kappa=KAPPA, lo=lo, hi=hi)
