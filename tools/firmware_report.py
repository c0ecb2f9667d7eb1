"""Code size of the generated C library on a Cortex-M4F, and proof that the
float functions use no double precision.

Cross-compiles generated/c/attitude_f64.c and attitude_f32.c for a Cortex-M4F
(FPv4-SP, hard float, -ffunction-sections), reads every function's section size
and scans every att_*_f32 section's relocations (ELF read with pyelftools) for
double-precision helpers and double libm functions, links all functions of each
precision into a newlib-nano image to measure the footprint with libm and
libgcc, measures a 400 Hz gyro loop built from both files or from
attitude_f32.c alone (with and without --gc-sections), and writes docs/c-size.md.

    python tools/firmware_report.py            # write docs/c-size.md
    python tools/firmware_report.py --check    # exit 1 if docs/c-size.md is stale

The report needs arm-none-eabi-gcc with newlib (Debian: gcc-arm-none-eabi
libnewlib-arm-none-eabi). The object-code checks also run with the clang of the
`ziglang` package (class Zig, no libc: compile only), which tests/test_cortex_m4.py
uses where arm-none-eabi-gcc is missing. The output depends only on the source
and the compiler (no dates, no paths).
"""
import argparse
import importlib.util
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
C_DIR = ROOT / "generated" / "c"
PRECISIONS = ("f64", "f32")
SOURCES = {p: C_DIR / f"attitude_{p}.c" for p in PRECISIONS}
HEADER = C_DIR / "attitude.h"
REPORT = ROOT / "docs" / "c-size.md"

CC = "arm-none-eabi-gcc"
SIZE = "arm-none-eabi-size"
OBJDUMP = "arm-none-eabi-objdump"
WARNINGS = ["-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wdouble-promotion",
            "-Wfloat-conversion", "-Wshadow", "-Wcast-qual", "-Wstrict-prototypes",
            "-Wmissing-prototypes", "-Werror"]
M4_FLAGS = ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard", "-O2",
            "-std=c99", "-ffunction-sections"]
LINK_FLAGS = ["--specs=nano.specs", "--specs=nosys.specs", "-Wl,--gc-sections"]
GC_FLAGS = ["-ffunction-sections", "-fdata-sections", "-Wl,--gc-sections"]

# Function sections: .text.att_NAME_PREC (plus GCC's hot/cold split variants).
_SECTION = re.compile(r"^\.text(?:\.(?:unlikely|hot|startup|exit))?\.(att_\w+_f(?:32|64))$")
_DOUBLE_LIBM = {
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "asinh",
    "acosh", "atanh", "exp", "exp2", "expm1", "log", "log2", "log10", "log1p", "pow", "sqrt",
    "cbrt", "hypot", "fabs", "floor", "ceil", "round", "lround", "trunc", "fmod", "remainder",
    "copysign", "fmin", "fmax", "fma", "frexp", "ldexp", "modf", "nearbyint", "rint", "lrint",
    "sincos", "erf", "erfc", "tgamma", "lgamma",
}
_FLOAT_OK = re.compile(r"^(att_\w+_f32|__aeabi_f\w*|__aeabi_mem\w+|mem(cpy|set|move))$")


class Zig:
    """Cortex-M4F clang of the `ziglang` Python package (`python -m ziglang cc`):
    thumbv7em, FPv4-SP-D16, hard-float ABI, freestanding (no libc: <math.h> is a
    stub with the C99 prototypes, so objects compile but do not link)."""
    MATH_H = ("double sin(double);\ndouble cos(double);\ndouble tan(double);\ndouble sqrt(double);\n"
              "double exp(double);\ndouble log(double);\ndouble atan(double);\ndouble fabs(double);\n"
              "double copysign(double, double);\ndouble fma(double, double, double);\n"
              "float sinf(float);\nfloat cosf(float);\nfloat tanf(float);\nfloat sqrtf(float);\n"
              "float fabsf(float);\nfloat copysignf(float, float);\nfloat fmaf(float, float, float);\n"
              "#define INFINITY __builtin_inff()\n#define NAN __builtin_nanf(\"\")\n")
    STRING_H = "#include <stddef.h>\nvoid *memcpy(void *, const void *, size_t);\n"
    FLAGS = ["-target", "thumb-freestanding-eabihf", "-mcpu=cortex_m4+vfp4d16sp", "-O2", "-std=c99",
             "-ffunction-sections", "-fno-unwind-tables", "-fno-asynchronous-unwind-tables"]

    @staticmethod
    def available():
        return importlib.util.find_spec("ziglang") is not None

    @classmethod
    def compile(cls, source, obj, include_dir=None, extra=()):
        stub = Path(obj).parent / "zig-include"
        stub.mkdir(exist_ok=True)
        (stub / "math.h").write_text(cls.MATH_H)
        (stub / "string.h").write_text(cls.STRING_H)
        inc = ["-I", include_dir] if include_dir else []
        return run([sys.executable, "-m", "ziglang", "cc", *cls.FLAGS, *WARNINGS, *extra, "-isystem", stub,
                    *inc, "-c", source, "-o", obj])


