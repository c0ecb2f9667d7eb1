"""The generated C library as a firmware team uses it.

* strict compiles: gcc and clang, C99 and C11, every warning an error; the
  header from C++17;
* Cortex-M4F (arm-none-eabi-gcc, FPv4-SP): no att_*_f32 function references
  double-precision code (soft-double helpers, double libm, _f64 functions),
  read from the relocations of each function section; a planted double use is
  caught, so the check cannot pass vacuously;
* tests/c/test_attitude.c (known vectors, round trips, both precisions) under
  AddressSanitizer + UBSan, with clang, and cross-built for ARM Linux (VFPv3,
  and VFPv4 with fused multiply-add contraction), run under qemu-arm;
* CMake: add_subdirectory consumer, and the top-level build with CTest;
* docs/c.md: its example compiles and prints what the page says, its function
  table lists exactly the generated functions; docs/c-size.md is up to date.

Tools come from .ci/install-debian-packages.sh; a test skips (naming the tool)
only when one is missing.
"""
import importlib.util
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
C_DIR = ROOT / "generated" / "c"
SOURCE = C_DIR / "attitude.c"
HEADER = C_DIR / "attitude.h"
TEST_PROGRAM = ROOT / "tests" / "c" / "test_attitude.c"
DOC = ROOT / "docs" / "c.md"
SIZE_DOC = ROOT / "docs" / "c-size.md"
NAMES = sorted(json.loads((ROOT / "generated" / "opcount.json").read_text()))
SEQUENCES = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")
TEST_PROGRAM_FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion",
                      "-Wdouble-promotion", "-Wshadow", "-Werror"]
SUMMARY = re.compile(r"^(\d+) passed, (\d+) failed$")
MIN_CHECKS = 500   # tests/c/test_attitude.c runs ~870 checks; guards against an empty run


def _load_report():
    spec = importlib.util.spec_from_file_location("firmware_report", ROOT / "tools" / "firmware_report.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


report = _load_report()
WARNINGS = report.WARNINGS


def need(*tools):
    missing = [t for t in tools if shutil.which(t) is None]
    if missing:
        pytest.skip(f"{', '.join(missing)} not installed (.ci/install-debian-packages.sh installs it)")


def run(cmd, cwd=None, env=None, check=True, timeout=120):
    res = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True,
                         timeout=timeout)
    if check:
        assert res.returncode == 0, f"{' '.join(map(str, cmd))} -> {res.returncode}\n{res.stdout}{res.stderr}"
    return res


def assert_summary(stdout):
    last = stdout.strip().splitlines()[-1]
    m = SUMMARY.match(last)
    assert m, f"no summary line, last line {last!r}"
    passed, failed = int(m.group(1)), int(m.group(2))
    assert failed == 0 and passed >= MIN_CHECKS, last


# ---------------------------------------------------------------- strict compiles
@pytest.mark.parametrize("std", ["c99", "c11"])
@pytest.mark.parametrize("cc", ["gcc", "clang"])
def test_strict_compile(cc, std, tmp_path):
    need(cc)
    res = run([cc, f"-std={std}", "-O2", *WARNINGS, "-c", SOURCE, "-o", tmp_path / "attitude.o"])
    assert res.stderr.strip() == ""


CXX_MAIN = r"""
#include <cstdio>
#include "attitude.h"

int main()
{
    const double q[4] = {0.0, 1.0, 0.0, 0.0};      // 180 deg about x
    double R[9];
    att_quat_to_dcm_f64(q, R);
    const float i[4] = {0.0F, 1.0F, 0.0F, 0.0F}, j[4] = {0.0F, 0.0F, 1.0F, 0.0F};
    float k[4];
    att_quat_multiply_f32(i, j, k);                 // i j = k
    std::printf("%g %g %g|%g %g %g %g\n", R[0], R[4], R[8], double(k[0]), double(k[1]),
                double(k[2]), double(k[3]));
    return 0;
}
"""


def test_header_from_cxx17(tmp_path):
    need("gcc", "g++")
    obj = tmp_path / "attitude.o"
    run(["gcc", "-std=c99", "-O2", *WARNINGS, "-c", SOURCE, "-o", obj])
    (tmp_path / "main.cpp").write_text(CXX_MAIN)
    exe = tmp_path / "app"
    res = run(["g++", "-std=c++17", "-Wall", "-Wextra", "-Werror", "-I", C_DIR,
               tmp_path / "main.cpp", obj, "-lm", "-o", exe])
    assert res.stderr.strip() == ""
    assert run([exe]).stdout.strip() == "1 -1 -1|0 0 0 1"


# ---------------------------------------------------------------- Cortex-M4F
@pytest.fixture(scope="module")
def m4():
    need(report.CC, report.SIZE, report.OBJDUMP)
    return report.analyse()


