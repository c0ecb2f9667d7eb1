"""Forward-mode symbolic differentiation of a registered Kernel's steps.

`jacobian(registry, kernel, arg)` returns a new Kernel with the same inputs
and one output J (m x n, row-major): m = the flat size of all outputs in
output order, n = the flat size of input `arg`; J[i, j] = d out_i / d arg_j.
It is the kernel's own program with, after each step, the tangent step:

* Let t = e:      dt = sum over bound symbols s of (de/ds) ds, SymPy's diff of
                  e, with e itself replaced by t (d sqrt(x) = dx / (2 t));
* Cases:          every arm differentiated on its own (conditions are locally
                  constant), same conditions, same CasADi `safe` values (they
                  cover the primal symbols the derivative uses; derivative
                  symbols come from earlier steps and are finite); an arm
                  whose value is NaN has NaN derivatives; an arm marked
                  `singular` (gimbal lock, or a text naming the point where
                  the derivative does not exist) gives NaN for the whole J; Taylor
                  arms get their own derived series (derive/jacobian_series.py);
* Call callee:    chain rule through the callee's Jacobian kernels (called,
                  so registered first): dT = sum_a J_a dA.

Tangent seeds: one column per element of `arg` (d arg_j / d arg_k = delta_jk),
zero for the other inputs.  |x| in a Cases arm must be the rescaling factor m of
derive/scaling.rescale / rotvec_scaled; the result is homogeneous of degree 0
proven there to give the unscaled result for every m > 0, so the result does
not depend on m and its m-derivative term vanishes (for rescale: F'(u) u dm / m
= 0 by Euler's theorem, F of degree 0): m is differentiated as a constant
(exact, and no sign()); any other |x| is refused (write its two signs as
arms).  |x| in a Let step is refused (it would need sign) unless the step
binds the kernel's `scale_factors` (proven not to change its results).  Dead
primal steps are removed, and a Cases whose remaining arms agree becomes a Let.

Limitation: the Jacobians of any-scale inputs are reliable for SQ_LO <= |x|^2
<= 2^(2 emax / 3) (|x| from ~1e-138 to ~2^341 in f64, ~1e-12 to ~2^42 in f32):
below, the tiny arm's u = x / (2^p m) has components ~2^-p and the derivative
chain forms products beyond the range (1/u^2 times dx / (2^p m)); above, the
|x|^-3 of e.g. d(x / |x|) underflows (or 1/|x|^2 overflows elsewhere), so J may
be inf, NaN or lose a term although J ~ 1/|x| is representable.  Normalise
such inputs first.  (The versine of axis_angle_to_dcm / rodrigues_rotate is
2 sin^2(theta/2), not 1 - cos(theta): their k-Jacobians have scale theta.)
"""
from dataclasses import replace

import sympy as sp

from . import jacobian_series as TS
from .registry import Call, Cases, Kernel, Kind, Let
from .scaling import is_scale_factor

NAN = sp.nan


def jacobian_name(kernel, arg):
    return f"{kernel.name}_jacobian" if len(kernel.inputs) == 1 else f"{kernel.name}_jacobian_{arg.name}"


def out_size(kernel):
    return sum(a.size for a in kernel.outputs)


