"""The convention sentences and doc texts of a configured library (issue 14):
derive/conventions.py's sentences, per-function lines, kernel and argument
docs rendered in a Convention (derive/config.py).  The default Convention
never comes here (convention_map returns the canonical registry)."""
import re

from .registry import Kind


def quat_layout(conv):
    return "[x, y, z, w]" if conv.scalar_last else "[w, x, y, z]"


def pure(conv, v="v"):
    """The pure quaternion of a vector in the storage order."""
    return f"[{v}, 0]" if conv.scalar_last else f"[0, {v}]"


def algebra(conv):
    return "JPL (i^2 = j^2 = k^2 = -1, i j = -k)" if conv.jpl else "Hamilton (i^2 = j^2 = k^2 = ijk = -1)"


def dcm_name(conv):
    return "C_n^b" if conv.r2b else "C_b^n"


def dcm_action(conv):
    return "v_b = R v_n" if conv.r2b else "v_n = R v_b"


def storage(conv):
    return "column-major (R[i + 3 j] in C)" if conv.column_major else "row-major (R[3 i + j] in C)"


def sentences(conv):
    """key -> sentence (the keys of derive/conventions.py)."""
    rot = (f"q (x) {pure(conv)} (x) q* = C_n^b v (the JPL sandwich rotates into the body frame)" if conv.jpl
           else f"v_n = q (x) {pure(conv, 'v_b')} (x) q*")
    comp = "C(q (x) p) = C(q) C(p)" if conv.composes_in_order else "C(q (x) p) = C(p) C(q)"
    order = "reversed [a3, a2, a1]" if conv.reversed_euler else "sequence order [a1, a2, a3]"
    rate_q = (f"dq/dt = 1/2 {pure(conv, 'omega')} (x) q" if conv.jpl
              else f"dq/dt = 1/2 q (x) {pure(conv, 'omega')}")
    rate_r = "dR/dt = -[omega]x R" if conv.r2b else "dR/dt = R [omega]x"
    return {
        "quaternion": f"Quaternions are {algebra(conv)}, stored {quat_layout(conv)} "
                      f"(components [cos(theta/2), sin(theta/2) axis] of the attitude C_b^n); {rot}; {comp}.",
        "rotation": "Every attitude is the rotation C_b^n from the body to the navigation frame, whatever "
                    "its parametrisation" + ("; DCM arguments are C_n^b = (C_b^n)^T." if conv.r2b else "."),
        "dcm": f"A direction cosine matrix is R = {dcm_name(conv)} acting as {dcm_action(conv)}, stored "
               f"{storage(conv)}.",
        "rotvec": "A rotation vector is phi = theta * axis, the rotation C_b^n by theta = |phi| about phi / |phi| "
                  "(right hand).",
        "euler": "Euler angles of sequence abc are intrinsic: C_b^n = R_a(a1) R_b(a2) R_c(a3), stored in "
                 f"{order}; first/third angle in (-pi, pi], third 0 at gimbal lock.",
        "rpy": "rpy = [roll, pitch, yaw] is the intrinsic zyx sequence stored reversed: "
               "C_b^n = Rz(yaw) Ry(pitch) Rx(roll) (its own order, whatever euler_angle_order).",
        "att": "att = [pitch theta, roll gamma, yaw psi] is the seed's section IV attitude, the intrinsic "
               "zxy sequence: C_b^n = Rz(psi) Rx(theta) Ry(gamma) (its own order).",
        "body_rate": f"omega is the body angular velocity, in the body frame [rad/s]: {rate_r}, {rate_q}.",
    }


def line(keys, conv):
    """The per-function `Convention:` line (derive/conventions.line in `conv`)."""
    short = {
        "quaternion": f"{'JPL' if conv.jpl else 'Hamilton'}, "
                      f"{'scalar-last' if conv.scalar_last else 'scalar-first'} {quat_layout(conv)}",
        "rotation": "attitude C_b^n" + ("; DCMs as C_n^b" if conv.r2b else " (active rotation)"),
        "dcm": f"R = {dcm_name(conv)} ({dcm_action(conv)}), "
               f"{'column-major' if conv.column_major else 'row-major'}",
        "body_rate": "omega: body angular velocity (body frame) [rad/s]",
    }
    return "; ".join(short[k] for k in keys if k in short)


