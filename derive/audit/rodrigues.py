"""Seed section I, Rodrigues' formula derived geometrically: equations (1)-(11).

Inside a check the seed's letters are bound locally to the shared symbols
(`k, v = AXIS_K, VEC_V`), so the formulas read as in the seed.
"""
import sympy as sp

from .decide import check, check_chain, equation, exp_check, must_hold, result, verdict
from .symbols import (AXIS_K, COS_T, EYE3, POINT_K, R_EQ2, SIN_T, SKEW_K, V_PAR, V_PERP, V_ROT_EQ1,
                      V_ROT_SPLIT, VEC_V)


@equation(1, "Rodrigues' rotation formula (vector form)")
def rodrigues_vector_form():
    r = [check(1, "(1) vs the construction v_par + cos(theta) v_perp + sin(theta) k x v_perp",
               V_ROT_EQ1, V_ROT_SPLIT, ["k"], POINT_K)]
    ex = exp_check(1, V_ROT_EQ1.jacobian(VEC_V), SKEW_K, ["k"])
    return result(*verdict(r, [ex + " (the matrix of (1) is exp(theta k^))."]))


@equation(2, "Rodrigues' formula (matrix form)")
def rodrigues_matrix_form():
    r = [check(2, "R v vs (1)", R_EQ2 * VEC_V, V_ROT_EQ1, (), POINT_K),
         check(2, "R^T R = I", R_EQ2.T * R_EQ2, EYE3, ["k"], POINT_K),
         check(2, "det R = 1", R_EQ2.det(), 1, ["k"], POINT_K)]
    return result(*verdict(r, [exp_check(2, R_EQ2, SKEW_K, ["k"]) + " Hence R = exp(theta k^)."]))


@equation(3, "Parallel/perpendicular decomposition")
def decomposition():
    k, v = AXIS_K, VEC_V
    return result("definition", "Defines the split v = v_par + v_perp with v_par = (v.k)k, "
                  "v_perp = v - v_par (4),(5). " + " ".join([
                      must_hold(3, "v_par + v_perp = v", V_PAR + V_PERP, v),
                      must_hold(3, "k x v_par = 0 (parallel)", k.cross(V_PAR), sp.zeros(3, 1)),
                      must_hold(3, "k . v_perp = 0 (orthogonal)", k.dot(V_PERP), 0, ["k"])]))


@equation(4, "Parallel component")
def parallel_component():
    k = AXIS_K
    r = [check(4, "k x (v.k)k = 0 (v_par is parallel to k)", k.cross(V_PAR), sp.zeros(3, 1)),
         check(4, "k . (v - (v.k)k) = 0 (remainder orthogonal to k)", k.dot(V_PERP), 0, ["k"], POINT_K)]
    return result(*verdict(r, ["So (v.k)k is the component of v along the unit axis (38 with |b|=1)."]))


@equation(5, "Perpendicular component")
def perpendicular_component():
    k, v = AXIS_K, VEC_V
    r = check_chain(5, ["v - v_par", "v - (v.k)k", "-k x (k x v)"],
                    [v - V_PAR, v - k.dot(v) * k, -k.cross(k.cross(v))], ["k"], POINT_K)
    return result(*verdict(r))


@equation(6, "Parallel component is invariant")
def parallel_invariant():
    return result(*verdict([check(6, "R v_par = v_par (R from (2) = exp(theta k^))", R_EQ2 * V_PAR, V_PAR,
                                  ["k"], POINT_K)]))


@equation(7, "Rotation of the perpendicular component")
def perpendicular_rotation():
    k, v, ct, st = AXIS_K, VEC_V, COS_T, SIN_T
    r = [check(7, "R v_perp = cos(theta) v_perp + sin(theta) k x v_perp", R_EQ2 * V_PERP,
               ct * V_PERP + st * k.cross(V_PERP), ["k"], POINT_K),
         check(7, "k x v_perp = k x v", k.cross(V_PERP), k.cross(v), (), POINT_K)]
    return result(*verdict(r))


def derivation_lines():
    """The five lines of (8) and of (9), each as a vector."""
    k, v, ct, st = AXIS_K, VEC_V, COS_T, SIN_T
    eq8 = [R_EQ2 * V_PAR + R_EQ2 * V_PERP, V_PAR + ct * V_PERP + st * k.cross(v),
           V_PAR + ct * (v - V_PAR) + st * k.cross(v), ct * v + (1 - ct) * V_PAR + st * k.cross(v),
           V_ROT_EQ1]
    eq9 = eq8[:2] + [v - V_PERP + ct * V_PERP + st * k.cross(v),
                     v + st * k.cross(v) + (ct - 1) * V_PERP,
                     v + st * k.cross(v) + (1 - ct) * k.cross(k.cross(v))]
    return eq8, eq9


@equation(8, "Derivation of (1)")
def derivation_of_eq1():
    lines = derivation_lines()[0]
    names = [f"line {i + 1}" for i in range(5)]
    r = [check(8, "v_par,rot + v_perp,rot = R v", lines[0], R_EQ2 * VEC_V, (), POINT_K)]
    return result(*verdict(r + check_chain(8, names, lines, ["k"], POINT_K)))


@equation(9, "Derivation of (11)")
def derivation_of_eq11():
    names = [f"line {i + 1}" for i in range(5)]
    return result(*verdict(check_chain(9, names, derivation_lines()[1], ["k"], POINT_K)))


@equation(10, "Rodrigues, cos form")
def rodrigues_cos_form():
    k, v, ct, st = AXIS_K, VEC_V, COS_T, SIN_T
    lhs = ct * v + (1 - ct) * v.dot(k) * k + st * k.cross(v)
    return result(*verdict([check(10, "(10) vs R v, R = exp(theta k^) from (2)", lhs, R_EQ2 * v, (),
                                  POINT_K)]))


@equation(11, "Rodrigues, cross form")
def rodrigues_cross_form():
    k, v, ct, st = AXIS_K, VEC_V, COS_T, SIN_T
    lhs = v + st * k.cross(v) + (1 - ct) * k.cross(k.cross(v))
    return result(*verdict([check(11, "(11) vs R v, R = exp(theta k^) from (2)", lhs, R_EQ2 * v, ["k"],
                                  POINT_K)]))
