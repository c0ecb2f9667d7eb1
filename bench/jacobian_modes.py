"""Reference Jacobians of the generated functions (issue 12 item 1), shared by
tests/test_jacobians_casadi.py and bench/jacobian_bench.py.

A Jacobian is taken of a base kernel's outputs (flattened row-major, all
outputs in order) with respect to one of its inputs (row-major), each side
either *ambient* (the flat entries) or *tangent* (3 coordinates of a rotation):

* tangent input:  q -> q (x) exp(d/2),  R -> R exp([d]x)  (right, body frame);
* tangent output: y -> 2 vec(y0* (x) y)  /  vee(skew(Y0^T Y))  (right), or
  2 vec(y (x) y0*) / vee(skew(Y Y0^T)) (left: so3_left_jacobian).

`casadi_jacobian` differentiates the SX Function of attitude.casadi (CasADi's
AD, exact); `central_difference` perturbs any NumPy-callable implementation
(the C through ctypes) with the same maps; `codegen_function` is the Jacobian
as a CasADi user would code-generate it (d = 0 and y0 = y substituted).  `spec_of` reads which base, input
and modes a `*_jacobian*` kernel of the registry stands for, from its name and
the shape of its output, or from its `jacobian_of` (no table of the Jacobian kernels)."""
import re
from dataclasses import dataclass

import numpy as np

from derive import kinds
from derive.registry import Kind

ROTATIONS = (Kind.UNIT_QUAT, Kind.QUAT, Kind.ROTATION)
_NAME = re.compile(r"^(?P<base>.+?)_(?P<tangent>tangent_)?jacobian(?:_(?P<arg>[A-Za-z]\w*))?$")
# SO(3) Jacobians are the tangent Jacobians of exp: Jr(phi) of rotvec_to_quat (right), Jl (left)
SO3 = {"so3_right_jacobian": ("rotvec_to_quat", "phi", "right", False),
       "so3_left_jacobian": ("rotvec_to_quat", "phi", "left", False),
       "so3_right_jacobian_inv": ("rotvec_to_quat", "phi", "right", True),
       "so3_left_jacobian_inv": ("rotvec_to_quat", "phi", "left", True)}


@dataclass(frozen=True)
class Spec:
    kernel: object          # the Jacobian kernel (None: a reference-only spec)
    base: object            # the kernel differentiated
    arg: str                # its input
    rows: str               # "ambient", "right" or "left"
    cols: str               # "ambient" or "tangent"
    inverse: bool = False   # the kernel is the matrix inverse of the Jacobian

    @property
    def input(self):
        return next(a for a in self.base.inputs if a.name == self.arg)

    def shape(self):
        m = 3 if self.rows != "ambient" else sum(a.size for a in self.base.outputs)
        return m, 3 if self.cols == "tangent" else self.input.size


def _row_modes(base):
    kinds_out = {a.kind for a in base.outputs}
    return ["ambient"] + (["right"] if len(base.outputs) == 1 and kinds_out <= set(ROTATIONS) else [])


def spec_of(kernel, by_name):
    """The Spec of a Jacobian kernel, or None if its name names no base kernel."""
    if kernel.name in SO3:
        base, arg, rows, inv = SO3[kernel.name]
        return Spec(kernel, by_name[base], arg, rows, "ambient", inv) if base in by_name else None
    declared = getattr(kernel, "jacobian_of", None)     # (base, input, "ambient" / "tangent")
    if declared:
        base_name, arg, cols = declared[0], declared[1], [declared[2]]
    else:
        m = _NAME.match(kernel.name)
        if not m:
            return None
        base_name, arg, cols = m["base"], m["arg"], ["tangent"] if m["tangent"] else ["ambient", "tangent"]
    if base_name not in by_name:
        return None
    base = by_name[base_name]
    names = [a.name for a in base.inputs]
    arg = arg or ("q" if cols == ["tangent"] and "q" in names else names[0] if len(names) == 1 else None)
    if arg not in names:
        return None
    size = kernel.outputs[0].size
    for rows in _row_modes(base):
        for c in cols:
            s = Spec(kernel, base, arg, rows, c)
            if c == "tangent" and s.input.kind not in ROTATIONS:
                continue
            if np.prod(s.shape()) == size:
                return s
    raise AssertionError(f"{kernel.name}: output size {size} fits no Jacobian of {base.name} w.r.t. {arg}")


