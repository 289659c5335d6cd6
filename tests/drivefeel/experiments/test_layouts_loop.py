"""The closed loop on five randomised curved layouts with a gap: no crash, no collision, no road departure.

The 200 layouts are ``bench/layouts.py``'s (``make bench``); these five, chosen by seed from the
first 40 for the mix and for short runs (12-18 s of driving each), run in ``make test``:

====  ===================================================================================
seed  layout (``planner.layouts.layout(seed)``, default ranges)
====  ===================================================================================
1     left curve of 91 m at 67 km/h, the obstacle 0.25 m left of the lane's centre
20    right curve of 64 m at 41 km/h, obstacle 0.66 m right, a car in the other lane with the lane
22    right curve of 74 m at 49 km/h, obstacle 1.72 m left (straddling the lane's left boundary)
29    left curve of 36 m at 26 km/h, obstacle 0.80 m right, an oncoming car
34    left curve of 30 m (the field tests' tightest) at 32 km/h, obstacle 1.20 m left
====  ===================================================================================
"""

from __future__ import annotations

import pytest

from drivefeel.experiments.closedloop import COLLISION, LEFT_ROAD, run_closed_loop
from drivefeel.experiments.settings import LoopSettings
from planner.layouts import layout
from vehicle.params import vehicle
from vehicle.plant import PlantSettings

#: Each seed with its kind: whether a car drives in the other lane, and whether against the lane.
SEEDS = {1: (False, False), 20: (True, False), 22: (False, False), 29: (True, True), 34: (False, False)}


@pytest.mark.parametrize("seed", sorted(SEEDS))
def test_a_layout_with_a_gap_is_driven_past_its_obstacle_without_touching_anything(seed):
    drawn = layout(seed)
    assert drawn.gap.exists and (drawn.moving, drawn.moving and drawn.oncoming) == SEEDS[seed]  # still the layout stated above
    result = run_closed_loop(drawn.scenario, vehicle(), None, LoopSettings(plant=PlantSettings(model="st")))
    summary = result.summary
    assert summary["outcome"] not in (COLLISION, LEFT_ROAD), summary["outcome"]
    assert not summary["collision"] and summary["min_clearance_m"] > 0
    assert not summary["left_road"] and summary["min_road_margin_m"] > 0
    assert summary["duration_s"] == pytest.approx(drawn.scenario.duration_s)  # driven to the end, past the obstacle
