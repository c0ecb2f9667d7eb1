"""derive -> verify -> (audit) -> registry: the symbolic half of the pipeline."""
import sympy as sp

from . import euler, kernels, kinematics, quaternion, rodrigues, so3_jacobians, so3_toolkit
from .proof import LEDGER, prove
from .so3 import vec


def derive_all():
    LEDGER.reset()
    geo = rodrigues.geometric()
    alg = rodrigues.algebraic()
    erv = rodrigues.rotation_vector()
    omega = vec("omega")
    quat = quaternion.half_angle(alg["R"], rodrigues.theta, omega)
    prod = quaternion.product_and_sandwich(quat["R_hom"])
    quaternion.euler_from_quaternion(quat["R_hom"])
    eul = euler.derive_all()
    kin = kinematics.derive_all(quat["R_inhom"], quat["R_hom"])
    so3 = so3_jacobians.derive()
    so3_toolkit.derive(quat["R_hom"])
    return {"geo": geo, "alg": alg, "erv": erv, "quat": quat, "prod": prod, "euler": eul, "kin": kin, "so3": so3}


def verify(results):
    """Cross-family identities: every derived DCM is a rotation, and the seed's
    three forms of section IV describe the same rotation."""
    k = vec("k")
    q = vec("q", 4)
    c = sp.symbols("c0:3", real=True)
    s = sp.symbols("s0:3", real=True)
    trig_sub = {}
    for i, a in enumerate(euler.ANGLES):
        trig_sub[sp.cos(a)] = c[i]
        trig_sub[sp.sin(a)] = s[i]
    trig_cons = [c[i] ** 2 + s[i] ** 2 - 1 for i in range(3)]
    th = rodrigues.theta
    cs, sn = sp.symbols("ct st", real=True)
    dcms = [("Rodrigues (2)", results["geo"]["R"].subs({sp.cos(th): cs, sp.sin(th): sn}),
             [k.dot(k) - 1, cs**2 + sn**2 - 1], [*k, cs, sn]),
            ("quaternion (31 corrected)", results["quat"]["R_inhom"], [q.dot(q) - 1], list(q))]
    for seq in euler.SEQUENCES:
        dcms.append((f"Euler {seq}", results["euler"][seq]["R"].subs(trig_sub), trig_cons, [*c, *s]))
    rodrigues.group_properties(dcms)
    LEDGER.section("Consistency of the seed's section IV (eq. 35-37)")
    for seq in euler.SEQUENCES:
        R, qe = results["euler"][seq]["R"], results["euler"][seq]["q"]
        prove(f"R(q_{seq}(angles)) = R_{seq}(angles)",
              results["quat"]["R_hom"].subs(dict(zip(q, qe))).applyfunc(sp.expand), R, eq=36)
    LEDGER.step(36, "For every sequence, the quaternion DCM (31, corrected) of "
                    "$q_{a_1}\\otimes q_{a_2}\\otimes q_{a_3}$ equals the Euler DCM: (35) and (36) "
                    "describe the same rotation when $q = q_z(\\psi)\\otimes q_x(\\theta)\\otimes q_y(\\gamma)$.")
    # (37): R(q) at q = [cos(phi/2), u sin(phi/2)] equals the rotation-vector form
    u = vec("omega")
    al = sp.Symbol("alpha", real=True)
    q_rv = [sp.cos(al)] + [u[i] * sp.sin(al) for i in range(3)]
    prove("R(q(Phi)) = I + sin(phi)[u]x + (1-cos(phi))[u]x^2",
          results["quat"]["R_inhom"].subs(dict(zip(q, q_rv))).subs(al, rodrigues.theta / 2)
          .applyfunc(lambda e: sp.expand(sp.expand_trig(e))),
          results["alg"]["R"].applyfunc(sp.expand), eq=37, constraints=[u.dot(u) - 1], gens=list(u))
    LEDGER.step(37, "With $q = [\\cos\\frac\\phi2, u\\sin\\frac\\phi2]$, (36) equals (37): the three "
                    "forms of section IV are one rotation.")


def build_registry():
    results = derive_all()
    verify(results)
    return kernels.build(results), results
