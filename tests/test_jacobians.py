"""Every Jacobian kernel (NAME_jacobian[_ARG], NAME_tangent_jacobian[_q]) in C
f64/f32 and NumPy f64/f32 against mpmath differentiation of an independent
reference, at random points and the kind edge sets of derive/kinds.py.

Reference: the closed forms of tests/closed_forms.py (kernels without one, the
kinematics family, by the 50-digit mpmath interpretation of the kernel's own
steps with every switch at its closed form), differentiated by mpmath central
differences at 60 digits (step 1e-20 |x|: truncation ~1e-40; at a jump of the
output, e.g. a rotation vector at |phi| = pi, an angle at +-pi or a branch
switch of the own steps next to R (the arms differ by R's rounding off SO(3),
~1e-16), the second-order one-sided difference on a side where it is smooth).
Directions: ambient unit vectors, except for inputs on a manifold (|q| = 1,
unit axes, rotation matrices), whose ambient Jacobian depends on how the
formula is extended off it: there J is applied to the tangent directions,
q (x) [0, e_j/2], k x e_j, R [e_j]x, and compared with the derivative along
the curves q (x) exp(h e_j / 2), (k + h u) / |k + h u|, R exp(h [e_j]x).

Rotation-matrix inputs: a float R is off SO(3) by its rounding (up to ~4 eps for
the computed edge samples), and there J of the formula as evaluated and J of the
closed form at the nearest rotation differ by J' (R - polar(R)): ~1/lock^2 near
gimbal lock, a few eps at Shepperd's branch ties.  That is the extension, not
rounding, so for those kernels J may match either reference: the closed form at
polar(R), or the exact (mpmath) evaluation of the kernel's own steps at the same
R (the smaller error counts; at a tie of branches the latter can jump on both
sides of R, then the former holds).  The own steps' derivative is checked equal
to the closed form's at polar(R) (to 1e-30: test_own_rotation_reference_is_the_closed_form).
The issue's metric is J's entries relative to their scale: the ambient J of a
rotation-matrix input (d out / d R_k, the 9 unit directions of R^9) is also
measured entry by entry against the own steps' derivative at R, and the goal
holds for the smallest of the three errors.  The tangent projections sum
products of several entries (vec(R [e_j]x) has up to 6 non-zero entries), so
they amplify the per-entry rounding by up to sqrt(2): dcm_boxplus_jacobian_R,
whose entries are those of rotvec_to_dcm(dtheta) (3.5 f32 eps), measured
4.14 eps along the tangents and 3.50 eps entry by entry.

Metric: derive/jacobian_metrics.py (shared with the C test of a configured library
and the configured-convention oracle): per output block error relative to the
block's scale, in eps, scaled by the primal's conditioning (gimbal lock, the
geodesic angles' cone, CONDITION, the slerp rules).  NaN is
required where the kernel is NaN by design (nan_at: gimbal lock) and the
point is within 1e-6 of lock; everywhere else J must be finite (the geodesic
angles: NaN allowed within 1e-6 of angle 0 and pi, where they have no derivative).
"""
import os

import mpmath
import numpy as np
import pytest

import closed_forms
from derive import jacobian_metrics as JM
from derive import kinds
from derive.evaluate import Interpreter
from derive.registry import Kind
from targets import run_c, run_numpy

mpf = mpmath.mpf
DPS = 60
N_RANDOM, N_ROWS = 4, 14
MANIFOLD_TOL = 1e-30    # own steps vs closed form at polar(R), relative to the block's scale
MEASURED = {}


def jacobians(registry):
    only = os.environ.get("JAC_ONLY")       # development: name substrings, comma-separated
    return [k for k in registry if k.jacobian_of and (not only or any(o in k.name for o in only.split(",")))]