class _Forward:
    """Tangents of the bound symbols (symbol -> n expressions, None = zero)."""

    def __init__(self, kernel, n, used):
        self.k, self.n, self.d = kernel, n, {}
        self.used = set(used)
        self.steps, self.nan_flags, self.root_names, self.nan_texts = [], [], [], []

    def fresh(self, name):
        s = sp.Symbol(name, real=True)
        if s in self.used:
            raise ValueError(f"{self.k.name}: derivative symbol {name} clashes")
        self.used.add(s)
        return s

    def grad(self, expr, itself=None, taylor=False):
        """n expressions d expr / d arg_j (None if all zero); `itself` = the symbol
        bound to expr; taylor: look for Taylor polynomials (Cases arms)."""
        expr = sp.sympify(expr)
        if expr.has(NAN):
            return [NAN] * self.n
        if itself is not None and isinstance(expr, sp.Pow) and not expr.exp.is_Integer:
            g = self.grad(expr.base)        # d b^k = k b^k / b db, in the bound symbol
            return None if g is None else [expr.exp * itself / expr.base * x for x in g]
        free = sorted((s for s in expr.free_symbols if self.d.get(s)), key=str)
        if not free:
            return None
        self.refuse_abs(expr)
        consts = {a: sp.Dummy() for a in expr.atoms(sp.Abs)}       # the rescaling factor m: constant
        marked = TS.mark(expr.xreplace(consts)) if taylor else expr.xreplace(consts)
        back = {v: k for k, v in consts.items()}
        out = [sp.Integer(0)] * self.n
        for s in free:
            p = sp.diff(marked, s)
            if p == 0:
                continue
            p = (TS.unmark(p) if taylor else p).xreplace(back)
            if itself is not None:
                p = p.xreplace({expr: itself})
            out = [o + p * ds for o, ds in zip(out, self.d[s])]
        return out if any(o != 0 for o in out) else None

    def refuse_abs(self, expr):
        """|x| is differentiated as a constant only inside a rescaling factor
        m = abs_scale(xs) (derive/scaling.py); any other |x| would lose its sign(x)."""
        rest = expr.replace(is_scale_factor, lambda e: sp.Dummy())
        if rest.has(sp.Abs):
            raise ValueError(f"{self.k.name}: |x| outside a rescaling factor in {sp.sstr(expr)[:120]}: its "
                             "derivative sign(x) dx would be lost; write the two signs as Cases arms")

    def bind(self, target, exprs, into):
        """Tangent of `target`: atoms inline, others as fresh symbols in the Let lists `into`."""
        vals = []
        for j, e in enumerate(exprs):
            if e.is_Atom:
                vals.append(e)
            else:
                s = self.fresh(f"D_{target.name}_{j}")
                into[0].append(s)
                into[1].append(e)
                vals.append(s)
        self.d[target] = vals

    def roots(self, exprs):
        """b^(p/2), |p| >= 3 (no pow()-free C form) -> r^p with r = sqrt(b) a
        fresh symbol; returns (exprs, {base: r}) for the caller to bind."""
        found = {}
        for e in exprs:
            for pw in sp.sympify(e).atoms(sp.Pow):
                if pw.exp.is_Rational and pw.exp.q == 2 and abs(pw.exp.p) >= 3 and pw.base not in found:
                    found[pw.base] = self.fresh(f"D_root{len(self.root_names)}")
                    self.root_names.append(found[pw.base])
        if not found:
            return list(exprs), {}
        rep = lambda e: sp.sympify(e).replace(
            lambda x: isinstance(x, sp.Pow) and x.base in found and x.exp.is_Rational and x.exp.q == 2,
            lambda x: found[x.base] ** x.exp.p)
        return [rep(e) for e in exprs], found

    def let_roots(self, exprs):
        exprs, found = self.roots(exprs)
        if found:
            self.steps.append(Let(tuple(found.values()), tuple(sp.sqrt(b) for b in found)))
        return exprs

    # ------------------------------------------------------------ steps
    def let(self, st):
        if any(sp.sympify(e).has(sp.Abs) for e in st.exprs) and not set(st.targets) <= set(self.k.scale_factors):
            raise ValueError(f"{self.k.name}: |x| in a Let step; only the rescaling factor of a Cases arm "
                             "(derive/scaling.py) is differentiated as a constant")
        self.steps.append(st)
        ts, es = [], []
        for t, e in zip(st.targets, st.exprs):
            g = self.grad(e, t)
            if g is not None:
                self.bind(t, g, (ts, es))
        if ts:
            self.steps.append(Let(tuple(ts), tuple(self.let_roots(es))))

    def cases(self, st):
        self.steps.append(st)
        arms = [[self._arm_grad(b, t, e) for t, e in zip(st.targets, b.exprs)] for b in st.branches]
        live = [i for i, t in enumerate(st.targets) if any(a[i] is not None for a in arms)]
        singular = any(b.singular for b in st.branches)
        if not live and not singular:
            return
        zero = [sp.Integer(0)] * self.n
        targets, cols, post = [], [], ([], [])
        for i in live:
            t = st.targets[i]
            per_arm = [a[i] if a[i] is not None else zero for a in arms]
            self.d[t] = [None] * self.n
            for j in range(self.n):
                vals = [v[j] for v in per_arm]
                if all(v == vals[0] for v in vals) and not vals[0].has(NAN):   # (a lock still NaNs J)
                    if vals[0].is_Atom:           # the same in every arm: no Cases entry
                        self.d[t][j] = vals[0]
                    else:
                        s = self.fresh(f"D_{t.name}_{j}")
                        post[0].append(s)
                        post[1].append(vals[0])
                        self.d[t][j] = s
                    continue
                s = self.fresh(f"D_{t.name}_{j}")
                self.d[t][j] = s
                targets.append(s)
                cols.append(vals)
        if not targets and not singular:
            if post[0]:
                self.steps.append(Let(tuple(post[0]), tuple(self.let_roots(post[1]))))
            return
        if singular:
            flag = self.fresh(f"D_lock{len(self.nan_flags)}")
            self.nan_flags.append(flag)
            self.nan_texts += [b.singular if isinstance(b.singular, str) else "gimbal lock"
                               for b in st.branches if b.singular]
            targets.append(flag)
        arm_vals, roots = [], {}
        for bi, b in enumerate(st.branches):
            vals = [NAN if b.singular else c[bi] for c in cols]
            if singular:
                vals.append(NAN if b.singular else sp.Integer(0))
            vals, found = self.roots(vals)
            arm_vals.append(vals)
            roots.update({r: (bi, base) for base, r in found.items()})
        if roots:     # the primal Cases also binds the square roots, in the arms that use them
            rs = tuple(roots)
            extra = [tuple(sp.sqrt(roots[r][1]) if roots[r][0] == bi else sp.Integer(1) for r in rs)
                     for bi in range(len(st.branches))]
            self.steps[-1] = Cases(
                st.targets + rs, tuple(replace(b, exprs=b.exprs + x)
                                       for b, x in zip(st.branches, extra)), st.casadi_arms)
        branches = [replace(b, exprs=tuple(v), singular=False) for b, v in zip(st.branches, arm_vals)]
        self.steps.append(Cases(tuple(targets), tuple(branches), st.casadi_arms))
        if post[0]:
            self.steps.append(Let(tuple(post[0]), tuple(self.let_roots(post[1]))))

    def _arm_grad(self, branch, target, expr):
        return self.grad(expr, target, taylor=True)

    def call(self, st, registry):
        self.steps.append(st)
        callee, i, parts = registry[st.kernel], 0, []
        for a in callee.inputs:
            chunk = st.args[i:i + a.size]
            i += a.size
            dargs = [self.grad(x) for x in chunk]
            if any(g is not None for g in dargs):
                parts.append((a, [g or [sp.Integer(0)] * self.n for g in dargs]))
        if not parts:
            return
        m = out_size(callee)
        ts, es = [], []
        tangents = [[sp.Integer(0)] * self.n for _ in range(m)]
        for a, dargs in parts:
            J = [self.fresh(f"J{len(self.steps)}{a.name}_{r}_{c}") for r in range(m) for c in range(a.size)]
            self.steps.append(Call(jacobian_name(callee, a), st.args, tuple(J)))
            for r in range(m):
                for c in range(a.size):
                    tangents[r] = [x + J[r * a.size + c] * dx for x, dx in zip(tangents[r], dargs[c])]
        for t, g in zip(st.targets, tangents):
            self.bind(t, g, (ts, es))
        if ts:
            self.steps.append(Let(tuple(ts), tuple(es)))


