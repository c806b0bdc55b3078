#!/usr/bin/env python3
"""The onset ladder: at each SPH spacing, the speed index where a start leaves rest, bracketed by
the attractor study's records (attractor_study.py), and whether that onset has settled to within
a tolerance (2 %) between two spacings.

    /usr/bin/python3 tests/bench/onset_ladder.py --runs output/attractor_levers --out ladder.md
    /usr/bin/python3 tests/bench/onset_ladder.py --verdicts verdicts.csv      # a table of verdicts instead

Each record is a directory dx<dx>_vf<V_f>_<start> (the attractor study's names), classified by
`sloshwing analyze HISTORY -Q structure/alpha`. Its verdict follows the rule by which
`sloshwing boundary` places one run on either side of the onset (core/src/sweep/boundary_search.cpp:
`past_onset`, `usable`), each start judged alone (`boundary --high-start` judges a point by both
starts together):

- leaves rest: a run stopped before its end; a limit cycle (from below or above);
- otherwise by the sign of the growth rate: zero or above leaves rest, below is rest. A neutral
  record so placed is marked in the table;
- not decided: an undetermined record, or one without a finite growth rate.

Records shorter than --min-periods (20) are listed but not used, since a start has not yet left
its first swing by then; a run stopped before its end is used whatever its length, the stop being
its verdict.

The rule, per start and spacing, over the records sorted by V_f: the onset lies above the highest
V_f at rest below the lowest V_f that leaves rest, and at or below that lowest one. A record at rest
above one that leaves rest makes the bracket not monotone: the ladder says so rather than picking
one. With no record leaving rest the onset is "above" the highest V_f; with none at rest, "at or
below" the lowest.

Between two spacings with closed brackets [lo1, hi1] and [lo2, hi2], taken about the finer
bracket's midpoint m: the onset changed by at least max(0, max(lo) - min(hi)) / m and at most
(max(hi) - min(lo)) / m. It has settled (within the tolerance) when the most it can have changed
is within it, it has not when the least it must have changed exceeds it, and otherwise the
brackets are too wide to say, and the ladder says how narrow they must become.

Within a closed bracket whose two ends both lie on the smooth growth curve (decaying, growing or
neutral, each with a finite growth rate, the lower below zero and the upper at or above it), the
onset is also estimated where the growth rate passes zero, linearly between the two ends: the regula
falsi step by which `boundary` narrows such a bracket. An end that is a limit cycle or a stop
carries no distance to the crossing (its growth rate is not a point of the curve), and there is then
no estimate. A growth too slow for its record to resolve (`analyze` tells rates apart down to 0.1
over half the window: 0.005 /s in a 53 s record, 80 periods at V_f 0.6) may be called a limit cycle
reached from below, and gives none either: run it longer. Between two spacings that both have one,
the estimate's change, taken about the finer spacing's, is judged against the tolerance too. It
rests on the growth being linear in V_f across the brackets, which their ends' rates show only as
far as two points can: read it with the brackets' widths. Each record is judged whole unless --until
cuts it: one that grows from rest and then holds a small cycle, or swings, is judged whole by what
it does after its growth, where the onset asks how it grew from rest. --until N judges every record
over its first N periods alone (`sloshwing analyze --until`), as if each run had ended there; a
run stopped after them is not stopped in that part (docs/study/attractor.md, "Where rest is lost":
80 periods at V_f 0.6).

A verdict rests on the record as long as it is: a decided record shorter than --periods (or still
being written) is listed with its length and makes its spacing's bracket provisional. Near the onset the records
rise and fall over 150-200 periods (docs/study/attractor.md), so a 50-period "leaves rest" there
can be a swing.

--verdicts reads a CSV with the columns dx, vf, start, response and periods (response: a kind that
`sloshwing analyze` prints, for example decaying, limit-cycle, growing, stopped, neutral) and growth
[1/s] (empty where there is none), instead of classifying records, so that the rule can be applied
to verdicts from elsewhere.
"""
import argparse
import csv
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import attractor_study  # noqa: E402  (the records' names, states and `analyze` verdicts)

