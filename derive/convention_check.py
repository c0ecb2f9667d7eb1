"""Proofs of the mapped registry against the convention-native derivation
(issue 14, item 3): symbolic for the algebra / DCM core (the mapped kernels'
expressions over the user's stored symbols equal the objects derived in
derive/convention_proofs.py, written in the user's storage), numeric at 30
digits (mpmath, derive/evaluate.py) for every mapped kernel.

The storage conversions here (`Storage`) are written from the configuration's
own words (the letters of quaternion_order, row/column index formulas, the
transpose for C_n^b), independently of derive/convention_map.py's symbol
permutations.
"""
import mpmath
import numpy as np
import sympy as sp

from . import euler as E
from . import kinds
from .evaluate import Interpreter
from .proof import DerivationError
from .registry import Kind, Let
from .so3 import pure, quat_conj, skew

DPS = 30


class Storage:
    """The user's storage of one convention, for sympy or mpmath values."""

    def __init__(self, conv):
        self.conv = conv

    def components(self, u):
        """Stored quaternion -> [w, x, y, z]."""
        return [u[self.conv.quaternion_order.index(c)] for c in "wxyz"]

    def stored(self, comp):
        return [comp["wxyz".index(c)] for c in self.conv.quaternion_order]

    def matrix(self, flat, r=3, c=3):
        """Flat storage -> rows (list of lists)."""
        cm = self.conv.column_major
        return [[flat[j * r + i] if cm else flat[i * c + j] for j in range(c)] for i in range(r)]

    def flat(self, rows):
        r, c = len(rows), len(rows[0])
        if self.conv.column_major:
            return [rows[i][j] for j in range(c) for i in range(r)]
        return [rows[i][j] for i in range(r) for j in range(c)]

    def dcm_rows(self, M):
        """The user's DCM (rows) -> rows of C_b^n."""
        return [list(r) for r in zip(*M)] if self.conv.r2b else M

    def angles(self, stored):
        return list(reversed(stored)) if self.conv.reversed_euler else list(stored)


def inline(kernel):
    """Results of a Let-only kernel as expressions of its inputs."""
    env = {}
    for st in kernel.steps:
        if not isinstance(st, Let):
            raise TypeError(f"{kernel.name}: only Let steps can be inlined")
        env.update({t: sp.sympify(e).xreplace(env) for t, e in zip(st.targets, st.exprs)})
    return {n: [sp.sympify(e).xreplace(env) for e in ex] for n, ex in kernel.results.items()}


# ---------------------------------------------------------------- symbolic
def _prove(ledger, name, lhs, rhs, **kw):
    from .proof import prove
    prove(name, sp.Matrix(lhs).applyfunc(sp.expand), sp.Matrix(rhs).applyfunc(sp.expand), ledger=ledger, **kw)