def _prune(steps, results):
    """Drop dead targets and steps; Cases whose kept arms agree become Lets."""
    live = set().union(*[sp.sympify(e).free_symbols for e in results])
    out = []
    for st in reversed(steps):
        if isinstance(st, Call):
            if live & set(st.targets):
                out.append(st)
                live |= set().union(*[sp.sympify(a).free_symbols for a in st.args])
            continue
        keep = [i for i, t in enumerate(st.targets) if t in live]
        if not keep:
            continue
        ts = tuple(st.targets[i] for i in keep)
        if isinstance(st, Let):
            es = tuple(st.exprs[i] for i in keep)
            out.append(Let(ts, es))
            live |= set().union(*[sp.sympify(e).free_symbols for e in es])
            continue
        arms = [tuple(b.exprs[i] for i in keep) for b in st.branches]
        if all(a == arms[0] for a in arms):
            out.append(Let(ts, arms[0]))
            live |= set().union(*[sp.sympify(e).free_symbols for e in arms[0]])
            continue
        branches = []
        for b, es in zip(st.branches, arms):
            used = set().union(*[sp.sympify(e).free_symbols for e in es])
            safe = tuple((s, v) for s, v in b.safe if s in used)
            branches.append(replace(b, exprs=es, safe=safe))
            live |= used | sp.sympify(b.cond).free_symbols
        out.append(Cases(ts, tuple(branches), st.casadi_arms))
    return list(reversed(out))


