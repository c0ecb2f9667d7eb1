"""docs/benchmarks.md (and the PNGs) from the measured data; no number in the
report is typed by hand."""
import math
from pathlib import Path

from . import accuracy, plots

OURS_F64 = ("C f64", "NumPy f64", "CasADi")
OURS_F32 = ("C f32", "NumPy f32")
FEW_EPS = 4.0
PLOT_ROTVEC = ("rotvec_to_dcm", "quat_to_rotvec", "dcm_to_rotvec")
PLOT_EULER = ("dcm_to_euler_zyx", "quat_to_euler_zyx")


# ---------------------------------------------------------------- formatting
def f_ns(x):
    return "-" if x is None else f"{x:.2f}" if x < 100 else f"{x:.0f}"


def f_ratio(x):
    return "-" if x is None else f"{x:.2f}x"


def f_ir(x):
    return "-" if x is None else f"{x:.0f}"


def f_bcm(x):
    return "-" if x is None else f"{max(x, 0.0):.2f}"


def f_eps(x):
    if x is None:
        return "-"
    if not math.isfinite(x):
        return "NaN"
    return f"{x:.2f}" if x < 100 else f"{x:.2g}"


def f_us(s):
    return f"{s * 1e6:.1f}" if s * 1e6 < 100 else f"{s * 1e6:.0f}"


def f_ms(s):
    return f"{s * 1e3:.2f}"


def f_input(vals):
    return "; ".join("[" + ", ".join(repr(float(v)) for v in a) + "]" if len(a) > 1 else repr(float(a[0]))
                     for a in vals)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |" for r in rows]
    return "\n".join(out)


# ---------------------------------------------------------------- goals
def c_goal(c):
    """{prec: (met list, missed list)} of ours/Eigen median ratios."""
    out = {}
    for prec in ("f64", "f32"):
        rows = [r for r in c["rows"] if r["prec"] == prec and "eigen" in r["ratio"]]
        met = [(r["name"], r["ratio"]["eigen"], r["ratio_iqr"]["eigen"]) for r in rows if r["ratio"]["eigen"] <= 1.0]
        miss = sorted(((r["name"], r["ratio"]["eigen"], r["ratio_iqr"]["eigen"]) for r in rows
                       if r["ratio"]["eigen"] > 1.0), key=lambda t: -t[1])
        out[prec] = (met, miss)
    return out


def accuracy_comparisons(acc, worse=False):
    """[(conversion, edge set, our target, ours max, bound, bound's source)] where a
    competitor exists: f64 targets vs min(scipy, transforms3d, Eigen f64) (worse: max),
    f32 targets vs Eigen f32."""
    out = []
    for name, sets in acc["table"].items():
        for s, impls in sets.items():
            for targets, comps in ((OURS_F64, ("scipy", "transforms3d", "Eigen f64")), (OURS_F32, ("Eigen f32",))):
                have = [(impls[c]["max"], c) for c in comps if c in impls]
                if not have:
                    continue
                bound, src = max(have) if worse else min(have)
                for t in targets:
                    if t in impls:
                        out.append((name, s, t, impls[t]["max"], bound, src))
    return out


def _goal_line(ok, text):
    return f"- **{'met' if ok else 'missed'}** - {text}"


