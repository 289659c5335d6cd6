"""What the planner's warm-start and dual-start tests share: a recording solver, a scenario's
start state, and rows read later along the horizon."""

from __future__ import annotations

import numpy as np

from planner.mpc_planner import PathPlanner


class Recording:
    """The planner's real solver, keeping the arguments and the start point of each call."""

    def __init__(self, solver):
        self.solver, self.starts, self.arguments = solver, [], []

    def __call__(self, **arguments):
        self.starts.append(np.array(arguments["x0"], float))
        self.arguments.append(arguments)
        return self.solver(**arguments)

    def stats(self):
        return self.solver.stats()


def start_state(planner: PathPlanner) -> np.ndarray:
    ego = planner.scenario.ego
    return np.array([ego.x_m, ego.y_m, ego.psi_rad, 0.0, 0.0, 0.0])


def moved_on(planner: PathPlanner, rows: np.ndarray, shift_s: float) -> np.ndarray:
    """``rows`` (one per quantity, one column per predicted point) read ``shift_s`` later, the end held."""
    return np.array([np.interp(planner.times_s + shift_s, planner.times_s, row) for row in rows])
