"""Overflow- and underflow-safe kernels, and NaN for non-finite input.

A kernel whose result does not depend on the scale of its input x (q / |q|,
angles or rotation vector of q) squares x.  Squares overflow for
|x| > 2^(emax/2) and lose precision (subnormal) for |x| < 2^(emin/2); at
|x|^2 = 0 or inf a plausible but wrong answer comes out.  `rescale` puts
Cases in front of such a kernel, all on n2 = |x|^2 (a sum the kernel
computes anyway):

* LO <= n2 <= HI (the usual case: two comparisons): the quantities from x,
  as before;
* otherwise: the same quantities from u = x / m, m = sum |x_i| / 4 (then
  1 <= max|u_i| <= 4), or, if n2 < LO, m = 2^p sum |x_i| / 4 (normal even for
  subnormal x; max|u_i| ~ 2^-p, squares still normal): no square over- or
  underflows, no reciprocal overflows.  The downstream
  formulas are positively homogeneous of degree 0, so the result is
  unchanged; this is proven (`prove_rescaled`), not assumed.

The second arm is also where every non-finite or zero input goes (NaN fails
every comparison; inf and 0 are out of range), and there u is NaN: inf * 0,
0 * inf and NaN propagate, so the kernel returns NaN instead of an attitude,
with no extra branch on the usual path.  (m is a sum of fabs, not an fmax:
fabs inlines, fmax is a library call that would cost a stack frame on the
usual path too.)
"""
import sympy as sp

from . import euler as E
from .parallel import table
from .proof import LEDGER as L, prove
from .registry import Branch, Cases, let, threshold

# precision -> (significand bits p, emin, emax) of the IEEE binary format
FORMAT = {"f64": (53, -1022, 1023), "f32": (24, -126, 127)}


def square_range(precision):
    """[LO, HI] of |x|^2 on which the kernels run unscaled.
    HI = 2^(emax - 3): every square, product of two components and sum of up
    to 8 of them stays finite.  LO = 2^(emin + 2p): every term at least
    eps^2 |x|^2 (all a result of p bits depends on) is a normal number."""
    p, emin, emax = FORMAT[precision]
    return 2.0 ** (emin + 2 * p), 2.0 ** (emax - 3)


def largest_finite(precision):
    p, _, emax = FORMAT[precision]
    return (2.0 - 2.0 ** (1 - p)) * 2.0 ** emax


def one_ulp(precision):
    """2^(1-p): one ulp of 1, the relative spacing of the format."""
    return 2.0 ** (1 - FORMAT[precision][0])


SQ_LO = threshold("sq_lo", {p: square_range(p)[0] for p in FORMAT},
                  "smallest |x|^2 with every term >= eps^2 |x|^2 normal: 2^(emin + 2p) "
                  "(derive/scaling.py)")
SQ_HI = threshold("sq_hi", {p: square_range(p)[1] for p in FORMAT},
                  "largest |x|^2 with every square, product and sum of up to 8 finite: "
                  "2^(emax - 3) (derive/scaling.py)")
TINY = threshold("tiny_scale", {p: 2.0 ** FORMAT[p][0] for p in FORMAT},
                 "2^p: makes the scale sum |x_i| / 4 of a tiny (even subnormal) x normal "
                 "(derive/scaling.py)")
FINITE = threshold("finite", {p: largest_finite(p) for p in FORMAT},
                   "largest finite number of the format: |phi|^2 above it has overflowed "
                   "(derive/scaling.py)")
LO, HI, TINY_SCALE = SQ_LO.symbol, SQ_HI.symbol, TINY.symbol


def abs_scale(xs, factor=sp.Rational(1, 4)):
    """m = factor * sum |x_i|, each term scaled first (no overflow).  With
    factor 1/4: between max|x_i| / 4 and max|x_i| (n <= 4).  NaN if an x_i is
    NaN, inf if one is infinite, 0 only for x = 0."""
    assert len(xs) <= 4
    SCALE_FACTORS.add(frozenset(sp.Abs(x) for x in xs))
    return sum(factor * sp.Abs(x) for x in xs)


SCALE_FACTORS = table("scale factors", set())   # the |x_i| of every m made by abs_scale (derive/jacobian.py: constants)


