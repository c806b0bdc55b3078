#!/usr/bin/env python3
"""Limit cycles as attractors: each scene run from two starts, the paper's small impulsive pitch
rate and a start above the limit cycle, long enough for `sloshwing analyze --high-start` to say
whether both approach one amplitude band (core/src/analysis/attractor.hpp), at several SPH
spacings. The decisive experiment of the fuelled study:

    # the 40 % internal tank at M 0.825, V_f 0.95, dx 4 and 8 cm, 50 periods, both starts,
    # as two one-thread shares on a 2-core machine (about 40 minutes each), then the table:
    for r in 0 1; do /usr/bin/python3 tests/bench/attractor_study.py --rank $r/2 --threads 1 --runs-only & done; wait
    /usr/bin/python3 tests/bench/attractor_study.py --report-only

Every run is resumable: a run that was killed, or is asked for more periods than it has, goes on
from its last restart file (written every 200 steps) instead of starting again; a finished or
stopped run is kept (--retry-stopped continues it from its last restart file). The table (OUT/attractor.md) gives, per spacing and speed index, what each
start did, the verdict of both together with the amplitude band, the periods run and the wall time
each run took; OUT/attractor_envelopes.png draws each run's peak pitch per period.

Starts: "small" is the case's own (initial_alpha_rate = 0.01 per unit tau, about 0.3 deg);
"high" is initial_alpha_rate = --high-rate (0.06: about 1.8 deg, twice the amplitude at which the
40 % tank's floor first accelerates downwards faster than gravity at dx 4 cm, 0.9 deg).
--small-rate replaces the small start's rate (0.00333: about 0.1 deg, to tell whether rest itself
is unstable where the 0.3 deg start lies near the amplitude that divides the basins); its runs
are named dx.._vf.._small<rate> and reported with the high start of the same scene.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
import history_file  # noqa: E402
import pyenv  # noqa: E402

pyenv.require("h5py", "matplotlib")

import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DEGREE = 3.141592653589793 / 180


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"))
    p.add_argument("--case", default=os.path.join(ROOT, "cases", "isogai_fuel_internal_40.toml"))
    p.add_argument("--out", default=os.path.join(ROOT, "output", "attractor"))
    p.add_argument("--mach", type=float, default=0.825)
    p.add_argument("--speeds", default="0.95", help="speed indices, comma-separated")
    p.add_argument("--spacings", default="0.04,0.08", help="SPH dx [m], comma-separated")
    p.add_argument("--periods", type=int, default=50)
    p.add_argument("--steps-per-period", type=int, default=40, help="coupled steps per period (the fuelled cases' 40)")
    p.add_argument("--high-rate", type=float, default=0.06, help="initial_alpha_rate of the high start")
    p.add_argument("--small-rate", type=float, default=None,
                   help="initial_alpha_rate of the small start (default: the case's own, 0.01); another value "
                        "names the runs ..._small<rate>, so that they sit beside the case's own")
    p.add_argument("--set", action="append", default=[], dest="sets", help="extra override for every run")
    p.add_argument("--rank", default="0/1", help="R/N: run every N-th run from the R-th (shares without MPI)")
    p.add_argument("--threads", type=int, default=0, help="OMP_NUM_THREADS of each run (0: the machine's)")
    p.add_argument("--retry-stopped", action="store_true",
                   help="continue runs that stopped (a diverged flow, a pitch limit) from their last restart file, "
                        "after a change that may let them pass")
    p.add_argument("--runs-only", action="store_true")
    p.add_argument("--report-only", action="store_true")
    return p.parse_args()


# The settings every run takes besides the case's: the speed levers whose effect on the answer was
# measured (docs/speed.md), and a pitch limit above the cycles.
COMMON_SETS = ["fuel.fuel_sph.courant=0.45", "coupling.iqn_reuse_steps=2", "structure.limit_alpha_deg=25",
               "simulation.vtk_every=40", "simulation.restart_every=200"]


def runs_of(a):
    runs = []
    for dx in [float(v) for v in a.spacings.split(",")]:
        for vf in [float(v) for v in a.speeds.split(",")]:
            for start in ("small", "high"):
                sets = [f"reference.mach={a.mach}", f"structure.speed_index={vf}", f"fuel.fuel_sph.dx={dx}",
                        f"simulation.periods={a.periods}", f"simulation.steps_per_period={a.steps_per_period}"
                        ] + COMMON_SETS + a.sets
                label = start
                if start == "high":
                    sets.append(f"structure.initial_alpha_rate={a.high_rate}")
                elif a.small_rate is not None:
                    sets.append(f"structure.initial_alpha_rate={a.small_rate}")
                    label = f"small{a.small_rate:g}"
                name = f"dx{dx:g}_vf{vf:g}_{label}"
                runs.append({"name": name, "dx": dx, "vf": vf, "start": start, "label": label, "sets": sets})
    return runs


def short_record_state(directory):
    """Of a record short of its periods and not stopped: "running" while a run writes it, else
    "interrupted" (it resumes from its last restart file when run again)."""
    return "running" if history_file.run_is_writing(os.path.join(directory, "history.h5")) else "interrupted"


def history_state(directory):
    """(completed steps, stop record or None) of a run's history.h5; (-1, None) when there is none."""
    path = os.path.join(directory, "history.h5")
    if not os.path.exists(path):
        return -1, None
    try:
        with h5py.File(path, "r") as f:
            h = f["history"]
            steps = int(h["step"][-1]) if "step" in h and len(h["step"]) else 0
            stop = None
            if "stopped_by" in h.attrs:
                stop = {"by": h.attrs["stopped_by"], "reason": h.attrs.get("stop_reason", "")}
            return steps, stop
    except (OSError, KeyError):
        return -1, None


