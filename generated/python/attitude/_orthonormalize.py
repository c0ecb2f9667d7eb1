"""attitude.dcm_orthonormalize: the nearest rotation matrix (the registry kernel
dcm_orthonormalize, the same Newton iteration as C and CasADi, behind the NumPy
argument checks: det R <= 0 is an error here, NaN there).

GENERATED FILE: written by `python -m derive` from
templates/python/orthonormalize.py.j2 (SymPy 1.14.0, CasADi 3.8.2) and the
SymPy derivations in derive/.
Do not edit; change the derivation or the template and regenerate.
"""
import numpy as np

from . import _numpy
from ._numpy import _Spec, _at, _check_finite, _load

_SPEC = _Spec(inputs=(("R", (3, 3)),), outputs=(("Q", (3, 3)),), nonzero=(), unit=(),
              rotation=(), py=None, py32=None, f64=None, f32=None)


def dcm_orthonormalize(R):
    """Nearest rotation matrix to R in the Frobenius norm.

    Method (derived, docs/derivations.md): the orthogonal polar factor Q of
    R = Q H (the U V^T of the SVD R = U S V^T) by Newton's iteration
    X <- (X + X^-T) / 2, X^-T = cof(X) / det X in closed form, from
    X0 = sqrt(3) R / ||R||_F, a fixed number of steps: the count is derived so that
    every R with sigma_max / sigma_min <= 10 converges to 2^-60 (each singular value
    s goes to (s + 1/s) / 2: quadratic); a drifted or rounded DCM converges in 4
    steps.  The same kernel as the C att_dcm_orthonormalize_f64 and CasADi's
    dcm_orthonormalize, computed in float64.  For det R > 0, det Q = +1, so Q is
    also the nearest rotation; R with det R <= 0 is rejected (the nearest rotation
    of a reflection is not near it, that of a singular matrix is not unique).  Q
    does not depend on the scale of R, and the nearest rotation of R^T is Q^T (so
    active and passive DCMs are treated alike).

    Accuracy: Q is orthonormal to rounding (||Q^T Q - I|| <= 4 eps) and within 2 eps
    of the exact polar factor of rotations that are exact, rounded, noisy, scaled or
    stretched (tested against a 50-digit Newton iteration, mpmath's SVD,
    scipy.linalg.polar and Rotation.from_matrix).  For R = Q (I + E), E symmetric and
    small (e.g. a rotation rounded to d decimals), ||Q - R||_F = ||E||_F, about
    ||R^T R - I||_F / 2: Q is the best estimate of the rotation, not the rotation
    before rounding.

    Batched over leading dimensions; float32 in gives float32 out (computed in
    float64, rounded once), anything else float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        matrix near a rotation, row-major, det R > 0

    Returns
    -------
    Q : ndarray, shape (..., 3, 3)
        the nearest rotation matrix (orthonormal, det = +1), C-contiguous

    Raises
    ------
    TypeError
        R is not real-valued numeric (or a masked array).
    ValueError
        wrong trailing shape, non-finite values, det R <= 0.
    """
    (a,), dt, lead = _load(_SPEC, (R,))
    a = a.astype(dt, copy=False)
    _check_finite("R", a, 2)
    det = np.linalg.det(a.astype(np.float64)).reshape(-1)
    bad = ~(det > 0)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"R is not near a rotation (reflection or singular): det R = "
                         f"{det[i]:.6g} <= 0{_at(bad, lead)}")
    return np.ascontiguousarray(_numpy.dcm_orthonormalize(a.astype(np.float64)).astype(dt))
