"""Reads a sloshwing history.h5 by the names of its quantities, for every script in viz/ and
tests/bench/: the file's own `columns` attributes say which column of /history/motion and of
/history/loads/<role> is which, so no script counts columns.

    import history_file
    with h5py.File("history.h5", "r") as h:
        t = history_file.series(h, "t")
        pitch = history_file.series(h, "theta")            # a motion column
        mz = history_file.series(h, "loads/fuel/mz")       # a load column
        alpha = history_file.series(h, "structure/alpha")  # a plugin's scalar

Names: t, step, iterations, residual, converged; a motion column (x, y, theta, vx, vy, omega, ax,
ay, alpha: alpha here is the angular acceleration, structure/alpha the section's pitch);
loads/<role>/<fx|fy|mz>; <role>/<scalar>.
"""
import fcntl
import os


def columns(dataset):
    """The column names of a two-dimensional history dataset, from its `columns` attribute."""
    names = dataset.attrs["columns"]
    if isinstance(names, bytes):
        names = names.decode()
    return str(names).split()


def quantities(h):
    """Every name series() takes for this file."""
    g = h["history"]
    names = ["t", "step", "iterations", "residual", "converged"] + columns(g["motion"])
    for role in g.get("loads", {}):
        names += [f"loads/{role}/{c}" for c in columns(g["loads"][role])]
    for role in g.get("scalars", {}):
        names += [f"{role}/{n}" for n in g["scalars"][role]]
    return names


def series(h, name):
    """One quantity of an open history file against its rows; KeyError listing the quantities the
    file has when it has no such one."""
    g = h["history"]
    if name in ("t", "step", "iterations", "residual", "converged"):
        return g[name][:]
    motion = columns(g["motion"])
    if name in motion:
        return g["motion"][:, motion.index(name)]
    parts = name.split("/")
    if parts[0] == "loads" and len(parts) == 3 and parts[1] in g.get("loads", {}):
        loads = g["loads"][parts[1]]
        if parts[2] in columns(loads):
            return loads[:, columns(loads).index(parts[2])]
    if len(parts) == 2 and parts[0] in g.get("scalars", {}) and parts[1] in g["scalars"][parts[0]]:
        return g["scalars"][parts[0]][parts[1]][:]
    raise KeyError(f"no quantity '{name}'; the history has: {', '.join(quantities(h))}")


def run_is_writing(history):
    """Whether a sloshwing run holds its output directory's lock (it writes the history)."""
    lock = os.path.join(os.path.dirname(os.path.abspath(history)), ".sloshwing.lock")
    if not os.path.exists(lock):
        return False
    with open(lock) as f:
        try:
            fcntl.flock(f, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except BlockingIOError:
            return True
        fcntl.flock(f, fcntl.LOCK_UN)
    return False
