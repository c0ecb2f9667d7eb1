"""No test module sets mpmath's global precision (mp.dps / mp.prec) when it is
imported: that state outlives the module and changed other modules' results in
one pytest session.  References raise it locally (mpmath.workdps, or an
autouse fixture around the module's tests)."""
import ast
from pathlib import Path

TESTS = Path(__file__).resolve().parent


def _global_precision_assignments(tree):
    """(line, text) of module-level statements assigning X.dps or X.prec."""
    out = []
    for node in tree.body:
        targets = node.targets if isinstance(node, ast.Assign) else \
            [node.target] if isinstance(node, (ast.AugAssign, ast.AnnAssign)) else []
        for t in targets:
            if isinstance(t, ast.Attribute) and t.attr in ("dps", "prec"):
                out.append((node.lineno, ast.unparse(node)))
    return out


def test_no_module_sets_mpmath_precision_at_import():
    bad = {p.name: found for p in sorted(TESTS.glob("*.py"))
           if (found := _global_precision_assignments(ast.parse(p.read_text())))}
    assert not bad, bad


def test_the_check_sees_an_assignment():
    assert _global_precision_assignments(ast.parse("import mpmath as mp\nmp.mp.dps = 40\n")) == [(2, "mp.mp.dps = 40")]
