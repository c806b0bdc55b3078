"""Runs of the sloshwing command for the benchmark and study scripts in this folder."""
import subprocess
import time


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