def last_restart(directory):
    folder = os.path.join(directory, "restart")
    if not os.path.isdir(folder):
        return None
    files = sorted(f for f in os.listdir(folder) if re.fullmatch(r"restart_\d+\.h5", f))
    return os.path.join(folder, files[-1]) if files else None


def execute(a, run, env):
    directory = os.path.join(a.out, run["name"])
    wanted = a.periods * a.steps_per_period
    steps, stop = history_state(directory)
    if steps >= wanted or (stop and not a.retry_stopped):
        return
    command = [a.sloshwing, "run", a.case, "-q", "--no-progress", "--out", directory]
    restart = last_restart(directory) if steps > 0 else None
    if restart:
        command += ["--restart", restart]
    for s in run["sets"]:
        command += ["--set", s]
    os.makedirs(directory, exist_ok=True)
    print(f"{run['name']}: {'from ' + os.path.basename(restart) if restart else 'from the start'} to {wanted} steps",
          flush=True)
    start = time.monotonic()
    with open(os.path.join(directory, "console.log"), "a") as log:
        code = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT, env=env).returncode
    wall = time.monotonic() - start
    cost_file = os.path.join(directory, "wall.json")
    cost = json.load(open(cost_file)) if os.path.exists(cost_file) else {"wall_seconds": 0.0, "invocations": 0}
    cost["wall_seconds"] += wall
    cost["invocations"] += 1
    cost["threads"] = env.get("OMP_NUM_THREADS", "all")
    json.dump(cost, open(cost_file, "w"))
    print(f"{run['name']}: exit {code} after {wall / 60:.1f} min", flush=True)