# ---------------------------------------------------------------- CasADi (exact AD)
def _as_matrix(ca, arg, flat):
    return ca.reshape(flat, arg.shape[1], arg.shape[0]).T if len(arg.shape) == 2 else flat


def _flat(ca, y):
    return ca.reshape(y.T, -1, 1)            # row-major


def _qmul(ca, p, q):
    w1, v1, w2, v2 = p[0], p[1:4], q[0], q[1:4]
    return ca.vertcat(w1 * w2 - ca.dot(v1, v2), w1 * v2 + w2 * v1 + ca.cross(v1, v2))


def _skew(ca, v):
    return ca.vertcat(ca.horzcat(0, -v[2], v[1]), ca.horzcat(v[2], 0, -v[0]), ca.horzcat(-v[1], v[0], 0))


def _conj(ca, q):
    return ca.vertcat(q[0], -q[1:4])


def _vee_skew(ca, M):
    return ca.vertcat(M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]) / 2


def _tangent_in(ca, arg, x, d):
    if arg.shape == (4,):
        return _qmul(ca, x, ca.vertcat(1, d / 2))          # first order of q (x) exp(d/2)
    R = _as_matrix(ca, arg, x)
    return _flat(ca, R @ (ca.DM.eye(3) + _skew(ca, d)))


def _tangent_out(ca, kind, y0, y, side):
    if kind in (Kind.UNIT_QUAT, Kind.QUAT):
        prod = _qmul(ca, _conj(ca, y0), y) if side == "right" else _qmul(ca, y, _conj(ca, y0))
        return 2 * prod[1:4]
    Y0, Y = ca.reshape(y0, 3, 3).T, ca.reshape(y, 3, 3).T
    return _vee_skew(ca, Y0.T @ Y if side == "right" else Y @ Y0.T)


_FUNCTIONS = {}     # (base, input, rows, cols) -> casadi_function, built once per process


def _key(spec):
    return spec.base.name, spec.arg, spec.rows, spec.cols


def casadi_function(spec):
    """casadi.Function(flat inputs..., d, y0) -> J (m x n) of attitude.casadi's SX Function
    (built once per mode: the tests ask for the same modes several times)."""
    if _key(spec) not in _FUNCTIONS:
        _FUNCTIONS[_key(spec)] = _casadi_function(spec)
    return _FUNCTIONS[_key(spec)]


def _casadi_function(spec):
    import casadi as ca
    import attitude.casadi as C
    base, arg = spec.base, spec.input
    flats = [ca.SX.sym(a.name, a.size) for a in base.inputs]
    d, i = ca.SX.sym("d", 3), [a.name for a in base.inputs].index(arg.name)
    x = flats[i] if spec.cols == "ambient" else _tangent_in(ca, arg, flats[i], d)
    mats = [_as_matrix(ca, a, x if j == i else f) for j, (a, f) in enumerate(zip(base.inputs, flats))]
    outs = C.build_function(base.name)(*mats)
    y = ca.vertcat(*[_flat(ca, o) for o in (outs if isinstance(outs, (list, tuple)) else [outs])])
    y0, flat = ca.SX.sym("y0", y.numel()), y
    if spec.rows != "ambient":
        y = _tangent_out(ca, base.outputs[0].kind, y0, y, spec.rows)
    J = ca.jacobian(y, flats[i] if spec.cols == "ambient" else d)
    return ca.Function(f"J_{spec.base.name}", [*flats, d, y0], [J, flat])


def codegen_function(spec, name):
    """casadi.Function(name, the Jacobian kernel's inputs (flat), [J flat row-major])."""
    import casadi as ca
    f = casadi_function(spec)
    flats = [ca.SX.sym(a.name, a.size) for a in spec.base.inputs]
    d0, y_flat = ca.DM.zeros(3), f(*flats, ca.DM.zeros(3), ca.DM.zeros(f.size1_in(f.n_in() - 1)))[1]
    J = f(*flats, d0, y_flat)[0]
    J = ca.inv(J) if spec.inverse else J
    keep = [a.name for a in spec.kernel.inputs]
    return ca.Function(name, [x for a, x in zip(spec.base.inputs, flats) if a.name in keep], [_flat(ca, J)],
                       keep, ["J"], {"cse": True})


