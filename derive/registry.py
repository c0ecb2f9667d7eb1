"""The registry: every derived expression the emitters turn into code.

A Kernel is a small straight-line program over SymPy expressions:

* inputs / outputs: named arrays with shapes ((), (3,), (4,), (3, 3));
  input element symbols are `vec`/`mat` style: q0..q3, R00..R22;
* steps, executed in order, each binding new SymPy symbols:
    Let(targets, exprs)          plain assignments;
    Cases(targets, branches)     first branch whose condition holds; each
                                 branch names, for targets-free evaluation in
                                 CasADi, a `safe` substitution that keeps it
                                 finite when it is not taken;
    Call(kernel, args, targets)  another registered kernel (by name);
* outputs map output name -> Matrix of expressions over bound symbols;
* thresholds: Symbol -> {"f64": value, "f32": value}, per-precision constants
  derived from series (see derive/series.py), used in branch conditions.

Emitters walk the steps; the reference evaluator (derive/evaluate.py) does the
same in mpmath.  Nothing downstream needs to know how a kernel was derived.
"""
from dataclasses import dataclass, field
from math import prod

import sympy as sp

PRECISIONS = ("f64", "f32")


@dataclass(frozen=True)
class Arg:
    name: str
    shape: tuple
    doc: str = ""

    @property
    def size(self):
        return prod(self.shape) if self.shape else 1

    def symbols(self):
        """Element symbols in row-major order."""
        if self.shape == ():
            return [sp.Symbol(self.name, real=True)]
        if len(self.shape) == 1:
            return [sp.Symbol(f"{self.name}{i}", real=True) for i in range(self.shape[0])]
        r, c = self.shape
        return [sp.Symbol(f"{self.name}{i}{j}", real=True) for i in range(r) for j in range(c)]


@dataclass(frozen=True)
class Let:
    targets: tuple
    exprs: tuple


@dataclass(frozen=True)
class Branch:
    cond: object          # SymPy boolean; sp.true for the final 'else'
    exprs: tuple          # one expression per Cases target
    label: str = ""
    safe: tuple = ()      # ((symbol, safe value), ...) used when not taken


@dataclass(frozen=True)
class Cases:
    targets: tuple
    branches: tuple
    casadi_arms: tuple = ()   # arms CasADi emits (it evaluates every arm): () = all;
    #                           the last one kept acts as the 'else'


@dataclass(frozen=True)
class Call:
    kernel: str
    args: tuple           # flattened argument expressions, kernel input order
    targets: tuple        # flattened output symbols, kernel output order


@dataclass
class Kernel:
    name: str
    inputs: list
    outputs: list
    steps: list
    results: dict          # output name -> flat list of expressions (row-major)
    doc: str
    seed_eq: str           # e.g. "31 (corrected)", "-" when not in the seed
    domain: str
    convention: str = "Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n"
    thresholds: dict = field(default_factory=dict)
    double_as_add: bool = False   # print 2*s as s + s (hand-optimisation hint)

    def input(self, name):
        return next(a for a in self.inputs if a.name == name)

    def input_symbols(self):
        return [s for a in self.inputs for s in a.symbols()]

    def bound_symbols(self):
        out = list(self.input_symbols())
        for st in self.steps:
            out.extend(st.targets)
        return out

    def called(self):
        return [st.kernel for st in self.steps if isinstance(st, Call)]


class Registry:
    def __init__(self):
        self._kernels = {}

    def add(self, kernel):
        if kernel.name in self._kernels:
            raise ValueError(f"kernel {kernel.name!r} registered twice")
        for dep in kernel.called():
            if dep not in self._kernels:
                raise ValueError(f"{kernel.name} calls unregistered kernel {dep!r}")
        _check_kernel(kernel)
        self._kernels[kernel.name] = kernel
        return kernel

    def __getitem__(self, name):
        return self._kernels[name]

    def __contains__(self, name):
        return name in self._kernels

    def __iter__(self):
        """Kernels in registration order (callees before callers)."""
        return iter(self._kernels.values())

    def names(self):
        return list(self._kernels)


def _check_kernel(k):
    """Every symbol a step or result uses must be bound before it."""
    bound = set(k.input_symbols()) | set(k.thresholds)
    for st in k.steps:
        exprs = list(st.exprs) if isinstance(st, Let) else list(st.args) if isinstance(st, Call) else \
            [e for b in st.branches for e in (*b.exprs, b.cond)]
        for e in exprs:
            free = sp.sympify(e).free_symbols - bound
            if free:
                raise ValueError(f"{k.name}: step uses unbound {sorted(map(str, free))}")
        if isinstance(st, Cases) and st.branches[-1].cond is not sp.true:
            raise ValueError(f"{k.name}: last branch of a Cases must be the 'else' (sp.true)")
        bound |= set(st.targets)
    for name, exprs in k.results.items():
        arg = next(a for a in k.outputs if a.name == name)
        if len(exprs) != arg.size:
            raise ValueError(f"{k.name}: output {name} has {len(exprs)} entries, shape {arg.shape}")
        for e in exprs:
            free = sp.sympify(e).free_symbols - bound
            if free:
                raise ValueError(f"{k.name}: output {name} uses unbound {sorted(map(str, free))}")


REGISTRY = Registry()


def let(names, exprs):
    """Fresh symbols for `exprs`; returns (step, symbols)."""
    syms = tuple(sp.Symbol(n, real=True) for n in names)
    return Let(syms, tuple(sp.sympify(e) for e in exprs)), syms