def analyze(a, small, high):
    """The verdict lines of `sloshwing analyze SMALL --high-start HIGH` for structure/alpha (HIGH
    None: the small start alone), judged over their first a.until periods when a has that
    (`analyze --until`)."""
    command = [a.sloshwing, "analyze", os.path.join(small, "history.h5"), "-Q", "structure/alpha"]
    if high:
        command += ["--high-start", os.path.join(high, "history.h5")]
    if getattr(a, "until", None):
        command += ["--until", f"{a.until:g}"]
    r = subprocess.run(command, capture_output=True, text=True)
    if r.returncode != 0:
        return {"error": (r.stdout + r.stderr).strip().splitlines()[-1]}
    text = r.stdout
    rows = re.findall(r"^structure/alpha\s+(\S+)\s+(from below|from above|-)\s+(\S+)\s+(\S+)\s+\S+\s+\S+\s+(\S+)",
                      text, re.M)
    verdict = re.search(r"structure/alpha from both starts: ([\w-]+)(?:, amplitude band (\S+) to ([^,\s]+))?"
                        r"(?:, a second cycle at (\S+))?", text)
    decide = re.search(r"to decide: (.*)", text)
    out = {"text": text}
    if rows:
        # Each start's block of the text (the high start's follows "with the high start"), for
        # where its record began to hold still.
        blocks = text.split("with the high start", 1)
        for label, row, block in zip(("small", "high"), rows[:2], blocks):
            held = re.search(r"structure/alpha: holds still from t = \S+ s \(period (\S+)\)", block)
            out[label] = {"kind": row[0] + ("" if row[1] == "-" else " " + row[1]), "growth": float(row[3]),
                          "amplitude": float(row[4]), "held_from": float(held.group(1)) if held else None}
    if verdict:
        out["verdict"] = verdict.group(1)
        if verdict.group(2):
            out["band"] = (float(verdict.group(2)), float(verdict.group(3)))
        if verdict.group(4):
            out["second"] = float(verdict.group(4))
    out["to_decide"] = decide.group(1) if decide else ""
    return out


def period_peaks(directory, steps_per_period):
    """Per whole period, the peak of |alpha| [deg]."""
    with h5py.File(os.path.join(directory, "history.h5"), "r") as f:
        alpha = f["history/scalars/structure/alpha"][:]
    whole = (len(alpha) - 1) // steps_per_period
    return [max(abs(v) for v in alpha[1 + k * steps_per_period:1 + (k + 1) * steps_per_period]) / DEGREE
            for k in range(whole)]


def last_peaks(directory, steps_per_period, periods=10):
    """The smallest and largest of the per-period peaks of |alpha| [deg] over the last `periods`
    whole periods of a run: the band its amplitude held at the end."""
    peaks = period_peaks(directory, steps_per_period)[-periods:]
    return (min(peaks), max(peaks)) if peaks else (float("nan"), float("nan"))