# ---------------------------------------------------------------- tools
def run(cmd):
    res = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} failed:\n{res.stdout}{res.stderr}")
    return res.stdout + res.stderr


def compiler_version():
    return run([CC, "--version"]).splitlines()[0].strip()


def compile_m4(source, obj, include_dir=None, extra=()):
    """Cortex-M4F object of `source` (arm-none-eabi-gcc) with the strict warning
    flags; returns the diagnostics."""
    inc = ["-I", include_dir] if include_dir else []
    return run([CC, *M4_FLAGS, *WARNINGS, *extra, *inc, "-c", source, "-o", obj])


def compiler():
    """compile_m4 of arm-none-eabi-gcc if installed, else Zig.compile, else None."""
    if shutil.which(CC):
        return compile_m4
    return Zig.compile if Zig.available() else None


def function_order(header=HEADER):
    """Kernel names in declaration (registry) order."""
    return re.findall(r"^void att_(\w+)_f64\(", Path(header).read_text(), flags=re.M)


# ---------------------------------------------------------------- object code
def _elf_relocations(obj):
    """[(section, symbol)]: every relocation of the ELF object `obj` against a
    named symbol (section symbols, i.e. literal pools and .rodata, left out)."""
    try:
        from elftools.elf.elffile import ELFFile
        from elftools.elf.relocation import RelocationSection
    except ImportError as e:   # pragma: no cover
        raise RuntimeError("reading object files needs pyelftools (pip install pyelftools)") from e
    out = []
    with open(obj, "rb") as fh:
        elf = ELFFile(fh)
        for sec in elf.iter_sections():
            if not isinstance(sec, RelocationSection):
                continue
            target, symtab = elf.get_section(sec["sh_info"]).name, elf.get_section(sec["sh_link"])
            for rel in sec.iter_relocations():
                sym = symtab.get_symbol(rel["r_info_sym"])
                if sym.name and not sym.name.startswith(".") and sym["st_info"]["type"] != "STT_SECTION":
                    out.append((target, sym.name))
    return out


def section_sizes(obj):
    """{att_NAME_PREC: bytes of its code sections (code + literal pool)}."""
    from elftools.elf.elffile import ELFFile
    sizes = {}
    with open(obj, "rb") as fh:
        for sec in ELFFile(fh).iter_sections():
            if m := _SECTION.match(sec.name):
                sizes[m.group(1)] = sizes.get(m.group(1), 0) + sec["sh_size"]
    return sizes


def references(obj):
    """{att_NAME_PREC: sorted symbols its code sections relocate against}."""
    refs = {}
    for section, symbol in _elf_relocations(obj):
        if m := _SECTION.match(section):
            refs.setdefault(m.group(1), set()).add(symbol)
    return {name: sorted(syms) for name, syms in refs.items()}


def undefined_double_symbols(objects):
    """Double-precision symbols any section of `objects` refers to, other than
    functions defined in them: what a link of these objects pulls in."""
    return sorted({s for o in objects for _, s in _elf_relocations(o)
                   if is_double_symbol(s) and not s.startswith("att_")})


def stack_frames(su_file):
    """{att_NAME_PREC: bytes of its own stack frame} from a -fstack-usage .su file."""
    frames = {}
    for line in Path(su_file).read_text().splitlines():
        where, size, _kind = line.rsplit("\t", 2)
        frames[where.rsplit(":", 1)[-1]] = int(size)
    return frames