def is_scale_factor(e):
    """e is c m (c > 0) for an m = abs_scale(xs, factor): positive multiples of
    the |x_i| of one scale factor (sympy distributes m / 2 over the sum)."""
    if not isinstance(e, sp.Add):
        return False
    found = set()
    for term in e.args:
        coeff, rest = term.as_coeff_Mul()
        absx = [f for f in sp.Mul.make_args(rest) if isinstance(f, sp.Abs)]
        others = [f for f in sp.Mul.make_args(rest) if not isinstance(f, sp.Abs)]
        if coeff <= 0 or len(absx) != 1 or not all(o.is_positive for o in others):
            return False
        found.add(absx[0])
    return frozenset(found) in SCALE_FACTORS


def rescale(targets, xs, raw, quantities, n2):
    """Two Cases on the condition LO <= n2 <= HI.  The first binds u = xs (in
    range), xs / (2^p m) (tiny: 2^p m is normal even for subnormal x, so the
    reciprocal is finite) or xs / m (huge, NaN, inf); the second binds
    `targets` to `raw` (= quantities(xs), already computed) in range, else to
    quantities(u).  (u are symbols: no square of an unscaled x_i is formed.)
    Returns (steps, thresholds).  CasADi (which evaluates every arm) emits only
    the huge arm of the first step, and both arms of the second: in range it
    uses the raw quantities (x / m is rounded, and near gimbal lock the small
    differences of those rounded components would lose their accuracy), out of
    range the rescaled ones, right for every q except one whose entries are all
    subnormal (1/m overflows; the result then contains NaN).  The out-of-range
    arms are `rare` (registry.Branch): the users' inputs are non-zero, so only
    |x| beyond ~2^(+-emax/2) takes them."""
    u = tuple(sp.Symbol(f"u{i}", real=True) for i in range(len(xs)))
    in_range = sp.And(n2 >= LO, n2 <= HI)
    safe = tuple((x, sp.Integer(1 if i == 0 else 0)) for i, x in enumerate(xs))
    tiny, huge = abs_scale(xs, TINY_SCALE / 4), abs_scale(xs)
    scaled = Cases(u, (Branch(in_range, tuple(xs), "|x|^2 in range"),
                       Branch(n2 < LO, tuple(x / tiny for x in xs), "tiny (also 0): x / (2^p m)", safe, rare=True),
                       Branch(sp.true, tuple(x / huge for x in xs), "huge (also NaN, inf): x / m", safe, rare=True)),
                   casadi_arms=(2,))
    picked = Cases(tuple(targets), (Branch(in_range, tuple(raw), "|x|^2 in range"),
                                    Branch(sp.true, tuple(quantities(u)), "from the rescaled x", rare=True)))
    return [scaled, picked], (SQ_LO, SQ_HI, TINY)


def _divide_atan2(e, c):
    """atan2(y, x) = atan2(y/c^k, x/c^k) for c > 0, with k the power of c
    common to y and x, applied to every atan2 in e."""
    def power(a):
        return sp.factor(a).as_powers_dict().get(c, 0)

    def divide(f):
        k = min(power(a) for a in f.args)
        return sp.atan2(*[sp.simplify(a / c**k) for a in f.args])
    return e.replace(lambda f: isinstance(f, sp.atan2), divide)


def _degree(e, sub, c):
    """k with e(scaled) = c^k e, or None."""
    ratio = sp.powsimp(sp.simplify(sp.sympify(e).xreplace(sub) / e))
    if ratio == 1:
        return 0
    base, ex = ratio.as_base_exp()
    return int(ex) if base == c and ex.is_Integer else None


