"""Regression tests of the Jacobian accuracy fixes of issue 12 (NumPy f64 / f32
against mpmath; tests/test_jacobians.py covers every Jacobian in C as well):

* the versine of axis_angle_to_dcm / rodrigues_rotate as 2 sin^2(theta/2): their
  k-Jacobians (scale theta) were ~eps / theta relative with 1 - cos(theta);
* the coefficient of I of Jr / Jr^-1 as 1 - t^2 b (1 - t^2 c) between the two
  switch points: the closed form's derivative (cos t / t - sin t / t^2) cancelled
  there, and enters d Jr / d phi unscaled (~75 eps f64 above t = 0.008);
* quat_angle / dcm_angle: NaN Jacobian exactly at angle 0 and pi (no derivative),
  finite and accurate close to both;
* the derive-time refusal of an |x| that is not a rescaling factor.
Errors: max |J - ref| over the block / max |ref|, in eps of the precision.
"""
import mpmath
import numpy as np
import pytest
import sympy as sp

import attitude as A
import closed_forms as CF

mpf = mpmath.mpf
EPS = {"f64": np.finfo(np.float64).eps, "f32": np.finfo(np.float32).eps}
DT = {"f64": np.float64, "f32": np.float32}
H = mpf("1e-25")
AXES = [np.array([1.0, 0, 0]), np.ones(3) / 3**0.5, np.array([0.36, -0.48, 0.8]), np.array([-0.6, 0.0, 0.8])]


def _err(got, ref, prec):
    ref = np.asarray(ref, float)
    return float(np.abs(np.asarray(got, float) - ref).max() / np.abs(ref).max() / EPS[prec])


def _cols(f, x, dirs):
    """d/dh f(x + h d) at 0 (mpmath central difference, 50 digits) per direction."""
    with mpmath.workdps(50):
        out = []
        for d in dirs:
            yp = f([xi + H * di for xi, di in zip(x, d)])
            ym = f([xi - H * di for xi, di in zip(x, d)])
            out.append([float((a - b) / (2 * H)) for a, b in zip(yp, ym)])
        return np.array(out).T          # outputs x directions


def _mp(x):
    return [mpf(float(v)) for v in np.ravel(x)]


# ---------------------------------------------------------------- versine (item 1)
def _rot(k, th):
    n = mpmath.sqrt(sum(c * c for c in k))
    return CF.rodrigues([th * c / n for c in k])


@pytest.mark.parametrize("prec", ["f64", "f32"])
@pytest.mark.parametrize("theta", [1e-9, 1e-5, 3e-3, 0.2, 3.1])
def test_versine_k_jacobians_relative_to_their_scale(prec, theta):
    """d/dk along the tangents k x e_j: scale theta (was 2.5e5 eps f64 at 1e-9)."""
    v = np.array([0.3, -1.2, 0.7], DT[prec])
    for k in AXES[1:]:
        k = k.astype(DT[prec])
        th = DT[prec](theta)
        dirs = [np.cross(k.astype(float), e) for e in np.eye(3)]
        kk, t = _mp(k), mpf(float(th))
        ref_R = _cols(lambda x: CF.flat(_rot(x, t)), kk, [_mp(d) for d in dirs])
        J = np.asarray(A.axis_angle_to_dcm_jacobian_k(k, th), float).reshape(9, 3)
        assert _err(J @ np.array(dirs).T, ref_R, prec) <= 4, (k, theta)
        vv = _mp(v)
        ref_v = _cols(lambda x: CF.flat(_rot(x, t) * mpmath.matrix(vv)), kk, [_mp(d) for d in dirs])
        J = np.asarray(A.rodrigues_rotate_jacobian_k(k, th, v), float).reshape(3, 3)
        assert _err(J @ np.array(dirs).T, ref_v, prec) <= 4, (k, theta)


# ---------------------------------------------------------------- Jr family (item 2)
def _jr(phi, sign, inverse):
    t = mpmath.sqrt(sum(x * x for x in phi))
    P = CF.skew(phi) * sign
    if inverse:
        h = t / 2
        return mpmath.eye(3) - P / 2 + (1 - h * mpmath.cot(h)) / t**2 * P * P
    return mpmath.eye(3) + (1 - mpmath.cos(t)) / t**2 * P + (t - mpmath.sin(t)) / t**3 * P * P