def worst_stack(frames, refs):
    """{function: frame + deepest chain of called att_ functions} (libm excluded)."""
    memo = {}

    def depth(name):
        if name not in memo:
            callees = [s for s in refs.get(name, []) if s in frames]
            memo[name] = frames[name] + max((depth(c) for c in callees), default=0)
        return memo[name]

    return {name: depth(name) for name in frames}


def is_double_symbol(symbol):
    """A double-precision soft-float helper, double libm function or f64 kernel."""
    return bool(symbol.startswith("__aeabi_d")
                or re.fullmatch(r"__aeabi_[a-z0-9]*2d", symbol)          # f2d, i2d, ui2d, l2d
                or re.fullmatch(r"__[a-z]*df[a-z0-9]*", symbol)          # __adddf3, __truncdfsf2
                or symbol in _DOUBLE_LIBM
                or re.fullmatch(r"att_\w+_f64", symbol))


def is_float_symbol(symbol):
    """Allowed in float code: f32 kernels, float libm (sinf, ...), single helpers, mem*."""
    return bool(_FLOAT_OK.match(symbol)
                or (symbol.endswith("f") and symbol[:-1] in _DOUBLE_LIBM))


def double_check(refs):
    """{att_*_f32: offending symbols} for every f32 function that references a
    double symbol or a symbol not known to be float-only (empty = pass)."""
    bad = {}
    for name, symbols in sorted(refs.items()):
        if name.endswith("_f32"):
            offending = [s for s in symbols if is_double_symbol(s) or not is_float_symbol(s)]
            if offending:
                bad[name] = offending
    return bad


# ---------------------------------------------------------------- linked footprint
def _table_program(names):
    entries = "".join(f"    (fn){n},\n" for n in names) or "    0,\n"
    return ("/* keeps every listed function in the image (never called) */\n"
            "#include \"attitude.h\"\n"
            "typedef void (*fn)(void);\n"
            f"fn volatile table[] = {{\n{entries}}};\n"
            "int main(void) { return table[0] != 0; }\n")


def _image_bytes(elf):
    text, data = run([SIZE, elf]).splitlines()[1].split()[:2]
    return int(text) + int(data)


def linked_footprint(obj, names, work, include_dir=C_DIR):
    """Flash bytes (text + data) that the functions `names` add to an empty
    newlib-nano program, with everything they pull from libm and libgcc."""
    sizes = []
    for tag, listed in (("empty", []), ("all", names)):
        src, elf = Path(work) / f"{tag}.c", Path(work) / f"{tag}.elf"
        src.write_text(_table_program(listed))
        objects = [obj] if listed else []
        run([CC, *M4_FLAGS, *LINK_FLAGS, "-I", include_dir, src, *objects, "-lm", "-o", elf])
        sizes.append(_image_bytes(elf))
    return sizes[1] - sizes[0]


# ---------------------------------------------------------------- a 400 Hz gyro loop
GYRO_LOOP = r"""/* 400 Hz attitude loop: integrate gyro increments, output yaw, pitch, roll */
#include "attitude.h"

volatile float gyro[3];   /* rad/s, written by the IMU driver */
volatile float ypr[3];    /* read by the application */

int main(void)
{
    float q[4] = {1.0F, 0.0F, 0.0F, 0.0F}, dphi[3], dq[4], angles[3];
    for (;;) {
        for (int i = 0; i < 3; i++) {
            dphi[i] = gyro[i] * (1.0F / 400.0F);
        }
        att_rotvec_to_quat_f32(dphi, dq);
        att_quat_multiply_f32(q, dq, q);
        att_quat_normalize_f32(q, q);
        att_quat_to_euler_zyx_f32(q, angles);
        for (int i = 0; i < 3; i++) {
            ypr[i] = angles[i];
        }
    }
}
"""
LOOP_BUILDS = (("attitude_f64.c attitude_f32.c", False), ("attitude_f64.c attitude_f32.c", True),
               ("attitude_f32.c", False), ("attitude_f32.c", True))
_CALL = re.compile(r"\sb(?:l|lx|\.w)?\s+[0-9a-f]+ <([\w.]+)>")


def loop_build_flags(gc):
    """Flags of one loop build: the M4 flags, with or without section garbage collection."""
    base = [f for f in M4_FLAGS if f != "-ffunction-sections"]
    return base + (GC_FLAGS if gc else [])


