"""The registry in the user's convention (issue 14): `convention_registry(reg, conv)`.

A registry -> registry pass.  Every canonical kernel K (Hamilton, [w, x, y, z],
C_b^n, row-major, angles in sequence order) becomes K' with the same names and
shapes whose flat inputs and outputs are stored in the configured convention:

    K'(u) = out(K(in(u)))

where `in` maps the user's flat inputs to the canonical ones and `out` the
canonical outputs to the user's, both signed permutations chosen by the Kind of
each Arg (derive/registry.Kind), never by its name:

* UNIT_QUAT / QUAT (4,): the storage order (xyzw: w last);
* ROTATION (3, 3), and MATRIX (3, 3) of a kernel that has a ROTATION argument
  (its derivative Rdot): C_n^b = (C_b^n)^T for dcm = "reference_to_body";
* every 2-D argument: column-major storage (Arg.layout);
* EULER angles stored in sequence order, and the rates of those angles:
  reversed for euler_angle_order = "reversed" (the rpy / att aliases keep their
  own documented storage);
* JPL changes only the kernels whose meaning is an algebra operation
  (ALGEBRA): the product's arguments swap (p (x)_JPL q = q (x)_H p), the
  rotations conjugate q (q (x)_JPL v (x)_JPL q* = R_H(q)^T v).  Every other
  kernel keeps its physical meaning and therefore its numbers.

`in` and `out` are substitutions of the kernel's input symbols, so K' runs the
same steps (no extra operations).  A Call step inside a composite kernel maps
its arguments into the callee's user layout and reads the callee's user outputs
back (the callee is mapped too).  The default convention maps every kernel to
itself (the same object: byte-identical output).  Docs render in the
convention (derive/convention_text.py).  Proofs: derive/convention_proofs.py.
"""
from dataclasses import dataclass, fields, replace

import sympy as sp

from . import convention_text as T
from .registry import Call, Cases, Kernel, Kind, Let, Registry, _check_kernel

QUAT_KINDS = (Kind.UNIT_QUAT, Kind.QUAT)
WXYZ_TO_XYZW = (3, 0, 1, 2)          # canonical component i is stored at user index WXYZ_TO_XYZW[i]
CONJUGATE = (1, -1, -1, -1)


@dataclass(kw_only=True)
class MappedKernel(Kernel):
    """A kernel of the mapped registry: its `Convention:` line in the convention."""
    convention_text: str = ""
    canonical: object = None        # the kernel it was mapped from

    @property
    def convention(self):
        return self.convention_text


# ---------------------------------------------------------------- per-argument maps
def is_dcm(kernel, arg):
    """A DCM argument: a rotation matrix, or a 3x3 matrix of a kernel about a rotation matrix."""
    if arg.kind is Kind.ROTATION:
        return True
    return arg.kind is Kind.MATRIX and arg.shape == (3, 3) and \
        any(a.kind is Kind.ROTATION for a in (*kernel.inputs, *kernel.outputs))


def is_sequence_angles(arg):
    return arg.kind is Kind.EULER and arg.order is None


def is_sequence_rates(kernel, arg):
    """The rates of sequence-order angles (euler_SEQ_rates_to_omega / omega_to_euler_SEQ_rates)."""
    return arg.kind is Kind.VECTOR and arg.shape == (3,) and arg.name == "rates" and \
        any(is_sequence_angles(a) for a in kernel.inputs)


def user_arg(kernel, arg, conv):
    """The Arg as the user stores it (layout, Euler order, doc)."""
    changes = {"doc": T.arg_doc(kernel, arg, conv)}
    if len(arg.shape) == 2 and conv.column_major:
        changes["layout"] = "column_major"
    if is_sequence_angles(arg) and conv.reversed_euler:
        changes["order"] = (2, 1, 0)
    return replace(arg, **changes)


def arg_perm(kernel, arg, conv):
    """canonical flat index i -> (user flat index, sign): canonical[i] = sign * user[index]."""
    n = arg.size
    if arg.kind in QUAT_KINDS and arg.shape == (4,) and conv.scalar_last:
        return [(WXYZ_TO_XYZW[i], 1) for i in range(4)]
    if len(arg.shape) == 2:
        r, c = arg.shape
        transpose = is_dcm(kernel, arg) and conv.r2b
        out = []
        for i in range(r):
            for j in range(c):
                a, b = (j, i) if transpose else (i, j)            # element (i, j) of C_b^n is M(a, b)
                out.append((b * r + a if conv.column_major else a * c + b, 1))
        return out
    if conv.reversed_euler and (is_sequence_angles(arg) or is_sequence_rates(kernel, arg)):
        return [(2 - i, 1) for i in range(3)]
    return [(i, 1) for i in range(n)]


def _concat(kernel, args, conv):
    """Concatenated map over a list of Args (flat over all of them)."""
    out, base = [], 0
    for a in args:
        out += [(base + j, s) for j, s in arg_perm(kernel, a, conv)]
        base += a.size
    return out


def _jpl_product(inputs):
    """p (x)_JPL q = q (x)_H p: canonical p is the user's q and canonical q the user's p."""
    return [(j + 4, s) for j, s in inputs[:4]] + [(j - 4, s) for j, s in inputs[4:]]


