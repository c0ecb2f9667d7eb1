"""Self-test of tests/convention_oracle.py against textbook facts and other
libraries, per convention (independent of derive/ and the generated code):
the JPL product rule, the MSCKF DCM formula (Trawny & Roumeliotis 2005,
eq. 62), the composition rule of each algebra x dcm pair, scipy's Rotation
(scalar-last), transforms3d, and Eigen's Quaterniond / Matrix3d memory
(compiled C++, column-major)."""
import subprocess

import mpmath
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import closed_forms as cf
from convention_oracle import Convention
from toolchain import cxx

EPS = np.finfo(np.float64).eps
ROS = {"quaternion_order": "xyzw", "matrix_storage": "column_major"}
MSCKF = {"quaternion_order": "xyzw", "quaternion_algebra": "jpl", "dcm": "reference_to_body"}
RNG = np.random.default_rng(14)


def unit_quats(n):
    q = RNG.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def mat(flat, order="C"):
    return np.array([float(c) for c in flat]).reshape(3, 3, order=order)


def floats(x):
    return np.array([float(c) for c in x])


@pytest.mark.parametrize("order", ["wxyz", "xyzw"])
@pytest.mark.parametrize("algebra, sign", [("hamilton", 1), ("jpl", -1)])
def test_product_rule_i_j(order, algebra, sign):
    """Hamilton: i j = k; JPL: i j = -k (Breckenridge 1979; Trawny eq. 8), in either storage."""
    c = Convention({"quaternion_order": order, "quaternion_algebra": algebra})
    unit = {a: c.store("quat", [0, *[1 if b == a else 0 for b in "ijk"]]) for a in "ijk"}
    assert floats(c.expected("quat_multiply", unit["i"], unit["j"])).tolist() == [sign * v for v in unit["k"]]
    assert floats(c.expected("quat_multiply", unit["j"], unit["k"])).tolist() == [sign * v for v in unit["i"]]


def test_msckf_dcm_formula():
    """Trawny & Roumeliotis, 'Indirect Kalman Filter for 3D Attitude Estimation' eq. 62:
    C(q) = (2 q4^2 - 1) I - 2 q4 [q]x + 2 q q^T for q = [q1 q2 q3 q4] (JPL, scalar last)."""
    c = Convention(MSCKF)
    for q in unit_quats(20):
        v, q4 = q[:3], q[3]
        S = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
        trawny = (2 * q4 ** 2 - 1) * np.eye(3) - 2 * q4 * S + 2 * np.outer(v, v)
        np.testing.assert_allclose(mat(c.expected("quat_to_dcm", q)), trawny, atol=4 * EPS)
        # quat_rotate of the JPL algebra applies the same C(q): v_body = C(q) v_ref
        w = RNG.normal(size=3)
        np.testing.assert_allclose(floats(c.expected("quat_rotate", q, w)), trawny @ w, atol=8 * EPS)


def test_msckf_error_quaternion():
    """MSCKF: q_true = dq (x) q with dq ~ [dtheta/2; 1] (JPL) gives C(q_true) ~ (I - [dtheta]x) C(q)."""
    c = Convention(MSCKF)
    q, dth = unit_quats(1)[0], 1e-6 * RNG.normal(size=3)
    dq = np.array([*dth / 2, 1.0])
    q_true = floats(c.expected("quat_multiply", dq, q))
    S = np.array([[0, -dth[2], dth[1]], [dth[2], 0, -dth[0]], [-dth[1], dth[0], 0]])
    C, C_true = mat(c.expected("quat_to_dcm", q)), mat(c.expected("quat_to_dcm", q_true))
    np.testing.assert_allclose(C_true, (np.eye(3) - S) @ C, atol=1e-11)


@pytest.mark.parametrize("algebra, dcm, same", [("hamilton", "body_to_reference", True),
                                                ("jpl", "reference_to_body", True),
                                                ("hamilton", "reference_to_body", False),
                                                ("jpl", "body_to_reference", False)])
def test_composition_rule(algebra, dcm, same):
    """C(q (x) p) = C(q) C(p) for the matched pairs, C(p) C(q) for the mixed ones."""
    c = Convention({"quaternion_algebra": algebra, "dcm": dcm, "quaternion_order": "xyzw"})
    for q, p in zip(unit_quats(10), unit_quats(10)):
        Cq, Cp = mat(c.expected("quat_to_dcm", q)), mat(c.expected("quat_to_dcm", p))
        Cqp = mat(c.expected("quat_to_dcm", floats(c.expected("quat_multiply", q, p))))
        np.testing.assert_allclose(Cqp, Cq @ Cp if same else Cp @ Cq, atol=8 * EPS)
        assert np.abs(Cqp - (Cp @ Cq if same else Cq @ Cp)).max() > 1e-3