RECORD_NAME = re.compile(r"dx(?P<dx>[0-9.]+)_vf(?P<vf>[0-9.]+)_(?P<start>small[0-9.e-]*|high)")
REST, LEAVES, UNDECIDED = "rest", "leaves rest", "not decided"


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument("--runs", action="append", help="a folder of the attractor study's records (repeatable)")
    source.add_argument("--verdicts", help="CSV of verdicts (dx, vf, start, response, periods, growth) instead of records")
    p.add_argument("--sloshwing", default=os.path.join(attractor_study.ROOT, "build", "bin", "sloshwing"))
    p.add_argument("--steps-per-period", type=int, default=40, help="coupled steps per period of the records")
    p.add_argument("--periods", type=float, default=50, help="records shorter than this make a bracket provisional")
    p.add_argument("--min-periods", type=float, default=20, help="records shorter than this are not used")
    p.add_argument("--speeds", metavar="V1,V2,...", type=lambda text: [float(v) for v in text.split(",")],
                   help="only the records at these speed indices (the onset's own, apart from the cycles above it)")
    p.add_argument("--until", type=float, metavar="N",
                   help="judge each record over its first N periods only (the growth from rest before it settles)")
    p.add_argument("--tolerance", type=float, default=0.02, help="settled when the onset changes less than this")
    p.add_argument("--out", help="also write the ladder (markdown) to this file")
    return p.parse_args()


KINDS = ("decaying", "limit-cycle", "growing", "stopped", "neutral", "undetermined")


def verdict_of(response, growth):
    """rest, leaves rest or not decided, from a response kind of `sloshwing analyze` (which may
    carry its approach, "limit-cycle from above") and its growth rate, by `boundary`'s rule."""
    kind = kind_of(response)
    if kind not in KINDS:
        raise ValueError(f"unknown response kind '{response}' (known: {', '.join(KINDS)})")
    if kind == "stopped":
        return LEAVES
    if kind == "undetermined" or not math.isfinite(growth):
        return UNDECIDED
    if kind == "limit-cycle":
        return LEAVES
    return LEAVES if growth >= 0 else REST


def kind_of(response):
    return response.split()[0] if response else ""


def record(dx, vf, start, periods, complete, stopped, response=None, growth=float("nan"), amplitude=float("nan"),
           note=""):
    """One row of the ladder's input; its verdict is judged here, once (None: a record too short to
    be classified). Raises ValueError on an unknown response kind."""
    return {"dx": dx, "vf": vf, "start": start, "response": response or "-", "growth": growth,
            "amplitude": amplitude, "periods": periods, "complete": complete, "stopped": stopped, "note": note,
            "verdict": verdict_of(response, growth) if response is not None else None}


def by_sign(row):
    """Whether the row's verdict rests on the sign of a neutral record's growth rate alone."""
    return kind_of(row["response"]) == "neutral" and row["verdict"] != UNDECIDED


def wanted_speed(a, vf):
    """Whether --speeds (none: every speed) names this V_f."""
    return not a.speeds or any(math.isclose(vf, v) for v in a.speeds)


def classified_records(a):
    """One row per record in the --runs folders: dx, vf, start, response, amplitude, growth, periods,
    and whether the record is complete."""
    rows = []
    for folder in a.runs:
        for name in sorted(os.listdir(folder)):
            match = RECORD_NAME.fullmatch(name)
            directory = os.path.join(folder, name)
            steps, stop = attractor_study.history_state(directory)
            if not match or steps < 1 or not wanted_speed(a, float(match["vf"])):
                continue
            periods = steps / a.steps_per_period
            writing = attractor_study.short_record_state(directory) == "running"
            if a.until and periods > a.until:
                # Only the first a.until periods are judged: what came after them, a stop or
                # rows still being written, is not part of it.
                periods, stop, writing = a.until, None, False
            found = {}
            if stop is not None or periods >= a.min_periods:
                v = attractor_study.analyze(a, directory, None)
                if "small" not in v:
                    raise SystemExit(f"{directory}: sloshwing analyze gave no verdict: {v.get('error', v.get('text'))}")
                found = {"response": v["small"]["kind"], "growth": v["small"]["growth"],
                         "amplitude": v["small"]["amplitude"]}
            try:
                rows.append(record(float(match["dx"]), float(match["vf"]), match["start"], periods,
                                   complete=(stop is not None or periods >= a.periods) and not writing,
                                   stopped=stop is not None, note="running" if writing else "", **found))
            except ValueError as e:
                raise SystemExit(f"{directory}: {e}")
    return rows


def read_verdicts(path, a):
    rows = []
    with open(path, newline="") as f:
        for line, r in enumerate(csv.DictReader(f), start=2):
            try:
                periods = float(r["periods"])
                growth = float(r["growth"]) if r["growth"].strip() else float("nan")
                response = r["response"].strip()
                stopped = kind_of(response) == "stopped"
                rows.append(record(float(r["dx"]), float(r["vf"]), r["start"].strip(), periods,
                                   complete=stopped or periods >= a.periods, stopped=stopped, response=response,
                                   growth=growth))
            except (KeyError, ValueError, AttributeError) as e:
                raise SystemExit(f"{path}:{line}: {e} (columns: dx, vf, start, response, periods, growth)")
    return rows