def prove_rescaled(name, xs, quantities, degrees, targets, downstream, conditions=(), eq="-"):
    """Proves (1) quantities(x / m) = quantities(x) / m^d (m > 0, degrees d) and
    (2) every downstream expression (over `targets`) is unchanged when the
    targets are multiplied by c^d (c > 0), and every condition lhs op rhs has
    lhs and rhs of one common degree (so the same arm is taken)."""
    m = sp.Symbol("m", positive=True)
    got = sp.Matrix(quantities([x / m for x in xs]))
    want = sp.Matrix([qt / m**d for qt, d in zip(quantities(xs), degrees)])
    prove(f"{name}: quantities of x / m", got, want)
    c = sp.Symbol("c", positive=True)
    sub = {t: t * c**d for t, d in zip(targets, degrees)}
    for e in downstream:
        scaled = _divide_atan2(sp.sympify(e).xreplace(sub), c)
        prove(f"{name}: result independent of the scale", scaled, e)
    for cond in conditions:
        dl, dr = _degree(cond.lhs, sub, c), _degree(cond.rhs, sub, c)
        if dl is None or dl != dr:
            raise RuntimeError(f"{name}: condition {cond} is not homogeneous ({dl}, {dr})")
    L.step(eq, f"`{name}`: overflow/underflow-safe arm (x / m) proven equal; "
           "NaN, inf and 0 give NaN")


# ---------------------------------------------------------------- users
def pairs_and_squares(seq):
    """quantities(x) of quat_to_euler_SEQ: the pairs P, M and |P|^2, |M|^2."""
    def quantities(x):
        P, M, _ = E.extraction_pairs(seq, x)
        return [*P, *M, P[0]**2 + P[1]**2, M[0]**2 + M[1]**2]
    return quantities


def prove_euler_rescaled(seq, q, targets, norms, exprs, lock):
    """The angles of q / m are those of q (every arm, every condition)."""
    down = [sp.sympify(e).xreplace(norms) for e in exprs]
    down += [sp.sympify(v).xreplace(norms) for b in lock.branches for v in b.exprs]
    conds = [b.cond.xreplace(norms) for b in lock.branches if b.cond is not sp.true]
    prove_rescaled(f"quat_to_euler_{seq}", q, pairs_and_squares(seq), (1, 1, 1, 1, 2, 2), targets, down, conds)


def rotvec_scaled(phi, t2):
    """u = phi / m (m = sum |phi_i| / 4) and m/2, for the arm where |phi|^2 overflows."""
    u, mh = sp.symbols("u0:3", real=True), sp.Symbol("mh", real=True)
    m = abs_scale(phi)
    safe = tuple(zip(phi, (sp.Integer(1), sp.Integer(0), sp.Integer(0))))
    zero = (sp.Integer(0),) * 4
    step = Cases((*u, mh), (Branch(t2 <= FINITE.symbol, zero, "|phi|^2 finite: unused"),
                            Branch(sp.true, (*[x / m for x in phi], m / 2), "|phi|^2 overflows", safe, rare=True)),
                 casadi_arms=(0,))
    return step, u, mh


def rotvec_huge_arm(phi, u, mh, closed):
    """|phi| = 2 mh |u| with u = phi / m, mh = m / 2: no product above m.
    Proven equal to the closed form (m > 0 stands for the scale)."""
    mp, rs = sp.Symbol("m", positive=True), sp.Symbol("r", positive=True)
    r = sp.sqrt(sum(x * x for x in u))
    h = mh * rs
    vals = sp.Matrix([sp.cos(h), *[sp.sin(h) / rs * x for x in u]])
    scaled = {**{x: p / mp for x, p in zip(u, phi)}, mh: mp / 2}
    norm = sp.sqrt(sum(x * x for x in phi))
    prove("rotvec_to_quat: 2 mh |u| = |phi|", (2 * mh * r).xreplace(scaled), norm)
    t2 = next(iter(sp.Matrix(closed).free_symbols - set(phi)))
    prove("rotvec_to_quat: overflow-safe arm = closed form",
          vals.xreplace({rs: sp.sqrt(t2) / mp}).xreplace(scaled), sp.Matrix(closed))
    return tuple(vals.xreplace({rs: r}))


def finite_guard(xs, bound, name):
    """(step, condition): `name` = the sum of xs, and |sum| <= bound, which is
    False when any x is NaN or infinite (a NaN/Inf makes the sum NaN or
    infinite).  A Cases whose arms require the condition and whose last arm is
    NaN then gives NaN outputs for non-finite input, at the cost of the sum."""
    step, (total,) = let([name], [sum(xs)])
    return step, sp.Abs(total) <= bound

