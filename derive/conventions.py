"""The conventions, one sentence per key: the single source every target's docs
render from (banners, per-function `Convention:` lines, docs/conventions.md).

A kernel names the keys that apply to it (`Kernel.conventions`).  `line(keys)`
renders the per-function line from the keys that have a short form (`LINE`),
joined by "; "; the other keys (rotvec, euler, rpy, att) carry only their
sentence, for banners and docs, and add nothing to that line.
"""

SENTENCES = {
    "quaternion": "Quaternions are Hamilton (i^2 = j^2 = k^2 = ijk = -1), scalar-first [w, x, y, z]; "
                  "v_n = q (x) [0, v_b] (x) q*, and p (x) q is q followed by p.",
    "rotation": "Every attitude is the active rotation R = C_b^n from the body to the navigation "
                "frame, whatever its parametrisation.",
    "dcm": "A direction cosine matrix is R = C_b^n acting as v_n = R v_b, stored row-major "
           "(R[3 i + j] in C).",
    "rotvec": "A rotation vector is phi = theta * axis, the rotation by theta = |phi| about phi / |phi| "
              "(right hand).",
    "euler": "Euler angles of sequence abc are intrinsic: R = R_a(a1) R_b(a2) R_c(a3), stored in "
             "sequence order; first/third angle in (-pi, pi], third 0 at gimbal lock.",
    "rpy": "rpy = [roll, pitch, yaw] is the intrinsic zyx sequence stored reversed: "
           "R = Rz(yaw) Ry(pitch) Rx(roll).",
    "att": "att = [pitch theta, roll gamma, yaw psi] is the seed's section IV attitude, the intrinsic "
           "zxy sequence: R = Rz(psi) Rx(theta) Ry(gamma).",
    "body_rate": "omega is the body angular velocity, in the body frame [rad/s]: dR/dt = R [omega]x, "
                 "dq/dt = 1/2 q (x) [0, omega].",
    "tangent": "Perturbations are right (body-frame) increments: q boxplus dtheta = q (x) exp(dtheta/2), "
               "R boxplus dtheta = R exp([dtheta]x), q1 boxminus q0 = log(q0* (x) q1) (|dtheta| <= pi); "
               "tangent Jacobians are d/d dtheta of these, row-major (outputs x inputs).",
}

# Short forms printed on each function's `Convention:` line (today's text).
LINE = {
    "quaternion": "Hamilton, scalar-first [w, x, y, z]",
    "rotation": "active rotation R = C_b^n",
    "dcm": "active rotation, R = C_b^n (v_n = R v_b), row-major",
    "body_rate": "omega: body angular velocity (body frame) [rad/s]",
}

DEFAULT = ("quaternion", "rotation")   # attitude conversions


def check(keys):
    unknown = [k for k in keys if k not in SENTENCES]
    if unknown:
        raise ValueError(f"unknown convention keys {unknown}; known: {sorted(SENTENCES)}")


def line(keys):
    """The per-function `Convention:` text of a kernel with these keys."""
    return "; ".join(LINE[k] for k in keys if k in LINE)