def test_cortex_m4_compiles_cleanly(m4):
    assert m4["diagnostics"] == ""
    expected = {f"att_{n}_{p}" for n in NAMES for p in ("f64", "f32")}
    assert set(m4["sizes"]) == expected     # one section per function: the scan covers all


def test_cortex_m4_f32_uses_no_double(m4):
    refs = m4["refs"]
    assert m4["bad"] == {}, f"f32 functions using double precision: {m4['bad']}"
    # the scan sees real calls: float libm in f32 code, soft-double helpers in f64 code
    f32_calls = {s for n, syms in refs.items() if n.endswith("_f32") for s in syms}
    f64_calls = {s for n, syms in refs.items() if n.endswith("_f64") for s in syms}
    assert {"sinf", "cosf", "atan2f"} <= f32_calls
    assert {"__aeabi_dmul", "__aeabi_dadd", "atan2"} <= f64_calls
    assert all(report.is_double_symbol(s) for s in ("__aeabi_dmul", "__aeabi_f2d", "__aeabi_d2f",
                                                    "sin", "atan2", "sqrt", "att_skew_f64"))


PLANTED = r"""
#include <math.h>
void att_good_f32(const float x[1], float y[1]);
void att_widened_f32(const float x[1], float y[1]);
void att_libm_f32(const float x[1], float y[1]);
void att_calls_f64_f32(const float x[1], float y[1]);
void att_skew_f64(const double v[3], double S[9]);

void att_good_f32(const float x[1], float y[1]) { y[0] = sinf(x[0]) * 2.0F; }
void att_widened_f32(const float x[1], float y[1]) { y[0] = (float)((double)x[0] * 1.000001); }
void att_libm_f32(const float x[1], float y[1]) { y[0] = (float)atan2((double)x[0], 3.0); }
void att_calls_f64_f32(const float x[1], float y[1])
{
    const double v[3] = {(double)x[0], 0.0, 0.0};
    double S[9];
    att_skew_f64(v, S);
    y[0] = (float)S[7];
}
"""


def test_double_check_catches_planted_double_use(tmp_path):
    need(report.CC, report.OBJDUMP)
    (tmp_path / "planted.c").write_text(PLANTED)
    obj = tmp_path / "planted.o"
    assert report.compile_m4(tmp_path / "planted.c", obj).strip() == ""
    bad = report.double_check(report.references(obj))
    assert set(bad) == {"att_widened_f32", "att_libm_f32", "att_calls_f64_f32"}
    assert "__aeabi_dmul" in bad["att_widened_f32"] and "__aeabi_f2d" in bad["att_widened_f32"]
    assert "atan2" in bad["att_libm_f32"]
    assert "att_skew_f64" in bad["att_calls_f64_f32"]


def test_size_report_is_current(m4):
    fresh = report.render(m4)
    assert "**PASS**" in fresh
    committed = SIZE_DOC.read_text() if SIZE_DOC.exists() else ""
    if f"`{m4['version']}`" in committed:   # sizes are only comparable for the same compiler
        assert committed == fresh, "docs/c-size.md is stale: run python tools/firmware_report.py"
    else:
        assert "## Per function" in committed, "docs/c-size.md missing: run tools/firmware_report.py"


# ---------------------------------------------------------------- the C test program
def test_c_program_with_sanitizers(tmp_path):
    need("gcc")
    exe = tmp_path / "test_attitude"
    run(["gcc", *TEST_PROGRAM_FLAGS, "-O1", "-g", "-fsanitize=address,undefined",
         "-fno-sanitize-recover=all", "-fno-omit-frame-pointer", "-I", C_DIR,
         TEST_PROGRAM, SOURCE, "-lm", "-o", exe])
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0:abort_on_error=0",
               UBSAN_OPTIONS="print_stacktrace=1")
    res = run([exe], env=env, check=False)
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr[-4000:]
    assert res.stderr.strip() == ""
    assert_summary(res.stdout)


def test_c_program_clang(tmp_path):
    need("clang")
    exe = tmp_path / "test_attitude"
    run(["clang", *TEST_PROGRAM_FLAGS, "-O2", "-I", C_DIR, TEST_PROGRAM, SOURCE, "-lm", "-o", exe])
    assert_summary(run([exe]).stdout)


@pytest.mark.parametrize("fpu", [
    ["-mfpu=vfpv3-d16", "-std=c99"],                                 # Debian armhf default FPU
    ["-mfpu=vfpv4-d16", "-std=gnu99", "-ffp-contract=fast"],         # fused multiply-add, as
])                                                                   # GNU-mode firmware builds get
def test_c_program_on_arm_linux_under_qemu(fpu, tmp_path):
    need("arm-linux-gnueabihf-gcc", "qemu-arm")
    exe = tmp_path / "test_attitude_armhf"
    run(["arm-linux-gnueabihf-gcc", *TEST_PROGRAM_FLAGS, *fpu, "-O2", "-static", "-mfloat-abi=hard",
         "-I", C_DIR, TEST_PROGRAM, SOURCE, "-lm", "-o", exe])
    res = run(["qemu-arm", exe], check=False)
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr[-4000:]
    assert_summary(res.stdout)


