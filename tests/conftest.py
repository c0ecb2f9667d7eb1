import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
for p in (ROOT, ROOT / "generated" / "python"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))


@pytest.fixture(scope="session")
def derivation():
    """(registry, results) as `python -m derive` builds them (derive -> verify -> kernels)."""
    from derive.pipeline import build_registry
    return build_registry()


@pytest.fixture(scope="session")
def registry(derivation):
    """The registry as `python -m derive` builds it (derive -> verify -> kernels)."""
    return derivation[0]


@pytest.fixture(scope="session")
def reference(registry):
    """mpmath interpreters of the registry at 50 digits, per precision."""
    from derive.evaluate import Interpreter
    return {p: Interpreter(registry, p, dps=50) for p in ("f64", "f32")}


@pytest.fixture(scope="session")
def clib(tmp_path_factory):
    """The generated C (both precisions) built once with the strict flags, loaded."""
    import ctypes
    from c_harness import GENERATED_SOURCES, compile_library, find_compiler
    if find_compiler() is None:
        pytest.skip("no C compiler (cc, gcc or clang) on PATH, and no ziglang")
    path, _ = compile_library(GENERATED_SOURCES, tmp_path_factory.mktemp("clib"))
    return ctypes.CDLL(str(path))

