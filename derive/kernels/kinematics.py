"""Kernels of the attitude kinematics (issue 11, items 1-3): derivatives, exact
constant-rate updates and Euler-angle rates, from derive/kinematics.py.  Each
evaluation form is proven equal to the derived formula before registration."""
import sympy as sp

from .. import euler as E
from .. import kinematics as K
from ..proof import LEDGER as L, prove
from ..registry import Arg, Branch, Call, Cases, Domain, Kernel, Kind, let, threshold
from ..scaling import FINITE, FORMAT, one_ulp
from ..series import HALF_COS, HALF_SINC
from ..so3 import quat_mul
from .args import ACTIVE, ATT, HAMILTON, RPY, R_in, alias, ang_in, flat, q_in as q_unit, qany_in, syms

Q_BODY, R_BODY = (*HAMILTON, "body_rate"), (*ACTIVE, "body_rate")
om_in = Arg("omega", (3,), Kind.VECTOR, "body angular velocity [rad/s], body frame")
dt_in = Arg("dt", (), Kind.SCALAR, "time step [s]")
rates_in = Arg("rates", (3,), Kind.VECTOR, "Euler angle rates in sequence order [rad/s]")
om_out = Arg("omega", (3,), Kind.VECTOR, "body angular velocity [rad/s]")
q_in = qany_in
ANY = Domain.of("any", "q", "omega")
STEP = Domain.of("finite", "omega", "dt")
RATE_LOCK = threshold("rate_lock", {p: one_ulp(p) for p in FORMAT},
                      "Euler rates: |det J| (cos or sin of the middle angle) at most one ulp of 1, 2^(1-p)")


def k_quat_derivative(kin):
    q, w = syms(q_in), syms(om_in)
    st, hw = let(["hx", "hy", "hz"], [x / 2 for x in w])
    form = quat_mul(sp.Matrix(q), sp.Matrix([0, *hw]))
    prove("quat_derivative evaluation form q (x) [0, omega/2]", form.subs(dict(zip(hw, st.exprs))), kin["q_dot"])
    return Kernel(name="quat_derivative", inputs=[q_in, om_in], outputs=[Arg("qdot", (4,), Kind.QUAT, "dq/dt [1/s]")],
                  steps=[st], results={"qdot": flat(form.applyfunc(sp.expand))},
                  doc="Quaternion kinematics qdot = 1/2 q (x) [0, omega], omega the body rate; derived from "
                      "q(t + h) = q(t) (x) q_exp(omega h). Keeps |q| (q . qdot = 0); an attitude q has |q| = 1.",
                  seed_eq="- (32 applied)", domain=ANY, conventions=Q_BODY)


def k_dcm_derivative(kin):
    return Kernel(name="dcm_derivative", inputs=[R_in, om_in],
                  outputs=[Arg("Rdot", (3, 3), Kind.MATRIX, "dR/dt [1/s], row-major")], steps=[],
                  results={"Rdot": flat(kin["R_dot"])},
                  doc="DCM kinematics Rdot = R [omega]x, omega the body rate; derived from "
                      "R(t + h) = R(t) exp([omega]x h) (an attitude R is a rotation; any R is accepted).",
                  seed_eq="- (21 applied)", domain=Domain.of("any", "R", "omega"), conventions=R_BODY)


def _rotvec_quat_closed(phi, t2):
    return sp.Matrix([HALF_COS.closed_in(t2), *(HALF_SINC.closed_in(t2) * sp.Matrix(phi))])


def k_quat_integrate(kin):
    q, w, dt = syms(q_in), syms(om_in), syms(dt_in)[0]
    st, phi = let(["phi0", "phi1", "phi2"], [x * dt for x in w])
    d, r, out = (sp.symbols(f"{p}0:4", real=True) for p in ("d", "r", "qn"))
    # rotvec_to_quat's closed form at phi = omega dt is the derived q_exp(dt)
    dtp = sp.Symbol("dt_p", positive=True)
    closed = _rotvec_quat_closed([x * dtp for x in w], (K.n * dtp)**2)     # |omega dt|^2 = n^2 dt^2
    prove("rotvec_to_quat(omega dt) = q_exp(dt)", closed, kin["qexp"].subs(K.h, dtp), eq="23, 29")
    return Kernel(name="quat_integrate", inputs=[q_unit, om_in, dt_in],
                  outputs=[Arg("q_next", (4,), Kind.UNIT_QUAT, "unit quaternion q (x) exp(omega dt/2)")],
                  steps=[st, Call("rotvec_to_quat", tuple(phi), d), Call("quat_multiply", (*q, *d), r),
                         Call("quat_normalize", r, out)], results={"q_next": list(out)},
                  doc="Exact attitude update for constant body rate omega over dt: q (x) q(omega dt), "
                      "normalised (so a q that drifted off |q| = 1 is brought back; q(phi) as rotvec_to_quat: derived Taylor branch below its switch point, "
                      "finite for every finite omega dt, also |omega dt| near 2 pi).",
                  seed_eq="25 (extension: exact, not first order)", domain=Domain.of("unit", "q") & STEP,
                  conventions=Q_BODY)


