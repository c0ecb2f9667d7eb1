"""The optional extension `_attitude_ufunc` (generated/ext/, NumPy gufuncs over
the generated C, which it #includes).  Everything else is in pyproject.toml.

optional=True: where it cannot be compiled (no C compiler, no Python headers)
the build warns and the package installs without it; attitude.backend is then
"numpy".  Contraction of a*b + c into FMA is off so the results are bitwise
those of the C library built with -std=c99 (ISO mode, no contraction);
-fno-math-errno only stops sqrt & co. from setting errno (same values, sqrt inlined
without the errno fallback call)."""
import sys

from setuptools import Extension, setup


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
        sources=["generated/ext/_attitude_ufunc.c"],
        include_dirs=["generated/c", inc],
        depends=["generated/c/attitude.h", "generated/c/attitude_f64.c", "generated/c/attitude_f32.c"],
        define_macros=[("NPY_NO_DEPRECATED_API", "NPY_1_7_API_VERSION")],
        extra_compile_args=["-ffp-contract=off", "-fno-fast-math", "-fno-math-errno", "-g0"] if unix else ["/fp:precise"],
        libraries=["m"] if unix else [],
        optional=True,
    )]


setup(ext_modules=_extensions())