def test_scipy_scalar_last():
    """scipy Rotation: as_quat() is [x, y, z, w] of the active rotation (Hamilton),
    as_matrix() its C_b^n, apply() = C_b^n v, r1 * r2 = Hamilton q1 (x) q2,
    from_euler('ZYX', [yaw, pitch, roll]) intrinsic, as_rotvec()."""
    c = Convention({"quaternion_order": "xyzw"})
    for q, p in zip(unit_quats(10), unit_quats(10)):
        r, s, v = Rotation.from_quat(q), Rotation.from_quat(p), RNG.normal(size=3)
        np.testing.assert_allclose(mat(c.expected("quat_to_dcm", q)), r.as_matrix(), atol=4 * EPS)
        np.testing.assert_allclose(floats(c.expected("quat_rotate", q, v)), r.apply(v), atol=8 * EPS)
        np.testing.assert_allclose(floats(c.expected("quat_multiply", q, p)), (r * s).as_quat(canonical=False), atol=4 * EPS)
        np.testing.assert_allclose(floats(c.expected("quat_to_rotvec", q)), r.as_rotvec(), atol=8 * EPS)
        got = floats(c.expected("dcm_to_quat", r.as_matrix().ravel()))
        assert min(np.abs(got - r.as_quat()).max(), np.abs(got + r.as_quat()).max()) < 4 * EPS
        a = RNG.uniform(-1.5, 1.5, size=3)
        np.testing.assert_allclose(mat(c.expected("euler_zyx_to_dcm", a)),
                                   Rotation.from_euler("ZYX", a).as_matrix(), atol=4 * EPS)


def test_transforms3d():
    """transforms3d: quat2mat of [w, x, y, z]; euler2mat(roll, pitch, yaw, 'sxyz') = Rz Ry Rx."""
    from transforms3d.euler import euler2mat
    from transforms3d.quaternions import qmult, quat2mat
    c = Convention()
    q, p = unit_quats(2)
    np.testing.assert_allclose(mat(c.expected("quat_to_dcm", q)), quat2mat(q), atol=4 * EPS)
    np.testing.assert_allclose(floats(c.expected("quat_multiply", q, p)), qmult(q, p), atol=4 * EPS)
    rpy = [0.3, -0.7, 2.1]
    np.testing.assert_allclose(mat(c.expected("rpy_to_dcm", rpy)), euler2mat(*rpy, "sxyz"), atol=4 * EPS)


def test_euler_storage_orders():
    """reversed zyx storage is [roll, pitch, yaw] = the rpy alias; att = [pitch, roll, yaw] of zxy."""
    rev = Convention({"euler_angle_order": "reversed"})
    rpy = [0.3, -0.7, 2.1]
    assert rev.expected("euler_zyx_to_dcm", rpy) == rev.expected("rpy_to_dcm", rpy) == \
        Convention().expected("euler_zyx_to_dcm", rpy[::-1])
    R = cf.flat(Convention().rotation("rpy", [mpmath.mpf(v) for v in rpy[::-1]]))
    np.testing.assert_allclose(floats(rev.expected("dcm_to_euler_zyx", R)), rpy, atol=4 * EPS)
    att = [0.2, -0.4, 1.0]                 # R = Rz(yaw) Rx(pitch) Ry(roll)
    zxy = Convention().expected("euler_zxy_to_dcm", [att[2], att[0], att[1]])
    assert Convention({"euler_angle_order": "reversed"}).expected("att_to_dcm", att) == zxy


@pytest.mark.parametrize("dcm", ["body_to_reference", "reference_to_body"])
@pytest.mark.parametrize("storage", ["row_major", "column_major"])
def test_dcm_derivative_direction(dcm, storage):
    """dcm_derivative is d/dt of the configured DCM: C [w]x for C_b^n, -[w]x C for C_n^b;
    it matches a finite difference of dcm_integrate in the same convention."""
    c = Convention({"dcm": dcm, "matrix_storage": storage})
    w = RNG.normal(size=3)
    R = c.store("dcm", cf.quat_dcm([mpmath.mpf(v) for v in unit_quats(1)[0]]))
    order = "F" if storage == "column_major" else "C"
    S = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    C = mat(R, order)
    np.testing.assert_allclose(mat(c.expected("dcm_derivative", R, w), order),
                               C @ S if dcm == "body_to_reference" else -S @ C, atol=8 * EPS)
    h = 1e-7
    fd = (mat(c.expected("dcm_integrate", R, w, h), order) - mat(c.expected("dcm_integrate", R, w, -h), order)) / (2 * h)
    np.testing.assert_allclose(fd, mat(c.expected("dcm_derivative", R, w), order), atol=1e-7)