def goals_section(res):
    lines = ["## Goals", "",
             "Targets set in the project issue; each line says met or missed and by how much, from the "
             "numbers below.", ""]
    c = res.get("c")
    if c:
        for prec, (met, miss) in c_goal(c).items():
            n = len(met) + len(miss)
            worst = f"; worst {miss[0][0]} at {miss[0][1]:.3f}x (+{(miss[0][1] - 1) * 100:.1f} %)" if miss else ""
            text = (f"C {prec} <= 1.0x Eigen's time on every function both have: {len(met)} of {n} at or "
                    f"below 1.0x, {len(miss)} above{worst}.")
            if miss:
                text += (" Above 1.0x (median, [interquartile range] of the per-round ratios): "
                         + ", ".join(f"{nm} {r:.3f}x [{iq[0]:.3f}, {iq[1]:.3f}]" for nm, r, iq in miss) + ".")
            lines.append(_goal_line(not miss, text))
    py = res.get("python")
    if py:
        rows = py["rows"]
        slow_b = [(r["case"], 1 / r["batch"]["ratio"]) for r in rows if r["batch"]["ratio"] > 0.5]
        text = (f"Python batched (100000) >= 2x scipy's throughput: {len(rows) - len(slow_b)} of {len(rows)} "
                f"conversions reach 2x.")
        if slow_b:
            text += " Below 2x: " + ", ".join(f"{c} {t:.2f}x" for c, t in sorted(slow_b, key=lambda t: t[1])) + "."
        lines.append(_goal_line(not slow_b, text))
        slow_s = [(r["case"], r["single"]["ratio"]) for r in rows if r["single"]["ratio"] >= 1.0]
        text = (f"Python single rotation faster than scipy: {len(rows) - len(slow_s)} of {len(rows)} faster "
                f"(median time ratio ours/scipy {_median([r['single']['ratio'] for r in rows]):.2f}x).")
        if slow_s:
            text += " Not faster: " + ", ".join(f"{c} {t:.2f}x" for c, t in slow_s) + "."
        lines.append(_goal_line(not slow_s, text))
    acc = res.get("accuracy")
    if acc:
        comps = accuracy_comparisons(acc)
        miss = sorted([c for c in comps if c[3] > c[4]], key=lambda c: -(c[3] - c[4]))
        big = [m for m in miss if m[3] > 2 * m[4] and m[3] - m[4] > 1.0]
        worse = accuracy_comparisons(acc, worse=True)
        miss_w = [c for c in worse if c[3] > c[4]]
        text = (f"Accuracy at or below the best of scipy, transforms3d and Eigen on every edge set: "
                f"{len(comps) - len(miss)} of {len(comps)} (conversion, edge set, target) comparisons at or below "
                f"the best of scipy's, transforms3d's and Eigen's max error (float targets: Eigen float), {len(miss)} above; {len(big)} of these by "
                f"more than 1 eps and more than 2x. Against the worst of scipy / transforms3d / Eigen: {len(worse) - len(miss_w)} "
                f"of {len(worse)} at or below.")
        if miss:
            text += (f" Largest excess: {miss[0][0]} ({miss[0][1]}, {miss[0][2]}) {f_eps(miss[0][3])} eps vs "
                     f"{miss[0][5]} {f_eps(miss[0][4])} eps (list in the accuracy section).")
        lines.append(_goal_line(not miss, text))
        ours_all = [(name, s, t, v["max"]) for name, sets in acc["table"].items() for s, impls in sets.items()
                    for t, v in impls.items() if t in accuracy.OURS]
        over = sorted([o for o in ours_all if o[3] > FEW_EPS], key=lambda o: -o[3])
        text = (f"A few eps everywhere (max <= {FEW_EPS:g} eps of the precision, every conversion, edge set and "
                f"target): {len(ours_all) - len(over)} of {len(ours_all)} within.")
        if over:
            text += " Above: " + ", ".join(f"{n} {s} {t} {f_eps(v)}" for n, s, t, v in over[:12])
            text += (" ..." if len(over) > 12 else "") + "."
        lines.append(_goal_line(not over, text))
    return "\n".join(lines)


