"""The C99 library generated/c/attitude_{f64,f32}.c: compiles cleanly under strict
warnings, exports every function, and the generated text is what the emitter
writes (float-only f32, counted operations, a self-contained header linkable
from C++).  Values: tests/test_accuracy.py (every function, both precisions,
against the closed forms); here the C-specific special points (exact gimbal
lock, documented w >= 0, float pitch at lock with |q| slightly above 1).
"""
import ctypes
import json
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import closed_forms
from c_harness import CFunction, compile_library, count_ops, find_compiler, function_bodies
from derive import kinds
from derive.registry import Kind
from toolchain import cxx

EPS = kinds.EPS
ROOT = Path(__file__).resolve().parents[1]
C_DIR = ROOT / "generated" / "c"
SOURCES = {p: C_DIR / f"attitude_{p}.c" for p in ("f64", "f32")}
OPCOUNT = ROOT / "generated" / "opcount.json"
NAMES = sorted(json.loads(OPCOUNT.read_text())) if OPCOUNT.exists() else []   # test_names_match_registry
PRECISIONS = ("f64", "f32")


# ---------------------------------------------------------------- the library
@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    if find_compiler() is None:
        pytest.skip("no C compiler (cc, gcc, clang or the ziglang package of the test extra)")
    path, warnings = compile_library(SOURCES.values(), tmp_path_factory.mktemp("c"))
    assert warnings.strip() == "", warnings
    return ctypes.CDLL(str(path))


# ---------------------------------------------------------------- special points
def angle_kernels(registry):
    """Kernels from one rotation (q or R) to Euler angles."""
    return [k for k in registry if len(k.inputs) == 1 and k.outputs[0].kind is Kind.EULER
            and k.inputs[0].kind in (Kind.QUAT, Kind.UNIT_QUAT, Kind.ROTATION)]


def test_angle_kernels_cover_quat_and_dcm_inputs(registry):
    ins = [k.inputs[0].kind for k in angle_kernels(registry)]
    assert ins.count(Kind.ROTATION) == 14 and len(ins) == 27


@pytest.mark.parametrize("precision", PRECISIONS)
def test_third_angle_exactly_zero_at_exact_lock(lib, registry, precision):
    for k in angle_kernels(registry):
        seq, arg, out = kinds.sequence_of(k), k.inputs[0], k.outputs[0]
        fn = CFunction(lib, k, precision)
        points = kinds.exact_lock_dcms(seq).reshape(-1, 9) if arg.kind is Kind.ROTATION else kinds.exact_lock_quats(seq)
        for x in points:
            x = kinds.rounded(x, precision)
            c = fn(x)[out.name]
            assert kinds.sequence_order(out, list(c))[2] == 0.0, f"{k.name}_{precision}({x.tolist()}) = {c}"
            err = kinds.error(out, c, closed_forms.reference(k, [x])[out.name], precision)
            assert err <= 4, f"{k.name}_{precision}({x.tolist()}): rotation off by {err:.1f} eps"


@pytest.mark.parametrize("precision", PRECISIONS)
def test_documented_nonnegative_scalar_part(lib, registry, precision):
    """Every quaternion output documented 'w >= 0' (dcm_to_quat) has w >= 0 on all inputs."""
    promised = [(k, a) for k in registry for a in k.outputs if "w >= 0" in a.doc]
    assert "dcm_to_quat" in [k.name for k, _ in promised]
    for k, arg in promised:
        fn = CFunction(lib, k, precision)
        xs = [kinds.rounded(a, precision) for a in kinds.kernel_inputs(k, seed=3, precision=precision)]
        for row in zip(*xs):
            q = fn(*row)[arg.name]
            assert q[0] >= 0.0, f"{k.name}_{precision}({[v.tolist() for v in row]}) = {q}"


@pytest.mark.parametrize("pitch", [np.pi / 2, -np.pi / 2])
def test_float_pitch_at_lock_with_norm_slightly_above_one(lib, registry, pitch):
    """|q| = 1 + 2e-7 (float rounding of a normalised q) at pitch +-90 deg: an
    asin(2(wy - xz)) extraction would see |argument| > 1; ours stays finite."""
    to_q, to_rpy = CFunction(lib, registry["rpy_to_quat"], "f64"), CFunction(lib, registry["quat_to_rpy"], "f32")
    for roll, yaw in [(0.3, -1.0), (2.0, 0.5), (-3.0, 3.0)]:
        q = (to_q([roll, pitch, yaw])["q"] * (1 + 2e-7)).astype(np.float32)
        assert np.linalg.norm(q.astype(float)) > 1 + 1e-7
        rpy = to_rpy(q)["rpy"]
        assert np.all(np.isfinite(rpy)), rpy
        assert abs(float(rpy[1]) - pitch) < 4 * EPS["f32"], rpy


