"""Wahba's problem with CasADi: the attitude that best maps body-frame vector
observations onto their reference directions, parametrised by a rotation
vector phi through the generated `rotvec_to_dcm`, solved with IPOPT started
exactly at phi = 0 (where sin(t)/t-style code has 0/0 in its derivatives).

    minimise  1/2 sum_i w_i |r_i - R(phi) b_i|^2

The result is compared with the SVD solution (Markley 1988).
"""
import sys
from pathlib import Path

import casadi as ca
import numpy as np

try:
    import attitude.casadi as att
except ImportError:
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "generated" / "python"))
    import attitude.casadi as att


def observations(n=8, noise=1e-3, seed=3):
    """Reference unit vectors r_i, body measurements b_i = R_true^T r_i + noise."""
    rng = np.random.default_rng(seed)
    phi_true = np.array([0.4, -1.1, 2.0])
    R_true = np.array(att.rotvec_to_dcm(ca.DM(phi_true)))
    r = rng.normal(size=(n, 3))
    r /= np.linalg.norm(r, axis=1, keepdims=True)
    b = r @ R_true + noise * rng.normal(size=(n, 3))       # rows: (R^T r_i)^T
    b /= np.linalg.norm(b, axis=1, keepdims=True)
    w = rng.uniform(0.5, 1.5, n)
    return r, b, w, R_true


def solve_wahba(r, b, w):
    phi = ca.MX.sym("phi", 3)
    R = att.rotvec_to_dcm(phi)
    f = 0
    for ri, bi, wi in zip(r, b, w):
        f += 0.5 * wi * ca.sumsqr(ca.DM(ri) - ca.mtimes(R, ca.DM(bi)))
    solver = ca.nlpsol("wahba", "ipopt", {"x": phi, "f": f},
                       {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                        "ipopt.tol": 1e-14, "ipopt.check_derivatives_for_naninf": "yes"})
    sol = solver(x0=np.zeros(3))
    phi_opt = np.array(sol["x"]).ravel()
    return phi_opt, np.array(att.rotvec_to_dcm(ca.DM(phi_opt))), solver.stats()


def svd_solution(r, b, w):
    B = sum(wi * np.outer(ri, bi) for ri, bi, wi in zip(r, b, w))
    U, _, Vt = np.linalg.svd(B)
    d = np.linalg.det(U) * np.linalg.det(Vt)
    return U @ np.diag([1, 1, d]) @ Vt


def main():
    r, b, w, R_true = observations()
    phi, R, stats = solve_wahba(r, b, w)
    R_svd = svd_solution(r, b, w)
    print(f"IPOPT: {stats['return_status']} in {stats['iter_count']} iterations from phi = 0")
    print(f"|R_ipopt - R_svd|_max = {np.abs(R - R_svd).max():.2e}, |R_ipopt - R_true|_max = {np.abs(R - R_true).max():.2e}")


if __name__ == "__main__":
    main()