def _median(xs):
    xs = sorted(xs)
    return xs[len(xs) // 2] if len(xs) % 2 else (xs[len(xs) // 2 - 1] + xs[len(xs) // 2]) / 2


# ---------------------------------------------------------------- sections
def machine_section(res):
    m = res["meta"]["machine"]
    mods = ", ".join(f"{k} {v}" for k, v in m["modules"].items())
    gen = ("generated/ has uncommitted changes" if m["generated_uncommitted"]
           else "generated/ as committed" if m["generated_uncommitted"] is not None else "git state unknown")
    return "\n".join([
        "## Machine and software", "",
        f"- CPU: {m['cpu']}, {m['nproc']} logical CPUs (`nproc`); {m['os']}",
        f"- C compiler: {m['cc']}; C++: {m['cxx']}; Eigen {m['eigen']}; {m['valgrind']}",
        f"- Python {m['python']}; {mods}; OPENBLAS_CORETYPE={m['openblas_coretype']} "
        "(irrelevant for these element-wise operations)",
        f"- Source: git {m['git_head']}, {gen}",
        f"- Run: `{res['meta']['command']}`, {res['meta']['runtime_s']:.0f} s in total ("
        + ", ".join(f"{k} {v:.0f} s" for k, v in res["meta"]["section_times"].items()) + ")",
        "- The machine may be shared with other work: timings use interleaved rounds and medians, and "
        "the callgrind instruction counts do not depend on load at all.",
    ])


def c_section(c, img):
    info, rows = c["info"], c["rows"]
    by = {(r["name"], r["prec"]): r for r in rows}
    names = list(dict.fromkeys(r["name"] for r in rows))
    eig = [n for n in names if "eigen" in by.get((n, "f64"), {}).get("ratio", {})]
    tb = [n for n in names if "textbook" in by.get((n, "f64"), {}).get("ratio", {})]

    def cells(n, impl):
        out = []
        for prec in ("f64", "f32"):
            r = by.get((n, prec))
            if not r or impl not in r["ns"]:
                out += ["-"] * 4
                continue
            ratio = f_ratio(r["ratio"][impl])
            out += [f"{f_ns(r['ns']['ours'])} / {f_ns(r['ns'][impl])}",
                    f"**{ratio}**" if r["ratio"][impl] > 1 else ratio,
                    f"{f_ir(r['ir'].get('ours'))} / {f_ir(r['ir'].get(impl))}",
                    f"{f_bcm(r.get('bcm', {}).get('ours'))} / {f_bcm(r.get('bcm', {}).get(impl))}"]
        return out

    hdr = ["function", "f64 ns ours / {X}", "ours/{X}", "Ir ours / {X}", "mispredicts ours / {X}",
           "f32 ns ours / {X}", "ours/{X}", "Ir ours / {X}", "mispredicts ours / {X}"]
    base = ", ".join(f"{k} {v:.2f} ns" for k, v in sorted(info["empty_ns"].items()))
    g = c_goal(c)
    lines = [
        "## C speed", "",
        f"Every generated `att_NAME_f64` / `att_NAME_f32` against the Eigen 3.4 call doing the same conversion "
        f"(`bench/c/eigen_impl.cpp`) and against a textbook C implementation of the seed's formulas "
        f"(`bench/c/textbook_body.h`: acos / asin / atan2, a zero guard only). Flags: C `{info['c_flags']}`, "
        f"C++ `{info['cxx_flags']}`, no LTO, no `-march`; the loop (generated `cases.c`) and the callee are in "
        f"different translation units. Inputs: {info['pool']} precomputed valid inputs per kind (unit "
        f"quaternions, their DCMs, rotation vectors with |phi| < pi, angles), one pass of {info['pool']} calls "
        f"per round, {info['rounds']} interleaved rounds (the order of ours / Eigen / textbook rotates every "
        f"round). ns = median over rounds of ns per call (includes the call; an empty function of the same "
        f"signature costs {base}); ours/X = median over rounds of the per-round ratio (< 1: ours faster). "
        f"Ir = instructions per call from callgrind ({info['count_calls']} calls between "
        f"`CALLGRIND_ZERO_STATS` and `CALLGRIND_DUMP_STATS_AT`, minus the same loop calling an empty function; "
        f"libm included), independent of machine load; mispredicts = mispredicted conditional branches per call "
        f"of callgrind's branch simulator (`--branch-sim=yes`, a simple predictor model, not the real CPU's) on "
        f"the same random inputs.", "",
        f"Summary: f64 {len(g['f64'][0])} of {len(g['f64'][0]) + len(g['f64'][1])} functions at or below "
        f"Eigen's time, f32 {len(g['f32'][0])} of {len(g['f32'][0]) + len(g['f32'][1])}; median ratio "
        f"f64 {_median([by[(n, 'f64')]['ratio']['eigen'] for n in eig]):.2f}x, "
        f"f32 {_median([by[(n, 'f32')]['ratio']['eigen'] for n in eig if (n, 'f32') in by]):.2f}x. "
        "Ratios above 1 are bold. Caveat: the same 1024 inputs repeat every round, and the CPU's branch "
        "predictor can partly learn their branch pattern (the simulated predictor cannot), so the measured "
        "times understate the cost of data-dependent branches; compare the mispredict column.", "",
        f"![C time ratio ours / Eigen]({img}/c_speed.png)", "",
        "### Against Eigen", "",
        table([h.replace("{X}", "Eigen") for h in hdr], [[f"`{n}`"] + cells(n, "eigen") for n in eig]), "",
        "### Against the textbook C", "",
        table([h.replace("{X}", "textbook") for h in hdr], [[f"`{n}`"] + cells(n, "textbook") for n in tb]), "",
    ]
    others = [n for n in names if n not in eig and n not in tb]
    if others:
        lines += ["Functions without a competitor: " + ", ".join(f"`{n}`" for n in others), ""]
    return "\n".join(lines)


def python_section(py, img):
    rows = py["rows"]
    body = []
    for r in rows:
        s, b = r["single"], r["batch"]
        body.append([f"`{r['case']}`", f_us(s["ours"]), f_us(s["scipy"]),
                     f"**{f_ratio(s['ratio'])}**" if s["ratio"] >= 1 else f_ratio(s["ratio"]),
                     f_ms(b["ours"]), f_ms(b["scipy"]),
                     f"**{f_ratio(b['ratio'])}**" if b["ratio"] > 0.5 else f_ratio(b["ratio"]),
                     f"{1 / b['ratio']:.2f}x", f_ms(r["batch_f32_ours"])])
    return "\n".join([
        "## Python speed", "",
        f"Our NumPy functions (package `attitude`) against `scipy.spatial.transform.Rotation` doing the same "
        f"conversion (`from_quat(...).as_matrix()`, `from_matrix(...).as_quat()`, `as_rotvec`, `from_rotvec`, "
        f"`from_euler` / `as_euler` with upper-case = intrinsic sequences, `apply`, `*`). One rotation per call "
        f"(shape (4,), (3, 3), ...) and a batch of {py['info']['batch']}; timeit, {py['info']['repeats']} "
        f"interleaved repeats (single) of about {py['info']['target_s']} s each, medians; ratio = median of "
        f"per-repeat ours/scipy time ratios. Our functions validate their inputs (shapes, finiteness, "
        f"orthonormality of DCMs) like scipy's do. Goals: single ratio < 1 (bold if not), batch ratio <= 0.5, "
        f"i.e. >= 2x throughput (bold if not). `dcm_to_quat` is listed twice: scipy's default `from_matrix` "
        f"orthogonalises its input, `assume_valid=True` skips that.", "",
        f"![Python time ratio ours / scipy]({img}/python_speed.png)", "",
        table(["conversion", "single ours us", "scipy us", "ours/scipy", "batch ours ms", "scipy ms", "ours/scipy",
               "throughput vs scipy", "ours float32 ms"], body), "",
    ])


def casadi_section(cs):
    body, special = [], []
    for r in cs["rows"]:
        o, h = r["ours"], r["hand"]
        body.append([f"`{r['label']}`", r["hand_formula"], f"{o['n_instructions']} / {h['n_instructions']}",
                     f"{o['jac_n_instructions']} / {h['jac_n_instructions']}",
                     f"{f_us(o['call_s'])} / {f_us(h['call_s'])}", f"{f_us(o['jac_call_s'])} / {f_us(h['jac_call_s'])}",
                     f"{o['map_s'] * 1e9:.0f} / {h['map_s'] * 1e9:.0f}",
                     f"{o['jac_map_s'] * 1e9:.0f} / {h['jac_map_s'] * 1e9:.0f}"])
        for pt in o["special"]:
            so, sh = o["special"][pt], h["special"][pt]
            special.append([f"`{r['label']}`", pt, f"{so['value']} / {so['jacobian']}",
                            f"{sh['value']} / {sh['jacobian']}"])
    return "\n".join([
        "## CasADi", "",
        f"Our generated Functions (`attitude.casadi.function(NAME)`, i.e. `attitude/casadi_functions/NAME.casadi`) "
        f"against a straightforward hand-written SX expression of the same formula. Cells are ours / "
        f"hand-written. Instructions = `Function.n_instructions()` of f and of `f.jacobian()`; DM call = one "
        f"numeric call from Python (dominated by CasADi's call overhead); per evaluation = time of "
        f"`f.map({cs['info']['map_n']})` on {cs['info']['map_n']} columns divided by {cs['info']['map_n']} "
        f"(the virtual machine's cost of the graph). CasADi {cs['info']['casadi']}. The `rotvec_to_dcm (guarded)` "
        f"row times our `rotvec_to_dcm` a second time: the difference between the two 'ours' cells shows the "
        f"timing noise.", "",
        table(["function", "hand-written formula", "instructions", "Jacobian instructions", "DM call us",
               "Jacobian DM call us", "per evaluation ns", "Jacobian per evaluation ns"], body), "",
        "Value / Jacobian at the special points (ok = finite and, for the hand-written version, equal to "
        "ours; wrong = finite but different; Jacobians are compared only for rotation-vector inputs, for "
        "quaternion / DCM inputs they depend on the extension off the unit sphere / SO(3), so only "
        "finiteness is checked there):", "",
        table(["function", "point", "ours", "hand-written"], special), "",
    ])


def families(tab):
    """{family label: [conversion names]} in table order."""
    def fam(n):
        if n.startswith(("quat_to_euler", "dcm_to_euler")) or n in ("quat_to_rpy", "dcm_to_rpy", "dcm_to_att"):
            return "-> Euler angles"
        if n.startswith(("euler_", "rpy_", "att_")):
            return "Euler angles ->"
        if "rotvec" in n:
            return "rotation vector"
        if n.startswith(("axis_angle", "rodrigues")):
            return "axis-angle"
        if n == "dcm_to_quat":
            return "dcm_to_quat"
        return "quaternion algebra"
    out = {}
    for n in tab:
        out.setdefault(fam(n), []).append(n)
    return out


def accuracy_section(acc, img):
    info, tab = acc["info"], acc["table"]
    impls = [i for i in accuracy.IMPLS if any(i in v for sets in tab.values() for v in sets.values())]
    summ = []
    for s in accuracy.SETS:
        row = [s]
        for i in impls:
            vals = [(sets[s][i]["max"], n) for n, sets in tab.items() if s in sets and i in sets[s]]
            row.append(f"{f_eps(max(vals)[0])} ({max(vals)[1]})" if vals else "-")
        summ.append(row)
    st = info["settings"]
    lines = [
        "## Accuracy", "",
        f"{info['conversions']} conversions that our targets share with scipy or Eigen, on the same inputs for "
        f"every implementation. Edge sets: **tiny** (rotation angle 0 and 1e-15 .. 1e-1, {st['per_decade']} per "
        f"decade, six axes), **near_pi** (pi - 1e-1 .. pi - 1e-15, float(pi), and for quaternion / DCM inputs "
        f"exact 180-degree rotations), **lock** (Euler conversions: middle angle at and 1e-15 .. 1e-1 from both "
        f"gimbal-lock points, {st['n_outer']} random outer-angle pairs each), **random** ({st['n_random']} "
        f"random rotations / angles). Inputs per conversion and precision: "
        + ", ".join(f"{k} {v[0]}" + (f"-{v[1]}" if v[1] != v[0] else "") for k, v in info["rows"].items()) + ".", "",
        "Reference: `derive.evaluate.Interpreter` at 50 digits with the series / lock switch points moved to "
        "1e-60, so it takes the closed forms and carries no truncation error of our series; it runs on the "
        "inputs as rounded to the precision under test, with quaternions normalised and DCMs replaced by "
        "their nearest rotation (polar factor) at 50 digits. Errors in eps of the precision (2^-52, float: "
        "2^-23), computed in long double: DCMs / vectors / quaternions (up to sign) max |got - ref| / "
        "max(1, max |ref|); rotation vectors relative to |phi| (antipode allowed at pi); Euler angles as the "
        "recomposed rotation max |R(angles) - R(input)| (angles are not unique at lock, and Eigen returns "
        "other ranges); **lock_angles**: the lock inputs at least "
        f"{accuracy.ANGLE_SET_MIN} eps of the precision from lock, each angle against the reference angles "
        "(mod 2 pi, after mapping other ranges to ours), max over the three. NaN outputs count as NaN. scipy "
        "and transforms3d work in double only; textbook = `bench/c/textbook.c`.",
        "",
        "NumPy f64 and C f64 run the same formulas but not the same elementary functions: the batched NumPy "
        "code uses NumPy's own vectorised loops, whose results differ from the C library's on this machine for "
        + ", ".join(f"{100 * v:.0f} % ({k})" for k, v in info.get("numpy_vs_libm", {}).items() if v > 0)
        + " of random arguments" + (" (identical: " + ", ".join(k for k, v in info.get("numpy_vs_libm", {}).items()
                                                               if v == 0) + ")"
                                    if any(v == 0 for v in info.get("numpy_vs_libm", {}).values()) else "")
        + "; so the two can differ by an ulp per call.", "",
        "### Worst error per edge set (max over conversions, eps; conversion in brackets)", "",
        table(["edge set"] + impls, summ), "",
    ]
    fam_rows = []
    for fam, members in families(tab).items():
        for s in accuracy.SETS:
            row = [fam, s]
            for i in impls:
                vals = [tab[n][s][i]["max"] for n in members if s in tab[n] and i in tab[n][s]]
                row.append(f_eps(max(vals)) if vals else "-")
            if any(c != "-" for c in row[2:]):
                fam_rows.append(row)
    lines += ["### Worst error per family of conversions and edge set (eps)", "",
              table(["family", "edge set"] + impls, fam_rows), ""]
    comps = accuracy_comparisons(acc)
    miss = sorted([c for c in comps if c[3] > c[4]], key=lambda c: -(c[3] - c[4]))
    groups = {}
    for n, s_, t, v, b, src in miss:
        groups.setdefault((n, s_), []).append((t, v, b, src))
    order = sorted(groups.items(), key=lambda kv: -max(v - b for _, v, b, _ in kv[1]))
    rows = []
    for (n, s_), items in order[:30]:
        worst = max(items, key=lambda it: it[1] - it[2])
        bounds = sorted({f"{f_eps(b)} ({src})" for _, _, b, src in items})
        rows.append([f"`{n}`", s_, ", ".join(f"{t} {f_eps(v)}" for t, v, _, _ in items), "; ".join(bounds),
                     f"`{f_input(tab[n][s_][worst[0]]['worst_input'])}` ({worst[0]})"])
    lines += [
        "### Where ours is above the best of scipy / transforms3d / Eigen", "",
        f"{len(miss)} of {len(comps)} comparisons, in {len(groups)} (conversion, edge set) pairs (float targets "
        "against Eigen float). The 30 pairs with the largest excess, with the input that gives the largest "
        "excess:", "",
        table(["conversion", "edge set", "ours max (eps)", "bound (eps)", "worst input"], rows), "",
        "### Plots", "",
        "Error against the distance to the singular configuration, one line per implementation (double "
        "on top, float below).", "",
    ]
    for n in PLOT_ROTVEC:
        if n in acc["curves"]:
            lines += [f"![{n} error]({img}/accuracy_{n}.png)", ""]
    lines += [f"![Euler zyx error near gimbal lock]({img}/accuracy_euler_zyx_lock.png)", ""]
    lines += ["### Every conversion", "", "max / p99 in eps, per edge set.", ""]
    for s in accuracy.SETS:
        rows = [[f"`{n}`"] + [f"{f_eps(sets[s][i]['max'])} / {f_eps(sets[s][i]['p99'])}" if i in sets[s] else "-"
                              for i in impls] for n, sets in tab.items() if s in sets]
        lines += [f"<details><summary>{s} ({len(rows)} conversions)</summary>", "",
                  table(["conversion"] + impls, rows), "", "</details>", ""]
    return "\n".join(lines)


def generation_section(gen):
    rows = [[s, f"{t:.2f}"] for s, t in gen["stages"]]
    status = "up to date" if gen["returncode"] == 0 else (
        f"exit {gen['returncode']}: " + ("; ".join(gen["failed"]) if gen["failed"] else
                                         f"{len(gen['stale'])} files differ from the committed tree "
                                         "(timings are valid; the tree was being edited)"))
    return "\n".join([
        "## Generation", "",
        f"Stage times of `python -m derive --check` (parsed from its `[derive] <stage> <seconds> s` lines); "
        f"wall time {gen['wall_s']:.1f} s including interpreter start-up; check result: {status}.", "",
        table(["stage", "seconds"], rows), "",
    ])


# ---------------------------------------------------------------- plots + document
def write_plots(res, img_dir):
    img_dir.mkdir(parents=True, exist_ok=True)
    written = []
    acc = res.get("accuracy")
    if acc:
        for n in PLOT_ROTVEC:
            if n in acc["curves"]:
                p = img_dir / f"accuracy_{n}.png"
                plots.error_figure(p, n, acc["curves"][n], ["tiny", "near_pi"])
                written.append(p)
        p = img_dir / "accuracy_euler_zyx_lock.png"
        plots.euler_figure(p, [n for n in PLOT_EULER if n in acc["curves"]], acc["curves"])
        written.append(p)
    c = res.get("c")
    if c:
        by = {(r["name"], r["prec"]): r for r in c["rows"]}
        names = [n for n in dict.fromkeys(r["name"] for r in c["rows"]) if "eigen" in by[(n, "f64")]["ratio"]]
        p = img_dir / "c_speed.png"
        plots.ratio_figure(p, names, {prec: [by[(n, prec)]["ratio"]["eigen"] if (n, prec) in by else None
                                             for n in names] for prec in ("f64", "f32")},
                           "C: time ours / Eigen (median of interleaved rounds)", "ratio (< 1: ours faster)",
                           {"goal 1.0": 1.0}, columns=2)
        written.append(p)
    py = res.get("python")
    if py:
        p = img_dir / "python_speed.png"
        plots.ratio_figure(p, [r["case"] for r in py["rows"]],
                           {"single rotation": [r["single"]["ratio"] for r in py["rows"]],
                            "batch of 100000": [r["batch"]["ratio"] for r in py["rows"]]},
                           "NumPy: time ours / scipy", "ratio (< 1: ours faster)",
                           {"goal single: < 1": 1.0, "goal batch: <= 0.5": 0.5})
        written.append(p)
    return written


KINEMATICS_LINK = ("Kinematics and strapdown kernels (issue 11) against textbook C, with a 400 Hz gyro-loop step: "
                   "[kinematics-benchmarks.md](kinematics-benchmarks.md) (`python -m bench.kinematics_bench`).")
UFUNC_LINK = ("The compiled backend (issue 13: NumPy gufuncs over the generated C) against the NumPy fallback, scipy "
              "and SymForce's `sym`, with the issue's goals and which of them are met: "
              "[ufunc-benchmarks.md](ufunc-benchmarks.md) (`python -m bench.ufunc_bench`).")
JACOBIAN_LINK = ("Jacobians (issue 12) against CasADi-generated C and hand-written manif-style forms: "
                 "[jacobian-benchmarks.md](jacobian-benchmarks.md) (`python -m bench.jacobian_bench`).")


def write(res, md_path, img_dir):
    md_path = Path(md_path)
    img_rel = Path("img") if img_dir == md_path.parent / "img" else img_dir
    pngs = write_plots(res, img_dir)
    parts = [
        "# Benchmarks", "",
        "Generated by `python -m bench` (see `bench/README.md`) from the data it measured in one run; "
        "do not edit by hand. " + ("**Quick run (reduced sizes): numbers are indicative only.** "
                                   if res["meta"]["quick"] else "")
        + f"Measured {res['meta']['started']}.", "",
        KINEMATICS_LINK, JACOBIAN_LINK, "", UFUNC_LINK, "",
        machine_section(res), "",
        goals_section(res), "",
    ]
    if res.get("c"):
        parts += [c_section(res["c"], img_rel), ""]
    if res.get("python"):
        parts += [python_section(res["python"], img_rel), ""]
    if res.get("casadi"):
        parts += [casadi_section(res["casadi"]), ""]
    if res.get("accuracy"):
        parts += [accuracy_section(res["accuracy"], img_rel), ""]
    if res.get("generation"):
        parts += [generation_section(res["generation"]), ""]
    md_path.parent.mkdir(parents=True, exist_ok=True)
    md_path.write_text("\n".join(parts).rstrip() + "\n")
    return [md_path, *pngs]