# ---------------------------------------------------------------- generated text
C_TEXTS = {p: f.read_text() if f.exists() else "" for p, f in SOURCES.items()}
C_TEXT = "\n".join(C_TEXTS.values())
H_TEXT = (C_DIR / "attitude.h").read_text() if (C_DIR / "attitude.h").exists() else ""


def test_files_are_what_the_emitter_writes(registry, tmp_path):
    from derive import emit_c
    emit_c.emit(registry, tmp_path)
    assert sorted(f.name for f in (tmp_path / "c").iterdir()) == ["attitude.h", "attitude_f32.c", "attitude_f64.c"]
    for p, f in SOURCES.items():
        assert (tmp_path / "c" / f.name).read_text() == C_TEXTS[p], f"generated/c/{f.name} is stale"
    assert (tmp_path / "c" / "attitude.h").read_text() == H_TEXT, "generated/c/attitude.h is stale"
    committed = OPCOUNT.read_text()
    assert (tmp_path / "opcount.json").read_text() == committed, "generated/opcount.json is stale"


def test_header_is_self_contained_and_marked_generated():
    assert "#ifndef ATTITUDE_H" in H_TEXT and "#define ATTITUDE_H" in H_TEXT
    assert 'extern "C" {' in H_TEXT
    for text in (H_TEXT, C_TEXT):
        assert "python -m derive" in text and "Do not edit" in text
    for p, text in C_TEXTS.items():
        assert re.findall(r"#include\s+(\S+)", text) == ['"attitude.h"', "<math.h>", "<float.h>", "<stdint.h>",
                                                           "<string.h>"]   # C99 only (the last two: atan2's blends)
        other = "f32" if p == "f64" else "f64"
        defined = set(re.findall(r"^void (att_\w+)\(", text, flags=re.M))
        assert defined and all(n.endswith(f"_{p}") for n in defined), f"attitude_{p}.c: {p} functions only"
        assert f"_{other}(" not in text and f"_{other}[" not in text, f"attitude_{p}.c refers to {other} code"
    assert "#include" not in H_TEXT
    for banned in ("pow(", "pow" + "f(", "M_PI", "malloc"):
        assert banned not in C_TEXT, banned
    statics = set(re.findall(r"^static inline \w+ (\w+)\(", C_TEXT, flags=re.M))   # internal: the elementary functions
    assert statics == {f"att__{f}{b}" for f in ("zero_if", "sel", "pick", "resid") for b in (64, 32)} | {
        f"att__{f}_{p}" for f in ("atan2", "sincos_core", "sincos", "sin", "cos") for p in ("f64", "f32")}
    assert len(re.findall(r"^static ", C_TEXT, flags=re.M)) == len(statics)          # each defined once


CPP_MAIN = """#include "attitude.h"
int main() {
    const double q[4] = {1.0, 0.0, 0.0, 0.0};
    const float qf[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    double R[9];
    float Rf[9];
    att_quat_to_dcm_f64(q, R);
    att_quat_to_dcm_f32(qf, Rf);
    return (R[0] == 1.0 && R[4] == 1.0 && Rf[0] == -1.0f && Rf[8] == 1.0f) ? 0 : 1;
}
"""


def test_header_links_from_cpp(tmp_path):
    """extern "C": a C++ program includes the header and links the C object."""
    cc, cpp = find_compiler(), cxx()
    if cc is None or cpp is None:
        pytest.skip("needs a C and a C++ compiler (system, or the ziglang package of the test extra)")
    (compile_cxx, link_cxx) = cpp
    (tmp_path / "main.cpp").write_text(CPP_MAIN)
    objs = [str(tmp_path / f"att_{p}.o") for p in SOURCES]
    steps = [[*cc, "-std=c99", "-O2", "-c", str(src), "-o", obj] for src, obj in zip(SOURCES.values(), objs)]
    steps += [[*compile_cxx, "-Wall", "-Wextra", "-Werror", "-I", str(C_DIR), "-c", str(tmp_path / "main.cpp"),
               "-o", str(tmp_path / "main.o")],
              [*link_cxx, str(tmp_path / "main.o"), *objs, "-lm", "-o", str(tmp_path / "main")],
              [str(tmp_path / "main")]]
    for cmd in steps:
        res = subprocess.run(cmd, capture_output=True, text=True)
        assert res.returncode == 0, f"{' '.join(cmd)}: {res.stderr}"


