"""Martin & Moyce's dam break as both of dam_break_race.py's solvers set it up: the column, the
tank, gravity, the end time and the time scale. They live here, apart from either solver's case,
so that the sloshwing case in dam_break_race.py and the interFoam case in interfoam_case.py are
built from one set of numbers and neither module has to import the other.
"""
import math

# Martin & Moyce's problem.
A = 0.05715                  # column width a [m] (2.25 in)
G = 9.81                     # gravity [m/s^2]
TANK_LENGTH = 6.0            # in a: the front stays clear of the right wall up to T = 3.4
TANK_HEIGHT = 2.5            # in a: above the column (2a), room for the surge to rise
T_END = 3.4                  # nondimensional end time
TSCALE = math.sqrt(2.0 * G / A)   # T = t * TSCALE
