"""The optional extension `_attitude_ufunc` (generated/ext/, NumPy gufuncs over
the generated C, which it #includes).  Everything else is in pyproject.toml.

optional=True: where it cannot be compiled (no C compiler, no Python headers)
the build warns and the package installs without it; attitude.backend is then
"numpy".  Contraction of a*b + c into FMA is off so the results are bitwise
those of the C library built with -std=c99 (ISO mode, no contraction);
-fno-math-errno only stops sqrt & co. from setting errno (same values, sqrt inlined
without the errno fallback call); -fno-trapping-math lets the compiler compute both
arms of a branch and select, which vectorising the block loops needs (same values; the
loops keep the floating-point flags NumPy reports: docs/compiled.md).

The extension is three translation units (generated/ext/: the module and one per
precision, each of those #including the generated C of its precision); BuildExt
compiles them at the same time (one compiler process each), so a 2-core build
takes about the time of the larger precision unit."""
import sys
from concurrent.futures import ThreadPoolExecutor

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext


def _numpy_include():
    try:
        import numpy
    except ImportError:           # no NumPy at build time: build without the extension
        return None
    return numpy.get_include()


def _extensions():
    inc = _numpy_include()
    if inc is None:
        print("attitude: NumPy is not importable at build time; building without the compiled backend",
              file=sys.stderr)
        return []
    unix = sys.platform != "win32"
    return [Extension(
        "_attitude_ufunc",
        sources=["generated/ext/_attitude_ufunc.c", "generated/ext/_attitude_ufunc_f64.c",
                 "generated/ext/_attitude_ufunc_f32.c"],
        include_dirs=["generated/ext", "generated/c", inc],
        depends=["generated/ext/_attitude_ufunc.h", "generated/c/attitude.h", "generated/c/attitude_f64.c",
                 "generated/c/attitude_f32.c"],
        define_macros=[("NPY_NO_DEPRECATED_API", "NPY_1_7_API_VERSION")],
        extra_compile_args=["-ffp-contract=off", "-fno-fast-math", "-fno-math-errno", "-fno-trapping-math", "-g0"] if unix else ["/fp:precise"],
        libraries=["m"] if unix else [],
        optional=True,
    )]


class BuildExt(build_ext):
    """build_ext compiling an extension's sources concurrently (Unix compilers:
    one process per source, threads only wait for them); others as usual."""

    def build_extension(self, ext):
        compiler = self.compiler
        if compiler.compiler_type != "unix" or len(ext.sources) < 2:
            return super().build_extension(ext)
        serial = compiler.compile

        def compile_all(sources, *args, **kwargs):
            with ThreadPoolExecutor(len(sources)) as pool:
                parts = pool.map(lambda src: serial([src], *args, **kwargs), sources)
                return [obj for objs in parts for obj in objs]
        compiler.compile = compile_all
        try:
            return super().build_extension(ext)
        finally:
            del compiler.compile


setup(ext_modules=_extensions(), cmdclass={"build_ext": BuildExt})