def test_float_functions_use_float_literals_and_functions_only():
    bodies = function_bodies(C_TEXT)
    assert len(bodies) == 2 * len(NAMES)
    for fname, body in bodies.items():
        code = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
        literals = re.findall(r"(?<![\w.])(\d+\.\d*(?:[eE][-+]?\d+)?F?|\d+[eE][-+]?\d+F?)", code)
        calls = re.findall(r"\b(sqrt\w*|sin\w*|cos\w*|tan\w*|atan2\w*|exp\w*|log\w*)\(", code)
        if fname.endswith("_f32"):
            assert "double" not in code, fname
            assert all(lit.endswith("F") for lit in literals), (fname, literals)
            assert all(c.endswith("f") for c in calls), (fname, calls)
        else:
            assert "float" not in code and not any(lit.endswith("F") for lit in literals), fname
            assert not any(c.endswith("f") for c in calls), (fname, calls)


def test_literals_round_to_nearest():
    from fractions import Fraction
    from derive.emit_c import literal
    import sympy as sp
    for value in (sp.Rational(1, 3840), sp.Rational(1, 3), sp.pi, sp.pi / 2, sp.Rational(-1, 48),
                  sp.Float(0.1, 17), sp.Integer(2)):
        for p, dt in (("f64", np.float64), ("f32", np.float32)):
            text = literal(value, p)
            assert text.endswith("F") == (p == "f32") and ("." in text or "e" in text), text
            got = dt(float(Fraction(text.rstrip("F"))))   # a candidate; verified against its neighbours
            exact = Fraction(str(sp.N(value, 60)))
            for nb in (np.nextafter(got, dt(np.inf)), np.nextafter(got, dt(-np.inf))):
                assert abs(Fraction(float(got)) - exact) <= abs(Fraction(float(nb)) - exact), (value, p, text)


def test_printed_operations_are_the_counted_ones(registry):
    """Re-count every function body's text: it must equal opcount's count of
    the same Program (all arms, callees excluded)."""
    from derive import opcount
    from derive.lower import lower
    bodies = function_bodies(C_TEXT)
    for k in registry:
        for p in PRECISIONS:
            want = opcount.count(lower(k, p), registry, k.double_as_add, p, worst=False)
            assert count_ops(bodies[f"att_{k.name}_{p}"]) == want, f"{k.name}_{p}"


def test_opcount_json_and_doc_comments(registry):
    from derive import opcount
    counts = json.loads(OPCOUNT.read_text())
    for name, per in counts.items():
        assert set(per) == set(PRECISIONS) and set(per["f64"]) == set(opcount.KEYS)
        for p, n in per.items():
            doc = H_TEXT.split(f"att_{name}_{p}(")[0].rsplit("/**", 1)[1]
            doc = " ".join(doc.replace("\n * ", " ").split())      # wrapped comment lines joined
            assert f"@par Operations: {opcount.describe(n)}" in doc, (name, p)
    assert counts["quat_multiply"]["f64"]["mul"] == 16 and counts["quat_multiply"]["f64"]["add"] == 12
    assert counts["quat_to_dcm"]["f64"]["mul"] <= 12 and counts["quat_to_dcm"]["f64"]["add"] <= 12
    assert counts["quat_rotate"]["f64"]["mul"] <= 18 and counts["quat_rotate"]["f64"]["add"] <= 15  # 3 exact halvings
    assert counts["rotvec_to_dcm"]["f64"]["call"] == 2 and counts["rotvec_to_dcm"]["f64"]["sqrt"] == 1


# ---------------------------------------------------------------- reference
def test_names_match_registry(registry):
    assert NAMES == sorted(registry.names())


def test_every_function_is_exported(lib, registry):
    for name in registry.names():
        for p in PRECISIONS:
            assert hasattr(lib, f"att_{name}_{p}"), name