def casadi_jacobian(spec, xs):
    """(N, m, n) Jacobians at the rows of xs (one (N, *shape) array per base input)."""
    n_pts, (m, n) = len(xs[0]), spec.shape()
    cols = [np.asarray(x, float).reshape(n_pts, -1).T for x in xs]
    key = (*_key(spec), "map", n_pts)
    if key not in _FUNCTIONS:
        _FUNCTIONS[key] = casadi_function(spec).map(n_pts)
    F = _FUNCTIONS[key]
    size = sum(a.size for a in spec.base.outputs)
    J, y = F(*cols, np.zeros((3, n_pts)), np.zeros((size, n_pts)))
    if spec.rows != "ambient":
        J, _ = F(*cols, np.zeros((3, n_pts)), y)
    out = np.array(J, float).reshape(m, n_pts, n).transpose(1, 0, 2)
    return np.linalg.inv(out) if spec.inverse else out


# ---------------------------------------------------------------- central differences (NumPy)
def _perturb(arg, x, mode, j, h):
    if mode == "ambient":
        x = x.copy()
        x.flat[j] += h
        return x
    d = np.zeros(3)
    d[j] = h
    if arg.shape == (4,):
        return kinds.quat_mul(x, kinds.rotvec_quat(d))
    return (x.reshape(3, 3) @ kinds.quat_dcm(kinds.rotvec_quat(d))).reshape(x.shape)


def _np_tangent_out(kind, y0, y, side):
    if kind in (Kind.UNIT_QUAT, Kind.QUAT):
        c0 = y0 * np.array([1, -1, -1, -1])
        return 2 * (kinds.quat_mul(c0, y) if side == "right" else kinds.quat_mul(y, c0))[1:]
    Y0, Y = y0.reshape(3, 3), y.reshape(3, 3)
    M = Y0.T @ Y if side == "right" else Y @ Y0.T
    return np.array([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]]) / 2


def central_difference(spec, f, row, h=1e-6):
    """(m, n) central-difference Jacobian of f(*row) -> flat outputs at one point."""
    i = [a.name for a in spec.base.inputs].index(spec.arg)
    arg, x = spec.input, np.asarray(row[i], float)
    size = float(np.abs(x).max())           # quaternions of any scale: a step relative to |q|
    scale = size if arg.kind in ROTATIONS and size > 0 else max(1.0, size)
    step = h * scale if spec.cols == "ambient" else h
    y0 = f(*row)

    def g(xp):
        y = f(*[xp if k == i else r for k, r in enumerate(row)])
        return y if spec.rows == "ambient" else _np_tangent_out(spec.base.outputs[0].kind, y0, y, spec.rows)
    n = spec.shape()[1]
    cols = [(g(_perturb(arg, x, spec.cols, j, step)) - g(_perturb(arg, x, spec.cols, j, -step))) / (2 * step)
            for j in range(n)]
    J = np.stack(cols, axis=-1)
    return np.linalg.inv(J) if spec.inverse else J


def error_eps(J, ref, eps=kinds.EPS["f64"]):
    """Per point: max |J - ref| over the matrix, in eps of its largest reference entry."""
    J, ref = np.asarray(J, float).reshape(len(ref), -1), np.asarray(ref, float).reshape(len(ref), -1)
    scale = np.maximum(np.abs(ref).max(axis=1), np.finfo(float).tiny)
    return np.abs(J - ref).max(axis=1) / (scale * eps)


# ---------------------------------------------------------------- mpmath (the arbiter)
def _mp_qmul(p, q):
    w1, v1, w2, v2 = p[0], p[1:], q[0], q[1:]
    cross = [v1[1] * v2[2] - v1[2] * v2[1], v1[2] * v2[0] - v1[0] * v2[2], v1[0] * v2[1] - v1[1] * v2[0]]
    return [w1 * w2 - sum(a * b for a, b in zip(v1, v2))] + [w1 * v2[i] + w2 * v1[i] + cross[i] for i in range(3)]


