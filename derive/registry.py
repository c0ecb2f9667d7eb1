"""The registry: every derived expression the emitters turn into code.

A Kernel is a small straight-line program over SymPy expressions:

* inputs / outputs: named arrays (Arg) with shapes ((), (3,), (4,), (3, 3)) and
  a Kind (what the value is); element symbols are q0..q3, R00..R22;
* domain: a Domain object (its own text and checks); composite kernels inherit
  their callees' clauses on the inputs they pass on whole;
* steps, executed in order, each binding new SymPy symbols:
    Let(targets, exprs)          plain assignments;
    Cases(targets, branches)     first branch whose condition holds; each
                                 branch names, for targets-free evaluation in
                                 CasADi, a `safe` substitution that keeps it
                                 finite when it is not taken;
    Call(kernel, args, targets)  another registered kernel (by name);
* outputs map output name -> Matrix of expressions over bound symbols;
* thresholds: Symbol -> Threshold ({"f64": value, "f32": value} and a one-line
  origin), per-precision constants derived from series (derive/series.py) or
  bounds (derive/scaling.py), used in branch conditions.  Every one is made by
  `threshold(name, values, origin)`: its symbol is THR_<name>, <name> saying
  what it bounds (rotvec_small, atan_small, gimbal_lock, sq_lo, ...), the same
  name always the same constant (Registry.add checks it), so a target may print
  it once as a named constant with its origin;
* conventions: keys of derive/conventions.py (the text is rendered from there).

Emitters walk the steps; the reference evaluator (derive/evaluate.py) does the
same in mpmath.  Nothing downstream needs to know how a kernel was derived.
"""
from dataclasses import dataclass, field
from enum import Enum
from math import prod

import sympy as sp

from . import conventions as C

PRECISIONS = ("f64", "f32")


class Kind(Enum):
    """What an argument is, independent of its name (samplers, checks and error
    metrics are chosen by kind, never by parsing names)."""
    UNIT_QUAT = "unit quaternion"       # a rotation, |q| = 1 (q and -q the same rotation)
    QUAT = "quaternion"                 # any quaternion (products, conjugates, q / |q| inputs)
    ROTATION = "rotation matrix"        # orthonormal, det = +1
    MATRIX = "3x3 matrix"               # any 3x3 matrix (e.g. [v]x)
    ROTVEC = "rotation vector"          # phi = theta * axis
    EULER = "Euler angles"              # three angles of Arg.sequence, stored in Arg.order
    AXIS = "unit axis"                  # |k| = 1
    VECTOR = "vector"                   # any 3-vector
    ANGLE = "angle"                     # radians
    SCALAR = "scalar"
    JACOBIAN = "Jacobian matrix"        # (m, n): d(all outputs, flat) / d(one input, flat), row-major


@dataclass(frozen=True)
class Arg:
    name: str
    shape: tuple
    kind: Kind
    doc: str = ""
    sequence: str = None    # EULER: intrinsic axis sequence, e.g. "zyx"
    order: tuple = None     # EULER: stored[i] is angle order[i] of the sequence; None = (0, 1, 2)
    layout: str = "row_major"   # 2-D: flat storage, "row_major" or "column_major" (derive/convention_map.py)

    def __post_init__(self):
        if not isinstance(self.kind, Kind):
            raise TypeError(f"Arg {self.name}: kind must be a Kind, got {self.kind!r}")
        if (self.kind is Kind.EULER) != (self.sequence is not None):
            raise ValueError(f"Arg {self.name}: a sequence is given exactly for Euler angles")

    @property
    def size(self):
        return prod(self.shape) if self.shape else 1

    @property
    def storage(self):
        """EULER: position in the sequence of each stored angle."""
        return self.order or (0, 1, 2)

    def symbols(self):
        """Element symbols in storage order (2-D: row-major unless `layout` says
        column-major); a 2-D symbol is named by its (row, column)."""
        if self.shape == ():
            return [sp.Symbol(self.name, real=True)]
        if len(self.shape) == 1:
            return [sp.Symbol(f"{self.name}{i}", real=True) for i in range(self.shape[0])]
        r, c = self.shape
        if self.layout == "column_major":
            return [sp.Symbol(f"{self.name}{i}{j}", real=True) for j in range(c) for i in range(r)]
        return [sp.Symbol(f"{self.name}{i}{j}", real=True) for i in range(r) for j in range(c)]


