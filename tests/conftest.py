import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
for p in (ROOT, ROOT / "generated" / "python"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))


@pytest.fixture(scope="session")
def registry():
    """The registry as `python -m derive` builds it (derive -> verify -> kernels)."""
    from derive.pipeline import build_registry
    return build_registry()[0]


@pytest.fixture(scope="session")
def reference(registry):
    """mpmath interpreters of the registry at 50 digits, per precision."""
    from derive.evaluate import Interpreter
    return {p: Interpreter(registry, p, dps=50) for p in ("f64", "f32")}