ON_THE_CURVE = ("decaying", "growing", "neutral")


def crossing(rows, lo, hi):
    """Where the growth rate passes zero between the bracket's ends at lo and hi, linearly; None
    when an end is off the growth curve (a limit cycle, a stop), its rate is not finite, the rates
    do not change sign across the bracket, or a V_f has more than one record."""
    ends = [[r for r in rows if r["vf"] == v] for v in (lo, hi)]
    if any(len(e) != 1 for e in ends):
        return None
    g = [e[0]["growth"] for e in ends]
    if any(kind_of(e[0]["response"]) not in ON_THE_CURVE for e in ends) or not all(map(math.isfinite, g)):
        return None
    if not g[0] < 0 <= g[1]:
        return None
    return lo + (hi - lo) * -g[0] / (g[1] - g[0])


def bracket(rows):
    """The onset bracket of one start at one spacing: {lo, hi, crossing, rest_above, undecided,
    provisional}. lo None: no record at rest below the first that leaves rest; hi None: none leaves
    rest; crossing None: no estimate of where the growth rate passes zero (crossing())."""
    rows = sorted(rows, key=lambda r: r["vf"])
    leaving = [r["vf"] for r in rows if r["verdict"] == LEAVES]
    hi = min(leaving) if leaving else None
    rest = [r["vf"] for r in rows if r["verdict"] == REST]
    lo = max([v for v in rest if hi is None or v < hi], default=None)
    above = [v for v in rest if hi is not None and v >= hi]  # a V_f at rest and leaving it: not monotone
    inside = [r["vf"] for r in rows if r["verdict"] == UNDECIDED
              and (lo is None or r["vf"] > lo) and (hi is None or r["vf"] < hi)]
    # Any decided record short of its periods may still turn, and move or break the bracket.
    closed = lo is not None and hi is not None and not above
    return {"lo": lo, "hi": hi, "crossing": crossing(rows, lo, hi) if closed else None,
            "rest_above": above, "undecided": inside,
            "provisional": any(not r["complete"] for r in rows if r["verdict"] != UNDECIDED)}


def bracket_text(b):
    if b["lo"] is not None and b["hi"] is not None:
        m = 0.5 * (b["lo"] + b["hi"])
        text = f"{b['lo']:g}-{b['hi']:g} (±{50 * (b['hi'] - b['lo']) / m:.1f} %)"
    elif b["hi"] is not None:
        text = f"at or below {b['hi']:g}"
    elif b["lo"] is not None:
        text = f"above {b['lo']:g}"
    else:
        text = "no verdict"
    if b["rest_above"]:
        text += ", not monotone: rest again at " + ", ".join(f"{v:g}" for v in b["rest_above"])
    if b["undecided"]:
        text += ", not decided at " + ", ".join(f"{v:g}" for v in b["undecided"])
    if b["provisional"]:
        text += ", provisional"
    return text


def settled(coarse, fine, tolerance):
    """(least, most, verdict) of the onset's change from the coarse to the fine bracket, as
    fractions of the fine bracket's midpoint; None where a bracket is open or not monotone."""
    if any(b["lo"] is None or b["hi"] is None or b["rest_above"] for b in (coarse, fine)):
        return None
    m = 0.5 * (fine["lo"] + fine["hi"])
    least = max(0.0, max(coarse["lo"], fine["lo"]) - min(coarse["hi"], fine["hi"])) / m
    most = (max(coarse["hi"], fine["hi"]) - min(coarse["lo"], fine["lo"])) / m
    if most <= tolerance:
        verdict = f"settled: within {100 * tolerance:g} %"
    elif least > tolerance:
        verdict = f"not settled: changed by more than {100 * tolerance:g} %"
    else:
        verdict = (f"brackets too wide to say: both must fit in {100 * tolerance:g} % of V_f "
                   f"({tolerance * m:.4g}) to show it settled")
    return least, most, verdict


def crossing_change(coarse, fine, tolerance):
    """The cell of the growth's zero crossing's change between two spacings: its size about the
    finer spacing's estimate and whether it is within the tolerance; "-" without two estimates."""
    if coarse["crossing"] is None or fine["crossing"] is None:
        return "-"
    change = abs(coarse["crossing"] - fine["crossing"]) / fine["crossing"]
    within = "within" if change <= tolerance else "more than"
    return f"{100 * change:.1f}: {within} {100 * tolerance:g} %"


