"""CasADi: our generated Functions (attitude.casadi.function(NAME), loaded from
attitude/casadi_functions/NAME.casadi) against a straightforward hand-written CasADi
expression of the same formula: evaluation time (one numeric DM call, and per
evaluation inside f.map(N)), the same for f.jacobian(), graph sizes
(n_instructions), and whether value or Jacobian is NaN / inf at the special
points (zero rotation, identity, 180 degrees)."""
import math
import statistics
import timeit

import numpy as np

MAP_N = 10_000


def _skew(ca, v):
    return ca.vertcat(ca.horzcat(0, -v[2], v[1]), ca.horzcat(v[2], 0, -v[0]), ca.horzcat(-v[1], v[0], 0))


def _vee_asym(ca, R):
    return ca.vertcat(R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1])


def hand_written(ca):
    """[(label, kernel, description, input shape, builder(sym) -> expression)]"""
    def quat_to_dcm(q):        # seed eq. (31), entry (2,3) corrected
        w, x, y, z = q[0], q[1], q[2], q[3]
        return ca.vertcat(
            ca.horzcat(w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)),
            ca.horzcat(2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)),
            ca.horzcat(2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z))

    def rotvec_to_dcm(phi):    # seed eq. (24), t = norm_2(phi)
        t = ca.norm_2(phi)
        K = _skew(ca, phi)
        return ca.DM.eye(3) + ca.sin(t) / t * K + (1 - ca.cos(t)) / t ** 2 * ca.mtimes(K, K)

    def rotvec_to_dcm_guarded(phi):   # the same with the usual if_else guard at t = 0
        t = ca.norm_2(phi)
        return ca.if_else(t > 0, rotvec_to_dcm(phi), ca.DM.eye(3))

    def rotvec_to_quat(phi):   # seed eqs. (29)-(30)
        t = ca.norm_2(phi)
        return ca.vertcat(ca.cos(t / 2), ca.sin(t / 2) / t * phi)

    def quat_to_rotvec(q):     # 2 acos(w) v / |v|
        v = q[1:4]
        return 2 * ca.acos(q[0]) * v / ca.norm_2(v)

    def dcm_to_quat(R):        # trace formula only
        w = ca.sqrt(1 + ca.trace(R)) / 2
        return ca.vertcat(w, _vee_asym(ca, R) / (4 * w))

    def dcm_to_rotvec(R):      # acos of the trace, vee(R - R^T) / (2 sin t)
        t = ca.acos((ca.trace(R) - 1) / 2)
        return t / (2 * ca.sin(t)) * _vee_asym(ca, R)

    return [
        ("quat_to_dcm", "quat_to_dcm", "seed (31) corrected", (4, 1), quat_to_dcm),
        ("rotvec_to_dcm", "rotvec_to_dcm", "I + sin(t)/t K + (1-cos t)/t^2 K^2, t = norm_2(phi)", (3, 1),
         rotvec_to_dcm),
        ("rotvec_to_dcm (guarded)", "rotvec_to_dcm", "the same inside if_else(t > 0, ..., I)", (3, 1),
         rotvec_to_dcm_guarded),
        ("rotvec_to_quat", "rotvec_to_quat", "[cos(t/2), sin(t/2)/t phi]", (3, 1), rotvec_to_quat),
        ("quat_to_rotvec", "quat_to_rotvec", "2 acos(w) v/|v|", (4, 1), quat_to_rotvec),
        ("dcm_to_quat", "dcm_to_quat", "trace only: w = sqrt(1+tr)/2, v = vee(R-R^T)/(4w)", (3, 3), dcm_to_quat),
        ("dcm_to_rotvec", "dcm_to_rotvec", "t = acos((tr-1)/2), t/(2 sin t) vee(R-R^T)", (3, 3), dcm_to_rotvec),
    ]


def special_points(shape):
    """{label: numeric input} for a (4,1) quaternion, (3,1) rotation vector or (3,3) DCM."""
    if shape == (4, 1):
        return {"identity": [1.0, 0, 0, 0], "180 deg": [0.0, 1, 0, 0]}
    if shape == (3, 1):
        return {"phi = 0": [0.0, 0, 0], "|phi| = pi": [math.pi, 0, 0]}
    return {"R = I": np.eye(3), "180 deg": np.diag([1.0, -1, -1])}