def plot_envelopes(a, runs, file):
    """Each run's peak |alpha| per period, one panel per speed index: the small start solid, the
    high start dashed, one colour per spacing (the same in every panel), so that the spacings of
    one scene lie side by side."""
    drawn = []
    for small, high in zip(runs[0::2], runs[1::2]):
        for run, style in ((small, "-"), (high, "--")):
            d = os.path.join(a.out, run["name"])
            if history_state(d)[0] >= a.steps_per_period:
                drawn.append((run, style, period_peaks(d, a.steps_per_period)))
    speeds = sorted({run["vf"] for run, _, _ in drawn})
    spacings = sorted({run["dx"] for run, _, _ in drawn}, reverse=True)
    if not speeds:
        return
    columns = min(3, len(speeds))
    rows = (len(speeds) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(3.6 * columns, 2.8 * rows), squeeze=False)
    colour = {dx: "C%d" % (n % 10) for n, dx in enumerate(spacings)}
    for ax, vf in zip(axes.flat, speeds):
        for run, style, peaks in drawn:
            if run["vf"] == vf:
                ax.plot(range(1, len(peaks) + 1), peaks, style, color=colour[run["dx"]], lw=1)
        ax.set_yscale("log")
        # Plain numbers; the minor ticks labelled only where a panel spans less than a decade (it
        # has no major tick to read then), since over several decades their labels overlap.
        low, high = ax.get_ylim()
        ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.yaxis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%g") if high < 10 * low
                                     else matplotlib.ticker.NullFormatter())
        ax.set_title(f"V_f {vf:g}", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.tick_params(labelsize=7)
    for ax in axes.flat[len(speeds):]:
        ax.set_visible(False)
    for ax in axes[:, 0]:
        ax.set_ylabel("peak |alpha| [deg]", fontsize=8)
    for ax in axes[-1, :]:
        ax.set_xlabel("period (T_alpha)", fontsize=8)
    handles = [plt.Line2D([], [], color=colour[dx], label=f"dx {dx * 100:g} cm") for dx in spacings]
    handles += [plt.Line2D([], [], color="k", ls="-", label="small start"),
                plt.Line2D([], [], color="k", ls="--", label="high start")]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    fig.suptitle(f"40 % internal tank, M {a.mach:g}: peak pitch per period, both starts", fontsize=10)
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    fig.savefig(file, dpi=90)
    plt.close(fig)


def report(a):
    lines = ["| dx [cm] | V_f | small start | high start | both starts | band [deg] | last 10 periods' peaks "
             "small / high [deg] | growth small / high [1/s] | periods | wall [min] small / high |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    notes = []
    runs = runs_of(a)
    for small, high in zip(runs[0::2], runs[1::2]):
        ds, dh = os.path.join(a.out, small["name"]), os.path.join(a.out, high["name"])
        steps = [history_state(d)[0] for d in (ds, dh)]
        if steps[0] < 1:
            continue
        # A high start that has not run, or has run fewer than 20 periods so far: the small
        # start's row alone (a record that short is not yet one to classify with it).
        short_high = None
        if steps[1] < 20 * a.steps_per_period and not history_state(dh)[1]:
            if steps[1] > 0:
                short_high = "%.1f periods so far (%s)" % (steps[1] / a.steps_per_period,
                                                          short_record_state(dh))
            dh = None
        walls = []
        for d in (ds, dh):
            if d is None:
                walls.append(float("nan"))
                continue
            f = os.path.join(d, "wall.json")
            walls.append(json.load(open(f))["wall_seconds"] / 60 if os.path.exists(f) else float("nan"))
        v = analyze(a, ds, dh)
        if "error" in v or "small" not in v:
            notes.append(f"- dx {small['dx']}, V_f {small['vf']}: {v.get('error', 'no verdict')}")
            continue
        band = "%.2f-%.2f" % (v["band"][0] / DEGREE, v["band"][1] / DEGREE) if "band" in v else ""
        if "second" in v:
            band += " and %.2f" % (v["second"] / DEGREE)
        wanted = a.periods * a.steps_per_period

        def record_length(directory, n):
            if directory is None or n <= 0:
                return "-"
            if n >= wanted or history_state(directory)[1]:
                return "%.1f" % (n / a.steps_per_period)
            return "%.1f (%s)" % (n / a.steps_per_period, short_record_state(directory))

        periods = " / ".join(record_length(d, n) for d, n in zip((ds, dh), steps))
        peaks = " / ".join("%.2f-%.2f" % last_peaks(d, a.steps_per_period) if d else "-" for d in (ds, dh))
        v.setdefault("high", {"kind": short_high or "not run", "amplitude": float("nan"), "growth": float("nan")})
        def start(label):
            r = v[label]
            if math.isnan(r["amplitude"]):  # not run, or too short to classify yet
                return r["kind"]
            held = f", still from period {r['held_from']:.0f}" if r.get("held_from") else ""
            return f"{r['kind']}, {r['amplitude'] / DEGREE:.2f} deg{held}"

        growth = " / ".join("-" if math.isnan(v[k]["growth"]) else "%.3g" % v[k]["growth"] for k in ("small", "high"))
        wall = " / ".join("-" if math.isnan(w) else "%.1f" % w for w in walls)
        both = v.get("verdict", "-" if dh is None else "?")
        lines.append(f"| {small['dx'] * 100:g} | {small['vf']:g} | {start('small')} | {start('high')} | {both} | "
                     f"{band} | {peaks} | {growth} | {periods} | {wall} |")
        if v["to_decide"]:
            notes.append(f"- dx {small['dx'] * 100:g} cm, V_f {small['vf']:g}: to decide: {v['to_decide']}")
    text = "\n".join(lines + [""] + notes) + "\n"
    with open(os.path.join(a.out, "attractor.md"), "w") as f:
        f.write(text)
    plot_envelopes(a, runs, os.path.join(a.out, "attractor_envelopes.png"))
    print(text)


def main():
    a = parse_args()
    rank, size = (int(v) for v in a.rank.split("/"))
    env = dict(os.environ)
    if a.threads > 0:
        env["OMP_NUM_THREADS"] = str(a.threads)
    if not a.report_only:
        for i, run in enumerate(runs_of(a)):
            if i % size == rank:
                execute(a, run, env)
    if not a.runs_only:
        report(a)


if __name__ == "__main__":
    main()