def test_euler_rates_are_the_body_rate():
    """omega of euler_SEQ_rates_to_omega is [omega]x = R^T dR/dt (mpmath derivative), and
    omega_to_euler_SEQ_rates inverts it."""
    c = Convention()
    a, rates = [0.4, -0.3, 1.2], [0.5, -1.1, 0.7]
    for seq in ("zyx", "zxz"):
        def R(t):
            return cf.mpmath.matrix(c.rotation(f"euler:{seq}", [x + r * t for x, r in zip(a, rates)]))
        with mpmath.workdps(40):
            dR = mpmath.matrix([[mpmath.diff(lambda t: R(t)[i, j], 0) for j in range(3)] for i in range(3)])
            W = R(0).T * dR
        omega = floats(c.expected(f"euler_{seq}_rates_to_omega", a, rates))
        np.testing.assert_allclose(omega, [float(W[2, 1]), float(W[0, 2]), float(W[1, 0])], atol=1e-13)
        np.testing.assert_allclose(floats(c.expected(f"omega_to_euler_{seq}_rates", a, omega)), rates, atol=1e-13)


EIGEN_PROGRAM = r"""
#include <Eigen/Geometry>
#include <cstdio>
int main() {
  double qa[4], qb[4], v[3];
  for (double *p : {qa, qb}) for (int i = 0; i < 4; ++i) std::scanf("%lf", p + i);
  for (int i = 0; i < 3; ++i) std::scanf("%lf", v + i);
  Eigen::Map<Eigen::Quaterniond> a(qa), b(qb);          // memory: coeffs() = [x, y, z, w]
  Eigen::Matrix3d R = a.toRotationMatrix();              // column-major memory
  Eigen::Quaterniond ab = a * b;
  Eigen::Vector3d w = a * Eigen::Map<Eigen::Vector3d>(v);
  for (int i = 0; i < 9; ++i) std::printf("%.17g\n", R.data()[i]);
  for (int i = 0; i < 4; ++i) std::printf("%.17g\n", ab.coeffs()[i]);
  for (int i = 0; i < 3; ++i) std::printf("%.17g\n", w[i]);
}
"""


def test_eigen_memory(tmp_path):
    """ROS/Eigen = xyzw + column_major: Quaterniond's memory and toRotationMatrix().data()
    are what the oracle stores for quat_to_dcm, quat_multiply and quat_rotate."""
    compile_cmd, link_cmd = cxx()
    src, exe = tmp_path / "eigen.cpp", tmp_path / "eigen"
    src.write_text(EIGEN_PROGRAM)
    subprocess.run([*compile_cmd, "-std=c++11", "-I/usr/include/eigen3", str(src), "-o", str(exe)],
                   check=True, capture_output=True)
    c = Convention(ROS)
    qa, qb = unit_quats(2)
    v = RNG.normal(size=3)
    out = subprocess.run([str(exe)], input=" ".join(repr(float(x)) for x in [*qa, *qb, *v]), capture_output=True,
                         text=True, check=True).stdout.split()
    got = np.array([float(x) for x in out])
    np.testing.assert_allclose(got[:9], floats(c.expected("quat_to_dcm", qa)), atol=4 * EPS)
    np.testing.assert_allclose(got[9:13], floats(c.expected("quat_multiply", qa, qb)), atol=4 * EPS)
    np.testing.assert_allclose(got[13:], floats(c.expected("quat_rotate", qa, v)), atol=8 * EPS)


def test_matlab_aerospace_examples():
    """MATLAB Aerospace Toolbox documentation examples (scalar first): quatmultiply([1 0 1 0],
    [1 0.5 0.5 0.75]) = [0.5 1.25 1.5 0.25] (help/aerotbx/ug/quatmultiply.html, Hamilton), and
    quat2dcm([1 0 1 0]) = [0 0 -1; 0 1 0; 1 0 0], "inertial axes to body axes" (quat2dcm.html):
    our quat_to_dcm with dcm = reference_to_body."""
    c = Convention({"dcm": "reference_to_body"})
    assert floats(c.expected("quat_multiply", [1, 0, 1, 0], [1, 0.5, 0.5, 0.75])).tolist() == [0.5, 1.25, 1.5, 0.25]
    np.testing.assert_allclose(mat(c.expected("quat_to_dcm", [1, 0, 1, 0])), [[0, 0, -1], [0, 1, 0], [1, 0, 0]],
                               atol=4 * EPS)


def test_coning_increments_follow_the_matrix_storage():
    """dtheta of coning_rotvec_nN is an N x 3 matrix (row i = increment i): column-major
    storage reads element (i, j) at [j N + i]; the result does not depend on the storage."""
    d = RNG.normal(size=(3, 3)) * 0.01
    row, col = Convention(), Convention({"matrix_storage": "column_major"})
    assert row.expected("coning_rotvec_n3", d.ravel()) == col.expected("coning_rotvec_n3", d.ravel(order="F"))
    assert row.expected("coning_rotvec_n3", d.ravel()) != col.expected("coning_rotvec_n3", d.ravel())