def _jpl_rotation(inputs):
    """q (x)_JPL v (x)_JPL q* is the Hamilton rotation by q*: canonical q = conj(user q)."""
    return [(j, s * CONJUGATE[i]) if i < 4 else (j, s) for i, (j, s) in enumerate(inputs)]


# kernels whose meaning is an algebra operation: how JPL changes their canonical inputs
ALGEBRA = {"quat_multiply": _jpl_product, "quat_rotate": _jpl_rotation, "quat_inverse_rotate": _jpl_rotation}


@dataclass(frozen=True)
class KernelMap:
    inputs: list        # canonical flat input i = sign * user flat input index
    outputs: list       # canonical flat output i is user flat output index (sign +1)


def kernel_map(kernel, conv):
    ins = _concat(kernel, kernel.inputs, conv)
    if conv.jpl and kernel.name in ALGEBRA:
        ins = ALGEBRA[kernel.name](ins)
    outs = _concat(kernel, kernel.outputs, conv)
    if any(s != 1 for _, s in outs):
        raise ValueError(f"{kernel.name}: output maps are permutations")
    return KernelMap(ins, outs)


def to_user(kmap, canonical_args):
    """The user's flat arguments whose canonical form is `canonical_args`."""
    user = [None] * len(canonical_args)
    for c, (j, s) in zip(canonical_args, kmap.inputs):
        user[j] = s * c
    return user


def _permute_out(kmap, canonical):
    user = [None] * len(canonical)
    for c, (j, _) in zip(canonical, kmap.outputs):
        user[j] = c
    return user


# ---------------------------------------------------------------- kernels
def _sub_step(st, sub, maps):
    x = lambda e: sp.sympify(e).xreplace(sub)
    if isinstance(st, Let):
        return Let(st.targets, tuple(x(e) for e in st.exprs))
    if isinstance(st, Cases):
        return replace(st, branches=tuple(
            replace(b, cond=x(b.cond), exprs=tuple(x(e) for e in b.exprs), singular=False,
                    safe=tuple((_safe_key(s, x), x(v)) for s, v in b.safe)) for b in st.branches))
    if isinstance(st, Call):
        cmap = maps[st.kernel]
        return Call(st.kernel, tuple(to_user(cmap, [x(a) for a in st.args])), tuple(_permute_out(cmap, st.targets)))
    raise TypeError(f"unknown step {st!r}")


def _safe_key(sym, x):
    """A CasADi safe substitution keyed by an input symbol follows its permutation."""
    new = x(sym)
    if not isinstance(new, sp.Symbol):
        raise ValueError(f"safe value of {sym}: the mapped input is {new}, not a symbol")
    return new


def map_kernel(kernel, conv, maps):
    if conv.is_default:
        return kernel
    kmap = maps[kernel.name]
    inputs = [user_arg(kernel, a, conv) for a in kernel.inputs]
    outputs = [user_arg(kernel, a, conv) for a in kernel.outputs]
    user_syms = [s for a in inputs for s in a.symbols()]
    canon_syms = kernel.input_symbols()
    sub = {c: s * user_syms[j] for c, (j, s) in zip(canon_syms, kmap.inputs)}
    steps = [_sub_step(st, sub, maps) for st in kernel.steps]
    canon_out = [sp.sympify(e).xreplace(sub) for a in kernel.outputs for e in kernel.results[a.name]]
    user_out, results, i = _permute_out(kmap, canon_out), {}, 0
    for a in outputs:
        results[a.name] = user_out[i:i + a.size]
        i += a.size
    own = {f.name: getattr(kernel, f.name) for f in fields(Kernel)}
    own.update(inputs=inputs, outputs=outputs, steps=steps, results=results,
               doc=T.kernel_doc(kernel, conv), domain=kernel.domain)
    return MappedKernel(**own, convention_text=T.line(kernel.conventions, conv), canonical=kernel)


def convention_registry(reg, conv):
    """The registry `reg` in convention `conv` (a new Registry; `reg` itself when
    conv is the default).  Every kernel is mapped; callees before callers."""
    if conv.is_default:
        return reg
    maps = {k.name: kernel_map(k, conv) for k in reg}
    out = Registry()
    for k in reg:
        mk = map_kernel(k, conv, maps)
        _add_keeping_domain(out, mk, k)
    out.maps = maps
    return out


def _add_keeping_domain(out, mk, canonical):
    """Register with the canonical kernel's resolved domain (argument names are
    kept, so its clauses hold as they are); the binding checks still run."""
    for dep in mk.called():
        if dep not in out:
            raise ValueError(f"{mk.name} calls unregistered kernel {dep!r}")
    _check_kernel(mk)
    mk.domain = canonical.domain
    out._kernels[mk.name] = mk
    out._thresholds.update({t.name: t for t in mk.thresholds.values()})
    return mk


def subset(reg, names):
    """A Registry of the kernels `names` (closed under calls), in registry order."""
    out = Registry()
    for k in reg:
        if k.name in names:
            out._kernels[k.name] = k
            out._thresholds.update({t.name: t for t in k.thresholds.values()})
    out.maps = getattr(reg, "maps", None)
    return out
