"""The configuration of `python -m derive --config FILE --out DIR` (issue 14).

A TOML file (tomllib) with optional keys; every key left out takes today's
convention, so an empty file is this project's library:

    prefix              C symbol prefix, default "att_" (C identifier start)
    python_package      NumPy/CasADi package name, default "attitude"
    quaternion_order    "wxyz" | "xyzw"              storage of a quaternion
    quaternion_algebra  "hamilton" | "jpl"           the product (i j = k or -k)
    dcm                 "body_to_reference" | "reference_to_body"   C_b^n or C_n^b
    matrix_storage      "row_major" | "column_major" flat storage of matrices
    euler_angle_order   "sequence" | "reversed"      angles of euler_SEQ_*, their rates
    precisions          non-empty subset of ["f64", "f32"]
    functions           names or fnmatch globs; callees follow; default all
    jacobians           true | false | "tangent"     Jacobians of the selected functions
    c_style             "source" | "header_only"     static inline in the header

Jacobians (derive/kernels/jacobians.py, derive/convention_jacobians.py):
`jacobians = true` (default) adds every Jacobian of each function a
`functions` pattern matched (NAME_jacobian[_ARG] and, where offered,
NAME_tangent_jacobian[_q]), "tangent" only the tangent ones, false none.
Jacobian kernels are matched only by patterns containing "jacobian"
(e.g. "quat_rotate_tangent_jacobian_q", "*_jacobian*"): such a name selects
that Jacobian and its base function (with the base's callees and the
Jacobians it calls), not the base's other Jacobians.  "*" and "quat_*"
select base functions only, so `jacobians` alone decides their Jacobians.

`load(path)` / `parse(text)` return a frozen Config or raise ConfigError
naming the key (unknown keys, values, wrong types, contradictions).
"""
import keyword
import re
import tomllib
from dataclasses import asdict, dataclass, fields

PRECISIONS = ("f64", "f32")


class ConfigError(ValueError):
    """A configuration that cannot be built; the message names the key."""


@dataclass(frozen=True)
class Convention:
    """How arguments are stored and which algebra/DCM they follow.  The physical
    meaning never changes: the attitude is C_b^n, a quaternion's components are
    [cos(t/2), sin(t/2) axis] of it in every convention."""
    quaternion_order: str = "wxyz"
    quaternion_algebra: str = "hamilton"
    dcm: str = "body_to_reference"
    matrix_storage: str = "row_major"
    euler_angle_order: str = "sequence"

    @property
    def is_default(self):
        return self == Convention()

    @property
    def jpl(self):
        return self.quaternion_algebra == "jpl"

    @property
    def r2b(self):
        return self.dcm == "reference_to_body"

    @property
    def scalar_last(self):
        return self.quaternion_order == "xyzw"

    @property
    def column_major(self):
        return self.matrix_storage == "column_major"

    @property
    def reversed_euler(self):
        return self.euler_angle_order == "reversed"

    @property
    def composes_in_order(self):
        """C(q (x) p) = C(q) C(p) (else C(p) C(q))."""
        return self.jpl == self.r2b


CHOICES = {
    "quaternion_order": ("wxyz", "xyzw"),
    "quaternion_algebra": ("hamilton", "jpl"),
    "dcm": ("body_to_reference", "reference_to_body"),
    "matrix_storage": ("row_major", "column_major"),
    "euler_angle_order": ("sequence", "reversed"),
    "c_style": ("source", "header_only"),
}


@dataclass(frozen=True)
class Config:
    convention: Convention = Convention()
    prefix: str = "att_"
    python_package: str = "attitude"
    precisions: tuple = PRECISIONS
    functions: tuple = ()          # patterns; () = every function
    c_style: str = "source"
    jacobians: object = True       # True | False | "tangent"

    def as_dict(self):
        """Every key, resolved (the config.toml written next to the library)."""
        out = asdict(self.convention)
        out.update(prefix=self.prefix, python_package=self.python_package,
                   precisions=list(self.precisions), functions=list(self.functions) or ["*"],
                   c_style=self.c_style, jacobians=self.jacobians)
        return out


KEYS = ("prefix", "python_package", *(f.name for f in fields(Convention)), "precisions", "functions", "c_style", "jacobians")


def _string(data, key):
    v = data[key]
    if not isinstance(v, str):
        raise ConfigError(f"{key}: expected a string, got {type(v).__name__} {v!r}")
    return v


def _choice(data, key):
    v = _string(data, key)
    if v not in CHOICES[key]:
        raise ConfigError(f"{key} = {v!r}: choose one of {', '.join(map(repr, CHOICES[key]))}")
    return v


