"""docs/casadi.md as a user follows it: the domain table matches the registry,
the stated behaviour for non-unit quaternions and for proper-Euler Jacobians at
the identity holds (against scipy), and the C++ build commands, run literally,
build a program that loads a saved Function and prints what the page says."""
import os
import re
import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import attitude.casadi as C
from derive import kinds
from derive.registry import Kind
from derive.euler import SEQUENCES, is_proper
from toolchain import run, which

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "casadi.md"
DOMAIN_ROWS = {        # docs/casadi.md row -> registry domain
    "all inputs": ("all v", "all p, q", "all q", "all finite phi", "all angles", "all finite dtheta"),
    "`|phi| < 2 pi` (the Bortz coefficient has a pole at `2 pi`)": ("all finite phi with |phi| < 2 pi, all omega",),
    "small `|phi|` (first order)": ("small |phi|",),
    "unit quaternion, `|q| = 1`": ("|q| = 1",),
    "any `q != 0` (scale-invariant)": ("q != 0 (any finite scale)",),
    "unit axis, `|k| = 1`": ("|k| = 1",),
    "orthonormal `R`, `det R = +1`": ("R orthonormal, det R = 1",),
    "body rate `omega`, any `q`, `R`": ("all q, omega", "all R, omega"),
    "exact step: unit `q` or orthonormal `R`, finite `omega`, `dt`": (
        "|q| = 1, all finite omega, dt", "R orthonormal, det R = 1, all finite omega, dt"),
    "Euler rates: all angles (inverse: NaN at gimbal lock)": (
        "all angles, all rates", "all angles, all rpy_rates", "all angles, all att_rates", "all angles, all omega"),
    "SO(3) inverse Jacobians: `|phi| < 2 pi` (pole at `2 pi`)": ("all finite phi with |phi| < 2 pi",),
    "toolkit: unit quaternions `q`, `q0`, `q1`": ("all finite dtheta, |q| = 1", "|q1| = 1, |q0| = 1", "|q| = 1",
                                                 "|q0| = 1, |q1| = 1", "|q0| = 1, |q1| = 1, all finite t"),
    "toolkit: orthonormal `R`, `R0`, `R1`": ("all finite dtheta, R orthonormal, det R = 1",
                                            "R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1",
                                            "R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1"),
    "non-zero vectors `a`, `b` (any finite scale)": ("a != 0 (any finite scale), b != 0 (any finite scale)",),
    "`det R > 0` (nearest rotation; NaN otherwise)": ("all finite R with det R > 0",),
}


def _section(title):
    text = DOC.read_text()
    start = text.index(title)
    end = text.find("\n## ", start + 1)
    return text[start:end if end > 0 else None]


def test_domain_table_matches_registry(registry):
    table = {}
    for row, cells in re.findall(r"^\| (.+?) \| (`.*`) \|$", _section("## Domains"), flags=re.M):
        names = set()
        for name in re.findall(r"`(\w+)`", cells):
            names |= {name.replace("SEQ", s) for s in SEQUENCES} if "SEQ" in name else {name}
        table[row] = names
    assert set(table) == set(DOMAIN_ROWS)
    for row, names in table.items():
        assert {registry[n].domain.text for n in names} <= set(DOMAIN_ROWS[row]), row
    derived = {k.name for k in registry if k.jacobian_of and k.outputs[0].kind is Kind.JACOBIAN}  # the pass's
    assert sorted(n for names in table.values() for n in names) == sorted(k.name for k in registry
                                                                          if k.name not in derived)
    for k in registry:           # "every Jacobian has the domain of its function" (the table's note)
        if k.jacobian_of:
            assert k.domain.text == registry[k.jacobian_of[0]].domain.text, k.name


def _dm(f, *args):
    return np.array(f(*[ca.DM(a) for a in args]), dtype=float)


@pytest.mark.parametrize("scale", [1e-3, 0.5, 2.0, 30.0])
def test_non_unit_quaternion_behaves_as_documented(scale):
    """quat_to_dcm(s q) = I + s^2 (R(q) - I), quat_rotate likewise; the
    extractions see q / |q| only (scipy's rotation of the unit quaternion)."""
    v = np.array([1.0, -2.0, 0.5])
    for q in kinds.random_quats(6, seed=3):
        rot = Rotation.from_quat(q, scalar_first=True)
        qs, R = scale * q, rot.as_matrix()
        tol = 1e-13 * max(1.0, scale ** 2)
        np.testing.assert_allclose(_dm(C.quat_to_dcm, qs), np.eye(3) + scale ** 2 * (R - np.eye(3)), atol=tol)
        np.testing.assert_allclose(_dm(C.quat_rotate, qs, v).ravel(), v + scale ** 2 * (R @ v - v), atol=tol * 3)
        np.testing.assert_allclose(_dm(C.quat_to_rotvec, qs).ravel(), rot.as_rotvec(), atol=1e-13)
        np.testing.assert_allclose(_dm(C.quat_normalize, qs).ravel(), q, atol=1e-15)
        for seq in ("zyx", "zxz"):
            angles = _dm(getattr(C, f"quat_to_euler_{seq}"), qs).ravel()
            back = Rotation.from_euler(seq.upper(), angles).as_matrix()
            np.testing.assert_allclose(back, R, atol=1e-13)


def _jacobian_at(name, point):
    x = ca.SX.sym("x", *point.shape)
    out = getattr(C, name)(x)
    return np.array(ca.Function("j", [x], [ca.jacobian(out, x)])(ca.DM(point)), dtype=float)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_euler_jacobian_at_identity_finite_only_for_tait_bryan(seq):
    """docs/casadi.md: the identity is gimbal lock of the proper-Euler sequences."""
    for name, point in ((f"quat_to_euler_{seq}", np.array([1.0, 0, 0, 0])), (f"dcm_to_euler_{seq}", np.eye(3))):
        finite = np.all(np.isfinite(_jacobian_at(name, point)))
        assert finite != is_proper(seq), f"{name}: Jacobian at the identity finite = {finite}"


# ---------------------------------------------------------------- C++
def _blocks(lang):
    return re.findall(rf"```{lang}\n(.*?)```", _section("## Saved Functions"), flags=re.S)


def test_cpp_build_commands_of_the_doc(tmp_path):
    """The page's load.cpp and its shell lines, literally: `python` is this
    interpreter, `c++` the system's (g++ or clang++: libcasadi.so is built against
    libstdc++, so not the ziglang package's libc++)."""
    compiler = which("c++") or which("g++") or which("clang++")
    if compiler is None:
        pytest.skip("no C++ compiler (Debian package g++ or clang)")
    (cpp,), (shell,), (expected,) = _blocks("cpp"), _blocks("sh"), _blocks("text")
    shims = tmp_path / "bin"
    shims.mkdir()
    (shims / "python").symlink_to(sys.executable)
    (shims / "c++").symlink_to(compiler)
    work = tmp_path / "work"
    work.mkdir()
    (work / "load.cpp").write_text(cpp)
    package_root = Path(C.__file__).resolve().parents[1]      # where this `attitude` is imported from
    env = dict(os.environ, PATH=f"{shims}{os.pathsep}{os.environ.get('PATH', '')}",
               PYTHONPATH=os.pathsep.join([str(package_root), os.environ.get("PYTHONPATH", "")]))
    res = run(["bash", "-euo", "pipefail", "-c", shell], cwd=work, env=env, timeout=300)
    assert res.stdout == expected
    R = Rotation.from_rotvec([0.1, 0.2, 0.3]).as_matrix()
    assert expected.split()[-3:] == [f"{x:.6f}" for x in R[:, 0]]    # the page's numbers are scipy's