# ---------------------------------------------------------------- reference
class Ref:
    """mpmath values of a base kernel at mpf inputs (closed form or interpreter)."""

    def __init__(self, registry, base, align=None, own=False):
        self.k, self.align = base, align
        self.closed = closed_forms.has(base) and not own
        # 400 digits: a derivative of 1e-300 (dt = 1e-300) must survive the difference of O(1) values
        # series switches at 1e-60 (closed forms, no truncation of our own); guards (finite, locks) kept
        small = {n: 1e-60 for n in registry.thresholds() if n.endswith("_small")}
        self.ip = None if self.closed else Interpreter(registry, "f64", dps=400, thresholds=small)

    def __call__(self, xs):
        with mpmath.workdps(DPS):
            if self.closed:
                out = closed_forms.reference(self.k, xs)
            else:
                flat = [list(x) if isinstance(x, list) else x for x in xs]
                out = self.ip.run(self.k.name, *flat)
            ys = []
            for a in self.k.outputs:
                y = out[a.name]
                if a.kind is Kind.UNIT_QUAT and self.align is not None:   # q and -q: the kernel's sign
                    y = [-v for v in y] if sum(float(v) * w for v, w in zip(y, self.align)) < 0 else y
                ys += y
            return ys


def _qmul(p, q):
    return closed_forms.hamilton(p, q)


def _rodrigues(axis_vec, h):
    return closed_forms.rodrigues([h * c for c in axis_vec])


def directions(base, arg, x, tangent=False, ambient=False):
    """[(direction in R^n (mp), curve(h) -> point)] for one input value x (mp
    list); curves on a manifold take an angle h, ambient ones a step h |x|
    (ambient: the unit directions of R^n even for an input on a manifold)."""
    n = arg.size
    unit = arg.name in base.domain.unit_names and not ambient
    if arg.kind in (Kind.UNIT_QUAT, Kind.QUAT) and (unit or tangent):
        out = []
        for j in range(3):
            e = [mpf(0)] * 4
            e[j + 1] = mpf(1) / 2
            out.append((_qmul(x, e), lambda h, j=j: _qmul(x, [mpmath.cos(h / 2)] +
                                                           [mpmath.sin(h / 2) * (i == j) for i in range(3)])))
        return out
    if arg.kind is Kind.ROTATION and not ambient:
        R = mpmath.matrix([x[0:3], x[3:6], x[6:9]])
        out = []
        for j in range(3):
            e = [mpf(int(i == j)) for i in range(3)]
            out.append((closed_forms.flat(R * closed_forms.skew(e)),
                        lambda h, e=e: closed_forms.flat(R * _rodrigues(e, h))))
        return out
    if arg.kind is Kind.AXIS and unit:
        out = []
        for j in range(3):
            e = [mpf(int(i == j)) for i in range(3)]
            u = closed_forms.cross(x, e)
            if mpmath.sqrt(closed_forms.dot(u, u)) < mpf("1e-3"):
                continue
            n0 = mpmath.sqrt(closed_forms.dot(x, x))      # the curve keeps |k| (k(0) = k as rounded)
            out.append((u, lambda h, u=u: [(a + h * b) * n0 / mpmath.sqrt(closed_forms.dot(
                [c + h * d for c, d in zip(x, u)], [c + h * d for c, d in zip(x, u)])) for a, b in zip(x, u)]))
        return out
    out = []
    for j in range(n):
        e = [mpf(int(i == j)) for i in range(n)]
        out.append((e, lambda h, j=j: [v + h * (i == j) for i, v in enumerate(x)]))
    return out


