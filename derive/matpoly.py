"""Polynomials in one matrix, for derivations that display what they compute.

`decompose` finds the coordinates of a computed matrix over a basis (modulo
side conditions such as |k| = 1) by solving the linear equations its entries
give; nothing is assumed about the answer.  Expressions in powers of a single
matrix W commute, so they are handled as polynomials in a commuting stand-in
symbol w: `as_matrix` renders one as a SymPy matrix expression in W (what the
docs display) and `at` evaluates it at an explicit matrix (what is proven).
"""
import sympy as sp

from .proof import DerivationError


def reduce_mod(e, constraints=(), gens=()):
    """Normal form of the polynomial e in gens modulo the constraints (grevlex)."""
    e = sp.expand(e)
    if not constraints:
        return e
    return sp.reduced(e, list(constraints), *gens, order="grevlex")[1]


def decompose(M, basis, constraints=(), gens=()):
    """The unique coefficients c, free of gens, with M = sum c_i basis_i modulo
    the constraints; DerivationError if there is none or it is not unique."""
    cs = sp.symbols(f"c0:{len(basis)}", cls=sp.Dummy)
    diff = M - sum((c * B for c, B in zip(cs, basis)), sp.zeros(*M.shape))
    eqs = [co for e in diff for co in sp.Poly(reduce_mod(e, constraints, gens), *gens).coeffs()]
    sol = sp.solve(eqs, cs, dict=True)
    if len(sol) != 1 or set(sol[0]) != set(cs):
        raise DerivationError(f"no unique decomposition over the basis: {sol}")
    return [sol[0][c] for c in cs]


def coefficients(e, w):
    """{power: coefficient} of the polynomial e in w, each coefficient as one fraction."""
    terms = sp.collect(sp.expand(e), w, evaluate=False)
    out = {}
    for mono, c in terms.items():
        n = sp.degree(mono, w) if mono != 1 else 0
        out[n] = sp.together(out.get(n, 0) + c)
    return dict(sorted(out.items()))


def as_matrix(e, w, W):
    """The polynomial e in w as the matrix expression sum_j c_j W^j (W^0 = I)."""
    n = W.shape[0]
    powers = {0: sp.Identity(n), 1: W}
    return sp.MatAdd(*[c * powers.get(j, W**j) for j, c in coefficients(e, w).items() if c != 0])


def at(e, w, M):
    """The polynomial e in w evaluated at the explicit square matrix M."""
    out = sp.zeros(*M.shape)
    for j, c in coefficients(e, w).items():
        out += c * M**j
    return out
