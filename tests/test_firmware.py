"""The generated C library as a firmware team uses it (Cortex-M4F checks:
tests/test_cortex_m4.py).

* strict compiles: gcc and clang, C99 and C11, every warning an error, each of
  attitude_f64.c and attitude_f32.c on its own; the header from C++17;
* tests/c/test_attitude.c (known vectors, round trips, both precisions) under
  AddressSanitizer + UBSan, with clang, and cross-built for ARM Linux (VFPv3,
  and VFPv4 with fused multiply-add contraction), run under qemu-arm;
* CMake: add_subdirectory consumer (both precisions, and f32 only), and the
  top-level build with CTest;
* docs/c.md: its example compiles and prints what the page says, its function
  table lists exactly the generated functions.

Tools: tests/toolchain.py (cmake, ninja and the ziglang clang come from the
test extra; the others from .ci/install-debian-packages.sh, and a test skips
naming the Debian package only when one is missing).
"""
import json
import os
import re
from pathlib import Path

import pytest

from toolchain import clang, cmake_generator, cxx, firmware_report, host_cc, need, run, which, why_missing

ROOT = Path(__file__).resolve().parents[1]
C_DIR = ROOT / "generated" / "c"
SOURCES = [C_DIR / "attitude_f64.c", C_DIR / "attitude_f32.c"]
F32_SOURCE = C_DIR / "attitude_f32.c"
HEADER = C_DIR / "attitude.h"
TEST_PROGRAM = ROOT / "tests" / "c" / "test_attitude.c"
DOC = ROOT / "docs" / "c.md"
NAMES = sorted(json.loads((ROOT / "generated" / "opcount.json").read_text()))
SEQUENCES = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")
TEST_PROGRAM_FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion",
                      "-Wdouble-promotion", "-Wshadow", "-Werror"]
SUMMARY = re.compile(r"^(\d+) passed, (\d+) failed$")
MIN_CHECKS = 500   # tests/c/test_attitude.c runs ~870 checks; guards against an empty run
WARNINGS = firmware_report().WARNINGS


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
    """Each precision's file compiles on its own (so a firmware build may take one)."""
    cmd = need("gcc") if cc == "gcc" else clang()   # clang: the system's, else the ziglang package's
    if cmd is None:
        pytest.skip(why_missing("clang", "ziglang"))
    for src in SOURCES:
        res = run([*cmd, f"-std={std}", "-O2", *WARNINGS, "-c", src, "-o", tmp_path / f"{src.stem}.o"])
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
    cc, cpp = host_cc(), cxx()
    if cc is None or cpp is None:
        pytest.skip(why_missing("gcc", "g++", "ziglang"))
    (compile_cxx, link_cxx), objs = cpp, []
    for src in SOURCES:
        objs.append(tmp_path / f"{src.stem}.o")
        run([*cc, "-std=c99", "-O2", *WARNINGS, "-c", src, "-o", objs[-1]])
    (tmp_path / "main.cpp").write_text(CXX_MAIN)
    res = run([*compile_cxx, "-std=c++17", "-Wall", "-Wextra", "-Werror", "-I", C_DIR,
               "-c", tmp_path / "main.cpp", "-o", tmp_path / "main.o"])
    assert res.stderr.strip() == ""
    exe = tmp_path / "app"
    run([*link_cxx, tmp_path / "main.o", *objs, "-lm", "-o", exe])
    assert run([exe]).stdout.strip() == "1 -1 -1|0 0 0 1"


# ---------------------------------------------------------------- the C test program
def test_c_program_with_sanitizers(tmp_path):
    cc = which("gcc") or which("clang")     # both have AddressSanitizer and UBSan
    if cc is None:
        pytest.skip(why_missing("gcc", "clang"))
    exe = tmp_path / "test_attitude"
    run([cc, *TEST_PROGRAM_FLAGS, "-O1", "-g", "-fsanitize=address,undefined",
         "-fno-sanitize-recover=all", "-fno-omit-frame-pointer", "-I", C_DIR,
         TEST_PROGRAM, *SOURCES, "-lm", "-o", exe])
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0:abort_on_error=0",
               UBSAN_OPTIONS="print_stacktrace=1")
    res = run([exe], env=env, check=False)
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr[-4000:]
    assert res.stderr.strip() == ""
    assert_summary(res.stdout)


