"""The CommonRoad solution file of a closed loop: written beside the run's other files, parsed
back as commonroad-io's reader parses it, its states checked against the log."""

from __future__ import annotations

import dataclasses
import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from drivefeel.experiments.closedloop import run_closed_loop, write_run
from drivefeel.experiments.settings import LoopSettings
from drivefeel.experiments.solution import ST_STATE, SolutionHeader, header_for
from foundation.catalog import LoopRunFolder
from planner.commonroad import read_commonroad
from planner.scenario import EgoStart, Road, Scenario, ScenarioError
from tests.support import COMMONROAD
from vehicle.params import vehicle
from vehicle.plant import PlantSettings

CAR = vehicle()
TUTORIAL = COMMONROAD / "ZAM_Tutorial-1_2_T-1.xml"
needs_tutorial = pytest.mark.skipif(not TUTORIAL.is_file(), reason=f"the shared CommonRoad scenario is not at {TUTORIAL}")


def _states(path) -> tuple[ET.Element, ET.Element, dict[str, np.ndarray]]:
    """The root, the trajectory and its states' values by element, as commonroad-io's
    ``CommonRoadSolutionReader`` reads them (the state elements sorted by their time step)."""
    root = ET.parse(path).getroot()
    (trajectory,) = list(root)
    states = sorted(trajectory, key=lambda state: int(state.find("time").text))
    names = [name for name, _ in ST_STATE]
    values = {name: np.array([float(state.find(name).text) for state in states]) for name in names}
    values["time"] = np.array([int(state.find("time").text) for state in states])
    return root, trajectory, values


def test_the_driven_trajectory_is_written_as_a_solution_with_the_logs_states_at_the_scenarios_time_steps(tmp_path):
    scenario = Scenario("straight_10mps", Road.straight(2, 3.5, 150.0, start_x_m=-20.0), EgoStart(lane=0, x_m=0.0, y_m=0.0, speed_mps=10.0), 3.0)
    result = run_closed_loop(scenario, CAR, settings=LoopSettings(plant=PlantSettings(model="st")))
    header = header_for(scenario)
    assert header == SolutionHeader(scenario_id="straight_10mps")
    paths = write_run(result, tmp_path, {}, solution=(CAR, header))
    assert paths["solution"] == LoopRunFolder(tmp_path).solution and paths["solution"].is_file()
    root, trajectory, values = _states(paths["solution"])
    assert root.tag == "CommonRoadSolution" and root.get("benchmark_id") == "ST2:SM1:straight_10mps:2020a"
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d", root.get("date"))
    assert float(root.get("computation_time")) == pytest.approx(result.log["plan_solve_s"].sum())
    assert trajectory.tag == "stTrajectory" and trajectory.get("planningProblem") == "0"
    assert all(state.tag == "stState" for state in trajectory)
    assert np.array_equal(values["time"], np.arange(31))  # 0 ... 3 s every 0.1 s
    log = result.log.iloc[::5].reset_index(drop=True)  # the log's 20 ms steps at 0.1 s
    assert np.allclose(log["t_s"], values["time"] * 0.1)
    for name, column in (("x", "x_m"), ("y", "y_m"), ("steeringAngle", "steer_rad"), ("orientation", "psi_rad"), ("yawRate", "yaw_rate_radps"), ("slipAngle", "sideslip_rad")):
        assert np.allclose(values[name], log[column], rtol=0, atol=1e-9), name
    assert np.allclose(values["velocity"], np.hypot(log["vx_mps"], log["vy_mps"]), rtol=0, atol=1e-9)
    assert values["x"][-1] == pytest.approx(30.0, abs=0.05)  # 3 s at 10 m/s


@needs_tutorial
def test_a_commonroad_files_benchmark_names_the_solution():
    scenario = read_commonroad(TUTORIAL)
    header = header_for(scenario)
    # the file's benchmarkID, not its name; its first (only) planning problem and its time step
    assert header == SolutionHeader(scenario_id="ZAM_Tutorial-1_1_T-1", version="2020a", planning_problem_id=100, time_step_s=0.1)


@needs_tutorial
def test_a_run_that_started_elsewhere_than_its_files_problem_is_refused_a_solution_naming_the_rule():
    scenario = read_commonroad(TUTORIAL)
    moved = dataclasses.replace(scenario, ego=dataclasses.replace(scenario.ego, x_m=scenario.ego.x_m + 1.0))
    with pytest.raises(ScenarioError) as raised:
        header_for(moved)
    assert raised.value.rule == "solution_start" and raised.value.file == str(TUTORIAL)
    assert "planningProblem[@id='100']/initialState/position" in str(raised.value)


def test_an_unknown_cost_function_is_refused():
    with pytest.raises(ValueError, match="cost_function must be one of JB1"):
        SolutionHeader(scenario_id="x", cost_function="XX1")