def _mp_rot(j, h):
    """exp([h e_j]x), row-major."""
    import mpmath
    c, s = mpmath.cos(h), mpmath.sin(h)
    R = [[mpmath.mpf(int(a == b)) for b in range(3)] for a in range(3)]
    k, m = (j + 1) % 3, (j + 2) % 3
    R[k][k], R[k][m], R[m][k], R[m][m] = c, -s, s, c
    return R


def _mp_perturb(arg, x, mode, j, h):
    import mpmath
    if mode == "ambient":
        return [v + h if i == j else v for i, v in enumerate(x)]
    if arg.shape == (4,):
        d = [mpmath.mpf(0)] * 3
        d[j] = mpmath.sin(h / 2)
        return _mp_qmul(x, [mpmath.cos(h / 2), *d])
    E = _mp_rot(j, h)
    return [sum(x[3 * r + k] * E[k][c] for k in range(3)) for r in range(3) for c in range(3)]


def _mp_tangent_out(kind, y0, y, side):
    if kind in (Kind.UNIT_QUAT, Kind.QUAT):
        c0 = [y0[0], -y0[1], -y0[2], -y0[3]]
        return [2 * v for v in (_mp_qmul(c0, y) if side == "right" else _mp_qmul(y, c0))[1:]]
    Y0 = [y0[3 * r:3 * r + 3] for r in range(3)]
    Y = [y[3 * r:3 * r + 3] for r in range(3)]
    if side == "right":
        M = [[sum(Y0[k][r] * Y[k][c] for k in range(3)) for c in range(3)] for r in range(3)]
    else:
        M = [[sum(Y[r][k] * Y0[c][k] for k in range(3)) for c in range(3)] for r in range(3)]
    return [(M[2][1] - M[1][2]) / 2, (M[0][2] - M[2][0]) / 2, (M[1][0] - M[0][1]) / 2]


def mp_jacobian(spec, interps, row, h=1e-20):
    """(m, n) float64 Jacobian at one point by central differences of a 50-digit
    interpreter of the base kernel: the first of `interps` that evaluates there
    (closed-form thresholds first: no truncation error; at an exact zero where only
    a Taylor arm is defined, the registered thresholds); None if none evaluates."""
    for interp in interps:
        try:
            return _mp_jacobian(spec, interp, row, h)
        except ZeroDivisionError:
            continue
    return None          # the formula divides by zero next to the point: no reference there


def _mp_jacobian(spec, interp, row, h):
    import mpmath
    with mpmath.workdps(interp.dps):
        i = [a.name for a in spec.base.inputs].index(spec.arg)
        arg = spec.input
        flat = [[mpmath.mpf(float(v)) for v in np.ravel(r)] if a.shape else mpmath.mpf(float(r))
                for a, r in zip(spec.base.inputs, row)]
        x = flat[i] if arg.shape else [flat[i]]
        scale = max(abs(v) for v in x) if spec.cols == "ambient" else 1
        step = mpmath.mpf(h) * (scale if scale != 0 else 1)

        def y(xp):
            args = [xp if (k == i and arg.shape) else xp[0] if k == i else f for k, f in enumerate(flat)]
            out = interp.run(spec.base.name, *args)
            return [v for a in spec.base.outputs for v in out[a.name]]
        y0 = y(x)

        def g(xp):
            v = y(xp)
            return v if spec.rows == "ambient" else _mp_tangent_out(spec.base.outputs[0].kind, y0, v, spec.rows)
        n = spec.shape()[1]
        cols = [[(a - b) / (2 * step) for a, b in zip(g(_mp_perturb(arg, x, spec.cols, j, step)),
                                                        g(_mp_perturb(arg, x, spec.cols, j, -step)))]
                for j in range(n)]
        J = mpmath.matrix([[cols[j][r] for j in range(n)] for r in range(len(cols[0]))])
        if spec.inverse:
            J = J ** -1
        return np.array(J.tolist(), dtype=float)
