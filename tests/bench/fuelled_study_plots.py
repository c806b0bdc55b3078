"""The fuelled flutter study's figures (OUT/figures/*.png), drawn from what
tests/bench/fuelled_study.py has read from its runs: the rows of the boundary searches' CSVs and
the paths of the histories to show. Nothing here knows how OUT is laid out, so the figures can be
changed without touching how the study runs or finds its results.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
import pyenv  # noqa: E402
import history_file  # noqa: E402

pyenv.require("h5py", "matplotlib")

import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def history(path):
    """Time, pitch angle and rate (the motion's theta and omega) and reference period of a run."""
    with h5py.File(path, "r") as f:
        t = history_file.series(f, "t")
        theta, omega = history_file.series(f, "theta"), history_file.series(f, "omega")
        period = float(f.attrs.get("reference_period", float("nan")))
    return t, theta, omega, period


def label_axes(ax, xlabel, ylabel, title):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(title)


def save(fig, figures, name):
    os.makedirs(figures, exist_ok=True)
    path = os.path.join(figures, name)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def plot_boundaries(boundaries, top, figures):
    """Onset against Mach for each tank, the band of limit cycles above it as a bar, and an arrow
    at the top of the interval where no run in it grew (the boundary lies higher). `boundaries`
    maps a search's label to the rows of its boundary.csv; `top` is the highest speed searched."""
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    styles = {"frozen": ("k", "s", "frozen fuel (= unfuelled, fixed totals)"), "internal_40": ("C0", "o", "internal 40 %"),
              "internal_67": ("C1", "^", "internal 67 %"), "external_30": ("C2", "v", "external 30 %")}
    for k, (label, (color, marker, name)) in enumerate(styles.items()):
        rows = sorted(boundaries.get(label, []), key=lambda r: float(r["mach"]))
        found = [r for r in rows if r["found"] == "1"]
        shift = 0.002 * (k - 1.5)  # side by side where the markers would overlap
        if found:
            ax.plot([float(r["mach"]) + shift for r in found], [float(r["speed_index"]) for r in found],
                    marker=marker, color=color, label=name + ": onset")
        for r in found:
            end = float(r["band_end"]) if r["band_end"] else top
            if end > float(r["speed_index"]):
                ax.plot([float(r["mach"]) + shift] * 2, [float(r["speed_index"]), end], color=color, lw=6,
                        alpha=0.3, solid_capstyle="butt", label=name + ": limit cycles")
        for r in rows:
            if r["found"] != "1" and "no crossing" in r["problem"]:
                ax.annotate("", xy=(float(r["mach"]) + shift, top + 0.08), xytext=(float(r["mach"]) + shift, top),
                            arrowprops=dict(arrowstyle="->", color=color))
                ax.plot(float(r["mach"]) + shift, top, marker=marker, color=color, mfc="none",
                        label=name + ": decaying up to V_f %g" % top)
    ax.set_ylim(top=max(ax.get_ylim()[1], top + 0.12))  # room for the arrows
    label_axes(ax, "Mach number", "speed index V_f", "flutter boundaries by time marching")
    return save(fig, figures, "boundaries.png")


def plot_lco_amplitude(runs, mach, figures):
    """The paper's Fig. 24: the amplitude each bounded run (limit cycle or neutral) holds at the end
    of its record, against the speed index; growing runs as open markers at the amplitude where
    their record ends, and stopped runs (limit_alpha_deg, a diverged flow) as crosses where they
    stopped: neither is a limit cycle. `runs` maps a search's label to the rows of its runs.csv."""
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, color in (("internal_40", "C0"), ("internal_67", "C1")):
        rows = [r for r in runs.get(label, []) if abs(float(r["mach"]) - mach) < 1e-9]
        name = label.replace("_", " ") + " %"
        bounded = sorted((float(r["speed_index"]), float(r["amplitude"])) for r in rows
                         if r["response"] in ("limit-cycle", "neutral"))
        growing = sorted((float(r["speed_index"]), float(r["amplitude"])) for r in rows if r["response"] == "growing")
        stopped = sorted((float(r["speed_index"]), float(r["amplitude"])) for r in rows if r["response"] == "stopped")
        if bounded:
            ax.plot(*zip(*bounded), "o-", color=color, label=name + ": bounded (LCO or neutral)")
        if growing:
            ax.plot(*zip(*growing), "o", mfc="none", color=color, label=name + ": growing (end of record)")
        if stopped:
            ax.plot(*zip(*stopped), "x", color=color, label=name + ": stopped (where it stopped)")
    ax.set_yscale("log")
    label_axes(ax, "speed index V_f", "amplitude of alpha [rad]",
               "amplitude against speed index, M %g (the paper's Fig. 24)" % mach)
    return save(fig, figures, "lco_amplitude.png")


def plot_growth(runs, mach, figures):
    """Growth rate of the pitch response against the speed index at `mach`: where it crosses
    zero is the onset; how flat it stays above is how soft the crossing is."""
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    styles = {"frozen": ("k", "s"), "internal_40": ("C0", "o"), "internal_67": ("C1", "^"),
              "external_30": ("C2", "v"), "pendulum_40": ("C3", "x"), "internal_40_dx2": ("C4", "+")}
    for label, (color, marker) in styles.items():
        rows = sorted((float(r["speed_index"]), float(r["growth_rate"])) for r in runs.get(label, [])
                      if abs(float(r["mach"]) - mach) < 1e-9 and r["growth_rate"] not in ("", "nan"))
        if rows:
            ax.plot(*zip(*rows), marker=marker, color=color, lw=0.8, label=label.replace("_", " "))
    ax.axhline(0, color="0.5", lw=0.8)
    label_axes(ax, "speed index V_f", "growth rate of alpha's rms [1/s]", "growth rate against speed index, M %g" % mach)
    return save(fig, figures, "growth_rates.png")


def plot_phase(paths, speeds, figures):
    """The paper's Fig. 20: a column for each fill, a row for each speed index. `paths` maps a
    configuration to its histories, one for each of `speeds` (None where it did not run)."""
    fig, axes = plt.subplots(len(speeds), len(paths), figsize=(7, 9), squeeze=False)
    for j, (name, column) in enumerate(paths.items()):
        for i, (v, path) in enumerate(zip(speeds, column)):
            ax = axes[i][j]
            if path:
                t, theta, omega, period = history(path)
                keep = t > 0.25 * t[-1]
                omega_alpha = 2 * math.pi / period
                ax.plot(theta[keep], omega[keep] / omega_alpha, lw=0.5)
            ax.set_title("%s, V_f %g" % (name.replace("_", " ") + " %", v), fontsize=8)
            ax.tick_params(labelsize=7)
            ax.set_xlabel("alpha [rad]", fontsize=7)
            ax.set_ylabel("d alpha / d tau", fontsize=7)
    return save(fig, figures, "phase_plots.png")


def plot_beating(chosen, path, figures):
    """The external tank's pitch against time: `chosen` is the row of its runs.csv to show and
    `path` that run's history, or both None for empty axes."""
    fig, ax = plt.subplots(figsize=(7, 3))
    if chosen:
        t, theta, _, period = history(path)
        ax.plot(t / period, theta, lw=0.6)
        ax.set_title("external 30 %%, M %s, V_f %s: %s %s" % (chosen["mach"], chosen["speed_index"], chosen["response"],
                                                           chosen["shape"]), fontsize=9)
    ax.set_xlabel("T / T_alpha")
    ax.set_ylabel("alpha [rad]")
    ax.grid(alpha=0.3)
    return save(fig, figures, "external_beating.png")
