"""The compiled backend (extension _attitude_ufunc: gufuncs over the generated C)
against the C library of the same precision (bitwise), the NumPy fallback
(within eps, same errors), and as a ufunc: broadcasting, out=, non-contiguous
inputs, dask, the GIL released; the backend switch and stale-build guard.

The extension is the one the install built (pip install -e . builds it in
place); when it is missing or stale and a C compiler exists, the fixture
builds it into a temporary directory (setup.py build_ext), so these tests
never depend on how the project was installed."""
import importlib
import os
import subprocess
import sys
import threading
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from attitude import _compiled, _numpy
from derive import emit_ext
from derive.cbuild import CFunction
from derive.kinds import sample

ROOT = Path(__file__).resolve().parents[1]
EPS = {"f64": 2.0 ** -52, "f32": 2.0 ** -23}
DT = {"f64": np.float64, "f32": np.float32}
NAMES = sorted(_compiled.SIGNATURES)
ROWS = 48


def _build_extension(out):
    """setup.py build_ext into `out` (nothing written into the source tree)."""
    from c_harness import find_compiler
    if find_compiler() is None:
        pytest.skip("no C compiler: the compiled backend cannot be built (the NumPy fallback is tested)")
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    subprocess.run([sys.executable, "setup.py", "-q", "build_ext", "--build-lib", str(out / "lib"),
                    "--build-temp", str(out / "tmp")], cwd=ROOT, check=True, env=env, capture_output=True)
    sys.path.insert(0, str(out / "lib"))
    sys.modules.pop(emit_ext.MODULE, None)
    importlib.invalidate_caches()


@pytest.fixture(scope="session")
def ext(tmp_path_factory):
    mod, _ = _compiled.load()
    if mod is None:
        _build_extension(tmp_path_factory.mktemp("ext"))
        mod, why = _compiled.load()
        assert mod is not None, why
    return mod


@pytest.fixture(scope="session")
def compiled(ext):
    """{name: attitude.NAME on the compiled backend}."""
    return _compiled.wrappers(ext)


def _unit_as_is(x, dt):
    """Is |x|^2 (summed in order, in dt) 1 to rounding, so no backend renormalises x?"""
    x = np.asarray(x, dt)
    sq = x[..., 0] * x[..., 0]
    for i in range(1, x.shape[-1]):
        sq = sq + x[..., i] * x[..., i]
    return np.abs(sq - dt(1)) <= dt(_numpy._ROUNDING[np.dtype(dt)])


def _batch(k, prec, seed=0, rows=ROWS):
    """`rows` valid inputs per argument in precision prec (unit inputs that need
    no renormalisation, so the C function sees exactly the same numbers)."""
    spec = getattr(_numpy, f"_SPEC_{k.name}")
    rng = np.random.default_rng(seed)
    cols = [[] for _ in k.inputs]
    while len(cols[0]) < rows:
        row = [np.asarray(sample(k, a, rng), DT[prec]) for a in k.inputs]
        if all(_unit_as_is(row[i], DT[prec]) for i in spec.unit):
            for c, x in zip(cols, row):
                c.append(x)
    return k, [np.array(c) for c in cols]


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_bitwise_equal_to_the_c_library(registry, compiled, clib, prec):
    """Every kernel, batched and single, gives exactly the bits of att_NAME_PREC."""
    for name in NAMES:
        k, xs = _batch(registry[name], prec)
        c = CFunction(clib, k, prec)
        want = np.array([c(*[x[i] for x in xs])[k.outputs[0].name] for i in range(ROWS)])
        got = compiled[name](*xs)
        assert got.dtype == DT[prec], name
        np.testing.assert_array_equal(got.reshape(ROWS, -1).view(np.uint8), want.view(np.uint8), err_msg=name)
        one = compiled[name](*[x[3] for x in xs])
        np.testing.assert_array_equal(one.ravel(), want[3], err_msg=f"{name} single")


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_agrees_with_the_numpy_fallback(registry, compiled, prec):
    """Same shapes and dtypes as the NumPy code, values within a few eps
    (including renormalised unit inputs and integer / list inputs)."""
    for name in NAMES:
        k, xs = _batch(registry[name], prec, seed=1)
        for args in (xs, [x[5] for x in xs], [x[:7].tolist() for x in xs]):
            got, ref = compiled[name](*args), getattr(_numpy, name)(*args)
            assert got.shape == ref.shape and got.dtype == ref.dtype, name
            assert got.flags.c_contiguous
            err = np.max(np.abs(got - ref) / np.maximum(1, np.abs(ref)), initial=0) / EPS[prec]
            assert err <= 8, f"{name} {prec}: {err:.1f} eps"
    q = np.array([[0.5, 0.5, 0.5, 0.5002]], np.float64)          # renormalised (within tol)
    np.testing.assert_allclose(compiled["quat_to_dcm"](q), _numpy.quat_to_dcm(q), rtol=0, atol=4 * EPS["f64"])
    np.testing.assert_array_equal(compiled["quat_to_dcm"]([1, 0, 0, 0]), np.eye(3))   # list of ints: float64
    assert compiled["quat_to_dcm"]([1, 0, 0, 0]).dtype == np.float64