# ---------------------------------------------------------------- CMake
CONSUMER_CMAKE = """cmake_minimum_required(VERSION 3.13)
project(consumer C)
add_subdirectory("{root}" attitude)
add_executable(app main.c)
target_link_libraries(app PRIVATE attitude)
"""
CONSUMER_MAIN = r"""#include <stdio.h>
#include "attitude.h"

int main(void)
{
    const double phi[3] = {0.0, 0.0, 3.141592653589793};   /* 180 deg about z */
    double q[4];
    att_rotvec_to_quat_f64(phi, q);
    printf("%.3f %.3f %.3f %.3f\n", q[0], q[1], q[2], q[3]);
    return 0;
}
"""


def _cmake_build(src, build):
    run(["cmake", "-S", src, "-B", build, "-DCMAKE_BUILD_TYPE=Release"])
    run(["cmake", "--build", build, "-j", "2"])


def test_cmake_add_subdirectory_consumer(tmp_path):
    need("cmake", "gcc")
    src = tmp_path / "consumer"
    src.mkdir()
    (src / "CMakeLists.txt").write_text(CONSUMER_CMAKE.format(root=ROOT.as_posix()))
    (src / "main.c").write_text(CONSUMER_MAIN)
    _cmake_build(src, tmp_path / "build")
    assert run([tmp_path / "build" / "app"]).stdout.strip() == "0.000 0.000 0.000 1.000"
    assert not list((tmp_path / "build").rglob("test_attitude")), "tests built in a consumer"


def test_cmake_top_level_ctest(tmp_path):
    need("cmake", "ctest", "gcc")
    _cmake_build(ROOT, tmp_path / "build")
    res = run(["ctest", "--test-dir", tmp_path / "build", "--output-on-failure"])
    assert "100% tests passed" in res.stdout


# ---------------------------------------------------------------- docs/c.md
def _doc_block(lang, after):
    text = DOC.read_text()
    tail = text[text.index(after):]
    return re.search(rf"```{lang}\n(.*?)```", tail, flags=re.S).group(1)


def test_doc_example_compiles_and_prints_documented_output(tmp_path):
    need("gcc")
    (tmp_path / "example.c").write_text(_doc_block("c", "## Example"))
    exe = tmp_path / "example"
    run(["gcc", *TEST_PROGRAM_FLAGS, "-Wfloat-conversion", "-I", C_DIR, tmp_path / "example.c",
         SOURCE, "-lm", "-o", exe])
    assert run([exe]).stdout == _doc_block("text", "## Example")


def test_doc_function_table_lists_every_function():
    rows = re.findall(r"^\| `(\w+)` \|", DOC.read_text(), flags=re.M)
    documented = set()
    for name in rows:
        documented |= {name.replace("SEQ", s) for s in SEQUENCES} if "SEQ" in name else {name}
    declared = set(re.findall(r"^void att_(\w+)_f64\(", HEADER.read_text(), flags=re.M))
    assert documented == set(NAMES) == declared
    prose = " ".join(DOC.read_text().split())
    assert f"{len(NAMES)} attitude functions" in prose and f"{2 * len(NAMES)} in all" in prose


def test_outputs_written_after_inputs_read():
    """docs/c.md: outputs may alias inputs, because every function reads all of
    its inputs (directly or by passing them to a callee) before it writes its
    output (directly or through a callee). Bodies are straight-line code with
    if/else, so line order is execution order."""
    signatures = dict(re.findall(r"^void (att_\w+)\((.*?)\);", HEADER.read_text(), flags=re.M))
    bodies = dict(re.findall(r"^void (att_\w+)\(.*?\)\n\{\n(.*?)^\}", SOURCE.read_text(), flags=re.S | re.M))
    assert set(bodies) == set(signatures) and len(bodies) == 2 * len(NAMES)
    for name, body in bodies.items():
        params = [p.strip() for p in signatures[name].split(",")]
        inputs = [re.findall(r"\w+", p)[-2 if "[" in p else -1] for p in params
                  if p.startswith("const") or "[" not in p]
        output = [re.findall(r"\w+", p)[-2] for p in params if not p.startswith("const") and "[" in p]
        assert len(output) == 1, name
        lines = body.splitlines()
        reads = [i for i, line in enumerate(lines)
                 if any(re.search(rf"\b{x}\b", line.split(" = ", 1)[-1]) for x in inputs)]
        writes = [i for i, line in enumerate(lines)
                  if re.match(rf"\s*{output[0]}\[\d+\] = ", line)
                  or re.search(rf"att_\w+\(.*\b{output[0]}\b.*\);", line)]
        assert writes, name
        assert not reads or max(reads) < min(writes), f"{name}: output written before an input is read"
