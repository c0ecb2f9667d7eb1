"""The generated C library on a Cortex-M4F (thumbv7em, FPv4-SP-D16, hard float).

* object code (arm-none-eabi-gcc, or where it is missing the clang of the
  ziglang package from the test extra): every function compiles cleanly into
  its own section, and no att_*_f32 function references double-precision code
  (soft-double helpers, double libm, _f64 functions), read from the relocations
  of each function section; a planted double use is caught, so the check cannot
  pass vacuously; a 400 Hz gyro loop built from attitude_f32.c alone refers to
  no double-precision symbol at all;
* linked images (arm-none-eabi-gcc with newlib-nano only): docs/c.md's build
  line, followed literally, links the loop with no double-precision code, the
  loop's sizes with and without --gc-sections, and docs/c-size.md is up to date.
"""
import re
import shutil
from pathlib import Path

import pytest

from toolchain import firmware_report, need, run, why_missing

ROOT = Path(__file__).resolve().parents[1]
C_DIR = ROOT / "generated" / "c"
DOC = ROOT / "docs" / "c.md"
SIZE_DOC = ROOT / "docs" / "c-size.md"
report = firmware_report()
NAMES = report.function_order()


def m4_compiler():
    cc = report.compiler()
    if cc is None:
        pytest.skip(why_missing("arm-none-eabi-gcc", "ziglang"))
    return cc


@pytest.fixture(scope="module")
def m4_objects(tmp_path_factory):
    """{sizes, refs, diagnostics} of both C files compiled for the Cortex-M4F."""
    cc, work = m4_compiler(), tmp_path_factory.mktemp("m4")
    out = {"sizes": {}, "refs": {}, "diagnostics": ""}
    for p, src in report.SOURCES.items():
        obj = work / f"attitude_{p}.o"
        out["diagnostics"] += cc(src, obj).strip()
        out["sizes"].update(report.section_sizes(obj))
        out["refs"].update(report.references(obj))
    return out


def test_cortex_m4_compiles_cleanly(m4_objects):
    assert m4_objects["diagnostics"] == ""
    expected = {f"att_{n}_{p}" for n in NAMES for p in ("f64", "f32")}
    helpers = {f"att__{f}_{p}" for f in ("atan2", "sincos_core", "sincos", "sin", "cos") for p in ("f64", "f32")}
    assert expected <= set(m4_objects["sizes"]) <= expected | helpers   # one section per function


def test_cortex_m4_f32_uses_no_double(m4_objects):
    refs = m4_objects["refs"]
    bad = report.double_check(refs)
    assert bad == {}, f"f32 functions using double precision: {bad}"
    # the scan sees real calls: float libm in f32 code, soft-double helpers in f64 code
    f32_calls = {s for n, syms in refs.items() if n.endswith("_f32") for s in syms}
    f64_calls = {s for n, syms in refs.items() if n.endswith("_f64") for s in syms}
    assert {"sinf", "cosf"} <= f32_calls and "atan2f" not in f32_calls       # atan2 is the library's own
    assert {"__aeabi_dmul", "__aeabi_dadd", "sin"} <= f64_calls and "atan2" not in f64_calls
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
    cc = m4_compiler()
    (tmp_path / "planted.c").write_text(PLANTED)
    obj = tmp_path / "planted.o"
    assert cc(tmp_path / "planted.c", obj).strip() == ""
    bad = report.double_check(report.references(obj))
    assert set(bad) == {"att_widened_f32", "att_libm_f32", "att_calls_f64_f32"}
    assert "__aeabi_dmul" in bad["att_widened_f32"] and "__aeabi_f2d" in bad["att_widened_f32"]
    assert "atan2" in bad["att_libm_f32"]
    assert "att_skew_f64" in bad["att_calls_f64_f32"]