BAD = [
    ("quat_to_dcm", ([1.0, 0, 0, np.nan],), {}),
    ("quat_to_dcm", ([[1.0, 0, 0, 0], [2.0, 0, 0, 0]],), {}),
    ("quat_to_dcm", (np.array([[1.0, 0, 0, 0], [1.0, 0, 0, 0.1]], np.float32),), {"tol": 1e-3}),
    ("quat_to_dcm", ([1.0, 0, 0, 0],), {"tol": 1.5}),
    ("quat_to_dcm", ([1.0, 0, 0],), {}),
    ("quat_to_dcm", (["a", "b", "c", "d"],), {}),
    ("quat_normalize", (np.zeros((3, 4)),), {}),
    ("quat_to_euler_zyx", ([0.0, 0, 0, 0],), {}),
    ("dcm_to_quat", (np.diag([1.0, 1, -1]),), {}),
    ("dcm_to_quat", (np.stack([np.eye(3), 1.01 * np.eye(3)]),), {}),
    ("dcm_to_rotvec", (np.eye(3),), {"tol": -1.0}),
    ("quat_multiply", (np.ones((2, 4)), np.ones((3, 4))), {}),
    ("rodrigues_rotate", (np.array([0.0, 0, 1], np.float32), 1e39, np.ones(3, np.float32)), {}),
    ("axis_angle_to_quat", ([0.0, 0, 2], 0.1), {}),
    ("rotvec_to_quat", (np.ma.masked_array(np.ones(3)),), {}),
]


@pytest.mark.parametrize("name, args, kw", BAD, ids=[f"{n}-{i}" for i, (n, _, _) in enumerate(BAD)])
def test_errors_are_those_of_the_numpy_code(compiled, name, args, kw):
    with pytest.raises((ValueError, TypeError)) as want:
        getattr(_numpy, name)(*args, **kw)
    with pytest.raises(want.type) as got:
        compiled[name](*args, **kw)
    assert str(got.value) == str(want.value)


def test_gufuncs_broadcast_take_out_and_strided_inputs(ext):
    """As any ufunc: leading dimensions broadcast, out= is written, views
    (reversed, transposed, Fortran order) give the bits of contiguous copies,
    float32 stays float32; a bad row raises DomainError, a ValueError."""
    rng = np.random.default_rng(2)
    p = rng.normal(size=(5, 1, 4))
    q = rng.normal(size=(3, 4))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    r = ext.quat_multiply(p, q)
    assert r.shape == (5, 3, 4)
    np.testing.assert_array_equal(r[4, 2], ext.quat_multiply(p[4, 0], q[2]))
    out = np.empty((5, 3, 4))
    assert ext.quat_multiply(p, q, out=out) is out
    np.testing.assert_array_equal(out, r)
    R = ext.quat_to_dcm(q)
    Rt = np.asfortranarray(R.transpose(0, 2, 1)).transpose(0, 2, 1)      # same values, other strides
    assert not Rt.flags.c_contiguous
    np.testing.assert_array_equal(ext.dcm_to_quat(Rt), ext.dcm_to_quat(R))
    np.testing.assert_array_equal(ext.quat_to_dcm(q[::-1]), R[::-1])
    wide = np.zeros((3, 8))
    wide[:, ::2] = q
    np.testing.assert_array_equal(ext.quat_to_dcm(wide[:, ::2]), R)
    R_out = np.empty((3, 3, 3)).transpose(1, 0, 2)
    ext.quat_to_dcm(q, out=R_out)
    np.testing.assert_array_equal(R_out, R)
    assert ext.quat_to_dcm(q.astype(np.float32)).dtype == np.float32
    with pytest.raises(ext.DomainError, match="unit norm") as e:
        ext.quat_to_dcm(2 * q)
    assert isinstance(e.value, ValueError)