def _common(text, conv):
    if conv.scalar_last:
        text = text.replace("[w, x, y, z]", "[x, y, z, w]").replace("[w, -x, -y, -z]", "[-x, -y, -z, w]")
        text = text.replace("[0, omega]", "[omega, 0]").replace("[0, v]", "[v, 0]")
    if conv.column_major:
        text = text.replace("row-major", "column-major")
    return text


def arg_doc(kernel, arg, conv):
    from .convention_map import is_dcm, is_sequence_angles, is_sequence_rates
    doc = _common(arg.doc, conv)
    if is_dcm(kernel, arg) and conv.r2b:
        doc = re.sub(r"^rotation matrix", "rotation matrix C_n^b", doc)
        doc = doc.replace("R exp([omega dt]x)", "exp(-[omega dt]x) R").replace("dR/dt", "dR/dt of C_n^b")
    if conv.reversed_euler and (is_sequence_angles(arg) or is_sequence_rates(kernel, arg)):
        doc = doc.replace("in sequence order", "in reversed sequence order [a3, a2, a1]")
        if arg.kind is Kind.EULER and "reversed" not in doc:
            doc += ", stored reversed [a3, a2, a1]"
    doc = toolkit_text(kernel.name, doc, conv)
    if conv.jpl and kernel.name == "quat_multiply" and arg.name == "r":
        doc = "p (x) q (JPL)"
    if conv.jpl and kernel.name == "quat_rotate" and arg.name == "v_rot":
        doc = "q (x) v (x) q* (JPL) = C_n^b v"
    return doc


JPL_DOCS = {
    "quat_multiply": "JPL product p (x) q (i j = -k; its components are the Hamilton product q (x) p).",
    "quat_rotate": "Rotate v into the body frame, C_n^b v = q (x) {v} (x) q* in the JPL algebra (the Hamilton "
                   "rotation by q*), as 2 (v/2 + s), s = -w (u x v) + u x (u x v), the Hamilton form at q* "
                   "(one rounding, no intermediate overflow).",
    "quat_derivative": "Quaternion kinematics qdot = 1/2 {omega} (x) q (JPL algebra), omega the body rate; "
                       "derived from q(t + h) = q_exp(omega h) (x) q(t). Keeps |q| (q . qdot = 0); an attitude "
                       "q has |q| = 1.",
}


# the SO(3) toolkit's formulas in the configured algebra / DCM direction (same numbers: physical operations)
JPL_TEXT = {
    "quat_boxplus": [("q (x) exp(dtheta/2) (right,", "exp(dtheta/2) (x) q in the JPL algebra (the Hamilton product of q and exp(dtheta/2), in that order;"),
                     ("q (x) exp(dtheta/2)", "exp(dtheta/2) (x) q (JPL)")],
    "quat_boxminus": [("log(q0* (x) q1)", "log(q1 (x) q0*) (JPL)")],
    "quat_slerp": [("q0 (x) exp(t log(q0* (x) q1))", "exp(t log(q1 (x) q0*)) (x) q0 (JPL algebra)")],
    "quat_angle": [("q0* (x) q1", "q1 (x) q0* (JPL)")],
}
R2B_TEXT = {
    "dcm_boxplus": [("R exp([dtheta]x) (right,", "exp(-[dtheta]x) R (C_n^b;"), ("R exp([dtheta]x)", "exp(-[dtheta]x) R")],
    "dcm_boxminus": [("log(R0^T R1)", "log(R0 R1^T)")],
    "dcm_angle": [("R0^T R1", "R0 R1^T")],
    "quat_from_two_vectors": [("R(q) a/|a| = b/|b|", "C_b^n(q) a/|a| = b/|b| (R(q)^T a/|a| = b/|b| for R(q) = C_n^b)"),
                              ("Minimal rotation taking", "Minimal rotation (C_b^n) taking")],
}