def test_c_program_clang(tmp_path):
    cmd = clang()
    if cmd is None:
        pytest.skip(why_missing("clang", "ziglang"))
    exe = tmp_path / "test_attitude"
    run([*cmd, *TEST_PROGRAM_FLAGS, "-O2", "-I", C_DIR, TEST_PROGRAM, *SOURCES, "-lm", "-o", exe])
    assert_summary(run([exe]).stdout)


@pytest.mark.parametrize("fpu", [
    ["-mfpu=vfpv3-d16", "-std=c99"],                                 # Debian armhf default FPU
    ["-mfpu=vfpv4-d16", "-std=gnu99", "-ffp-contract=fast"],         # fused multiply-add, as
])                                                                   # GNU-mode firmware builds get
def test_c_program_on_arm_linux_under_qemu(fpu, tmp_path):
    need("arm-linux-gnueabihf-gcc", "qemu-arm")
    exe = tmp_path / "test_attitude_armhf"
    run(["arm-linux-gnueabihf-gcc", *TEST_PROGRAM_FLAGS, *fpu, "-O2", "-static", "-mfloat-abi=hard",
         "-I", C_DIR, TEST_PROGRAM, *SOURCES, "-lm", "-o", exe])
    res = run(["qemu-arm", exe], check=False)
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr[-4000:]
    assert_summary(res.stdout)


# ---------------------------------------------------------------- CMake
CONSUMER_CMAKE = """cmake_minimum_required(VERSION 3.13)
project(consumer C)
add_subdirectory("{root}" attitude)
add_executable(app main.c)
target_link_libraries(app PRIVATE {target})
"""
CONSUMER_MAIN = r"""#include <stdio.h>
#include "attitude.h"

int main(void)
{
    const double phi[3] = {0.0, 0.0, 3.141592653589793};   /* 180 deg about z */
    const float phi_f[3] = {0.0F, 1.5707964F, 0.0F};       /* 90 deg about y */
    double q[4];
    float qf[4];
    att_rotvec_to_quat_f64(phi, q);
    att_rotvec_to_quat_f32(phi_f, qf);
    printf("%.3f %.3f %.3f %.3f|%.3f %.3f %.3f %.3f\n", q[0], q[1], q[2], q[3],
           (double)qf[0], (double)qf[1], (double)qf[2], (double)qf[3]);
    return 0;
}
"""
CONSUMER_MAIN_F32 = r"""#include <stdio.h>
#include "attitude.h"

int main(void)
{
    const float phi[3] = {1.5707964F, 0.0F, 0.0F};         /* 90 deg about x */
    float q[4];
    att_rotvec_to_quat_f32(phi, q);
    printf("%.3f %.3f %.3f %.3f\n", (double)q[0], (double)q[1], (double)q[2], (double)q[3]);
    return 0;
}
"""


def _cmake_build(src, build, *build_args):
    cmake, = need("cmake")
    run([cmake, *cmake_generator(), "-S", src, "-B", build, "-DCMAKE_BUILD_TYPE=Release"])
    run([cmake, "--build", build, "-j", "2", *build_args])


def _need_system_cc():
    if not (which("cc") or which("gcc") or which("clang")):
        pytest.skip(why_missing("gcc"))


def _consumer(tmp_path, target, main, *build_args):
    _need_system_cc()
    src = tmp_path / "consumer"
    src.mkdir()
    (src / "CMakeLists.txt").write_text(CONSUMER_CMAKE.format(root=ROOT.as_posix(), target=target))
    (src / "main.c").write_text(main)
    _cmake_build(src, tmp_path / "build", *build_args)
    assert not list((tmp_path / "build").rglob("test_attitude")), "tests built in a consumer"
    return tmp_path / "build"


def test_cmake_add_subdirectory_consumer(tmp_path):
    build = _consumer(tmp_path, "attitude", CONSUMER_MAIN)
    assert run([build / "app"]).stdout.strip() == "0.000 0.000 0.000 1.000|0.707 0.000 0.707 0.000"


