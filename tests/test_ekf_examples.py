"""Issue 12 item 5: the attitude-EKF gravity-update examples.

* examples/c/ekf_gravity_update.c, built with the strict warnings in double and
  float (-DEKF_F32): its H at the first state equals central differences of
  h(q (x) exp(d/2)) = R^T g computed with scipy, and 200 noisy updates converge
  to the true tilt (checked with scipy from the printed quaternions);
* examples/ekf_gravity_update.py (NumPy, a batch of 64 filters): the same;
* examples/ekf_gravity_casadi.py: the closed-form H equals CasADi's AD of
  h(q boxplus d), the symbolic update Function converges and equals the NumPy
  update, and the batch least-squares tilt (IPOPT) is at noise level."""
import re
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from toolchain import firmware_report, host_cc, run, why_missing

ROOT = Path(__file__).resolve().parents[1]
C_DIR = ROOT / "generated" / "c"
EXAMPLE = ROOT / "examples" / "c" / "ekf_gravity_update.c"
sys.path.insert(0, str(ROOT / "examples"))
G = np.array([0.0, 0.0, 9.81])

import ekf_gravity_update as ekf_np  # noqa: E402


def h_scipy(q, d=np.zeros(3)):
    """R(q (x) exp(d/2))^T g with scipy (R(q) R(exp d))."""
    return (Rotation.from_quat(q, scalar_first=True) * Rotation.from_rotvec(d)).inv().apply(G)


def fd_tangent(q, step=1e-6):
    cols = [(h_scipy(q, step * e) - h_scipy(q, -step * e)) / (2 * step) for e in np.eye(3)]
    return np.stack(cols, axis=1)


def tilt_deg(q, q_true):
    a, b = h_scipy(q), h_scipy(q_true)
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b)), a @ b))


def rel(a, b):
    return float(np.abs(np.asarray(a) - b).max() / np.abs(b).max())


# ---------------------------------------------------------------- C
@pytest.fixture(scope="module", params=["f64", "f32"])
def c_run(request, tmp_path_factory):
    cc = host_cc()
    if cc is None:
        pytest.skip(why_missing("gcc", "ziglang"))
    prec, exe = request.param, tmp_path_factory.mktemp("ekf") / "ekf"
    flag = ["-DEKF_F32"] if prec == "f32" else []
    run([*cc, "-std=c99", "-O2", *firmware_report().WARNINGS, *flag, "-I", C_DIR, EXAMPLE,
         C_DIR / f"attitude_{prec}.c", "-lm", "-o", exe])
    out = {}
    for line in run([exe]).stdout.splitlines():
        m = re.match(r"tilt k=(\d+) deg=(\S+)$", line)
        if m:
            out.setdefault("tilt", {})[int(m[1])] = float(m[2])
        else:
            key, *vals = line.split()
            out[key] = np.array([float(v) for v in vals])
    return prec, out


def test_c_example_H_is_the_central_difference_of_h(c_run):
    prec, out = c_run
    err = rel(out["H0"].reshape(3, 3), fd_tangent(out["q0"]))
    assert err < (1e-8 if prec == "f64" else 3e-6), err      # printed to 10 digits


def test_c_example_converges_to_the_true_tilt(c_run):
    prec, out = c_run
    tilt = out["tilt"]
    assert sorted(tilt) == list(range(0, 201, 25))
    assert tilt[0] > 50 and tilt[200] < 0.15 and tilt[200] < tilt[25] / 3, tilt
    assert abs(tilt_deg(out["q"], out["q_true"]) - tilt[200]) < 1e-4       # scipy agrees with the print
    P = out["P"].reshape(3, 3)
    assert np.allclose(P, P.T, rtol=0, atol=1e-12) and np.all(np.linalg.eigvalsh(P) > 0)


# ---------------------------------------------------------------- NumPy
def test_numpy_example_H_is_the_central_difference_of_h():
    q = ekf_np.attitude.rotvec_to_quat(np.random.default_rng(3).normal(size=(6, 3)) * [[1], [1], [1], [2], [3], [0]])
    h, H = ekf_np.gravity_model(q)
    for qi, hi, Hi in zip(q, h, H):
        np.testing.assert_allclose(hi, h_scipy(qi), rtol=0, atol=1e-14)
        assert rel(Hi, fd_tangent(qi)) < 1e-9


