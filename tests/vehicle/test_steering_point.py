"""The last points to steer: the paper's psychological table and the physical one."""

from __future__ import annotations

import math

import pytest

from vehicle.params import vehicle
from vehicle.steering_point import (
    PhysicalLimits,
    lateral_offset_needed_m,
    physical_last_point_to_steer_m,
    psychological_last_point_to_steer_m,
    required_onset_m,
)

EGO = vehicle()


def test_psychological_last_point_to_steer_is_the_papers_table_interpolated():
    for kmh, metres in ((10, 7.67), (30, 8.65), (60, 15.27), (80, 18.15)):
        assert psychological_last_point_to_steer_m(kmh / 3.6) == pytest.approx(metres)
    assert psychological_last_point_to_steer_m(45 / 3.6) == pytest.approx((8.65 + 15.27) / 2)
    for kmh in (5, 100):
        with pytest.raises(ValueError, match="10-80 km/h"):
            psychological_last_point_to_steer_m(kmh / 3.6)


def test_physical_last_point_to_steer_and_the_larger_of_the_two():
    limits = PhysicalLimits(max_lateral_acceleration_mps2=8.0, reaction_time_s=0.2)
    dy = lateral_offset_needed_m(0.0, 1.8, 0.0, EGO.width_m, 0.3)
    assert dy == pytest.approx((1.8 + EGO.width_m) / 2 + 0.3)
    assert lateral_offset_needed_m(0.0, 1.8, 3.5, EGO.width_m, 0.3) == 0.0  # already beside it
    v = 80 / 3.6
    assert physical_last_point_to_steer_m(v, dy, limits) == pytest.approx(v * 0.2 + v * math.sqrt(2 * dy / 8.0))
    # at 80 km/h the physics asks for more than the drivers' feeling; at 30 km/h the feeling does
    assert required_onset_m(v, dy, limits) == pytest.approx(physical_last_point_to_steer_m(v, dy, limits))
    assert required_onset_m(30 / 3.6, dy, limits) == pytest.approx(8.65)