def gyro_loop(work):
    """{(files, gc): bytes, soft-double calls and double functions of the linked loop}."""
    src = Path(work) / "gyro_loop.c"
    src.write_text(GYRO_LOOP)
    out = {}
    for files, gc in LOOP_BUILDS:
        elf = Path(work) / f"loop-{len(out)}.elf"
        run([CC, *loop_build_flags(gc), *LINK_FLAGS[:2], "-I", C_DIR, src,
             *[C_DIR / f for f in files.split()], "-lm", "-o", elf])
        calls = _CALL.findall(run([OBJDUMP, "-d", elf]))
        double = [c for c in calls if is_double_symbol(c) and not c.startswith("att_")]
        out[(files, gc)] = {"bytes": _image_bytes(elf), "double_calls": len(double),
                            "double_functions": sorted(set(double))}
    return out


# ---------------------------------------------------------------- report
def analyse(header=HEADER):
    with tempfile.TemporaryDirectory() as work:
        diagnostics, sizes, refs, frames, objs = [], {}, {}, {}, {}
        for p in PRECISIONS:
            objs[p] = Path(work) / f"attitude_{p}.o"
            diagnostics.append(compile_m4(SOURCES[p], objs[p], extra=["-fstack-usage"]).strip())
            sizes.update(section_sizes(objs[p]))
            refs.update(references(objs[p]))
            frames.update(stack_frames(objs[p].with_suffix(".su")))
        order = function_order(header)
        footprint = {p: linked_footprint(objs[p], [f"att_{n}_{p}" for n in order], work)
                     for p in PRECISIONS}
        loop = gyro_loop(work)
    return {"version": compiler_version(), "diagnostics": "\n".join(d for d in diagnostics if d),
            "order": order, "sizes": sizes, "refs": refs, "bad": double_check(refs),
            "footprint": footprint, "stack": worst_stack(frames, refs), "loop": loop}


def _external(refs, precision):
    """Non-kernel symbols referenced by the functions of one precision."""
    return sorted({s for name, syms in refs.items() if name.endswith(precision)
                   for s in syms if not s.startswith("att_")})


HELPERS = {"att__atan2": "atan2", "att__sincos": "sin and cos", "att__sin": "sin", "att__cos": "cos",
           "att__sincos_core": "sin and cos (the branch-free part)"}            # what the static helpers are


def internal_helpers(sizes):
    """The library's own static helpers that GCC kept out of line (att__atan2_PREC)."""
    return sorted(n for n in sizes if n.startswith("att__"))


