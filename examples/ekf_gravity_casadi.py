"""The attitude EKF gravity update of examples/c/ekf_gravity_update.c with the
symbolic CasADi functions, and the same measurement model inside an
optimisation.

* `update_function()`: one EKF update as a casadi.Function (q, P, a) -> (q+, P+)
  built from attitude.casadi.quat_inverse_rotate, the closed-form tangent
  Jacobian (TANGENT_JACOBIAN) and quat_boxplus; it can be saved, mapped or
  code-generated like any Function.
* `ad_jacobian()`: CasADi's AD of h(q boxplus d) w.r.t. d at d = 0, the quantity
  the closed form provides (equal to rounding: tests/test_ekf_examples.py).
* `batch_tilt()`: the tilt from a window of accelerometer samples as a
  least-squares problem over the error state (IPOPT, exact Jacobians by AD).

    python examples/ekf_gravity_casadi.py
"""
import casadi as ca
import numpy as np

import attitude.casadi as att

G_NAV = [0.0, 0.0, 9.81]
SIGMA = 0.05
TANGENT_JACOBIAN = "quat_inverse_rotate_tangent_jacobian_q"


def _as_3x3(J):
    return ca.reshape(J, 3, 3).T if J.shape == (9, 1) else J        # row-major flat or 3x3


def model(q):
    """h(q) = R(q)^T g and its closed-form tangent Jacobian H (3x3), symbolic."""
    g = ca.DM(G_NAV)
    return att.quat_inverse_rotate(q, g), _as_3x3(getattr(att, TANGENT_JACOBIAN)(q, g))


def update_function(r=SIGMA**2):
    q, P, a = ca.SX.sym("q", 4), ca.SX.sym("P", 3, 3), ca.SX.sym("a", 3)
    h, H = model(q)
    S = H @ P @ H.T + r * ca.DM.eye(3)
    K = P @ H.T @ ca.inv(S)
    IKH = ca.DM.eye(3) - K @ H
    P_new = IKH @ P @ IKH.T + r * K @ K.T
    return ca.Function("ekf_gravity_update", [q, P, a], [att.quat_boxplus(q, K @ (a - h)), (P_new + P_new.T) / 2],
                       ["q", "P", "a"], ["q_new", "P_new"])


def ad_jacobian():
    """Function q -> (closed-form H, CasADi AD of h(q boxplus d) at d = 0)."""
    q, d = ca.SX.sym("q", 4), ca.SX.sym("d", 3)
    h_perturbed = att.quat_inverse_rotate(att.quat_boxplus(q, d), ca.DM(G_NAV))
    J_ad = ca.substitute(ca.jacobian(h_perturbed, d), d, ca.DM.zeros(3))
    return ca.Function("H_vs_ad", [q], [model(q)[1], J_ad])


def tilt_error(q, q_true):
    a = np.array(att.quat_inverse_rotate(q, G_NAV)).ravel()
    b = np.array(att.quat_inverse_rotate(q_true, G_NAV)).ravel()
    return float(np.arctan2(np.linalg.norm(np.cross(a, b)), a @ b))


def simulate(q_true, n, seed=0):
    g_body = np.array(att.quat_inverse_rotate(q_true, G_NAV)).ravel()
    return g_body + SIGMA * np.random.default_rng(seed).normal(size=(n, 3))


def filter_run(q_true, q0, samples):
    """The EKF over the samples: final q and the tilt error after each update."""
    f = update_function()
    q, P, errors = ca.DM(q0), ca.DM.eye(3) * 0.25, [tilt_error(q0, q_true)]
    for a in samples:
        q, P = f(q, P, a)
        errors.append(tilt_error(q, q_true))
    return np.array(q).ravel(), np.array(errors)


def batch_tilt(q0, samples, prior=1e-6):
    """argmin_d sum |a_k - h(q0 boxplus d)|^2 / sigma^2 + prior |d|^2 (the prior fixes the
    unobservable yaw); returns q0 boxplus d."""
    d = ca.SX.sym("d", 3)
    h = att.quat_inverse_rotate(att.quat_boxplus(ca.DM(q0), d), ca.DM(G_NAV))
    cost = sum(ca.sumsqr(ca.DM(a) - h) for a in samples) / SIGMA**2 + prior * ca.sumsqr(d)
    solver = ca.nlpsol("tilt", "ipopt", {"x": d, "f": cost},
                       {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes"})
    res = solver(x0=ca.DM.zeros(3))
    return np.array(att.quat_boxplus(q0, res["x"])).ravel(), solver.stats()["success"]


if __name__ == "__main__":
    q_true = np.array(att.rotvec_to_quat([0.35, -0.6, 1.0])).ravel()
    q0 = np.array(att.rotvec_to_quat([-0.2, 0.3, 0.0])).ravel()
    samples = simulate(q_true, 200)
    H, J_ad = ad_jacobian()(q0)
    print("closed-form H - CasADi AD:", float(np.abs(np.array(H) - np.array(J_ad)).max()))
    q, err = filter_run(q_true, q0, samples)
    print(f"EKF tilt error: start {np.degrees(err[0]):.3f} deg, after 200 updates {np.degrees(err[-1]):.4f} deg")
    qb, ok = batch_tilt(q0, samples)
    print(f"batch least squares (IPOPT, success={ok}): tilt error {np.degrees(tilt_error(qb, q_true)):.4f} deg")