JR = {"so3_right_jacobian": (-1, False), "so3_left_jacobian": (1, False),
      "so3_right_jacobian_inv": (-1, True), "so3_left_jacobian_inv": (1, True)}


def _switches(registry, name, prec):
    base = "jrinv" if name.endswith("_inv") else "jr"
    thr = {t.name: t for t in registry["so3_right_jacobian" + ("_inv" if base == "jrinv" else "")].thresholds.values()}
    return [thr[f"THR_{base}_{w}"][prec] ** 0.5 for w in ("small", "series")]


@pytest.mark.parametrize("prec", ["f64", "f32"])
@pytest.mark.parametrize("name", sorted(JR))
def test_so3_jacobian_jacobians_around_the_switch_points(registry, name, prec):
    """At, just below and above both switches, and between them (was ~75 eps f64)."""
    sign, inverse = JR[name]
    lo, hi = _switches(registry, name, prec)
    ts = sorted({t * f for t in (lo, hi) for f in (0.98, 1.0, 1.02)} | set(np.geomspace(lo, hi, 8)))
    worst = 0.0
    for t in ts:
        for ax in AXES[1:]:
            phi = (t * ax).astype(DT[prec])
            J = np.asarray(getattr(A, name + "_jacobian")(phi), float).reshape(9, 3)
            ref = _cols(lambda x: CF.flat(_jr(x, sign, inverse)), _mp(phi), [[mpf(int(i == j)) for i in range(3)]
                                                                            for j in range(3)])
            worst = max(worst, _err(J, ref, prec))
    assert worst <= 4, worst


# ---------------------------------------------------------------- geodesic angles (item 4)
def _qrel(angle, axis):
    return np.array([np.cos(angle / 2), *(np.sin(angle / 2) * axis)])


def test_angle_jacobians_nan_exactly_at_0_and_pi(registry):
    """Documented (nan_at, doc) and NaN at angle 0 and pi, for both inputs (pairs whose
    relative rotation is exact in floating point: q0 == q1 in general gives a
    vector part of a few ulps, and J is the derivative of that computed rotation)."""
    e, x, y = np.eye(4)[0], np.eye(4)[1], np.eye(4)[2]
    turn = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])      # a quarter turn about z, exact
    cases = {"quat_angle": [(e, e), (x, x), (x, -x), (e, y), (x, y), (-x, e)],
             "dcm_angle": [(np.eye(3), np.eye(3)), (turn, turn), (np.diag([1.0, -1, -1]), np.eye(3)),
                           (turn, turn @ np.diag([-1.0, -1, 1]))]}
    for base, pairs in cases.items():
        for arg in ("q0", "q1") if base == "quat_angle" else ("R0", "R1"):
            jk = registry[f"{base}_jacobian_{arg}"]
            assert jk.nan_at == "angle 0 and angle pi" and "NaN at angle 0 and angle pi" in jk.doc, jk.doc
            for a, b in pairs:
                assert np.isnan(getattr(A, jk.name)(a, b)).all(), (jk.name, a, b)


def _angle(q0, q1):
    d = CF.hamilton([q0[0], *[-x for x in q0[1:]]], q1)
    return [2 * mpmath.atan2(mpmath.sqrt(sum(x * x for x in d[1:])), abs(d[0]))]


@pytest.mark.parametrize("angle", [1e-7, 1e-3, 1.0, np.pi - 1e-3, np.pi - 1e-7, np.pi + 1e-7])
def test_quat_angle_jacobian_close_to_0_and_pi(angle):
    """Finite and accurate arbitrarily close to both points (tangent directions of q1);
    near 0 relative to eps / angle: the direction of the tiny relative rotation
    q0* (x) q1 carries the rounding of its vector part (as J near gimbal lock)."""
    q0 = A.quat_normalize(np.array([0.9, 0.1, -0.3, 0.2]))
    for ax in AXES[1:]:
        q1 = A.quat_multiply(q0, _qrel(angle, ax))
        J = np.asarray(A.quat_angle_jacobian_q1(q0, q1), float).reshape(1, 4)
        dirs = [CF.hamilton(_mp(q1), [0, *[mpf(int(i == j)) / 2 for i in range(3)]]) for j in range(3)]
        ref = _cols(lambda x: _angle(_mp(q0), x), _mp(q1), dirs)
        assert _err(J @ np.array(dirs, float).T, ref, "f64") * min(1.0, angle) <= 4, (angle, ax)


