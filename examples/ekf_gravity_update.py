"""Attitude EKF gravity update with the NumPy package, vectorised over a batch of
filters (the NumPy twin of examples/c/ekf_gravity_update.c).

Nominal state q (N, 4), error state dtheta (body-frame rotation vector,
q_true = q (x) exp(dtheta/2)), covariance P (N, 3, 3).  Measurement model
h(q) = R(q)^T g (attitude.quat_inverse_rotate) with its tangent Jacobian
H = d h(q (x) exp(dtheta/2)) / d dtheta at 0 (TANGENT_JACOBIAN below); update
q <- attitude.quat_boxplus(q, K (a - h)), Joseph-form covariance.

    python examples/ekf_gravity_update.py
"""
import numpy as np

import attitude

G_NAV = np.array([0.0, 0.0, 9.81])      # specific force at rest, z up [m/s^2]
SIGMA = 0.05                            # accelerometer noise [m/s^2]
TANGENT_JACOBIAN = "quat_inverse_rotate_tangent_jacobian_q"


def gravity_model(q):
    """h (N, 3) and H (N, 3, 3) at the nominal attitudes q (N, 4)."""
    g = np.broadcast_to(G_NAV, (len(q), 3))
    H = getattr(attitude, TANGENT_JACOBIAN)(q, g)
    return attitude.quat_inverse_rotate(q, g), np.reshape(H, (len(q), 3, 3))


def update(q, P, a, r=SIGMA**2):
    """One measurement update of every filter: accelerometer samples a (N, 3)."""
    h, H = gravity_model(q)
    PHt = P @ H.transpose(0, 2, 1)
    S = H @ PHt + r * np.eye(3)
    K = np.linalg.solve(S, PHt.transpose(0, 2, 1)).transpose(0, 2, 1)      # P H^T S^-1 (S symmetric)
    dtheta = np.einsum("nij,nj->ni", K, a - h)
    IKH = np.eye(3) - K @ H
    P = IKH @ P @ IKH.transpose(0, 2, 1) + r * K @ K.transpose(0, 2, 1)
    return attitude.quat_boxplus(q, dtheta), (P + P.transpose(0, 2, 1)) / 2


def tilt_error(q, q_true):
    """Angle [rad] between the body-frame gravity directions of q and q_true."""
    g = np.broadcast_to(G_NAV, (len(q), 3))
    a, b = attitude.quat_inverse_rotate(q, g), attitude.quat_inverse_rotate(q_true, g)
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.einsum("ni,ni->n", a, b))


def run(n_filters=64, updates=200, seed=0):
    """Static sensors at random attitudes, filters started 30 deg off in tilt:
    (q_true, q, P, [tilt error per update])."""
    rng = np.random.default_rng(seed)
    q_true = attitude.rotvec_to_quat(rng.normal(size=(n_filters, 3)))
    start = rng.normal(size=(n_filters, 3)) * [1, 1, 0]
    q = attitude.quat_boxplus(q_true, np.radians(30) * start / np.linalg.norm(start, axis=1, keepdims=True))
    P = np.broadcast_to(0.25 * np.eye(3), (n_filters, 3, 3)).copy()         # (0.5 rad)^2
    g_body = attitude.quat_inverse_rotate(q_true, np.broadcast_to(G_NAV, (n_filters, 3)))
    errors = [tilt_error(q, q_true)]
    for _ in range(updates):
        q, P = update(q, P, g_body + SIGMA * rng.normal(size=g_body.shape))
        errors.append(tilt_error(q, q_true))
    return q_true, q, P, np.array(errors)


if __name__ == "__main__":
    _, _, P, err = run()
    for k in (0, 1, 10, 50, 200):
        print(f"update {k:3d}: tilt error max {np.degrees(err[k].max()):8.4f} deg, "
              f"median {np.degrees(np.median(err[k])):8.4f} deg")