def _derivative(f, y0, step):
    """d/dh f(h) at 0 per component: central where both one-sided slopes agree, else
    one-sided (second order) on the side that continues y0.  A jump can be of the
    size of rounding: a rotation matrix off SO(3) by 1e-16 at a tie of two branches
    (Shepperd's equal diagonal entries) that agree on SO(3) only."""
    yp, ym = f(step), f(-step)
    out, more = [], {}
    for i, (a, b, c) in enumerate(zip(yp, ym, y0)):
        fwd, bwd = a - c, c - b
        if abs(fwd - bwd) <= mpf("1e-8") * max(abs(fwd), abs(bwd)) + mpf(10) ** (-mpmath.mp.dps // 2):
            out.append((a - b) / (2 * step))
            continue
        for s in (1, -1):
            if s not in more:
                more[s] = f(2 * s * step)
        y1 = {1: a, -1: b}
        bend = {s: abs((more[s][i] - y1[s]) - (y1[s] - c)) for s in (1, -1)}
        s = 1 if bend[1] <= bend[-1] else -1          # the side without the jump
        out.append(s * (-3 * c + 4 * y1[s] - more[s][i]) / (2 * step))
    return out


def _mp(x):
    return x if isinstance(x, mpf) else mpf(float(x))


def reference_columns(ref, jk, base, xs, ambient=False):
    """(D (n x d) directions, columns (m x d) of d out / d direction) in mpmath
    (xs: floats, or mpf lists as on_manifold gives)."""
    i = [a.name for a in base.inputs].index(jk.jacobian_of[1])
    arg = base.inputs[i]
    with mpmath.workdps(DPS):
        mp = [[_mp(v) for v in (x if isinstance(x, list) else np.ravel(x))] if arg_.shape else _mp(x)
              for arg_, x in zip(base.inputs, xs)]
        x = mp[i] if arg.shape else [mp[i]]
        scale = max([abs(v) for v in x] + [mpf(0)]) or mpf(1)
        step = mpf("1e-20") * (scale if base.domain.any_scale(arg.name) else max(scale, mpf(1)))
        y0 = ref(mp)
        dirs, cols = [], []
        dirs_curves = directions(base, arg, x, jk.jacobian_of[2] == "tangent", ambient)
        if len(dirs_curves) != arg.size or arg.kind is Kind.ROTATION:
            step = mpf("1e-20")                  # an angle along the manifold
        for d, curve in dirs_curves:
            def f(h):
                pt = curve(h)
                return ref([pt if j == i and arg.shape else (pt[0] if j == i else v) for j, v in enumerate(mp)])
            dirs.append(d)
            cols.append(_derivative(f, y0, step))
        return dirs, cols, y0


def tangent_check(jk, got_row, dirs, cols, blocks, floor=0.0):
    """Error (relative, not eps) of got (flat J) against the reference columns
    (derive/jacobian_metrics.error: per output block)."""
    tangent = jk.jacobian_of[2] == "tangent"         # the tangent J is already per direction
    return JM.error(got_row, None if tangent else dirs, cols, 1.0, blocks, floor)


def on_manifold(base, row):
    """The row in mpmath with each rotation-matrix input replaced by its polar factor."""
    with mpmath.workdps(DPS):
        out = []
        for a, x in zip(base.inputs, row):
            if a.kind is Kind.ROTATION:
                R = mpmath.matrix([[mpf(float(v)) for v in r] for r in np.reshape(x, (3, 3))])
                x = closed_forms.flat(closed_forms.nearest_rotation(R))
            out.append(x)
        return out


def at_wrap(base, y0):
    """An angle output at +-pi or a rotation vector at |phi| = pi: there the two
    references may take their one-sided derivatives on different sides of the jump."""
    r0, near = 0, lambda v: abs(abs(float(v)) - np.pi) < 1e-9
    for a in base.outputs:
        y = y0[r0:r0 + a.size]
        r0 += a.size
        if a.kind in (Kind.EULER, Kind.ANGLE) and any(near(v) for v in y) or \
                a.kind is Kind.ROTVEC and near(mpmath.sqrt(sum(v * v for v in y))):
            return True
    return False


def block_difference(a, b, blocks):
    """max over output blocks of max |a - b| / max |b| (columns a, b: d x m)."""
    worst, r0 = mpf(0), 0
    for size in blocks:
        rows = range(r0, r0 + size)
        r0 += size
        scale = max(abs(c[r]) for c in b for r in rows) or mpf(1)
        worst = max(worst, max(abs(x[r] - y[r]) for x, y in zip(a, b) for r in rows) / scale)
    return float(worst)


# ---------------------------------------------------------------- sampling
def rows_for(base, precision):
    xs = kinds.kernel_inputs(base, n=N_RANDOM, seed=3, edges=True, precision=precision)
    n = len(xs[0])
    idx = sorted(i for i in set(range(N_RANDOM)) | set(np.linspace(N_RANDOM, n - 1, N_ROWS).astype(int).tolist())
                 if i < n)
    return [x[idx] for x in xs]


def tiny(jk, row, precision):
    """An any-scale input outside SQ_LO <= |x|^2 <= 2^(2 emax / 3), where the
    Jacobian's intermediates (1/u^2 in the rescaled arm, |x|^-3) leave the range
    (documented in derive/jacobian.py)."""
    from derive.scaling import FORMAT, square_range
    lo, hi = square_range(precision)[0], 2.0 ** (2 * FORMAT[precision][2] / 3)
    return any(jk.domain.any_scale(a.name) and not lo <= float(np.sum(np.square(np.ravel(x)))) <= hi
               for a, x in zip(jk.inputs, row))


def curves(base, jk):
    """What the reference columns of a Jacobian kernel depend on: its base, the input and
    whether that input moves along tangent curves (`directions`): NAME_jacobian of a unit
    quaternion and NAME_tangent_jacobian share them."""
    arg = next(a for a in base.inputs if a.name == jk.jacobian_of[1])
    along = arg.kind in (Kind.UNIT_QUAT, Kind.QUAT) and (arg.name in base.domain.unit_names
                                                         or jk.jacobian_of[2] == "tangent")
    return base.name, arg.name, along


@pytest.fixture(scope="module")
def cases(registry):
    store = {}

    def get(jk, precision):
        base = registry[jk.jacobian_of[0]]
        key = (*curves(base, jk), precision)
        if key not in store:
            xs = [kinds.rounded(a, precision) for a in rows_for(base, precision)]
            data = []
            import attitude
            ref = Ref(registry, base)
            rot = ref.closed and any(a.kind is Kind.ROTATION for a in base.inputs)
            own = Ref(registry, base, own=True) if rot else None
            blocks = [a.size for a in base.outputs]
            for r in range(len(xs[0])):
                row = [x[r] for x in xs]
                with np.errstate(all="ignore"):
                    y = np.ravel(getattr(attitude, base.name)(*row))
                ref.align = y if all(a.kind is Kind.UNIT_QUAT for a in base.outputs) else None
                dirs, cols, y0 = reference_columns(ref, jk, base, row)
                lock, manifold, own_cols = JM.lock(base, [np.ravel(x) for x in row], y0), None, None
                if own is not None:
                    own.align = ref.align
                    if precision == "f64" and not (lock[0] is not None and lock[0] < 1e-6) and not at_wrap(base, y0):
                        exact = on_manifold(base, row)
                        manifold = block_difference(reference_columns(own, jk, base, exact)[1],
                                                    reference_columns(ref, jk, base, exact)[1], blocks)
                    own_cols = reference_columns(own, jk, base, row)[1]      # the same extension at R
                entries = None          # J's own entries: d out / d R_k of the own steps at R
                if own is not None and next(a for a in base.inputs if a.name == jk.jacobian_of[1]).kind \
                        is Kind.ROTATION:
                    entries = reference_columns(own, jk, base, row, ambient=True)[:2]
                data.append((dirs, cols, lock, manifold, own_cols, entries))
            store[key] = xs, data
        return store[key]
    return get


TARGETS = [("C", "f64"), ("C", "f32"), ("NumPy", "f64"), ("NumPy", "f32")]


@pytest.fixture(scope="module", autouse=True)
def report():
    yield
    fam = {}
    for (t, p, name), v in MEASURED.items():
        key = (t, p, name if os.environ.get("JAC_ONLY") else name.split("_jacobian")[0].split("_tangent")[0])
        fam[key] = max(fam.get(key, 0.0), v)
    for (t, p, n), v in sorted(fam.items()):
        print(f"\n  {t:<5} {p} {n:<28} max {v:8.2f} eps", end="")


@pytest.mark.parametrize("target, precision", TARGETS)
def test_jacobians_against_mpmath(registry, clib, cases, target, precision):
    failures = []
    eps = kinds.EPS[precision]
    for jk in jacobians(registry):
        base_name = jk.jacobian_of[0]
        base = registry[base_name]
        xs, data = cases(jk, precision)
        with np.errstate(all="ignore"):     # FP flags of the extreme-scale rows: the values are judged below
            got = (run_c(clib, jk, precision, xs) if target == "C" else run_numpy(jk, precision, xs))["J"]
        worst = 0.0
        for r, (dirs, cols, (lock, cone), _, own_cols, entries) in enumerate(data):
            near_lock = lock is not None and lock < 1e-6     # ANGLES: NaN allowed next to 0 and pi
            row = [x[r] for x in xs]
            big = max(abs(v) for c in cols for v in c)
            if big > 0.01 * np.finfo(kinds.DTYPE[precision]).max or tiny(jk, row, precision):
                continue            # J not representable, or the tiny-scale arm (documented limitation)
            if np.isnan(got[r]).any():
                if not (jk.nan_at and near_lock and np.isnan(got[r]).all()):
                    failures.append(f"{jk.name}: NaN at {[x.tolist() for x in row]}")
                continue
            if jk.nan_at and lock is not None and lock == 0 and cone is None:
                failures.append(f"{jk.name}: finite at exact lock {[x.tolist() for x in row]}")
                continue
            if not np.isfinite(got[r]).all():
                failures.append(f"{jk.name}: non-finite at {[x.tolist() for x in row]}")
                continue
            blocks, floor = [a.size for a in base.outputs], JM.floor(base_name)
            err = tangent_check(jk, got[r], dirs, cols, blocks, floor) / eps
            if own_cols is not None:        # a rotation-matrix input off SO(3): either extension
                err = min(err, tangent_check(jk, got[r], dirs, own_cols, blocks, floor) / eps)
            if entries is not None:         # the ambient J of a rotation-matrix input: its entries
                err = min(err, JM.error(got[r], *entries, eps, blocks, floor))
            if not np.isfinite(err):
                failures.append(f"{jk.name}: reference not finite at {[x.tolist() for x in row]}")
                continue
            err = JM.judged(base_name, err, row, lock, cone)
            worst = max(worst, err)
            if err > JM.bound(base_name, precision):
                failures.append(f"{jk.name}: {err:.2f} eps at {[x.tolist() for x in row]}")
        MEASURED[(target, precision, jk.name)] = worst
    assert not failures, f"{target} {precision}: {len(failures)} failures\n" + "\n".join(failures[:60])


def test_own_rotation_reference_is_the_closed_form(registry, cases):
    """The kernels with a rotation-matrix input are measured against their own steps
    at R (off SO(3) by rounding); on SO(3) (polar(R), mpmath) those steps' derivative
    is the independent closed form's, so the measure is not of a wrong formula."""
    bad, seen = [], 0
    for jk in jacobians(registry):
        for diff in (d[3] for d in cases(jk, "f64")[1]):
            if diff is None:
                continue
            seen += 1
            if not diff <= MANIFOLD_TOL:
                bad.append((jk.name, diff))
    assert not bad, bad[:10]
    if not os.environ.get("JAC_ONLY"):
        assert seen > 200, seen


def test_every_kernel_has_its_jacobians(registry):
    """Coverage: each kernel (not itself a derivative) and each input has its Jacobian kernel."""
    from derive.jacobian import jacobian_name
    for k in registry:
        if k.jacobian_of:
            continue
        for a in k.inputs:
            jk = registry[jacobian_name(k, a)]
            m = sum(o.size for o in k.outputs)
            if jk.jacobian_of[2] == "tangent":      # the toolkit's boxminus J: tangent in and out (a 3x3 matrix)
                assert jk.outputs[0].shape == (m, 3) and jk.name.startswith("quat_boxminus"), jk.name
                continue
            assert jk.outputs[0].shape == (m, a.size) and jk.outputs[0].kind is Kind.JACOBIAN, jk.name
            assert jk.domain.text == k.domain.text, (jk.name, jk.domain.text, k.domain.text)
            assert jk.nan_at == k.nan_at or not k.nan_at, jk.name


# ---------------------------------------------------------------- CasADi AD, float64 differences
def test_against_casadi_ad(registry):
    """Ambient Jacobians = casadi.jacobian of the generated CasADi function (SX AD,
    every arm through if_else; bench/jacobian_modes.casadi_jacobian, the one of
    tests/test_jacobians_casadi.py, mapped over the points) at random domain
    points, to 1e-10 of J's scale."""
    from bench import jacobian_modes as jm
    import attitude as A
    bad = []
    for jk in jacobians(registry):
        base_name, arg_name, how = jk.jacobian_of
        if how != "ambient":
            continue
        base = registry[base_name]
        xs = kinds.kernel_inputs(base, n=3, seed=9, edges=False)
        keep = [r for r in range(len(xs[0])) if not tiny(jk, [x[r] for x in xs], "f64")]
        if not keep:
            continue
        xs = [x[keep] for x in xs]
        cas = jm.casadi_jacobian(jm.Spec(jk, base, arg_name, "ambient", "ambient"), xs)
        for r in range(len(xs[0])):
            row = [x[r] for x in xs]
            ours = getattr(A, jk.name)(*row).reshape(cas[r].shape)
            if not np.abs(ours - cas[r]).max() <= 1e-10 * max(1.0, np.abs(cas[r]).max()):
                bad.append((jk.name, [v.tolist() for v in row], np.abs(ours - cas[r]).max()))
    assert not bad, bad[:5]


def test_against_float64_differences(registry):
    """Tangent Jacobians and the ambient Jacobians of unconstrained inputs against
    float64 central differences (step 1e-6 |x|, or 1e-6 rad along the tangent:
    agreement to ~1e-8 of J's scale)."""
    import attitude as A
    bad = []
    for jk in jacobians(registry):
        base_name, arg_name, how = jk.jacobian_of
        base = registry[base_name]
        i = [a.name for a in base.inputs].index(arg_name)
        arg = base.inputs[i]
        constrained = arg.name in base.domain.unit_names or arg.kind in (Kind.ROTATION, Kind.AXIS)
        if how == "ambient" and constrained:
            continue
        xs = kinds.kernel_inputs(base, n=3, seed=21, edges=False)
        fn = getattr(A, base_name)
        for r in range(len(xs[0])):
            row = [np.array(x[r], float) for x in xs]
            if tiny(jk, row, "f64"):
                continue
            J = getattr(A, jk.name)(*row).reshape(-1, 3 if how == "tangent" else arg.size)
            h, cols = 1e-6 * (1.0 if how == "tangent" else max(1e-300, np.abs(row[i]).max())), []
            for j in range(J.shape[1]):
                def at(s):
                    pt = list(row)
                    if how == "tangent":
                        pt[i] = kinds.quat_mul(row[i], kinds.rotvec_quat(s * np.eye(3)[j]))
                    else:
                        pt[i] = (row[i].ravel() + s * np.eye(arg.size)[j]).reshape(row[i].shape)
                    return np.concatenate([np.ravel(o) for o in np.atleast_1d(fn(*pt))]) \
                        if len(base.outputs) == 1 else None
                cols.append((at(h) - at(-h)) / (2 * h))
            fd = np.array(cols).T
            if not np.abs(J - fd).max() <= 1e-7 * max(1.0, np.abs(J).max()):
                bad.append((jk.name, [v.tolist() for v in row], np.abs(J - fd).max()))
    assert not bad, bad[:5]