def k_dcm_integrate(kin):
    w, dt = syms(om_in), syms(dt_in)[0]
    Rs = sp.Matrix(3, 3, syms(R_in))
    st, phi = let(["phi0", "phi1", "phi2"], [x * dt for x in w])
    D = sp.Matrix(3, 3, sp.symbols("D0:9", real=True))
    return Kernel(name="dcm_integrate", inputs=[R_in, om_in, dt_in],
                  outputs=[Arg("R_next", (3, 3), Kind.ROTATION, "R exp([omega dt]x), row-major")],
                  steps=[st, Call("rotvec_to_dcm", tuple(phi), tuple(D))], results={"R_next": flat(Rs * D)},
                  doc="Exact attitude update for constant body rate omega over dt: R exp([omega dt]x) "
                      "(rotvec_to_dcm of phi = omega dt, then the product; not re-orthonormalised, so "
                      "an orthogonality error of R is carried, not corrected).",
                  seed_eq="25 (extension: exact, not first order)", domain=Domain.of("rotation", "R") & STEP,
                  conventions=R_BODY)


# ---------------------------------------------------------------- Euler rates
def _trig(seq):
    a = syms(ang_in(seq))
    st, cs = let(["c2", "s2", "c3", "s3"], [sp.cos(a[1]), sp.sin(a[1]), sp.cos(a[2]), sp.sin(a[2])])
    sub = {sp.cos(E.a2): cs[0], sp.sin(E.a2): cs[1], sp.cos(E.a3): cs[2], sp.sin(E.a3): cs[3]}
    return st, (lambda m: m.subs(sub))


def _lock_text(seq):
    return ("alpha2 = 0 or pi (sin alpha2 = 0)" if E.is_proper(seq) else "alpha2 = +-pi/2 (cos alpha2 = 0)")


def _first_finite(seq):
    """J does not depend on the first angle: |alpha1| <= the largest finite number
    keeps a NaN/Inf there from passing unnoticed (NaN fails the comparison)."""
    return sp.Abs(syms(ang_in(seq))[0]) <= FINITE.symbol


def k_rates_to_omega(seq, r):
    st, sub = _trig(seq)
    w = sub(r["J"]) * sp.Matrix(syms(rates_in))
    wt = sp.symbols("w0:3", real=True)
    guard = Cases(wt, (Branch(_first_finite(seq), tuple(w), "first angle finite"),
                       Branch(sp.true, (sp.nan,) * 3, "non-finite first angle: NaN")))
    return Kernel(name=f"euler_{seq}_rates_to_omega", inputs=[ang_in(seq), rates_in], outputs=[om_out],
                  steps=[st, guard], results={"omega": list(wt)},
                  doc=f"Body angular velocity of intrinsic {seq} angles changing at `rates`: omega = "
                      f"J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_{seq[0]} R_{seq[1]} R_{seq[2]}.",
                  seed_eq="35 (extension)" if seq == "zxy" else "- (IV extension)",
                  domain=Domain.of("angles") & Domain.of("any", "rates"), conventions=R_BODY,
                  thresholds=(FINITE,))