def _string_list(data, key):
    v = data[key]
    if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
        raise ConfigError(f"{key}: expected a list of strings, got {v!r}")
    if not v:
        raise ConfigError(f"{key}: must not be empty")
    dup = sorted({x for x in v if v.count(x) > 1})
    if dup:
        raise ConfigError(f"{key}: listed twice: {dup}")
    return v


C_PREFIX = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def _prefix(data):
    v = _string(data, "prefix")
    if not C_PREFIX.match(v):
        raise ConfigError(f"prefix = {v!r}: not the start of a C identifier ([A-Za-z_][A-Za-z0-9_]*)")
    if v.startswith("__") or re.match(r"_[A-Z]", v):
        raise ConfigError(f"prefix = {v!r}: identifiers starting with '__' or '_' + capital are reserved in C")
    return v


def _package(data):
    v = _string(data, "python_package")
    if not v.isidentifier() or not v.isascii() or keyword.iskeyword(v):
        raise ConfigError(f"python_package = {v!r}: not a valid Python identifier")
    return v


def _precisions(data):
    v = _string_list(data, "precisions")
    bad = [x for x in v if x not in PRECISIONS]
    if bad:
        raise ConfigError(f"precisions: unknown {bad}; choose from {list(PRECISIONS)}")
    return tuple(p for p in PRECISIONS if p in v)


def _jacobians(data):
    v = data["jacobians"]
    if v is not True and v is not False and v != "tangent":
        raise ConfigError(f"jacobians = {v!r}: choose true, false or \"tangent\"")
    return v


def parse(text, source="config"):
    """The Config of a TOML text (ConfigError naming the key, or the TOML error)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"{source}: not valid TOML: {e}") from None
    unknown = sorted(set(data) - set(KEYS))
    if unknown:
        raise ConfigError(f"unknown key{'s' if len(unknown) > 1 else ''} {', '.join(unknown)}; "
                          f"known keys: {', '.join(KEYS)}")
    conv = Convention(**{f.name: _choice(data, f.name) for f in fields(Convention) if f.name in data})
    kw = {"convention": conv}
    if "prefix" in data:
        kw["prefix"] = _prefix(data)
    if "python_package" in data:
        kw["python_package"] = _package(data)
    if "precisions" in data:
        kw["precisions"] = _precisions(data)
    if "functions" in data:
        kw["functions"] = tuple(_string_list(data, "functions"))
    if "c_style" in data:
        kw["c_style"] = _choice(data, "c_style")
    if "jacobians" in data:
        kw["jacobians"] = _jacobians(data)
    return Config(**kw)


def load(path):
    try:
        text = open(path, encoding="utf-8").read()
    except OSError as e:
        raise ConfigError(f"cannot read the configuration {path}: {e.strerror}") from None
    return parse(text, str(path))


def to_toml(cfg):
    """config.toml text of a Config (all keys, resolved)."""
    lines = ["# resolved configuration of this library (python -m derive --config)"]
    for key, v in cfg.as_dict().items():
        val = "[" + ", ".join(f'"{x}"' for x in v) + "]" if isinstance(v, list) else \
            str(v).lower() if isinstance(v, bool) else f'"{v}"'
        lines.append(f"{key} = {val}")
    return "\n".join(lines) + "\n"


def select(registry, patterns):
    """Names of the kernels matched by `patterns` (names or fnmatch globs) and
    everything they call, in registry order; a pattern matching nothing is an error."""
    return select_functions(registry, patterns, False, [])[0]


def select_functions(registry, patterns, jacobians, plan):
    """(kernel names, Jacobian names) of a configuration: `registry` without Jacobians, `plan`
    its planned Jacobians [(name, base, input, form)] (kernels/jacobians.planned); the kernel
    names are closed under calls and in registry order (the Jacobians' own callees follow
    when they are derived: convention_jacobians.add)."""
    import fnmatch
    names = registry.names()
    jac = [n for n, *_ in plan]
    base_of = {n: b for n, b, _, _ in plan}
    direct, explicit = (set(names), set()) if not patterns else (set(), set())
    for pat in patterns:
        hit = fnmatch.filter(names, pat) + (fnmatch.filter(jac, pat) if "jacobian" in pat else [])
        if not hit:
            raise ConfigError(f"functions: {pat!r} matches no function")
        for h in hit:
            (explicit if h in base_of else direct).add(h)
    forms = {True: ("ambient", "tangent"), "tangent": ("tangent",), False: ()}[jacobians]
    wanted = explicit | {n for n, b, _, f in plan if b in direct and f in forms}
    chosen = direct | {base_of[n] for n in wanted}
    todo = list(chosen)
    while todo:
        for dep in registry[todo.pop()].called():
            if dep not in chosen:
                chosen.add(dep)
                todo.append(dep)
    return [n for n in names if n in chosen], [n for n in jac if n in wanted]
