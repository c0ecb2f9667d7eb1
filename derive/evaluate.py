"""Reference interpreter for registered kernels: walks the steps exactly as
the emitters do, in mpmath at any precision (tests use 50 digits)."""
import mpmath
import sympy as sp
from sympy.printing.pycode import MpmathPrinter

from .registry import Call, Cases, Let


class _Printer(MpmathPrinter):
    """lambdify's mpmath printer (its settings for modules="mpmath") with each
    sub-expression printed once: the unexpanded derivative expressions repeat
    large sub-trees, which SymPy would print (and sort the terms of) anew at
    every occurrence.  A sub-expression prints the same wherever it occurs."""

    def __init__(self):
        super().__init__({"fully_qualified_modules": False, "inline": True, "allow_unknown_functions": True,
                          "user_functions": {}})
        self._memo = {}

    def _print(self, expr, **kwargs):
        if kwargs or not isinstance(expr, sp.Basic):
            return super()._print(expr, **kwargs)
        text = self._memo.get(expr)
        if text is None:
            text = self._memo[expr] = super()._print(expr)
        return text


_PRINTER = _Printer()


def _compile(args, expr):
    return sp.lambdify(args, expr, modules="mpmath", printer=_PRINTER)


CLOSED_SWITCH = 1e-60   # thresholds="closed": every switch point moved here
# expression(s) -> (sorted free symbols, lambdified function), shared by every
# Interpreter: the function does not depend on the precision, the digits or the
# thresholds (those are values in the environment), and a Jacobian kernel
# repeats its base kernel's steps
_COMPILED = {}


class Interpreter:
    """thresholds: None, the registered switch points of `precision`; "closed",
    every one at CLOSED_SWITCH, so at `dps` digits the closed forms are taken
    (Taylor and gimbal-lock arms only at exact 0, the proven-equal rescaled
    arms elsewhere) and no truncation error of our own series is carried; or a
    dict threshold name (THR_...) -> value, overriding those it names."""

    def __init__(self, registry, precision="f64", dps=50, thresholds=None):
        self.reg, self.precision, self.dps = registry, precision, dps
        if thresholds == "closed":
            thresholds = dict.fromkeys(registry.thresholds(), CLOSED_SWITCH)
        self.overrides = dict(thresholds or {})
        unknown = set(self.overrides) - set(registry.thresholds())
        if unknown:
            raise ValueError(f"no registered thresholds {sorted(unknown)}; "
                             f"known: {sorted(registry.thresholds())}")
        self._cache = _COMPILED

    def threshold(self, thr):
        return self.overrides[thr.name] if thr.name in self.overrides else thr[self.precision]

    def _fn(self, kernel, expr):
        key = expr
        if key not in self._cache:
            syms = sorted(sp.sympify(expr).free_symbols, key=str)
            self._cache[key] = (syms, _compile(syms, expr))
        return self._cache[key]

    def _eval(self, kernel, expr, env):
        syms, f = self._fn(kernel, expr)
        return f(*[env[s] for s in syms])

    def _eval_all(self, kernel, exprs, env):
        """Several expressions through one lambdified function (one compile per step)."""
        exprs = tuple(exprs)
        if len(exprs) < 2:
            return [self._eval(kernel, e, env) for e in exprs]
        key = exprs
        if key not in self._cache:
            syms = sorted(set().union(*[sp.sympify(e).free_symbols for e in exprs]), key=str)
            self._cache[key] = (syms, _compile(syms, list(exprs)))
        syms, f = self._cache[key]
        return list(f(*[env[s] for s in syms]))

    def run(self, name, *inputs):
        """inputs: one flat sequence per kernel input (row-major); returns a
        dict output name -> list of mpf."""
        with mpmath.workdps(self.dps):
            return self._run(self.reg[name], inputs)

    def _run(self, k, inputs):
        env = {s: mpmath.mpf(self.threshold(t)) for s, t in k.thresholds.items()}
        for arg, val in zip(k.inputs, inputs):
            vals = list(val) if arg.shape else [val]
            env.update({s: mpmath.mpf(x) for s, x in zip(arg.symbols(), vals)})
        for st in k.steps:
            if isinstance(st, Let):
                env.update(zip(st.targets, self._eval_all(k, st.exprs, env)))
            elif isinstance(st, Cases):
                br = next(b for b in st.branches if b.cond is sp.true or bool(self._eval(k, b.cond, env)))
                env.update(zip(st.targets, self._eval_all(k, br.exprs, env)))
            elif isinstance(st, Call):
                callee = self.reg[st.kernel]
                flat_args = [self._eval(k, a, env) for a in st.args]
                chunks, i = [], 0
                for arg in callee.inputs:
                    chunks.append(flat_args[i:i + arg.size] if arg.shape else flat_args[i])
                    i += arg.size
                out = self._run(callee, chunks)
                flat_out = [x for a in callee.outputs for x in out[a.name]]
                env.update(dict(zip(st.targets, flat_out)))
        return {name: self._eval_all(k, exprs, env) for name, exprs in k.results.items()}
