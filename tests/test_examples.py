"""The optimal-control user's path: the examples solve, derivatives stay
finite through the identity, and CasADi's own C code generation of a
generated Function (with its Jacobian) compiles and agrees."""
import shutil
import subprocess
import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))

import slew_ocp  # noqa: E402
import wahba  # noqa: E402
import attitude.casadi as att  # noqa: E402
from toolchain import host_cc  # noqa: E402


@pytest.mark.parametrize("axis, angle", [([1, 1, 0], np.pi / 2), ([0.2, -0.4, 1.0], np.pi)],
                         ids=["90deg", "180deg"])
def test_slew_converges_to_target(axis, angle):
    r = slew_ocp.solve_slew(slew_ocp.axis_angle_quat(axis, angle), n=12, t_final=20.0)
    assert r["success"], r["status"]
    assert r["final_error"] < 1e-8
    assert r["derivatives_finite"]
    assert np.abs(r["U"]).max() <= slew_ocp.TAU_MAX + 1e-9
    np.testing.assert_allclose(r["X"][4:, -1], 0, atol=1e-9)       # at rest


def test_naive_rotvec_has_nan_derivative_at_identity():
    """Why the generated function matters: 2 acos(w) v / |v| has no finite Jacobian at q = 1."""
    q = ca.SX.sym("q", 4)
    naive = 2 * ca.acos(q[0]) * q[1:] / ca.norm_2(q[1:])
    ident = ca.DM([1, 0, 0, 0])
    J_naive = ca.Function("jn", [q], [ca.jacobian(naive, q)])(ident)
    J_ours = ca.Function("jo", [q], [ca.jacobian(att.quat_to_rotvec(q), q)])(ident)
    assert not np.all(np.isfinite(np.array(J_naive)))
    np.testing.assert_allclose(np.array(J_ours), np.c_[np.zeros(3), 2 * np.eye(3)], atol=1e-15)


def test_wahba_from_zero_matches_svd():
    r, b, w, R_true = wahba.observations()
    phi, R, stats = wahba.solve_wahba(r, b, w)
    assert stats["success"]
    np.testing.assert_allclose(R, wahba.svd_solution(r, b, w), atol=1e-10)
    assert np.abs(R - R_true).max() < 5e-3                     # noise level 1e-3


@pytest.mark.skipif(host_cc() is None, reason="no C compiler (system, or the ziglang package of the test extra)")
def test_casadi_codegen_of_function_and_jacobian(tmp_path):
    f = ca.Function.load(str(att.function_path("quat_to_rotvec")))
    jf = f.jacobian()
    cg = ca.CodeGenerator("qrv.c", {"with_header": True})
    cg.add(f)
    cg.add(jf)
    cg.generate(str(tmp_path) + "/")
    lib = tmp_path / "qrv.so"
    subprocess.run([*host_cc(), "-O2", "-fPIC", "-shared", str(tmp_path / "qrv.c"), "-o", str(lib), "-lm"], check=True)
    ext = ca.external(f.name(), str(lib))
    ext_j = ca.external(jf.name(), str(lib))
    rng = np.random.default_rng(5)
    points = [np.array([1.0, 0, 0, 0]), np.array([0.0, 0.6, 0.0, 0.8])]
    points += [q / np.linalg.norm(q) for q in rng.normal(size=(5, 4))]
    for q in points:
        np.testing.assert_allclose(np.array(ext(q)), np.array(f(q)), rtol=0, atol=1e-15)
        out = np.array(ext_j(q, f(q)))
        np.testing.assert_allclose(out, np.array(jf(q, f(q))), rtol=0, atol=1e-14)
        assert np.all(np.isfinite(out))


CPP_LOADER = r"""
#include <casadi/casadi.hpp>
#include <cmath>
#include <cstdio>
int main(int argc, char** argv) {
    casadi::Function f = casadi::Function::load(argv[1]);
    std::vector<casadi::DM> out = f(std::vector<casadi::DM>{casadi::DM({0.0, 0.0, M_PI / 2})});
    std::vector<double> R = out.at(0).get_elements();      // column-major 3x3
    std::printf("%s %.17g %.17g %.17g\n", f.name().c_str(), R[0], R[1], R[3]);
    return 0;
}
"""


CXX = shutil.which("c++") or shutil.which("g++") or shutil.which("clang++")   # libstdc++, as libcasadi


@pytest.mark.skipif(CXX is None, reason="no C++ compiler (Debian package g++ or clang)")
def test_saved_function_loads_from_cpp(tmp_path):
    """attitude/casadi_functions/rotvec_to_dcm.casadi loads in C++ (casadi's own library from the wheel)."""
    base = Path(ca.__file__).parent
    src = tmp_path / "load.cpp"
    src.write_text(CPP_LOADER)
    exe = tmp_path / "load"
    subprocess.run([CXX, "-std=c++17", str(src), "-I", str(base / "include"), "-L", str(base),
                    "-lcasadi", f"-Wl,-rpath,{base}", "-o", str(exe)], check=True)
    out = subprocess.run([str(exe), str(att.function_path("rotvec_to_dcm"))],
                         capture_output=True, text=True, check=True).stdout.split()
    assert out[0] == "rotvec_to_dcm"
    # 90 deg about z: R00 = 0, R10 = 1, R01 = -1 (column-major elements 0, 1, 3)
    np.testing.assert_allclose([float(x) for x in out[1:]], [0.0, 1.0, -1.0], atol=1e-15)
