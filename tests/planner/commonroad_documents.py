"""Builders of small hand-written CommonRoad documents, for the ``test_commonroad*`` files: lanelets,
links, shapes, obstacles, planning problems and goals as XML text, and reading or refusing them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from planner.commonroad import CommonRoadScenario, read_commonroad
from planner.scenario import ScenarioError


def points(xs, ys) -> str:
    return "".join(f"<point><x>{x}</x><y>{y}</y></point>" for x, y in zip(xs, ys))


def lanelet_of(id_, left, right, links="") -> str:
    """A lanelet with the given bounds (sequences of (x, y)) and links (successors, adjacents)."""
    return f'<lanelet id="{id_}"><leftBound>{points(*zip(*left))}</leftBound><rightBound>{points(*zip(*right))}</rightBound>{links}</lanelet>'


def lanelet(id_, left_y, right_y, forward=True, adjacent="", x0=0.0, x1=100.0) -> str:
    """A straight lanelet from x0 to x1 (or back), its bounds at ``left_y`` and ``right_y``."""
    xs = list(np.linspace(x0, x1, 3)) if forward else list(np.linspace(x1, x0, 3))
    return lanelet_of(id_, [(x, left_y) for x in xs], [(x, right_y) for x in xs], adjacent)


def links(successors=(), predecessors=(), left=None, right=None) -> str:
    """``left`` / ``right``: (ref, drivingDir)."""
    text = "".join(f'<predecessor ref="{r}"/>' for r in predecessors) + "".join(f'<successor ref="{r}"/>' for r in successors)
    if left:
        text += f'<adjacentLeft ref="{left[0]}" drivingDir="{left[1]}"/>'
    if right:
        text += f'<adjacentRight ref="{right[0]}" drivingDir="{right[1]}"/>'
    return text


def polygon_xml(corners) -> str:
    return "<polygon>" + "".join(f"<point><x>{x}</x><y>{y}</y></point>" for x, y in corners) + "</polygon>"


def rectangle_xml(length, width, x=None, y=None, orientation=None) -> str:
    centre = "" if x is None else f"<center><x>{x}</x><y>{y}</y></center>"
    turn = "" if orientation is None else f"<orientation>{orientation}</orientation>"
    return f"<rectangle><length>{length}</length><width>{width}</width>{turn}{centre}</rectangle>"


def goal_state(position="", time=(0, 50), velocity=None, orientation=None) -> str:
    parts = [f"<position>{position}</position>"] if position else []
    if time is not None:
        parts.append(f"<time><intervalStart>{time[0]}</intervalStart><intervalEnd>{time[1]}</intervalEnd></time>")
    if velocity is not None:
        parts.append(f"<velocity><intervalStart>{velocity[0]}</intervalStart><intervalEnd>{velocity[1]}</intervalEnd></velocity>")
    if orientation is not None:
        parts.append(f"<orientation><intervalStart>{orientation[0]}</intervalStart><intervalEnd>{orientation[1]}</intervalEnd></orientation>")
    return f"<goalState>{''.join(parts)}</goalState>"


def problem(x=10.0, y=1.75, psi=0.0, speed=10.0, goals="") -> str:
    return (
        f'<planningProblem id="7"><initialState><position><point><x>{x}</x><y>{y}</y></point></position>'
        f"<orientation><exact>{psi}</exact></orientation><velocity><exact>{speed}</exact></velocity>"
        f"<time><exact>0</exact></time></initialState>{goals}</planningProblem>"
    )


def static_obstacle(id_="5", x=50.0, y=1.75, psi=0.0, rectangle="<length>4</length><width>2</width>", shape=None) -> str:
    shape = f"<rectangle>{rectangle}</rectangle>" if shape is None else shape
    return (
        f'<staticObstacle id="{id_}"><type>parkedVehicle</type><shape>{shape}</shape>'
        f"<initialState><position><point><x>{x}</x><y>{y}</y></point></position>"
        f"<orientation><exact>{psi}</exact></orientation><time><exact>0</exact></time></initialState></staticObstacle>"
    )


def state_xml(tag, x, y, psi, time, speed=None) -> str:
    velocity = "" if speed is None else f"<velocity><exact>{speed}</exact></velocity>"
    return (
        f"<{tag}><position><point><x>{x}</x><y>{y}</y></point></position><orientation><exact>{psi}</exact></orientation>"
        f"<time><exact>{time}</exact></time>{velocity}</{tag}>"
    )


def dynamic_obstacle(id_="8", initial=(30.0, -1.75, 0.0, 0, 5.0), states=(), shape=None) -> str:
    """A 2020a dynamic obstacle: its initial state (x, y, psi, step, speed) and trajectory states (x, y, psi, step)."""
    shape = rectangle_xml(4, 2) if shape is None else shape
    trajectory = f"<trajectory>{''.join(state_xml('state', *s) for s in states)}</trajectory>" if states else ""
    return f'<dynamicObstacle id="{id_}"><type>car</type><shape>{shape}</shape>{state_xml("initialState", *initial)}{trajectory}</dynamicObstacle>'


def document(*parts: str, time_step="0.1") -> str:
    step = "" if time_step is None else f' timeStepSize="{time_step}"'
    return f'<?xml version="1.0" encoding="utf-8"?><commonRoad commonRoadVersion="2020a" benchmarkID="ZAM_Test-1_1_T-1"{step}>{"".join(parts)}</commonRoad>'


# two lanes: "10" along +x (y 0 to 3.5) and "20" along -x (y -3.5 to 0) to its right
OPPOSITE_ON_THE_RIGHT = (
    lanelet("10", 3.5, 0.0, adjacent='<adjacentRight ref="20" drivingDir="opposite"/>'),
    lanelet("20", -3.5, 0.0, forward=False, adjacent='<adjacentRight ref="10" drivingDir="opposite"/>'),
)


def write(tmp_path: Path, text: str, name: str = "scenario.xml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def read(tmp_path: Path, *parts: str, **options) -> CommonRoadScenario:
    return read_commonroad(write(tmp_path, document(*parts, **options)))


def refusal(tmp_path: Path, *parts: str, **options) -> ScenarioError:
    """The error reading the document fails with; it names the file, its key and its rule."""
    path = write(tmp_path, document(*parts, **options))
    with pytest.raises(ScenarioError) as caught:
        read_commonroad(path)
    error = caught.value
    assert str(path) in str(error) and error.key in str(error) and f"(rule {error.rule})" in str(error)
    return error