def _dcm_angle(R0, R1):
    """The angle of the nearest rotation to R0^T R1 (the rounded DCMs are not
    exactly orthogonal; off SO(3) the skew part's formula would not be a reference)."""
    return [CF.geodesic(CF.shepperd(CF.nearest_rotation(CF.matrix3(R0).T * CF.matrix3(R1))))]


# dcm_angle differentiates dcm_to_quat.  Along the tangent directions against the closed form at the
# nearest rotation its Jacobian is up to 6.9 eps (f64, pi - 1e-7 about (1,1,1)/sqrt 3): the rounded R1 is
# off SO(3) and J of the formula at R1 differs by J' (R1 - polar R1).  Its entries against the exact
# evaluation of its own steps at R1 (derive/jacobian_metrics: the metric) are within the goal.
@pytest.mark.parametrize("angle", [1e-7, 1e-3, 1.0, np.pi - 1e-3, np.pi - 1e-7])
def test_dcm_angle_jacobian_close_to_0_and_pi(registry, angle):
    """Tangent directions R1 [e_j]x, against the derivative along R1 exp(h [e_j]x); entries
    against the own steps' derivative along the 9 unit directions."""
    from derive import jacobian_metrics as JM
    from test_jacobians import Ref, reference_columns
    jk, base = registry["dcm_angle_jacobian_R1"], registry["dcm_angle"]
    own = Ref(registry, base, own=True)
    R0 = A.quat_to_dcm(A.quat_normalize(np.array([0.9, 0.1, -0.3, 0.2])))
    for ax in AXES[1:]:
        R1 = R0 @ A.quat_to_dcm(_qrel(angle, ax))
        J = np.asarray(A.dcm_angle_jacobian_R1(R0, R1), float).reshape(1, 9)
        M1 = CF.matrix3(_mp(R1))
        dirs = [CF.flat(M1 * CF.skew([mpf(int(i == j)) for i in range(3)])) for j in range(3)]
        with mpmath.workdps(50):
            ref = np.array([[float((_dcm_angle(_mp(R0), CF.flat(M1 * CF.rodrigues([H * (i == j) for i in range(3)])))[0]
                                    - _dcm_angle(_mp(R0), CF.flat(M1 * CF.rodrigues([-H * (i == j) for i in range(3)])))[0])
                                   / (2 * H)) for j in range(3)]])
        tangent = _err(J @ np.array(dirs, float).T, ref, "f64")
        entries = JM.error(J.ravel(), *reference_columns(own, jk, base, [R0, R1], ambient=True)[:2], EPS["f64"])
        err = JM.judged("dcm_angle", min(tangent, entries), [R0, R1], cone=angle)
        assert err <= JM.bound("dcm_angle", "f64"), (angle, ax, tangent, entries)


# ---------------------------------------------------------------- |x| refusal (item 4)
def test_abs_outside_a_rescaling_factor_is_refused():
    from derive.jacobian import jacobian
    from derive.registry import Arg, Branch, Cases, Domain, Kernel, Kind
    from derive.scaling import abs_scale, is_scale_factor
    x = Arg("x", (2,), Kind.VECTOR, "x")
    x0, x1 = x.symbols()
    y = sp.Symbol("y", real=True)
    assert is_scale_factor(abs_scale([x0, x1]) / 2) and not is_scale_factor(sp.Abs(x0) + x1)

    def kernel(arm):
        return Kernel(name="absk", inputs=[x], outputs=[Arg("y", (), Kind.SCALAR, "y")],
                      steps=[Cases((y,), (Branch(x0 > 0, (arm,), "a"), Branch(sp.true, (x0,), "b")))],
                      results={"y": [y]}, doc="-", seed_eq="-", domain=Domain.of("any", "x"))
    with pytest.raises(ValueError, match="outside a rescaling factor"):
        jacobian({}, kernel(sp.Abs(x1) * x0), x, "-", lambda jk: None)
    jacobian({}, kernel(x0 / abs_scale([x0, x1])), x, "-", lambda jk: None)     # the rescaling factor: allowed
