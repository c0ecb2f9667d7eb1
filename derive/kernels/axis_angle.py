"""Axis-angle kernels (seed section I: Rodrigues) and the skew matrix."""
import sympy as sp

from ..proof import prove
from ..registry import Arg, Domain, Kernel, Kind, let
from ..so3 import skew
from .args import ACTIVE, HAMILTON, R_out, flat, k_in, qunit_out, syms, th_in, v_in


def k_skew():
    v = syms(v_in)
    return Kernel(
        name="skew", inputs=[v_in], outputs=[Arg("S", (3, 3), Kind.MATRIX, "[v]x")],
        results={"S": flat(skew(sp.Matrix(v)))},
        doc="Skew-symmetric cross-product matrix, [v]x b = v x b.",
        seed_eq="41", domain=Domain.of("any", "v"), conventions=ACTIVE)


def versine_steps(th, names=("c", "s")):
    """c = cos th, s = sin th (those in `names`) and the versine 1 - cos th as
    oc = 2 sin^2(th/2) (proven equal): no cancellation for small th, where d/dk
    of the results has scale th (1 - cos th would carry an absolute error of eps)."""
    fns = {"c": sp.cos(th), "s": sp.sin(th)}
    trig, (*cs, h) = let([*names, "h"], [*(fns[n] for n in names), sp.sin(th / 2)])
    versine, (oc,) = let(["oc"], [2 * h * h])
    prove("versine: 2 sin^2(theta/2) = 1 - cos(theta)", versine.exprs[0].subs(h, sp.sin(th / 2)), 1 - sp.cos(th))
    return [trig, versine], dict(zip(names, cs)), oc


def k_rodrigues_rotate(geo):
    k, v = sp.Matrix(syms(k_in)), sp.Matrix(syms(v_in))
    th = syms(th_in)[0]
    # the derived v_rot, collected as (10): c v + (1 - c)(k.v) k + s k x v
    steps, cs, oc = versine_steps(th)
    c, s = cs["c"], cs["s"]
    proj, (d,) = let(["d"], [oc * k.dot(v)])
    out = c * v + d * k + s * k.cross(v)
    prove("rodrigues_rotate evaluation form",
          out.subs({d: (1 - c) * k.dot(v)}).subs({c: sp.cos(th), s: sp.sin(th)}),
          geo["v_rot"], eq=10, constraints=[k.dot(k) - 1], gens=list(k))
    return Kernel(
        name="rodrigues_rotate", inputs=[k_in, th_in, v_in],
        outputs=[Arg("v_rot", (3,), Kind.VECTOR, "rotated vector")],
        steps=[*steps, proj], results={"v_rot": flat(out)},
        doc="Rotate v by theta about the unit axis k (Rodrigues).",
        seed_eq="1, 10", domain=Domain.of("unit", "k"), conventions=ACTIVE)


def k_axis_angle_to_dcm(geo):
    k = sp.Matrix(syms(k_in))
    th = syms(th_in)[0]
    steps, cs, oc = versine_steps(th, ("s",))      # the entries need no cos th
    R = geo["R"].subs({sp.Symbol(f"k{i}", real=True): k[i] for i in range(3)})
    R = R.subs({1 - sp.cos(th): oc}).subs({sp.sin(th): cs["s"]})
    if R.has(sp.cos(th)):
        raise ValueError("axis_angle_to_dcm: cos(theta) left outside the versine")
    return Kernel(
        name="axis_angle_to_dcm", inputs=[k_in, th_in], outputs=[R_out],
        steps=steps, results={"R": flat(R.applyfunc(sp.expand))},
        doc="DCM of the rotation by theta about the unit axis k.",
        seed_eq="2", domain=Domain.of("unit", "k"), conventions=ACTIVE)


def k_axis_angle_to_quat():
    k = syms(k_in)
    th = syms(th_in)[0]
    half, (c, s) = let(["c", "s"], [sp.cos(th / 2), sp.sin(th / 2)])
    return Kernel(
        name="axis_angle_to_quat", inputs=[k_in, th_in], outputs=[qunit_out],
        steps=[half], results={"q": [c, s * k[0], s * k[1], s * k[2]]},
        doc="Quaternion cos(theta/2) + k sin(theta/2).",
        seed_eq="29, 30", domain=Domain.of("unit", "k"), conventions=HAMILTON)


def kernels(results):
    geo = results["geo"]
    return [k_skew(), k_rodrigues_rotate(geo), k_axis_angle_to_dcm(geo), k_axis_angle_to_quat()]