def symbolic(reg, conv, native, ledger):
    """The mapped core kernels equal the native derivation in the user's storage."""
    S, n, C = Storage(conv), native["native"], native["dcm"]
    q4 = sp.Matrix(sp.symbols("q0:4", real=True))
    ledger.section("The generated functions in this convention",
                   "Each mapped function's expressions (over the stored arguments) equal the objects derived "
                   "above, written in this storage.")
    have = set(reg.names())
    if "quat_multiply" in have:
        k = reg["quat_multiply"]
        pu, qu = (a.symbols() for a in k.inputs)
        want = S.stored(list(n.mul(sp.Matrix(S.components(pu)), sp.Matrix(S.components(qu)))))
        _prove(ledger, f"quat_multiply = the {n.name} product", inline(k)["r"], want)
    comp = lambda syms: sp.Matrix(S.components(syms))
    at = lambda M, syms: M.subs(dict(zip(q4, comp(syms))), simultaneous=True)
    if "quat_to_dcm" in have:
        k = reg["quat_to_dcm"]
        qs = k.inputs[0].symbols()
        want = S.flat(at(C, qs).tolist())
        _prove(ledger, "quat_to_dcm = the configured DCM of q", inline(k)["R"], want,
               constraints=[sum(x * x for x in qs) - 1], gens=qs)
    if "quat_rotate" in have:
        k = reg["quat_rotate"]
        qs, vs = (a.symbols() for a in k.inputs)
        sw = n.mul(n.mul(comp(qs), pure(vs)), quat_conj(comp(qs)))
        _prove(ledger, f"quat_rotate = q (x) v (x) q* ({n.name})", inline(k)["v_rot"], list(sw[1:]),
               constraints=[sum(x * x for x in qs) - 1], gens=qs)
    if "quat_conjugate" in have:
        k = reg["quat_conjugate"]
        qs = k.inputs[0].symbols()
        _prove(ledger, "quat_conjugate = q*", inline(k)["qc"], S.stored(list(quat_conj(comp(qs)))))
    if "quat_derivative" in have:
        k = reg["quat_derivative"]
        qs, ws = (a.symbols() for a in k.inputs)
        form = (n.mul(comp(qs), pure(ws)) if n.s > 0 else n.mul(pure(ws), comp(qs))) / 2
        _prove(ledger, "quat_derivative = " + ("1/2 q (x) [0, omega]" if n.s > 0 else "1/2 [0, omega] (x) q (JPL)"),
               inline(k)["qdot"], S.stored(list(form)))
    if "dcm_derivative" in have:
        k = reg["dcm_derivative"]
        Rs, ws = (a.symbols() for a in k.inputs)
        M = sp.Matrix(S.matrix(Rs))
        Md = -skew(sp.Matrix(ws)) * M if conv.r2b else M * skew(sp.Matrix(ws))
        _prove(ledger, "dcm_derivative = " + ("-[omega]x R" if conv.r2b else "R [omega]x"), inline(k)["Rdot"],
               S.flat(Md.tolist()))
    for seq in E.SEQUENCES:
        name = f"euler_{seq}_to_dcm"
        if name in have:
            k = reg[name]
            a = S.angles(k.inputs[0].symbols())
            R = E.dcm(seq).subs(dict(zip(E.ANGLES, a)), simultaneous=True)
            _prove(ledger, f"{name} = " + ("(R_a1 R_a2 R_a3)^T" if conv.r2b else "R_a1 R_a2 R_a3"),
                   inline(k)["R"], S.flat((R.T if conv.r2b else R).tolist()))


# ---------------------------------------------------------------- numeric
def _to_canonical(k, arg, x, S):
    """The canonical input of a user input x (mpmath list) of a non-algebra kernel."""
    from .convention_map import is_dcm, is_sequence_angles, is_sequence_rates
    if arg.kind in (Kind.UNIT_QUAT, Kind.QUAT) and arg.shape == (4,):
        return S.components(x)
    if len(arg.shape) == 2:
        rows = S.matrix(x, *arg.shape)
        rows = S.dcm_rows(rows) if is_dcm(k, arg) else rows
        return [e for r in rows for e in r]
    if is_sequence_angles(arg) or is_sequence_rates(k, arg):
        return S.angles(x)
    return x


def _to_user(k, arg, y, S):
    from .convention_map import is_dcm, is_sequence_angles, is_sequence_rates
    if arg.kind in (Kind.UNIT_QUAT, Kind.QUAT) and arg.shape == (4,):
        return S.stored(y)
    if len(arg.shape) == 2:
        r, c = arg.shape
        rows = [y[i * c:(i + 1) * c] for i in range(r)]
        rows = S.dcm_rows(rows) if is_dcm(k, arg) else rows       # (C_b^n)^T for r2b: its own inverse
        return S.flat(rows)
    if is_sequence_angles(arg) or is_sequence_rates(k, arg):
        return S.angles(y)
    return y


def _expected_algebra(name, xs, S, native):
    """JPL quat_multiply / quat_rotate / quat_inverse_rotate by the native (table) algebra, in mpmath."""
    n = native["native"]
    a, b = sp.symbols("a0:4", real=True), sp.symbols("b0:4", real=True)
    if name == "quat_multiply":
        f = sp.lambdify([a, b], list(n.mul(sp.Matrix(a), sp.Matrix(b))), "mpmath")
        return [S.stored(f(S.components(xs[0]), S.components(xs[1])))]
    x, xc = sp.Matrix(a), quat_conj(sp.Matrix(a))
    left, right = (xc, x) if name == "quat_inverse_rotate" else (x, xc)     # q* v q, else q v q*
    sw = n.mul(n.mul(left, pure(b[:3])), right)
    f = sp.lambdify([a, b[:3]], list(sw[1:]), "mpmath")
    return [f(S.components(xs[0]), list(xs[1]))]


