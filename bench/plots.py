"""PNG plots of the measured data (matplotlib, Agg backend)."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter  # noqa: E402

TICKS = (0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0)

STYLE = {  # impl: (color, linestyle, marker)
    "C f64": ("tab:blue", "-", "o"), "NumPy f64": ("tab:cyan", "--", "s"), "CasADi": ("tab:purple", ":", "^"),
    "scipy": ("tab:orange", "-", "D"), "Eigen f64": ("tab:green", "-", "v"),
    "textbook C f64": ("tab:gray", "-.", "x"),
    "C f32": ("tab:blue", "-", "o"), "NumPy f32": ("tab:cyan", "--", "s"), "Eigen f32": ("tab:green", "-", "v"),
}
F64 = ("C f64", "NumPy f64", "CasADi", "scipy", "Eigen f64", "textbook C f64")
F32 = ("C f32", "NumPy f32", "Eigen f32")
X0 = 1e-17          # where an exact 0 / pi / lock is drawn
Y_FLOOR, Y_CEIL = 1e-2, 1e17
XLABEL = {"tiny": "|phi| (rad)", "near_pi": "pi - |phi| (rad)", "lock": "distance of the middle angle to gimbal lock (rad)"}
ZERO_TICK = {"tiny": "0", "near_pi": "at pi", "lock": "at lock"}
TITLE = {"tiny": "near 0", "near_pi": "near pi", "lock": "near gimbal lock"}


def _panel(ax, curves, impls, set_name, unit):
    for impl in impls:
        if impl not in curves:
            continue
        xs = [X0 if x <= 0 else x for x, _ in curves[impl]]
        ys = [Y_CEIL if not math.isfinite(y) else min(max(y, Y_FLOOR), Y_CEIL) for _, y in curves[impl]]
        color, ls, marker = STYLE[impl]
        ax.plot(xs, ys, color=color, linestyle=ls, marker=marker, markersize=4, linewidth=1.3,
                label=impl, alpha=0.85)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(Y_FLOOR / 2, None)
    ticks = [X0] + [10.0 ** e for e in range(-15, 0, 2)]
    ax.set_xticks(ticks)
    ax.set_xticklabels([ZERO_TICK[set_name]] + [f"1e{e}" for e in range(-15, 0, 2)], fontsize=8)
    ax.set_xlabel(XLABEL[set_name], fontsize=9)
    ax.set_ylabel(f"max error ({unit})", fontsize=9)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7, loc="best")


def error_figure(path, name, curves_by_set, sets):
    """2 rows (float64 / float32 implementations) x one column per edge set."""
    fig, axes = plt.subplots(2, len(sets), figsize=(5.6 * len(sets), 8.0), squeeze=False)
    for j, s in enumerate(sets):
        curves = curves_by_set.get(s, {})
        _panel(axes[0][j], curves, F64, s, "eps = 2^-52")
        axes[0][j].set_title(f"{name}, {TITLE[s]}: double", fontsize=10)
        _panel(axes[1][j], curves, F32, s, "eps = 2^-23")
        axes[1][j].set_title(f"{name}, {TITLE[s]}: float", fontsize=10)
    fig.text(0.01, 0.005, f"max over axes / outer angles per x; exact 0 drawn at the left tick, errors below "
                          f"{Y_FLOOR} eps at {Y_FLOOR}, NaN at the top", fontsize=7)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def euler_figure(path, names, curves):
    fig, axes = plt.subplots(2, len(names), figsize=(5.6 * len(names), 8.0), squeeze=False)
    for j, name in enumerate(names):
        c = curves.get(name, {}).get("lock", {})
        _panel(axes[0][j], c, F64, "lock", "eps = 2^-52")
        axes[0][j].set_title(f"{name} near lock: double (recomposed rotation)", fontsize=10)
        _panel(axes[1][j], c, F32, "lock", "eps = 2^-23")
        axes[1][j].set_title(f"{name} near lock: float (recomposed rotation)", fontsize=10)
    fig.text(0.01, 0.005, f"both lock points (alpha2 = +-pi/2), max over outer angles; errors below {Y_FLOOR} eps "
                          f"drawn at {Y_FLOOR}", fontsize=7)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def ratio_figure(path, labels, series, title, xlabel, goals, columns=1):
    """Dot plot of ratios on a log axis, one row per label, one marker per series
    (series = {name: [ratio or None]}), goals = {label: ratio} as dashed lines,
    labels split over `columns` panels."""
    per = -(-len(labels) // columns)
    fig, axes = plt.subplots(1, columns, figsize=(6.0 * columns if columns > 1 else 8.0, 0.2 * per + 1.6),
                             squeeze=False)
    marks = [("tab:blue", "o"), ("tab:orange", "s"), ("tab:green", "^"), ("tab:red", "D")]
    vals = [v for vs in series.values() for v in vs if v]
    lo, hi = min(vals + list(goals.values())) / 1.3, max(vals + list(goals.values())) * 1.3
    for c in range(columns):
        ax = axes[0][c]
        idx = range(c * per, min(len(labels), (c + 1) * per))
        for i, (sname, vs) in enumerate(series.items()):
            color, m = marks[i % 4]
            pts = [(vs[j], j - c * per) for j in idx if vs[j]]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], color=color, marker=m, s=22, label=sname, zorder=3)
        for (glabel, g), ls in zip(goals.items(), ("--", ":", "-.")):
            ax.axvline(g, color="k", linestyle=ls, linewidth=1, label=glabel)
        ax.set_xscale("log")
        ax.set_xlim(lo, hi)
        ax.xaxis.set_major_locator(FixedLocator([t for t in TICKS if lo <= t <= hi]))
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_yticks(range(len(idx)))
        ax.set_yticklabels([labels[j] for j in idx], fontsize=7)
        ax.set_ylim(len(idx) - 0.5, -0.5)
        ax.grid(True, which="both", alpha=0.3)
        ax.set_xlabel(xlabel, fontsize=9)
    handles, names = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, names, fontsize=7, loc="upper center", ncol=len(names), bbox_to_anchor=(0.5, 0.975))
    fig.suptitle(title, fontsize=10, y=0.995)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(path, dpi=100)
    plt.close(fig)