@dataclass(frozen=True)
class Clause:
    """One condition of a domain on named inputs; `what` is one of CLAUSE_TEXT."""
    what: str
    names: tuple

    def text(self):
        return CLAUSE_TEXT[self.what](", ".join(self.names))


CLAUSE_TEXT = {
    "any": lambda n: f"all {n}",
    "angles": lambda n: "all angles",
    "finite": lambda n: f"all finite {n}",
    "small": lambda n: f"small |{n}|",
    "below_2pi": lambda n: f"all finite {n} with |{n}| < 2 pi",
    "below_2pi": lambda n: f"all finite {n} with |{n}| < 2 pi",
    "unit": lambda n: f"|{n}| = 1",
    "nonzero": lambda n: f"{n} != 0 (any finite scale)",
    "rotation": lambda n: f"{n} orthonormal, det {n} = 1",
    "positive_det": lambda n: f"all finite {n} with det {n} > 0",
}


@dataclass(frozen=True)
class Domain:
    """The inputs a kernel accepts: renders its own text and tells each target
    what to check (unit norm, non-zero, rotation)."""
    clauses: tuple = ()

    @staticmethod
    def of(what, *names):
        if what not in CLAUSE_TEXT:
            raise ValueError(f"unknown domain clause {what!r}")
        return Domain((Clause(what, tuple(names)),))

    def __and__(self, other):
        return Domain(self.clauses + other.clauses)

    @property
    def text(self):
        return ", ".join(c.text() for c in self.clauses)

    def names(self, what):
        return [n for c in self.clauses if c.what == what for n in c.names]

    @property
    def unit_names(self):
        return self.names("unit")

    @property
    def nonzero_names(self):
        return self.names("nonzero")

    @property
    def rotation_names(self):
        return self.names("rotation")

    def any_scale(self, name):
        """True when `name` may have any non-zero finite norm (scale-invariant)."""
        return name in self.nonzero_names

    def renamed(self, mapping):
        """The clauses on names in `mapping`, renamed; others dropped."""
        kept = []
        for c in self.clauses:
            names = tuple(mapping[n] for n in c.names if n in mapping)
            if names or (not c.names and mapping):
                kept.append(Clause(c.what, names))
        return Domain(tuple(kept))


@dataclass(frozen=True)
class Threshold:
    """A per-precision switch point with a one-line origin (series, bound, precision)."""
    symbol: sp.Symbol
    values: dict            # precision -> float
    origin: str

    def __getitem__(self, precision):
        return self.values[precision]

    @property
    def name(self):
        return self.symbol.name


def threshold(name, values, origin):
    """The one way to make a switch point: symbol THR_<name> (positive), the
    value per precision, and where the number comes from, in one line."""
    if not origin or "\n" in origin:
        raise ValueError(f"threshold {name}: the origin must be one non-empty line")
    if set(values) != set(PRECISIONS):
        raise ValueError(f"threshold {name}: values for {sorted(values)}, need {list(PRECISIONS)}")
    return Threshold(sp.Symbol(f"THR_{name}", positive=True), dict(values), origin)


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
    singular: bool = False   # a true singularity (gimbal lock): derivatives are NaN in this arm
    #                          (a str names the point, e.g. "angle 0": the Jacobian's nan_at text)
    rare: bool = False    # taken only where |x|^2 leaves the format's range (over/underflow; inputs
    #                       of ~1e154 and beyond, ~1e-154 and below): the extension's vectorised twins
    #                       leave it out (NaN) and recompute such a row by the library's code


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