def long_enough(row, a):
    """Whether a record is used: --min-periods long, or stopped (the stop is its verdict)."""
    return row["periods"] >= a.min_periods or row["stopped"]


def mark(row):
    """V_f of a row, with a star when its verdict rests on its growth rate's sign alone."""
    return f"{row['vf']:g}{'*' if by_sign(row) else ''}"


def ladder(rows, a):
    """The ladder (one row per start and spacing) and the onset's change between successive
    spacings, as markdown; records shorter than --min-periods are left out of both."""
    used = [r for r in rows if long_enough(r, a)]
    lines = ["| start | dx [cm] | at rest (V_f) | leaves rest (V_f) | onset | growth's zero crossing (V_f) | "
             "records [periods] |",
             "|---|---|---|---|---|---|---|"]
    changes = ["| start | dx [cm], coarse to fine | change of the onset [%], least-most | verdict | "
               "change of the zero crossing [%] |",
               "|---|---|---|---|---|"]
    for start in sorted({r["start"] for r in used}):
        spacings = sorted({r["dx"] for r in used if r["start"] == start}, reverse=True)
        brackets = []
        for dx in spacings:
            mine = sorted((r for r in used if r["start"] == start and r["dx"] == dx), key=lambda r: r["vf"])
            b = bracket(mine)
            brackets.append((dx, b))
            at = [mark(r) for r in mine if r["verdict"] == REST]
            off = [mark(r) for r in mine if r["verdict"] == LEAVES]
            lengths = ", ".join(f"{r['vf']:g}: {r['periods']:.0f}{' ' + r['note'] if r['note'] else ''}" for r in mine)
            zero = "-" if b["crossing"] is None else f"{b['crossing']:.4g}"
            lines.append(f"| {start} | {100 * dx:g} | {', '.join(at) or '-'} | {', '.join(off) or '-'} | "
                         f"{bracket_text(b)} | {zero} | {lengths} |")
        for (dx1, b1), (dx2, b2) in zip(brackets, brackets[1:]):
            s = settled(b1, b2, a.tolerance)
            if s is None:
                changes.append(f"| {start} | {100 * dx1:g} to {100 * dx2:g} | - | a bracket is open or not monotone | "
                               f"{crossing_change(b1, b2, a.tolerance)} |")
            else:
                tail = ", provisional" if b1["provisional"] or b2["provisional"] else ""
                changes.append(f"| {start} | {100 * dx1:g} to {100 * dx2:g} | {100 * s[0]:.1f}-{100 * s[1]:.1f} | "
                               f"{s[2]}{tail} | {crossing_change(b1, b2, a.tolerance)} |")
    notes = []
    if any(by_sign(r) for r in used):
        notes.append("*: neutral, placed by the sign of its growth rate (`boundary`'s rule).")
    short = [r for r in rows if not long_enough(r, a)]
    if short:
        notes.append(f"Left out, shorter than {a.min_periods:g} periods: " + ", ".join(
            f"{100 * r['dx']:g} cm V_f {r['vf']:g} {r['start']} ({r['periods']:.1f})" for r in short) + ".")
    return "\n".join(lines) + "\n\n" + "\n".join(changes) + "\n" + "".join("\n" + n + "\n" for n in notes)


def record_table(rows):
    lines = ["| dx [cm] | V_f | start | response | amplitude [deg] | growth [1/s] | periods |",
             "|---|---|---|---|---|---|---|"]
    for r in sorted(rows, key=lambda r: (r["start"], -r["dx"], r["vf"])):
        amplitude = "-" if math.isnan(r["amplitude"]) else f"{r['amplitude'] / attractor_study.DEGREE:.3f}"
        growth = "-" if math.isnan(r["growth"]) else f"{r['growth']:.3g}"
        lines.append(f"| {100 * r['dx']:g} | {r['vf']:g} | {r['start']} | {r['response']} | {amplitude} | {growth} | "
                     f"{r['periods']:.1f}{' (' + r['note'] + ')' if r['note'] else ''} |")
    return "\n".join(lines) + "\n"


def main():
    a = parse_args()
    if a.verdicts and a.until:
        raise SystemExit("--until cuts records, and a table of verdicts (--verdicts) has none to cut")
    rows = read_verdicts(a.verdicts, a) if a.verdicts else classified_records(a)
    rows = [r for r in rows if wanted_speed(a, r["vf"])]
    if not rows:
        raise SystemExit("no records: " + (a.verdicts or ", ".join(a.runs)))
    text = ladder(rows, a) + "\n" + record_table(rows)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    print(text, end="")


if __name__ == "__main__":
    main()