def _unit(x):
    """A unit quaternion to the working precision (the unit-domain forms are exact only there)."""
    n = mpmath.sqrt(sum(v * v for v in x))
    return [v / n for v in x]


def _flat(x):
    return [mpmath.mpf(float(v)) for v in np.ravel(x)] if np.ndim(x) else mpmath.mpf(float(x))


def numeric(mapped, canonical, conv, native, names, n_points=2, seed=14):
    """Every mapped kernel at random points of its domain equals the canonical kernel on the
    converted inputs (the algebra kernels: the native algebra); returns the number of checks."""
    from .convention_map import ALGEBRA
    S = Storage(conv)
    im, ic = Interpreter(mapped, "f64", DPS), Interpreter(canonical, "f64", DPS)
    count = 0
    with mpmath.workdps(DPS):
        for name in names:
            k, kc = mapped[name], canonical[name]
            cols = [kinds.samples(k, a, n=n_points, seed=seed + i, edges=False) for i, a in enumerate(k.inputs)]
            for row in range(n_points):
                xs = [_unit(_flat(c[row])) if a.kind is Kind.UNIT_QUAT else _flat(c[row])
                      for a, c in zip(k.inputs, cols)]
                got = im.run(name, *xs)
                got = [got[a.name] for a in k.outputs]
                if conv.jpl and name in ALGEBRA:
                    want = _expected_algebra(name, xs, S, native)
                else:
                    ins = [_to_canonical(kc, a, x, S) if a.shape else x for a, x in zip(kc.inputs, xs)]
                    out = ic.run(name, *ins)
                    want = [_to_user(kc, a, out[a.name], S) for a in kc.outputs]
                for a, g, w in zip(k.outputs, got, want):
                    scale = max([mpmath.mpf(1)] + [abs(x) for x in w])
                    err = max(abs(x - y) for x, y in zip(g, w)) / scale
                    if not err < mpmath.mpf(10) ** (8 - DPS):
                        raise DerivationError(f"convention check '{name}' output {a.name}: mapped "
                                              f"{[float(x) for x in g]} != expected {[float(x) for x in w]}")
                count += 1
    return count


def round_trip(mapped, conv, n_points=3):
    """dcm_to_quat(quat_to_dcm(q)) = +-q and rotvec_to_dcm(phi) = exp([phi]x) (C_b^n) in storage."""
    S = Storage(conv)
    im = Interpreter(mapped, "f64", DPS)
    done = []
    with mpmath.workdps(DPS):
        if {"dcm_to_quat", "quat_to_dcm"} <= set(mapped.names()):
            for q in kinds.random_quats(n_points, 3):
                u = S.stored([mpmath.mpf(float(x)) for x in q])
                back = im.run("dcm_to_quat", im.run("quat_to_dcm", u)["R"])["q"]
                err = min(max(abs(a - s * b) for a, b in zip(back, u)) for s in (1, -1))
                if not err < mpmath.mpf(10) ** (8 - DPS):
                    raise DerivationError(f"convention check: dcm_to_quat(quat_to_dcm(q)) != +-q at {q.tolist()}")
            done.append("dcm_to_quat o quat_to_dcm = +-identity")
        if "rotvec_to_dcm" in mapped.names():
            for phi in kinds.rotvecs(n_points, 4, False):
                x = [mpmath.mpf(float(v)) for v in phi]
                got = im.run("rotvec_to_dcm", x)["R"]
                E3 = mpmath.expm(mpmath.matrix([[0, -x[2], x[1]], [x[2], 0, -x[0]], [-x[1], x[0], 0]]))
                rows = [[E3[i, j] for j in range(3)] for i in range(3)]
                want = S.flat(S.dcm_rows(rows))
                if not max(abs(a - b) for a, b in zip(got, want)) < mpmath.mpf(10) ** (8 - DPS):
                    raise DerivationError(f"convention check: rotvec_to_dcm != exp([phi]x) at {phi.tolist()}")
            done.append("rotvec_to_dcm = " + ("exp(-[phi]x)" if conv.r2b else "exp([phi]x)"))
    return done
