"""Seed appendix, vector algebra: equations (38)-(43).

Inside a check the seed's letters are bound locally to the shared symbols
(`k, v = AXIS_K, VEC_V`), so the formulas read as in the seed.
"""
import sympy as sp

from derive.so3 import skew

from .decide import check, equation, must_hold, result, verdict
from .symbols import AXIS_K, EYE3, NORM_B, POINT_K, V_PAR, V_PERP, VEC_A, VEC_B, VEC_V


@equation(38, "Vector projection")
def vector_projection():
    a, b, nb = VEC_A, VEC_B, NORM_B
    bh = b / nb
    a1 = a.dot(b) / nb * b / nb
    r = [check(38, "(a.b)/|b| b/|b| = (a.b^)b^", a1, a.dot(bh) * bh),
         check(38, "a - a_1 is orthogonal to b", (a - a1).dot(b), 0, ["nb"])]
    return result(*verdict(r, ["(a_1 = a.b^ is the scalar projection.)"]))


@equation(39, "Cross product (geometric)")
def cross_product_geometric():
    a, b = VEC_A, VEC_B
    c = a.cross(b)
    return result("definition", "Geometric definition of a x b. Checked against the component "
                  "form (40): " + " ".join([
                      must_hold(39, "|a x b|^2 = |a|^2|b|^2 - (a.b)^2 = |a|^2|b|^2 sin^2(theta) (Lagrange)",
                                c.dot(c), a.dot(a) * b.dot(b) - a.dot(b)**2),
                      must_hold(39, "(a x b).a = 0", c.dot(a), 0),
                      must_hold(39, "(a x b).b = 0", c.dot(b), 0),
                      must_hold(39, "det[a, b, a x b] = |a x b|^2 >= 0 (right-handed)",
                                sp.Matrix.hstack(a, b, c).det(), c.dot(c))]))


@equation(40, "Cross product (components)")
def cross_product_components():
    a, b = VEC_A, VEC_B
    E = [EYE3[:, i] for i in range(3)]
    bil = sp.zeros(3, 1)
    for i in range(3):
        for j in range(3):
            for kk in range(3):
                bil += a[i] * b[j] * sp.LeviCivita(i, j, kk) * E[kk]
    comp = sp.Matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])
    ei, ej, ek = sp.symbols("i j k")
    det = sp.expand(sp.Matrix([[ei, ej, ek], list(a), list(b)]).det())
    cof = sp.Matrix([det.coeff(x) for x in (ei, ej, ek)])
    r = [check(40, "bilinear expansion with i x j = k, j x k = i, k x i = j (anticommuting)", bil, comp),
         check(40, "component form = cofactor expansion of the determinant", comp, cof),
         check(40, "component form = sympy Matrix.cross", comp, a.cross(b))]
    return result(*verdict(r))


@equation(41, "Cross product as matrix")
def cross_product_matrix():
    a, b = VEC_A, VEC_B
    r = [check(41, "a x b = [a]x b", a.cross(b), skew(a) * b),
         check(41, "[a]x b = [b]x^T a", skew(a) * b, skew(b).T * a)]
    return result(*verdict(r))


@equation(42, "Cross product with the decomposition")
def cross_product_decomposition():
    k, v = AXIS_K, VEC_V
    r = [check(42, "k x v = k x (v_par + v_perp)", k.cross(v), k.cross(V_PAR + V_PERP)),
         check(42, "k x v_par = 0", k.cross(V_PAR), sp.zeros(3, 1)),
         check(42, "k x v = k x v_perp", k.cross(v), k.cross(V_PERP))]
    return result(*verdict(r))


@equation(43, "Perpendicular component (appendix)")
def perpendicular_component_appendix():
    k, v = AXIS_K, VEC_V
    return result(*verdict([check(43, "v_perp = -k x (k x v)", V_PERP, -k.cross(k.cross(v)), ["k"],
                                  POINT_K)]))
