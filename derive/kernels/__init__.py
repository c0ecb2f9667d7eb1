"""Turn the derived expressions into registered kernels (the code generator's
input).  Evaluation forms that differ from the textbook ones (absorbed
factors of two, half-angle coefficients, Shepperd branches, half-sum/half-
difference Euler extraction) are each proven equal to the derived formula
before they are registered.

One module per family, each exposing `kernels(results) -> [Kernel, ...]` (in
registration order, callees first; `results` is the dict of derive_all):

    args.py        the argument table (Arg with Kind), convention keys, the
                   gimbal-lock thresholds and the `alias` helper;
    axis_angle.py  skew, Rodrigues rotation, axis-angle -> DCM / quaternion;
    quaternion.py  quaternion algebra, quaternion <-> DCM;
    rotvec.py      rotation vector <-> quaternion / DCM;
    euler.py       the 12 Euler sequences and the rpy / att aliases;
    kinematics.py  derivatives, constant-rate updates, Euler-angle rates;
    coning.py      the Bortz equation and N-sample coning compensation;
    so3.py         SO(3) Jacobians Jr, Jl and inverses, boxplus / boxminus;
    so3_tools.py   slerp, geodesic angles, inverse rotation, two-vector alignment;
    jacobians.py   a final pass: the Jacobian of every kernel (add_jacobians).

A new family (e.g. modified Rodrigues parameters) is one module here with a
`kernels(results)` function and one entry in FAMILIES; its derivation lives in
derive/<topic>.py, its argument kinds in registry.Kind, its convention sentence
in derive/conventions.py.  Nothing downstream (emitters, tests, bench) lists
kernels by name.
"""
from ..parallel import Recorded
from ..proof import LEDGER as L
from ..registry import Registry
from . import axis_angle, coning, euler, jacobians, kinematics, quaternion, rotvec, so3, so3_tools

# Families whose registrations docs/derivations.md lists one line each (as it
# always has); the "Registered functions" table there lists every kernel.
LISTED = (axis_angle, quaternion, rotvec)
# Every family, in registration order: append a new family module here.
FAMILIES = (*LISTED, euler, kinematics, coning, so3, so3_tools)
# FAMILIES[LATE:] are made in a second process beside the others (derive/parallel.py):
# coning's Bortz series take about as long as every family before it
LATE = FAMILIES.index(coning)


def build(results, jacobians_pass=True):
    """results: dict from the derivation stage. Returns the filled Registry (without the
    Jacobians when not `jacobians_pass`: derive/configured.py adds them to the mapped registry)."""
    L.section("Evaluation forms of the generated functions",
              "Each rewrite below is proven equal to the derived formula before it is registered.")
    reg = Registry()
    with Recorded(_family_kernels, FAMILIES[LATE:], results) as late:    # beside the earlier families
        listed = [k for family in LISTED for k in family.kernels(results)]
        for k in listed:
            reg.add(k)
            L.step(k.seed_eq, f"`{k.name}` registered")
        for k in _family_kernels(FAMILIES[len(LISTED):LATE], results) + late.replayed():
            reg.add(k)
    return jacobians.add_jacobians(reg) if jacobians_pass else reg     # after every family


def _family_kernels(families, results):
    return [k for family in families for k in family.kernels(results)]
