"""Stage 'check' of python -m derive: the freshly emitted NumPy code, run on
random points of each function's domain, must agree with the 40-digit mpmath
interpretation of the registry, and a few conversions with an independent
construction (quaternion sandwich product).  Fails naming the function."""
import numpy as np

from . import sourceload
from .evaluate import Interpreter
from .proof import DerivationError

TOL_EPS = 64        # generous: this is a smoke check; the tests state tight bounds
N_POINTS = 3


def _unit_quat(rng):
    q = rng.normal(size=4)
    return q / np.linalg.norm(q)


def _dcm(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y*y + z*z), 2 * (x*y - w*z), 2 * (x*z + w*y)],
                     [2 * (x*y + w*z), 1 - 2 * (x*x + z*z), 2 * (y*z - w*x)],
                     [2 * (x*z - w*y), 2 * (y*z + w*x), 1 - 2 * (x*x + y*y)]])


def sample(arg, rng):
    """A point of the domain for an input named as the registry names them."""
    if arg.name in ("q", "p"):
        return _unit_quat(rng)
    if arg.name == "R":
        return _dcm(_unit_quat(rng))
    if arg.name == "k":
        k = rng.normal(size=3)
        return k / np.linalg.norm(k)
    if arg.name == "theta":
        return float(rng.uniform(-np.pi, np.pi))
    if arg.name in ("angles", "rpy", "att"):
        return rng.uniform(-1.4, 1.4, 3)       # valid middle angle for every sequence
    return rng.uniform(-2, 2, arg.shape)


def load_package(gen_dir):
    """Import gen_dir/python/attitude as a fresh, uniquely named module (no byte-code)."""
    return sourceload.load_package(gen_dir / "python" / "attitude" / "__init__.py", "_attitude_selfcheck")


def run(registry, gen_dir):
    with sourceload.no_bytecode():      # also any lazy import while checking
        return _check(load_package(gen_dir), registry)


def _check(pkg, registry):
    ref = Interpreter(registry, "f64", dps=40)
    rng = np.random.default_rng(20261212)
    eps = np.finfo(np.float64).eps
    worst = {}
    for k in registry:
        fn = getattr(pkg, k.name)
        for _ in range(N_POINTS):
            xs = [sample(a, rng) for a in k.inputs]
            got = np.ravel(fn(*xs))
            exp = np.array([float(v) for v in next(iter(ref.run(k.name, *[np.ravel(x) if np.ndim(x) else x for x in xs]).values()))])
            err = np.max(np.abs(got - exp) / np.maximum(1.0, np.abs(exp))) / eps
            worst[k.name] = max(worst.get(k.name, 0.0), float(err))
            if not np.all(np.isfinite(got)) or err > TOL_EPS:
                raise DerivationError(f"check '{k.name}' at {xs}: error {err:.1f} eps vs mpmath (> {TOL_EPS})")
    # independent: R(q) v equals the quaternion sandwich product
    q, v = _unit_quat(rng), rng.normal(size=3)
    qv = pkg.quat_multiply(pkg.quat_multiply(q, np.r_[0.0, v]), pkg.quat_conjugate(q))[1:]
    if not np.allclose(pkg.quat_to_dcm(q) @ v, qv, atol=1e-14) or not np.allclose(pkg.quat_rotate(q, v), qv, atol=1e-14):
        raise DerivationError("check 'quat_to_dcm(q) v = q (x) v (x) q*' failed")
    print(f"[derive] check: {len(worst)} functions vs mpmath, worst {max(worst.values()):.1f} eps "
          f"({max(worst, key=worst.get)})")
    return worst
