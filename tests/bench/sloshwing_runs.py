"""Runs of the sloshwing command for the benchmark and study scripts in this folder."""
import os
import resource
import subprocess
import time


def busy_cpu_seconds():
    """CPU seconds the whole machine has spent busy since boot (/proc/stat's first line: user,
    nice, system, irq, softirq, steal; idle and iowait left out)."""
    with open("/proc/stat") as f:
        ticks = [float(x) for x in f.readline().split()[1:9]]
    return (sum(ticks) - ticks[3] - ticks[4]) / os.sysconf("SC_CLK_TCK")


def children_cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


class OtherLoad:
    """The CPUs other processes kept busy, on average, while the block ran: the machine's busy CPU
    time less that of this script's children, over the wall time. A run beside another one is
    slowed far more than its share (its spinning threads wait for descheduled ones), so a figure
    well above 0 means the times measured meanwhile are not fair ones.

        with OtherLoad() as other:
            ...
        other.cpus"""

    def __enter__(self):
        self.start = time.monotonic()
        self.machine, self.own = busy_cpu_seconds(), children_cpu_seconds()
        return self

    def __exit__(self, *exc):
        wall = time.monotonic() - self.start
        others = (busy_cpu_seconds() - self.machine) - (children_cpu_seconds() - self.own)
        self.cpus = max(others, 0.0) / wall if wall > 0 else 0.0
        return False


def run_case(sloshwing, case, out_dir, sets=(), who="bench", allowed=(0,)):
    """Runs `case` quietly into `out_dir` with `--set` overrides; returns (exit code, wall seconds).
    A run that ends with an exit code not in `allowed` stops the script with its output."""
    command = [sloshwing, "run", case, "-q", "--no-progress", "--out", out_dir]
    for s in sets:
        command += ["--set", s]
    start = time.monotonic()
    r = subprocess.run(command, capture_output=True, text=True)
    wall = time.monotonic() - start
    if r.returncode not in allowed:
        raise SystemExit(f"{who}: {' '.join(command)} failed ({r.returncode}):\n{r.stdout}{r.stderr}")
    return r.returncode, wall