def toolkit_text(name, text, conv):
    for table, on in ((JPL_TEXT, conv.jpl), (R2B_TEXT, conv.r2b)):
        for old, new in table.get(name, []) if on else []:
            text = text.replace(old, new)
    return text


def kernel_doc(kernel, conv):
    doc = kernel.doc
    if conv.jpl and kernel.name in JPL_DOCS:
        doc = JPL_DOCS[kernel.name].format(v=pure(conv), omega=pure(conv, "omega"))
    elif conv.jpl:
        doc = doc.replace("q (x) q(omega dt)", "q(omega dt) (x) q (JPL)")
        doc = doc.replace("Hamilton", "JPL")
    doc = toolkit_text(kernel.name, _common(doc, conv), conv)
    has_dcm = any(is_dcm_arg(kernel, a) for a in (*kernel.inputs, *kernel.outputs))
    if conv.r2b and has_dcm:
        doc = doc.replace("Rdot = R [omega]x", "Rdot = -[omega]x R").replace(
            "R(t + h) = R(t) exp([omega]x h)", "R(t + h) = exp(-[omega]x h) R(t)").replace(
            "R exp([omega dt]x)", "exp(-[omega dt]x) R").replace("C_b^n of", "C_n^b of")
        doc += " DCMs are C_n^b = (C_b^n)^T (reference to body)."
    return doc


def is_dcm_arg(kernel, arg):
    from .convention_map import is_dcm
    return is_dcm(kernel, arg)


def jacobian_doc(jk, conv):
    """A Jacobian kernel's doc (derive/kernels/jacobians.py) in the convention: rows and columns
    are the arguments as stored; J itself row-major; the tangent seed as its users write it."""
    doc = jk.doc
    if jk.jacobian_of[2] == "tangent":
        small = "[dtheta/2, 1]" if conv.scalar_last else "[1, dtheta/2]"
        doc += (f" In this algebra q_true = delta q (x) q_hat with delta q = {small} to first order (the MSCKF "
                "error quaternion of Trawny & Roumeliotis), C_n^b(true) = (I - [dtheta]x) C_n^b(q_hat)."
                if conv.jpl else f" delta q = {small} to first order: q_true = q_hat (x) delta q.")
    if conv.column_major:
        doc = doc.replace("flattened row-major", "in their stored order (matrices column-major)")
    return doc + (" Rows and columns follow the arguments as this library stores them "
                  "(docs/conventions.md); J itself is row-major, J[n i + j], whatever matrix_storage.")


def jacobian_sentences(conv):
    """The Jacobians of a configured library (docs/conventions.md of DIR)."""
    small = "[dtheta/2, 1]" if conv.scalar_last else "[1, dtheta/2]"
    seed = ("q_true = delta q (x) q_hat in the JPL product (the MSCKF error quaternion of Trawny & "
            "Roumeliotis; q_hat (x) delta q in Hamilton terms)" if conv.jpl else "q_true = q_hat (x) delta q")
    return [
        "Ambient `NAME_jacobian[_ARG]`: J[i, j] = d out_i / d in_j over the flat arguments as this library "
        "stores them (the storage table above); J is stored row-major, J[n i + j] for n inputs, whatever "
        "matrix_storage (NumPy / CasADi: an (m, n) array).",
        f"Tangent `NAME_tangent_jacobian[_q]`: d/d dtheta at 0 of NAME(q_true, ...) with {seed}, delta q = "
        f"exp(dtheta/2) = {small} to first order: C_b^n(true) = C_b^n(q_hat) exp([dtheta]x), "
        "C_n^b(true) = exp(-[dtheta]x) C_n^b(q_hat); dtheta is the attitude error in the body frame.",
        "Derived from this library's own (mapped) functions, so they are the Jacobians in this convention "
        "by construction; the C test compares them with mpmath central differences of those functions.",
    ]