def k_omega_to_rates(seq, r):
    st, sub = _trig(seq)
    sign, det = r["det"].as_coeff_Mul()              # det J = sign * cos or sin alpha2
    st2, (dj,) = let(["dj"], [sub(sp.Matrix([det]))[0]])
    adj, w = sign * r["adj"], sp.Matrix(syms(om_in))
    # adj(J)_ij / det J, cancelled where the entry has the factor det J (no division there)
    rows = sp.Matrix([sum(sp.cancel(adj[i, j] / det) * w[j] for j in range(3)) for i in range(3)])
    regular = tuple(sub(rows).subs(st2.exprs[0], dj))
    cs = st.targets
    prove(f"{seq}: J rates(omega) = omega (evaluation form)",
          (sub(r["J"]) * sp.Matrix(regular)).subs(dj, st2.exprs[0]), w,
          constraints=[cs[0]**2 + cs[1]**2 - 1, cs[2]**2 + cs[3]**2 - 1], gens=cs)
    rt = sp.symbols("r1 r2 r3", real=True)
    lock = Cases(rt, (Branch(sp.And(sp.Abs(dj) > RATE_LOCK.symbol, _first_finite(seq)), regular, "regular",
                             ((dj, sp.Integer(1)),)),
                      Branch(sp.true, (sp.nan,) * 3, "gimbal lock (or non-finite input): NaN")))
    which = "sin alpha2" if E.is_proper(seq) else "cos alpha2"
    return Kernel(name=f"omega_to_euler_{seq}_rates", inputs=[ang_in(seq), om_in],
                  outputs=[Arg("rates", (3,), Kind.VECTOR, f"intrinsic {seq} angle rates [rad/s]")],
                  steps=[st, st2, lock], results={"rates": list(rt)},
                  doc=f"Intrinsic {seq} Euler angle rates of the body rate omega: rates = adj(J) omega / det J, "
                  f"det J = {sp.sstr(sign * det)}. Singular at gimbal lock ({_lock_text(seq)}): NaN in all "
                  f"three rates when |{which}| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the "
                  "same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
                  seed_eq="35 (extension)" if seq == "zxy" else "- (IV extension)",
                  domain=Domain.of("angles") & Domain.of("any", "omega"), conventions=R_BODY,
                  thresholds=(RATE_LOCK, FINITE), nan_at="gimbal lock")   # |det J| <= one ulp of 1: lock


def rate_aliases():
    rpy_rates = Arg("rpy_rates", (3,), Kind.VECTOR, "[roll rate, pitch rate, yaw rate] [rad/s]")
    att_rates = Arg("att_rates", (3,), Kind.VECTOR, "[pitch rate, roll rate, yaw rate] [rad/s]")
    rev, perm = (2, 1, 0), (2, 0, 1)       # rpy = zyx reversed; zxy angles = (att[2], att[0], att[1])
    rows = [
        ("rpy_rates_to_omega", "euler_zyx_rates_to_omega", [RPY, rpy_rates], [om_out], (*rev, 5, 4, 3), range(3),
         "Body rate of roll, pitch, yaw changing at rpy_rates.", "-", "rpy_rates"),
        ("omega_to_rpy_rates", "omega_to_euler_zyx_rates", [RPY, om_in], [rpy_rates], (*rev, 3, 4, 5), rev,
         "Roll, pitch, yaw rates of the body rate omega; NaN at pitch = +-pi/2 (gimbal lock).", "-", "omega"),
        ("att_rates_to_omega", "euler_zxy_rates_to_omega", [ATT, att_rates], [om_out],
         (*perm, *(3 + i for i in perm)), range(3),
         "Body rate of the seed's section IV attitude [pitch, roll, yaw] changing at att_rates.",
         "35 (extension)", "att_rates"),
        ("omega_to_att_rates", "omega_to_euler_zxy_rates", [ATT, om_in], [att_rates], (*perm, 3, 4, 5), (1, 2, 0),
         "Seed section IV attitude rates [pitch, roll, yaw] of the body rate omega; NaN at pitch = +-pi/2.",
         "35 (extension)", "omega"),
    ]
    out = []
    for *row, vec in rows:
        out.append(alias(*row, conventions=R_BODY))         # domain inherited from the callee
    return out


def kernels(results):
    """The kinematics kernels, callees first (they call rotvec_to_quat, quat_multiply,
    quat_normalize, rotvec_to_dcm, which build() registers before)."""
    kin = results["kin"]
    out = [k_quat_derivative(kin), k_dcm_derivative(kin), k_quat_integrate(kin), k_dcm_integrate(kin)]
    for seq in E.SEQUENCES:
        out += [k_rates_to_omega(seq, kin["rates"][seq]), k_omega_to_rates(seq, kin["rates"][seq])]
    out += rate_aliases()
    L.step("-", "Kinematics: " + ", ".join(f"`{k.name}`" for k in out[:4]) + " and the Euler-rate maps "
                "registered (evaluation forms proven above)")
    return out