def random_input(shape, seed=0):
    r = np.random.default_rng(seed)
    q = r.normal(size=4)
    q *= np.sign(q[0]) / np.linalg.norm(q)
    if shape == (4, 1):
        return q
    if shape == (3, 1):
        return q[1:] / np.linalg.norm(q[1:]) * 2.0
    from scipy.spatial.transform import Rotation as Rot
    return Rot.from_quat(q, scalar_first=True).as_matrix()


def _time(fn, repeats, target):
    n = 1
    while timeit.timeit(fn, number=n) < target / 5 and n < 10 ** 6:
        n *= 10
    n = max(1, int(n * target / max(timeit.timeit(fn, number=n), 1e-9)))
    return statistics.median(timeit.timeit(fn, number=n) / n for _ in range(repeats))


def _profile(ca, f, x, repeats, target):
    J = f.jacobian()
    placeholder = [ca.DM(J.sparsity_in(i)) for i in range(1, J.n_in())]
    xm = ca.DM(np.asarray(x, dtype=float))
    F, JF = f.map(MAP_N), J.map(MAP_N)
    xs = ca.repmat(xm, 1, MAP_N)
    phs = [ca.repmat(p, 1, MAP_N) for p in placeholder]
    return {
        "n_instructions": f.n_instructions(), "jac_n_instructions": J.n_instructions(),
        "call_s": _time(lambda: f(xm), repeats, target),
        "jac_call_s": _time(lambda: J(xm, *placeholder), repeats, target),
        "map_s": _time(lambda: F(xs), max(3, repeats // 3), target) / MAP_N,
        "jac_map_s": _time(lambda: JF(xs, *phs), max(3, repeats // 3), target) / MAP_N,
    }, J, placeholder


def _status(got, ref):
    """'ok' (finite and equal to ours up to sign / antipode), 'NaN' or 'wrong'."""
    if not np.all(np.isfinite(got)):
        return "NaN"
    if ref is None:
        return "ok"
    close = min(np.max(np.abs(got - ref)), np.max(np.abs(got + ref)))
    return "ok" if close <= 1e-9 * max(1.0, np.max(np.abs(ref))) else "wrong"


def _special(ca, f, J, placeholder, x, ref=None):
    """Value and Jacobian at x: status strings, and the numbers (for the reference).
    Jacobians are compared with ours only for rotation-vector inputs: for
    quaternion and DCM inputs they depend on how the formula extends off the
    unit sphere / SO(3), so there only finiteness is checked."""
    xm = ca.DM(np.asarray(x, dtype=float))
    val = np.array(f(xm).full())
    jac = np.array(J(xm, *placeholder).full())
    if ref is None:
        return {"value": _status(val, None), "jacobian": _status(jac, None)}, (val, jac)
    jac_ref = ref[1] if np.shape(x) == (3,) else None
    return {"value": _status(val, ref[0]), "jacobian": _status(jac, jac_ref)}, (val, jac)


def measure(quick=False, log=print):
    import casadi as ca
    import attitude.casadi as AC
    repeats, target = (3, 0.01) if quick else (11, 0.05)
    rows = []
    for label_row, name, desc, shape, build in hand_written(ca):
        sym = ca.SX.sym("x", *shape)
        hand = ca.Function(f"hand_{name}", [sym], [build(sym)])
        ours = AC.function(name)
        x = random_input(shape)
        row = {"label": label_row, "name": name, "hand_formula": desc}
        refs = {}
        for label, f in (("ours", ours), ("hand", hand)):
            prof, J, ph = _profile(ca, f, x, repeats, target)
            prof["special"] = {}
            for pt, xv in special_points(shape).items():
                prof["special"][pt], vals = _special(ca, f, J, ph, xv, refs.get(pt))
                refs.setdefault(pt, vals)
            row[label] = prof
        ref = np.array(ours(ca.DM(np.asarray(x, dtype=float))).full())
        got = np.array(hand(ca.DM(np.asarray(x, dtype=float))).full())
        row["max_abs_diff_random"] = float(np.max(np.abs(ref - got)))
        rows.append(row)
        log(f"[bench] casadi {label_row}: instructions {row['ours']['n_instructions']} vs {row['hand']['n_instructions']}")
    return {"info": {"map_n": MAP_N, "casadi": ca.__version__}, "rows": rows}
