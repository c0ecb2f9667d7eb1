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
    # the docstring is the kernel's (set below): Newton polar iteration, det R > 0 checked here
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


dcm_orthonormalize.__doc__ = _numpy.dcm_orthonormalize.__doc__
