"""The driven trajectory as a CommonRoad solution file, for CommonRoad's own checkers.

The format is commonroad-io's (``commonroad/common/solution.py``: ``CommonRoadSolutionWriter``,
read back by ``CommonRoadSolutionReader``), written with :mod:`xml.etree.ElementTree` since
commonroad-io cannot share drivefeel's environment (see :mod:`planner.commonroad`)::

    <CommonRoadSolution benchmark_id="ST2:SM1:ZAM_Tutorial-1_2_T-1:2020a" date="2026-12-17T14:00:00">
      <stTrajectory planningProblem="100">
        <stState><x/><y/><steeringAngle/><velocity/><orientation/><yawRate/><slipAngle/><time/></stState>
        ...

The benchmark id is ``<vehicle model><vehicle type>:<cost function>:<scenario id>:<version>``.
The states are the single-track model's (``ST``), whatever the plant: they are what the log holds
for either plant (the multi-body model's 29 states are not logged), with the position of the centre
of gravity (where CommonRoad's ST model and drivefeel's footprint put the vehicle), ``velocity``
the speed ``hypot(vx, vy)``, ``slipAngle`` the sideslip at the centre of gravity, and ``time`` the
scenario's integer time step. The vehicle type is the CommonRoad parameter set the plant runs on
(``VehicleParams.commonroad_id``: 1 Ford Escort, 2 BMW 320i, 3 VW Vanagon). One state per time
step of the scenario, from the log at those times (the log's 20 ms steps hit the 0.1 s steps
exactly; elsewhere a state is interpolated linearly).
"""

from __future__ import annotations

import datetime
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from foundation.files import atomic_write
from planner.commonroad import CommonRoadScenario
from planner.scenario import Scenario, ScenarioError
from vehicle.params import VehicleParams

#: The ST state's elements and the log column (or derived quantity) each is written from.
ST_STATE = (("x", "x_m"), ("y", "y_m"), ("steeringAngle", "steer_rad"), ("velocity", "speed_mps"), ("orientation", "psi_rad"), ("yawRate", "yaw_rate_radps"), ("slipAngle", "sideslip_rad"))
#: CommonRoad's cost function ids (``CostFunction``).
COST_FUNCTIONS = ("JB1", "SA1", "WX1", "SM1", "SM2", "SM3", "MW1", "TR1")


@dataclass(frozen=True)
class SolutionHeader:
    """What names the benchmark a solution answers.

    Attributes
    ----------
    scenario_id : str
        The scenario's benchmark id (a CommonRoad file's ``benchmarkID``).
    version : str
        The CommonRoad format version (``commonRoadVersion``), e.g. ``"2020a"``.
    planning_problem_id : int
        The planning problem the trajectory solves (``planningProblem id``).
    time_step_s : float
        The scenario's ``timeStepSize``; the states are written at its multiples.
    cost_function : str
        One of :data:`COST_FUNCTIONS`: which of CommonRoad's costs the checker ranks the solution
        by. drivefeel optimises none of them; SM1 is the one commonroad-io's solution tutorial
        uses.
    """

    scenario_id: str
    version: str = "2020a"
    planning_problem_id: int = 0
    time_step_s: float = 0.1
    cost_function: str = "SM1"

    def __post_init__(self):
        if self.cost_function not in COST_FUNCTIONS:
            raise ValueError(f"cost_function must be one of {', '.join(COST_FUNCTIONS)}, not {self.cost_function!r}")
        if not self.time_step_s > 0:
            raise ValueError(f"time_step_s must be > 0, not {self.time_step_s!r}")


def header_for(scenario: Scenario) -> SolutionHeader:
    """The benchmark a run on ``scenario`` answers: a CommonRoad file's own (its ``benchmarkID``,
    ``commonRoadVersion``, ``timeStepSize`` and its first planning problem's id, the one
    :mod:`planner.commonroad` reads the ego from), else the scenario's name with
    :class:`SolutionHeader`'s defaults.

    The time step, the problem's id and where its ego starts are the ones
    :class:`~planner.commonroad.CommonRoadScenario` read from the file. A run whose ego started
    elsewhere than the file's planning problem (a variation of the scenario) answers another
    problem: refused with rule ``solution_start``.
    """
    if not isinstance(scenario, CommonRoadScenario):
        return SolutionHeader(scenario_id=scenario.name)
    key = f"planningProblem[@id='{scenario.planning_problem_id}']"
    try:
        step_s = float(scenario.time_step_s)
        problem_id = int(scenario.planning_problem_id)
        x_m, y_m = scenario.problem_start_xy_m
    except (TypeError, ValueError):
        raise ScenarioError(scenario.source, f"commonRoad/@timeStepSize, {key}/@id, {key}/initialState/position/point", "solution_header", "a solution needs the file's time step, its planning problem's integer id and the ego's initial position") from None
    if math.hypot(x_m - scenario.ego.x_m, y_m - scenario.ego.y_m) > 1e-6:
        raise ScenarioError(scenario.source, f"{key}/initialState/position", "solution_start", f"the run's ego started at ({scenario.ego.x_m:.2f}, {scenario.ego.y_m:.2f}) m, the file's planning problem at ({x_m:.2f}, {y_m:.2f}) m, so the run answers another problem; no solution is written")
    return SolutionHeader(scenario_id=scenario.benchmark_id or scenario.name, version=scenario.commonroad_version, planning_problem_id=problem_id, time_step_s=step_s)


def solution_xml(log: pd.DataFrame, vehicle: VehicleParams, header: SolutionHeader, computation_time_s: float | None = None, date: datetime.datetime | None = None) -> str:
    """The CommonRoad solution document of a closed loop's ``log`` (see the module)."""
    steps = np.arange(int(math.floor(log["t_s"].iloc[-1] / header.time_step_s + 1e-9)) + 1)
    t = steps * header.time_step_s
    columns = log.assign(speed_mps=np.hypot(log["vx_mps"], log["vy_mps"]), psi_rad=np.unwrap(log["psi_rad"]))
    values = {name: np.interp(t, log["t_s"], columns[column]) for name, column in ST_STATE}
    root = ET.Element("CommonRoadSolution", benchmark_id=f"ST{vehicle.commonroad_id}:{header.cost_function}:{header.scenario_id}:{header.version}")
    if computation_time_s is not None:
        root.set("computation_time", repr(float(computation_time_s)))
    root.set("date", (date or datetime.datetime.now()).strftime("%Y-%m-%dT%H:%M:%S"))
    trajectory = ET.SubElement(root, "stTrajectory", planningProblem=str(header.planning_problem_id))
    for i, step in enumerate(steps):
        state = ET.SubElement(trajectory, "stState")
        for name, _ in ST_STATE:
            ET.SubElement(state, name).text = repr(float(values[name][i]))
        ET.SubElement(state, "time").text = str(int(step))
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


def write_solution(path: Path | str, log: pd.DataFrame, vehicle: VehicleParams, header: SolutionHeader, computation_time_s: float | None = None) -> Path:
    """Write :func:`solution_xml` to ``path`` (to a temporary file, then renamed)."""
    path = Path(path)
    text = solution_xml(log, vehicle, header, computation_time_s)
    atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))
    return path