def test_cmake_consumer_of_one_precision(tmp_path):
    """An app linking attitude::f32 needs attitude_f32.c only: no double function is compiled."""
    build = _consumer(tmp_path, "attitude::f32", CONSUMER_MAIN_F32, "--target", "app")
    assert run([build / "app"]).stdout.strip() == "0.707 0.707 0.000 0.000"
    objects = sorted(p.name for p in build.rglob("*.o"))
    assert any("attitude_f32.c" in o for o in objects), objects
    assert not any("attitude_f64.c" in o for o in objects), f"f64 code compiled: {objects}"


def test_cmake_top_level_ctest(tmp_path):
    _need_system_cc()
    _cmake_build(ROOT, tmp_path / "build")
    ctest, = need("ctest")
    res = run([ctest, "--test-dir", tmp_path / "build", "--output-on-failure"])
    assert "100% tests passed" in res.stdout


# ---------------------------------------------------------------- docs/c.md
def _doc_block(lang, after):
    text = DOC.read_text()
    tail = text[text.index(after):]
    return re.search(rf"```{lang}\n(.*?)```", tail, flags=re.S).group(1)


def test_doc_example_compiles_and_prints_documented_output(tmp_path):
    cc = host_cc()
    if cc is None:
        pytest.skip(why_missing("gcc", "ziglang"))
    (tmp_path / "example.c").write_text(_doc_block("c", "\n## Example"))
    exe = tmp_path / "example"
    run([*cc, *TEST_PROGRAM_FLAGS, "-Wfloat-conversion", "-I", C_DIR, tmp_path / "example.c",
         *SOURCES, "-lm", "-o", exe])
    assert run([exe]).stdout == _doc_block("text", "\n## Example")


def test_doc_function_table_lists_every_function():
    rows = re.findall(r"^\| `(\w+)` \|", DOC.read_text(), flags=re.M)
    documented = set()
    for name in rows:
        documented |= {name.replace("SEQ", s) for s in SEQUENCES} if "SEQ" in name else {name}
    declared = set(re.findall(r"^void att_(\w+)_f64\(", HEADER.read_text(), flags=re.M))
    # the Jacobians section: every NAME has NAME_jacobian[_ARG] (and some NAME_tangent_jacobian[_q])
    bases = set(documented)
    documented |= {n for n in NAMES if any(n == f"{b}_jacobian" or n.startswith((f"{b}_jacobian_", f"{b}_tangent_jacobian"))
                                           for b in bases)}
    assert documented == set(NAMES) == declared
    prose = " ".join(DOC.read_text().split())
    assert f"{len(NAMES)} attitude functions" in prose and f"{2 * len(NAMES)} in all" in prose


def test_outputs_written_after_inputs_read():
    """docs/c.md: outputs may alias inputs, because every function reads all of
    its inputs (directly or by passing them to a callee) before it writes its
    output (directly or through a callee). Bodies are straight-line code with
    if/else, so line order is execution order."""
    signatures = dict(re.findall(r"^void (att_\w+)\((.*?)\);", HEADER.read_text(), flags=re.M))
    bodies = dict(re.findall(r"^void (att_\w+)\(.*?\)\n\{\n(.*?)^\}", "".join(f.read_text() for f in SOURCES), flags=re.S | re.M))
    assert set(bodies) == set(signatures) and len(bodies) == 2 * len(NAMES)
    for name, body in bodies.items():
        params = [p.strip() for p in signatures[name].split(",")]
        inputs = [re.findall(r"\w+", p)[-2 if "[" in p else -1] for p in params
                  if p.startswith("const") or "[" not in p and "*" not in p]
        output = [re.findall(r"\w+", p)[-2 if "[" in p else -1] for p in params
                  if not p.startswith("const") and ("[" in p or "*" in p)]   # arrays, or *x for a scalar
        assert len(output) == 1, name
        lines = body.splitlines()
        reads = [i for i, line in enumerate(lines)
                 if any(re.search(rf"\b{x}\b", line.split(" = ", 1)[-1]) for x in inputs)]
        writes = [i for i, line in enumerate(lines)
                  if re.match(rf"\s*({output[0]}\[\d+\]|\*{output[0]}) = ", line)
                  or re.search(rf"att_\w+\(.*\b{output[0]}\b.*\);", line)]
        assert writes, name
        assert not reads or max(reads) < min(writes), f"{name}: output written before an input is read"