@dataclass(kw_only=True)
class Kernel:
    name: str
    inputs: list
    outputs: list
    steps: list = field(default_factory=list)
    results: dict          # output name -> flat list of expressions (row-major)
    doc: str
    seed_eq: str           # e.g. "31 (corrected)", "-" when not in the seed
    domain: Domain = None  # composite kernels: None, the callees' domains are inherited
    conventions: tuple = C.DEFAULT   # keys of derive/conventions.py
    thresholds: dict = field(default_factory=dict)   # Symbol -> Threshold (or an iterable of Threshold)
    double_as_add: bool = False   # print 2*s as s + s (hand-optimisation hint)
    nan_at: str = ""       # where the result is NaN by design (e.g. "gimbal lock"); callers inherit it
    jacobian_of: tuple = None     # (kernel name, input name, "ambient" or "tangent") for a derivative
    scale_factors: tuple = ()     # Let targets (e.g. sum |x_i| / 4) the results are proven not to depend on

    def __post_init__(self):
        if not isinstance(self.thresholds, dict):
            self.thresholds = {t.symbol: t for t in self.thresholds}
        C.check(self.conventions)

    @property
    def convention(self):
        """The per-function `Convention:` text, rendered from the keys."""
        return C.line(self.conventions)

    @property
    def signature(self):
        """(input kinds, output kinds): the family a kernel belongs to."""
        return tuple(a.kind for a in self.inputs), tuple(a.kind for a in self.outputs)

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
        self._thresholds = {}   # THR_ name -> Threshold

    def add(self, kernel):
        if kernel.name in self._kernels:
            raise ValueError(f"kernel {kernel.name!r} registered twice")
        for dep in kernel.called():
            if dep not in self._kernels:
                raise ValueError(f"{kernel.name} calls unregistered kernel {dep!r}")
        _check_kernel(kernel)
        domain = self._domain(kernel)
        self._check_thresholds(kernel)
        kernel.domain = domain
        kernel.nan_at = kernel.nan_at or next((self[d].nan_at for d in kernel.called() if self[d].nan_at), "")
        self._kernels[kernel.name] = kernel
        self._thresholds.update({t.name: t for t in kernel.thresholds.values()})
        return kernel

    def _domain(self, kernel):
        """A leaf kernel states its domain; a composite one inherits its callees'
        (and may only add clauses of its own, never restate an inherited one)."""
        if not kernel.called():
            if kernel.domain is None:
                raise ValueError(f"{kernel.name}: a kernel without calls needs a domain")
            return kernel.domain
        inherited = self.inherited_domain(kernel)
        own = kernel.domain or Domain()
        retyped = [c.text() for c in own.clauses if c in inherited.clauses]
        if retyped:
            raise ValueError(f"{kernel.name} restates its callees' domain {retyped}: leave it to inheritance")
        restricted = {n for c in own.clauses for n in c.names}     # "all q" yields to an own "|q| = 1"
        kept = tuple(c if c.what != "any" else Clause(c.what, tuple(n for n in c.names if n not in restricted))
                     for c in inherited.clauses if c.what != "any" or set(c.names) - restricted)
        return Domain(kept) & own

    def _check_thresholds(self, kernel):
        """Each threshold is a Threshold with an origin; one name, one constant."""
        for sym, thr in kernel.thresholds.items():
            if not isinstance(thr, Threshold) or thr.symbol != sym:
                raise TypeError(f"{kernel.name}: threshold {sym} must be the Threshold of that symbol, "
                                "made by registry.threshold()")
            if not thr.origin or "\n" in thr.origin:
                raise ValueError(f"{kernel.name}: threshold {sym} needs a one-line origin")
            if self._thresholds.get(thr.name, thr) != thr:
                raise ValueError(f"{kernel.name}: threshold {thr.name} differs from the one "
                                 "registered before under that name")

    def thresholds(self):
        """Every distinct threshold, by name, in registration order."""
        return dict(self._thresholds)

    def __getitem__(self, name):
        return self._kernels[name]

    def __contains__(self, name):
        return name in self._kernels

    def __iter__(self):
        """Kernels in registration order (callees before callers)."""
        return iter(self._kernels.values())

    def names(self):
        return list(self._kernels)

    def inherited_domain(self, kernel):
        """The callees' domain clauses on the inputs passed to them whole."""
        dom = Domain()
        for st in kernel.steps:
            if not isinstance(st, Call):
                continue
            callee, i, mapping = self[st.kernel], 0, {}
            for a in callee.inputs:
                fed = set(st.args[i:i + a.size])
                i += a.size
                mapping.update({a.name: b.name for b in kernel.inputs if set(b.symbols()) == fed})
            dom = dom & Domain(tuple(c for c in callee.domain.renamed(mapping).clauses
                                     if c not in dom.clauses))
        return dom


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



def let(names, exprs):
    """Fresh symbols for `exprs`; returns (step, symbols)."""
    syms = tuple(sp.Symbol(n, real=True) for n in names)
    return Let(syms, tuple(sp.sympify(e) for e in exprs)), syms