def render(a):
    order, sizes, refs, bad = a["order"], a["sizes"], a["refs"], a["bad"]
    helpers = internal_helpers(sizes)
    total = {p: sum(sizes.get(f"att_{n}_{p}", 0) for n in order) + sum(sizes[h] for h in helpers if h.endswith(p))
             for p in PRECISIONS}
    stack = {p: max(v for k, v in a["stack"].items() if k.endswith(p)) for p in PRECISIONS}
    lines = [
        "# C code size on a Cortex-M4F",
        "",
        "Written by `python tools/firmware_report.py` from `generated/c/attitude_f64.c` and",
        "`generated/c/attitude_f32.c`; do not edit. Every number here comes from the compiler",
        "below (arm-none-eabi-gcc with newlib-nano).",
        "Checked in CI by `tests/test_cortex_m4.py`.",
        "",
        f"* Compiler: `{a['version']}`",
        f"* Flags: `{' '.join(M4_FLAGS)}` plus `{' '.join(WARNINGS)}`"
        + (" (no diagnostics)" if not a["diagnostics"] else ""),
        "* Bytes per function: size of its own `.text.att_NAME_PREC` section (code and literal",
        "  pool, from the ELF section headers). Called `att_` functions, libm and libgcc are not",
        "  included; the linked footprint below includes them.",
        "* The Cortex-M4F FPU is single precision: every `double` operation is a software call",
        "  (`__aeabi_dmul`, ...), so the `_f64` functions are larger and much slower.",
        "",
        "## Double-precision check",
        "",
    ]
    n32 = sum(1 for n in order if f"att_{n}_f32" in sizes)
    if bad:
        lines.append(f"**FAIL**: {len(bad)} `att_*_f32` functions reference double-precision code:")
        lines.append("")
        lines += [f"* `{name}`: {', '.join(f'`{s}`' for s in syms)}" for name, syms in bad.items()]
    else:
        lines.append(f"**PASS**: none of the {n32} `att_*_f32` functions references a double-precision "
                     "helper (`__aeabi_d*`, `__aeabi_*2d`, `__*df*`), a double libm function or an "
                     "`_f64` function (relocations of each function section, read from the ELF object).")
    lines += [
        "",
        f"* `_f32` functions call: {', '.join(f'`{s}`' for s in _external(refs, '_f32'))}",
        f"* `_f64` functions call: {', '.join(f'`{s}`' for s in _external(refs, '_f64'))}",
        "",
        "## Totals",
        "",
        "| | f64 | f32 |",
        "|---|---:|---:|",
        f"| functions | {sum(1 for n in order if f'att_{n}_f64' in sizes)} "
        f"| {sum(1 for n in order if f'att_{n}_f32' in sizes)} |",
        f"| bytes, sum of the function sections | {total['f64']} | {total['f32']} |",
        f"| bytes, all functions linked with libm and libgcc (newlib-nano, `--gc-sections`), "
        f"over an empty `main` | {a['footprint']['f64']} | {a['footprint']['f32']} |",
        f"| worst-case stack of one call, bytes (`-fstack-usage`, called `att_` functions "
        f"included, libm excluded) | {stack['f64']} | {stack['f32']} |",
        "",
        "## Per function",
        "",
        "| name | f64 bytes | f32 bytes |",
        "|---|---:|---:|",
    ]
    lines += [f"| `{n}` | {sizes.get(f'att_{n}_f64', 0)} | {sizes.get(f'att_{n}_f32', 0)} |"
              for n in order]
    for base in sorted({h.rsplit("_", 1)[0] for h in helpers}):
        callers = {p: sum(1 for syms in refs.values() if f"{base}_{p}" in syms) for p in PRECISIONS}
        lines.append(f"| `{base}_PREC` (internal, static: the library's own {HELPERS.get(base, base)}, called by "
                     f"{callers['f64']} / {callers['f32']} functions) | {sizes.get(base + '_f64', 0)} "
                     f"| {sizes.get(base + '_f32', 0)} |")
    lines += [f"| **total** | **{total['f64']}** | **{total['f32']}** |", ""]
    return "\n".join(lines[:lines.index("## Per function")] + render_loop(a["loop"])
                     + lines[lines.index("## Per function"):])


def render_loop(loop):
    lines = [
        "## A 400 Hz gyro loop",
        "",
        "`rotvec_to_quat`, `quat_multiply`, `quat_normalize` and `quat_to_euler_zyx` in float, the",
        "program `GYRO_LOOP` of `tools/firmware_report.py`, linked with newlib-nano",
        "(`--specs=nano.specs --specs=nosys.specs ... -lm`). Flags: "
        f"`{' '.join(loop_build_flags(False))}`, with or without `{' '.join(GC_FLAGS)}`.",
        "Bytes: text + data of the image; soft-double calls: call instructions to a double-precision",
        "helper or double libm function in the image (`arm-none-eabi-objdump -d`).",
        "",
        "| C files built | section garbage collection | bytes | soft-double calls |",
        "|---|---|---:|---:|",
    ]
    for (files, gc), r in loop.items():
        names = " + ".join(f"`{f}`" for f in files.split())
        lines.append(f"| {names} | {'yes' if gc else 'no'} | {r['bytes']} | {r['double_calls']} |")
    return lines + ["", "Build `attitude_f32.c` alone, or pass the garbage-collection flags, and the image has",
                    "no double-precision code.", ""]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=REPORT)
    ap.add_argument("--check", action="store_true", help="fail if --out differs from a fresh report")
    args = ap.parse_args(argv)
    a = analyse()
    text = render(a)
    if args.check:
        current = args.out.read_text() if args.out.exists() else ""
        if current != text:
            print(f"{args.out} is stale: run python tools/firmware_report.py", file=sys.stderr)
            return 1
    else:
        args.out.write_text(text)
        print(f"wrote {args.out}")
    if a["bad"]:
        print(f"double-precision check FAILED: {sorted(a['bad'])}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