def _hazardous(expr):
    """A division (negative power): it may be 0/0 or x/0 on rows of another arm."""
    return any(p.exp.is_negative for p in sp.sympify(expr).atoms(sp.Pow))


def _sink(steps, results):
    """Derivative Lets that divide and are used only inside Cases arms are inlined
    into those arms: then they run only on the arms' own rows (d sqrt(t2) =
    dt2 / (2 sqrt(t2)) is 0/0 at t2 = 0, where the Taylor arm does not use it;
    computed for every row it raised FP flags and, in the NumPy single-row path,
    ZeroDivisionError)."""
    out = list(steps)
    for i in range(len(out) - 1, -1, -1):
        st = out[i]
        if not isinstance(st, Let):
            continue
        later = out[i + 1:]
        outside = set().union(*[sp.sympify(e).free_symbols for e in results])
        for s2 in later:
            if isinstance(s2, Let):
                outside |= set().union(*[sp.sympify(e).free_symbols for e in s2.exprs])
            elif isinstance(s2, Call):
                outside |= set().union(*[sp.sympify(a).free_symbols for a in s2.args])
            else:
                outside |= set().union(*[sp.sympify(b.cond).free_symbols for b in s2.branches])
        sink = {t: e for t, e in zip(st.targets, st.exprs)
                if t.name.startswith("D_") and t not in outside and _hazardous(e)}
        if not sink:
            continue
        keep = [(t, e) for t, e in zip(st.targets, st.exprs) if t not in sink]
        out[i] = Let(tuple(t for t, _ in keep), tuple(e for _, e in keep)) if keep else None
        for j, s2 in enumerate(later, i + 1):
            if isinstance(s2, Cases):
                out[j] = Cases(s2.targets, tuple(
                    replace(b, exprs=tuple(sp.sympify(e).xreplace(sink) for e in b.exprs))
                    for b in s2.branches), s2.casadi_arms)
        out = [x for x in out if x is not None] if not keep else out
    return out


def jacobian(registry, kernel, arg, doc, domain_of):
    """The Jacobian kernel d(outputs)/d(arg); `doc` its documentation text;
    `domain_of(jk)` the own domain clauses it needs (None when inherited)."""
    n = arg.size
    fw = _Forward(kernel, n, kernel.bound_symbols())
    for s in kernel.input_symbols():
        fw.d[s] = None
    for j, s in enumerate(arg.symbols()):
        fw.d[s] = [sp.Integer(int(i == j)) for i in range(n)]
    for st in kernel.steps:
        if isinstance(st, Let):
            fw.let(st)
        elif isinstance(st, Cases):
            fw.cases(st)
        else:
            fw.call(st, registry)
    flag = sum(fw.nan_flags, sp.Integer(0))
    zero = [sp.Integer(0)] * n
    rows = [fw.grad(e) or zero for a in kernel.outputs for e in kernel.results[a.name]]
    flat = fw.let_roots([x + flag for r in rows for x in r])
    m = out_size(kernel)
    out = Arg_J(m, n, kernel, arg)
    jk = Kernel(name=jacobian_name(kernel, arg), inputs=list(kernel.inputs), outputs=[out],
                steps=_sink(_prune(fw.steps, flat), flat), results={"J": flat}, doc=doc, seed_eq=kernel.seed_eq,
                conventions=kernel.conventions, thresholds=dict(kernel.thresholds),
                nan_at=kernel.nan_at or " and ".join(dict.fromkeys(fw.nan_texts)),
                jacobian_of=(kernel.name, arg.name, "ambient"))
    jk.domain = domain_of(jk)
    if jk.nan_at and "NaN at" not in doc:
        why = " (within one ulp of it; the derivative does not exist there)" if jk.nan_at == "gimbal lock" else ""
        jk.doc += f" NaN at {jk.nan_at}{why}."
    return jk


def Arg_J(m, n, kernel, arg):
    from .registry import Arg
    outs = ", ".join(a.name for a in kernel.outputs)
    return Arg("J", (m, n), Kind.JACOBIAN, f"d({outs}) / d{arg.name}, row-major ({m} outputs x {n} inputs)")
