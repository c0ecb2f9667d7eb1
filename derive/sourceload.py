"""Run freshly emitted Python from an output tree without writing byte-code into it.

The emitters and the self-check execute the code they have just written.  A
normal import would leave __pycache__/*.pyc next to the sources (unless
PYTHONDONTWRITEBYTECODE happens to be set), i.e. untracked files in generated/.
"""
import contextlib
import importlib.util
import sys
import types
from pathlib import Path


@contextlib.contextmanager
def no_bytecode():
    """Imports inside the block write no .pyc files (restored afterwards)."""
    old = sys.dont_write_bytecode
    sys.dont_write_bytecode = True
    try:
        yield
    finally:
        sys.dont_write_bytecode = old


def load_module(path, name):
    """A module from one source file, compiled in memory: never cached to disk."""
    path = Path(path)
    mod = types.ModuleType(name)
    mod.__file__ = str(path)
    exec(compile(path.read_text(), str(path), "exec"), mod.__dict__)
    return mod


def load_package(init, name):
    """The package of `init` (its __init__.py) as module `name`, registered in
    sys.modules so relative imports work; no .pyc for it or its submodules."""
    init = Path(init)
    spec = importlib.util.spec_from_file_location(name, init, submodule_search_locations=[str(init.parent)])
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    with no_bytecode():
        spec.loader.exec_module(mod)
    return mod