def test_dask_apply_gufunc(ext, compiled):
    """Chunked under dask: apply_gufunc on attitude.NAME and on the raw gufunc
    (dask treats the fixed core sizes of a signature as names: an output size
    no input carries is given as output_sizes, the dtype as output_dtypes)."""
    da = pytest.importorskip("dask.array")
    rng = np.random.default_rng(3)
    q = rng.normal(size=(1000, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    v = rng.normal(size=(1000, 3))
    qd, vd = da.from_array(q, chunks=(250, 4)), da.from_array(v, chunks=(250, 3))
    f = compiled["quat_to_dcm"]
    lazy = da.apply_gufunc(f, _compiled.SIGNATURES["quat_to_dcm"], qd, output_dtypes=q.dtype,
                           output_sizes={"3": 3})
    assert lazy.shape == (1000, 3, 3) and lazy.chunks[0] == (250,) * 4
    np.testing.assert_array_equal(lazy.compute(), f(q))
    rotated = da.apply_gufunc(ext.quat_rotate, ext.quat_rotate.signature, qd, vd, output_dtypes=q.dtype)
    np.testing.assert_array_equal(rotated.compute(), compiled["quat_rotate"](q, v))


def test_gil_is_released_during_a_large_batch(ext):
    """A Python thread keeps running while another computes a large batch."""
    q = np.tile([1.0, 0, 0, 0], (1_000_000, 1))
    done, ticks = threading.Event(), []

    def work():
        for _ in range(3):
            ext.quat_to_dcm(q)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
    t.join()
    assert len(ticks) > 1000, f"the main thread ran {len(ticks)} iterations during the batch"


def _run_python(code, extra_path=(), **env):
    path = os.pathsep.join([*map(str, extra_path), str(ROOT / "generated" / "python")])
    # cwd: the extension's own directory, so a stale in-place build at ROOT ('' on sys.path) is not picked up
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=extra_path[0] if extra_path else ROOT,
                          env={**os.environ, "PYTHONPATH": path, "PYTHONDONTWRITEBYTECODE": "1", **env})


def test_backend_switch(ext):
    """attitude.backend is 'compiled' with the extension, 'numpy' when forced
    (ATTITUDE_BACKEND=numpy) or when the extension is absent; =compiled without
    it is an error that says why."""
    where = [Path(ext.__file__).parent]
    show = "import attitude; print(attitude.backend, attitude.quat_to_dcm.__module__)"
    assert _run_python(show, where).stdout.split() == ["compiled", "attitude"]
    assert _run_python(show, where, ATTITUDE_BACKEND="numpy").stdout.split() == ["numpy", "attitude._numpy"]
    hide = f"import sys; sys.modules[{emit_ext.MODULE!r}] = None; "
    res = _run_python(hide + show + "; print(attitude.backend_reason)", where)
    assert res.stdout.split()[:2] == ["numpy", "attitude._numpy"]
    res = _run_python(hide + show, where, ATTITUDE_BACKEND="compiled")
    assert res.returncode != 0 and "ATTITUDE_BACKEND=compiled, but extension" in res.stderr


def test_a_stale_extension_is_not_used(ext, monkeypatch):
    monkeypatch.setattr(_compiled, "SOURCE_HASH", "0" * 16)
    mod, why = _compiled.load()
    assert mod is None and "rebuild it" in why


def test_extension_tables_match_the_numpy_package(ext):
    """Signatures from the same Arg shapes; the same rounding slack for unit inputs."""
    assert sorted(ext.NAMES) == NAMES
    for name in NAMES:
        spec = getattr(_numpy, f"_SPEC_{name}")
        shape = lambda s: "(" + ",".join(map(str, s)) + ")"
        assert _compiled.SIGNATURES[name] == (",".join(shape(s) for _, s in spec.inputs) + "->"
                                              + ",".join(shape(s) for _, s in spec.outputs))
        assert getattr(ext, name).signature.replace(" ", "") == _compiled.SIGNATURES[name]
    for prec, dt in (("f64", np.float64), ("f32", np.float32)):
        assert float.fromhex(emit_ext.ROUNDING[prec]) == _numpy._ROUNDING[np.dtype(dt)]
