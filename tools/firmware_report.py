"""Code size of the generated C library on a Cortex-M4F, and proof that the
float functions use no double precision.

Cross-compiles generated/c/attitude.c with arm-none-eabi-gcc (FPv4-SP, hard
float, -ffunction-sections), reads every function's section size
(arm-none-eabi-size -A), scans every att_*_f32 section's relocations
(arm-none-eabi-objdump -r) for double-precision helpers and double libm
functions, links all functions of each precision into a newlib-nano image to
measure the footprint with libm and libgcc, and writes docs/c-size.md.

    python tools/firmware_report.py            # write docs/c-size.md
    python tools/firmware_report.py --check    # exit 1 if docs/c-size.md is stale

The output depends only on the source and the compiler (no dates, no paths).
tests/test_firmware.py imports this module for the same checks.
"""
import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "generated" / "c" / "attitude.c"
HEADER = ROOT / "generated" / "c" / "attitude.h"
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
PRECISIONS = ("f64", "f32")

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


# ---------------------------------------------------------------- tools
def run(cmd):
    res = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} failed:\n{res.stdout}{res.stderr}")
    return res.stdout + res.stderr


def compiler_version():
    return run([CC, "--version"]).splitlines()[0].strip()


def compile_m4(source, obj, include_dir=None, extra=()):
    """Cortex-M4F object of `source` with the strict warning flags; returns the diagnostics."""
    inc = ["-I", include_dir] if include_dir else []
    return run([CC, *M4_FLAGS, *WARNINGS, *extra, *inc, "-c", source, "-o", obj])


def function_order(header=HEADER):
    """Kernel names in declaration (registry) order."""
    return re.findall(r"^void att_(\w+)_f64\(", Path(header).read_text(), flags=re.M)


# ---------------------------------------------------------------- object code
def section_sizes(obj):
    """{att_NAME_PREC: bytes of its code sections (code + literal pool)}."""
    sizes = {}
    for line in run([SIZE, "-A", obj]).splitlines():
        parts = line.split()
        if len(parts) == 3 and (m := _SECTION.match(parts[0])):
            sizes[m.group(1)] = sizes.get(m.group(1), 0) + int(parts[1])
    return sizes


def references(obj):
    """{att_NAME_PREC: sorted symbols its code sections relocate against}."""
    refs, current = {}, None
    for line in run([OBJDUMP, "-r", obj]).splitlines():
        if line.startswith("RELOCATION RECORDS FOR ["):
            m = _SECTION.match(line[len("RELOCATION RECORDS FOR ["):].rstrip("]:"))
            current = m.group(1) if m else None
            if current:
                refs.setdefault(current, set())
        elif current and (parts := line.split()) and len(parts) >= 3 and parts[1].startswith("R_ARM"):
            symbol = re.sub(r"[-+]0x[0-9a-f]+$", "", parts[2])
            if not symbol.startswith("."):   # section-relative data (literal pools, .rodata)
                refs[current].add(symbol)
    return {name: sorted(syms) for name, syms in refs.items()}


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


def linked_footprint(obj, names, work, include_dir=HEADER.parent):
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


# ---------------------------------------------------------------- report
def analyse(source=SOURCE, header=HEADER):
    with tempfile.TemporaryDirectory() as work:
        obj = Path(work) / "attitude.o"
        diagnostics = compile_m4(source, obj, extra=["-fstack-usage"])
        sizes, refs = section_sizes(obj), references(obj)
        stack = worst_stack(stack_frames(obj.with_suffix(".su")), refs)
        order = function_order(header)
        footprint = {p: linked_footprint(obj, [f"att_{n}_{p}" for n in order], work)
                     for p in PRECISIONS}
    return {"version": compiler_version(), "diagnostics": diagnostics.strip(), "order": order,
            "sizes": sizes, "refs": refs, "bad": double_check(refs), "footprint": footprint,
            "stack": stack}


def _external(refs, precision):
    """Non-kernel symbols referenced by the functions of one precision."""
    return sorted({s for name, syms in refs.items() if name.endswith(precision)
                   for s in syms if not s.startswith("att_")})


def render(a):
    order, sizes, refs, bad = a["order"], a["sizes"], a["refs"], a["bad"]
    total = {p: sum(sizes.get(f"att_{n}_{p}", 0) for n in order) for p in PRECISIONS}
    stack = {p: max(v for k, v in a["stack"].items() if k.endswith(p)) for p in PRECISIONS}
    lines = [
        "# C code size on a Cortex-M4F",
        "",
        "Written by `python tools/firmware_report.py` from `generated/c/attitude.c`; do not edit.",
        "Checked in CI by `tests/test_firmware.py`.",
        "",
        f"* Compiler: `{a['version']}`",
        f"* Flags: `{' '.join(M4_FLAGS)}` plus `{' '.join(WARNINGS)}`"
        + (" (no diagnostics)" if not a["diagnostics"] else ""),
        "* Bytes per function: size of its own `.text.att_NAME_PREC` section (code and literal",
        "  pool, `arm-none-eabi-size -A`). Called `att_` functions, libm and libgcc are not",
        "  included; the linked footprint below includes them.",
        "* The Cortex-M4F FPU is single precision: every `double` operation is a software call",
        "  (`__aeabi_dmul`, ...), so the `_f64` functions are larger and much slower.",
        "",
        "## Double-precision check",
        "",
    ]
    n32 = sum(1 for n in sizes if n.endswith("_f32"))
    if bad:
        lines.append(f"**FAIL**: {len(bad)} `att_*_f32` functions reference double-precision code:")
        lines.append("")
        lines += [f"* `{name}`: {', '.join(f'`{s}`' for s in syms)}" for name, syms in bad.items()]
    else:
        lines.append(f"**PASS**: none of the {n32} `att_*_f32` functions references a double-precision "
                     "helper (`__aeabi_d*`, `__aeabi_*2d`, `__*df*`), a double libm function or an "
                     "`_f64` function (relocations of each function section, `arm-none-eabi-objdump -r`).")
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
    lines += [f"| **total** | **{total['f64']}** | **{total['f32']}** |", ""]
    return "\n".join(lines)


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
