"""Seed appendix, vector algebra: equations (38)-(43)."""
import sympy as sp

from derive.so3 import skew

from .decide import check, equation, must_hold, result, verdict
from .symbols import AXIS_K, EYE3, NORM_B, POINT_K, V_PAR, V_PERP, VEC_A, VEC_B, VEC_V


@equation(38, 'Vector projection')
def vector_projection():
    bh = VEC_B / NORM_B
    a1 = VEC_A.dot(VEC_B) / NORM_B * VEC_B / NORM_B
    r = [check(38, "(a.b)/|b| b/|b| = (a.b^)b^", a1, VEC_A.dot(bh) * bh),
         check(38, "a - a_1 is orthogonal to b", (VEC_A - a1).dot(VEC_B), 0, ["nb"])]
    return result(*verdict(r, ["(a_1 = a.b^ is the scalar projection.)"]))


@equation(39, 'Cross product (geometric)')
def cross_product_geometric():
    c = VEC_A.cross(VEC_B)
    return result("definition", "Geometric definition of a x b. Checked against the component "
               "form (40): " + " ".join([
                   must_hold(39, "|a x b|^2 = |a|^2|b|^2 - (a.b)^2 = |a|^2|b|^2 sin^2(theta) (Lagrange)",
                        c.dot(c), VEC_A.dot(VEC_A) * VEC_B.dot(VEC_B) - VEC_A.dot(VEC_B)**2),
                   must_hold(39, "(a x b).a = 0", c.dot(VEC_A), 0), must_hold(39, "(a x b).b = 0", c.dot(VEC_B), 0),
                   must_hold(39, "det[a, b, a x b] = |a x b|^2 >= 0 (right-handed)",
                        sp.Matrix.hstack(VEC_A, VEC_B, c).det(), c.dot(c))]))


@equation(40, 'Cross product (components)')
def cross_product_components():
    E = [EYE3[:, i] for i in range(3)]
    bil = sp.zeros(3, 1)
    for i in range(3):
        for j in range(3):
            for kk in range(3):
                bil += VEC_A[i] * VEC_B[j] * sp.LeviCivita(i, j, kk) * E[kk]
    comp = sp.Matrix([VEC_A[1] * VEC_B[2] - VEC_A[2] * VEC_B[1], VEC_A[2] * VEC_B[0] - VEC_A[0] * VEC_B[2], VEC_A[0] * VEC_B[1] - VEC_A[1] * VEC_B[0]])
    ei, ej, ek = sp.symbols("i j k")
    det = sp.expand(sp.Matrix([[ei, ej, ek], list(VEC_A), list(VEC_B)]).det())
    cof = sp.Matrix([det.coeff(x) for x in (ei, ej, ek)])
    r = [check(40, "bilinear expansion with i x j = k, j x k = i, k x i = j (anticommuting)", bil, comp),
         check(40, "component form = cofactor expansion of the determinant", comp, cof),
         check(40, "component form = sympy Matrix.cross", comp, VEC_A.cross(VEC_B))]
    return result(*verdict(r))


@equation(41, 'Cross product as matrix')
def cross_product_as_matrix():
    r = [check(41, "a x b = [a]x b", VEC_A.cross(VEC_B), skew(VEC_A) * VEC_B),
         check(41, "[a]x b = [b]x^T a", skew(VEC_A) * VEC_B, skew(VEC_B).T * VEC_A)]
    return result(*verdict(r))


@equation(42, 'Cross product with the decomposition')
def cross_product_with_the_decomposition():
    r = [check(42, "k x v = k x (v_par + v_perp)", AXIS_K.cross(VEC_V), AXIS_K.cross(V_PAR + V_PERP)),
         check(42, "k x v_par = 0", AXIS_K.cross(V_PAR), sp.zeros(3, 1)),
         check(42, "k x v = k x v_perp", AXIS_K.cross(VEC_V), AXIS_K.cross(V_PERP))]
    return result(*verdict(r))


@equation(43, 'Perpendicular component (appendix)')
def perpendicular_component_appendix():
    return result(*verdict([check(43, "v_perp = -k x (k x v)", V_PERP, -AXIS_K.cross(AXIS_K.cross(VEC_V)), ["k"], POINT_K)]))