@pytest.mark.parametrize("files", [["attitude_f32.c"], ["attitude_f64.c", "attitude_f32.c"]])
def test_gyro_loop_objects_of_an_f32_only_build(files, tmp_path):
    """Every symbol the objects of a build refer to is what its link pulls in:
    from attitude_f32.c alone, nothing double; with attitude_f64.c, the soft-double
    helpers (what the f32-only build saves without relying on --gc-sections)."""
    cc = m4_compiler()
    (tmp_path / "loop.c").write_text(report.GYRO_LOOP)
    objs = [tmp_path / "loop.o"]
    assert cc(tmp_path / "loop.c", objs[0], include_dir=C_DIR).strip() == ""
    for f in files:
        objs.append(tmp_path / f.replace(".c", ".o"))
        assert cc(C_DIR / f, objs[-1]).strip() == ""
    double = report.undefined_double_symbols(objs)
    if files == ["attitude_f32.c"]:
        assert double == []
    else:
        assert {"__aeabi_dmul", "__aeabi_dadd", "cos", "sin"} <= set(double)


# ---------------------------------------------------------------- linked (arm-none-eabi-gcc, newlib)
@pytest.fixture(scope="module")
def m4_report():
    need(report.CC, report.SIZE, report.OBJDUMP)
    return report.analyse()


def test_gyro_loop_sizes(m4_report):
    loop = {(files, gc): r for (files, gc), r in m4_report["loop"].items()}
    both, f32 = "attitude_f64.c attitude_f32.c", "attitude_f32.c"
    assert loop[(both, False)]["double_calls"] > 100                    # the double half is linked
    for key in ((both, True), (f32, False), (f32, True)):
        assert loop[key]["double_calls"] == 0 and loop[key]["double_functions"] == [], key
    assert loop[(f32, False)]["bytes"] < loop[(both, False)]["bytes"] / 2
    assert loop[(f32, True)]["bytes"] < loop[(f32, False)]["bytes"]


def _doc_build_commands():
    text = DOC.read_text()
    block = re.search(r"```sh\n(.*?)```", text[text.index("## Integrating"):], flags=re.S).group(1)
    return block


def test_doc_build_line_links_f32_only_without_double(tmp_path):
    """docs/c.md's firmware build commands, run literally in a copy of the two files
    a user takes, with the gyro loop as the user's main.c."""
    need(report.CC, report.OBJDUMP)
    for f in ("attitude.h", "attitude_f32.c"):
        shutil.copy(C_DIR / f, tmp_path / f)
    (tmp_path / "main.c").write_text(report.GYRO_LOOP)
    run(["bash", "-euo", "pipefail", "-c", _doc_build_commands()], cwd=tmp_path)
    elf = tmp_path / "app.elf"
    calls = re.findall(r"<([\w.]+)>:", run([report.OBJDUMP, "-d", elf]).stdout)
    assert "att_quat_multiply_f32" in calls
    assert not [c for c in calls if report.is_double_symbol(c)], "double code in the image"


def test_size_report_is_current(m4_report):
    fresh = report.render(m4_report)
    assert "**PASS**" in fresh
    committed = SIZE_DOC.read_text() if SIZE_DOC.exists() else ""
    if f"`{m4_report['version']}`" in committed:   # sizes are only comparable for the same compiler
        assert committed == fresh, "docs/c-size.md is stale: run python tools/firmware_report.py"
    else:
        assert "## Per function" in committed, "docs/c-size.md missing: run tools/firmware_report.py"


def test_doc_loop_numbers_match_the_measurement(m4_report):
    """docs/c.md's rounded sizes of the 400 Hz loop are those of docs/c-size.md."""
    prose = " ".join(DOC.read_text().split())
    small = re.search(r"about (\d+) kB with no soft-double call", prose)
    large = re.search(r"about (\d+) kB with some ([\d,]+) soft-double calls", prose)
    assert small and large, "docs/c.md: the gyro-loop sentence changed"
    loop = m4_report["loop"]
    both = loop[("attitude_f64.c attitude_f32.c", False)]
    assert abs(int(small.group(1)) * 1000 - loop[("attitude_f32.c", True)]["bytes"]) < 1000
    assert abs(int(large.group(1)) * 1000 - both["bytes"]) < 1000
    assert abs(int(large.group(2).replace(",", "")) - both["double_calls"]) <= 100