def test_numpy_example_batch_converges():
    q_true, q, P, err = ekf_np.run(n_filters=64, updates=200)
    deg = np.degrees(err)
    assert deg[0].max() > 29 and deg[-1].max() < 0.2 and np.median(deg[-1]) < 0.05, deg[[0, 1, 10, -1]].max(1)
    assert all(abs(tilt_deg(a, b) - e) < 1e-9 for a, b, e in zip(q, q_true, deg[-1]))
    assert np.all(np.linalg.eigvalsh(P) > 0)


# ---------------------------------------------------------------- CasADi
@pytest.fixture(scope="module")
def ekf_ca():
    pytest.importorskip("casadi")
    import ekf_gravity_casadi
    return ekf_gravity_casadi


def test_casadi_closed_form_H_equals_ad(ekf_ca):
    f = ekf_ca.ad_jacobian()
    qs = [[1.0, 0, 0, 0], [0.0, 1, 0, 0], [0.0, 0, 0.6, 0.8]]
    qs += list(ekf_np.attitude.rotvec_to_quat(np.random.default_rng(4).normal(size=(8, 3)) * 2))
    for q in qs:
        H, J_ad = (np.array(x) for x in f(q))
        assert np.abs(H - J_ad).max() <= 8 * 2.0**-52 * 9.81, (q, H, J_ad)


def test_casadi_update_equals_numpy_update(ekf_ca):
    rng = np.random.default_rng(5)
    q = ekf_np.attitude.rotvec_to_quat(rng.normal(size=(4, 3)))
    A = rng.normal(size=(4, 3, 3))
    P, a = A @ A.transpose(0, 2, 1) * 0.1 + 1e-3 * np.eye(3), G + rng.normal(size=(4, 3))
    q_np, P_np = ekf_np.update(q, P, a)
    f = ekf_ca.update_function()
    for i in range(4):
        q_ca, P_ca = (np.array(x) for x in f(q[i], P[i], a[i]))
        np.testing.assert_allclose(q_ca.ravel(), q_np[i], rtol=0, atol=1e-12)
        np.testing.assert_allclose(P_ca, P_np[i], rtol=0, atol=1e-12)


def test_casadi_filter_and_batch_tilt_converge(ekf_ca):
    q_true = np.array([0.8203407, 0.1643887, -0.2818091, 0.4696819])
    q_true /= np.linalg.norm(q_true)
    q0 = ekf_np.attitude.rotvec_to_quat(np.array([-0.2, 0.3, 0.0]))
    samples = ekf_ca.simulate(q_true, 200)
    q, err = ekf_ca.filter_run(q_true, q0, samples)
    assert np.degrees(err[0]) > 50 and np.degrees(err[-1]) < 0.15
    qb, ok = ekf_ca.batch_tilt(q0, samples)
    assert ok and tilt_deg(qb, q_true) < 0.05


# ---------------------------------------------------------------- docs
DOC_EXAMPLES = {"c.md": EXAMPLE, "python.md": ROOT / "examples" / "ekf_gravity_update.py",
                "casadi.md": ROOT / "examples" / "ekf_gravity_casadi.py"}


@pytest.mark.parametrize("page", sorted(DOC_EXAMPLES))
def test_docs_jacobians_section_shows_the_tested_example(page):
    """Every code block of the page's "Jacobians" section is a verbatim excerpt of the example run above."""
    text = (ROOT / "docs" / page).read_text()
    section = re.search(r"^## Jacobians\n(.*?)(?=^## |\Z)", text, flags=re.S | re.M)
    assert section, f"docs/{page} has no '## Jacobians' section"
    blocks = re.findall(r"```\w*\n(.*?)```", section[1], flags=re.S)
    source = DOC_EXAMPLES[page].read_text()
    assert blocks and all(b in source for b in blocks), [b for b in blocks if b not in source]
    assert DOC_EXAMPLES[page].relative_to(ROOT).as_posix() in section[1]
