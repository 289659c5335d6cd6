"""Vehicle parameters: one dataclass, named presets, and the CommonRoad parameter set behind each.

The linear single-track (bicycle) numbers here are what a controller's prediction model uses; the
plant (:mod:`vehicle.plant`) runs CommonRoad's nonlinear models on :meth:`VehicleParams.commonroad`.
Presets:

``bmw_320i`` (default)
    CommonRoad vehicle parameter set 2 from ``commonroad-vehicle-models``. The axle cornering
    stiffnesses follow from its tyre parameters and static axle loads exactly as CommonRoad's
    single-track model forms them: ``C = -p_ky1 * F_z,axle`` with ``F_z,front = m g l_r / L``.
``c_class_hatchback``
    Close to the paper's C-class hatchback (m 1412 kg, Iz 1536.7 kg m^2, lf 1.06 m, lr 1.85 m,
    Cf 128916 N/rad, Cr 85944 N/rad per axle). CommonRoad has no such set, so its plant
    parameters are set 2 with this mass, inertia, geometry and footprint, and a tyre stiffness
    ``p_ky1`` that gives the same total ``Cf + Cr``. CommonRoad uses one tyre for all wheels, so
    on the plant the split between the axles follows the static loads (Cf 137 kN/rad, Cr 78 kN/rad)
    rather than the paper's: the plant is neutral-steer ("mb" nearly so), while the preset's linear
    model understeers. The paper gives no centre-of-gravity height, so it keeps set 2's; a changed
    ``cog_height_m`` moves the sprung mass's height ``h_s``, the one the models use.

Axes are ISO 8855 (x forward, y left, z up); the footprint is a rectangle centred on the centre of
gravity, as CommonRoad places the shape of a vehicle at its reference point.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass

#: Gravity as CommonRoad's vehicle models use it; cornering stiffness derived here must match them.
COMMONROAD_GRAVITY_MPS2 = 9.81


@functools.cache
def _commonroad_set(vehicle_id: int):
    from vehiclemodels.vehicle_parameters import setup_vehicle_parameters

    return setup_vehicle_parameters(vehicle_id=vehicle_id)


@dataclass(frozen=True)
class VehicleParams:
    """A vehicle as a controller sees it (linear single-track model) plus its footprint.

    Attributes
    ----------
    name : str
        The preset's name.
    mass_kg, yaw_inertia_kgm2 : float
        Total mass and yaw moment of inertia.
    cog_to_front_axle_m, cog_to_rear_axle_m : float
        Distances from the centre of gravity to the axles (lf, lr).
    cornering_stiffness_front_npr, cornering_stiffness_rear_npr : float
        Axle cornering stiffness, N per rad of slip angle (both tyres of the axle).
    length_m, width_m : float
        Footprint, centred on the centre of gravity.
    cog_height_m : float
        Height of the centre of gravity.
    friction_coefficient : float
        Peak lateral friction coefficient of the tyres.
    max_steer_rad, max_steer_rate_radps : float
        Limits of the front road-wheel angle and its rate.
    commonroad_id : int
        The CommonRoad parameter set the plant is built from.
    """

    name: str
    mass_kg: float
    yaw_inertia_kgm2: float
    cog_to_front_axle_m: float
    cog_to_rear_axle_m: float
    cornering_stiffness_front_npr: float
    cornering_stiffness_rear_npr: float
    length_m: float
    width_m: float
    cog_height_m: float
    friction_coefficient: float
    max_steer_rad: float
    max_steer_rate_radps: float
    commonroad_id: int = 2

    @property
    def wheelbase_m(self) -> float:
        return self.cog_to_front_axle_m + self.cog_to_rear_axle_m

    @property
    def understeer_gradient_rad_per_mps2(self) -> float:
        """K in delta = L / R + K * a_y (linear bicycle, steady state); > 0 understeers."""
        m, L = self.mass_kg, self.wheelbase_m
        return m / L * (self.cog_to_rear_axle_m / self.cornering_stiffness_front_npr - self.cog_to_front_axle_m / self.cornering_stiffness_rear_npr)

    def yaw_rate_gain_1ps(self, speed_mps: float) -> float:
        """Steady-state yaw rate per road-wheel angle, v / (L + K v^2), of the linear bicycle."""
        return speed_mps / (self.wheelbase_m + self.understeer_gradient_rad_per_mps2 * speed_mps**2)

    def commonroad(self):
        """The ``vehiclemodels`` parameter object the plant runs on (a fresh copy; safe to keep)."""
        base = _commonroad_set(self.commonroad_id)
        if self == _from_commonroad(self.commonroad_id, self.name):
            return dataclasses.replace(base)
        g = COMMONROAD_GRAVITY_MPS2
        unsprung_kg = base.m_uf + base.m_ur
        tire = dataclasses.replace(
            base.tire,
            p_ky1=-(self.cornering_stiffness_front_npr + self.cornering_stiffness_rear_npr) / (self.mass_kg * g),
            p_dy1=self.friction_coefficient,
        )
        steering = dataclasses.replace(
            base.steering, max=self.max_steer_rad, min=-self.max_steer_rad, v_max=self.max_steer_rate_radps, v_min=-self.max_steer_rate_radps
        )
        return dataclasses.replace(
            base,
            l=self.length_m,
            w=self.width_m,
            m=self.mass_kg,
            m_s=self.mass_kg - unsprung_kg,
            I_z=self.yaw_inertia_kgm2,
            a=self.cog_to_front_axle_m,
            b=self.cog_to_rear_axle_m,
            h_cg=self.cog_height_m,
            # the models use the sprung mass's height; move it with the total centre of gravity
            h_s=base.h_s + (self.cog_height_m - base.h_cg) * self.mass_kg / (self.mass_kg - unsprung_kg),
            tire=tire,
            steering=steering,
        )


def _from_commonroad(vehicle_id: int, name: str) -> VehicleParams:
    """A CommonRoad set as :class:`VehicleParams`, axle stiffness from its tyre and static loads."""
    p = _commonroad_set(vehicle_id)
    g = COMMONROAD_GRAVITY_MPS2
    wheelbase = p.a + p.b
    return VehicleParams(
        name=name,
        mass_kg=p.m,
        yaw_inertia_kgm2=p.I_z,
        cog_to_front_axle_m=p.a,
        cog_to_rear_axle_m=p.b,
        cornering_stiffness_front_npr=-p.tire.p_ky1 * p.m * g * p.b / wheelbase,
        cornering_stiffness_rear_npr=-p.tire.p_ky1 * p.m * g * p.a / wheelbase,
        length_m=p.l,
        width_m=p.w,
        cog_height_m=p.h_cg,
        friction_coefficient=p.tire.p_dy1,
        max_steer_rad=p.steering.max,
        max_steer_rate_radps=p.steering.v_max,
        commonroad_id=vehicle_id,
    )


def _c_class_hatchback() -> VehicleParams:
    bmw = _from_commonroad(2, "bmw_320i")
    return dataclasses.replace(
        bmw,
        name="c_class_hatchback",
        mass_kg=1412.0,
        yaw_inertia_kgm2=1536.7,
        cog_to_front_axle_m=1.06,
        cog_to_rear_axle_m=1.85,
        cornering_stiffness_front_npr=128916.0,
        cornering_stiffness_rear_npr=85944.0,
        length_m=4.30,
        width_m=1.80,
    )


PRESETS = {
    "bmw_320i": lambda: _from_commonroad(2, "bmw_320i"),
    "c_class_hatchback": _c_class_hatchback,
}
DEFAULT_PRESET = "bmw_320i"


def vehicle(name: str = DEFAULT_PRESET) -> VehicleParams:
    """The preset called ``name`` (see the module docstring)."""
    try:
        return PRESETS[name]()
    except KeyError:
        raise ValueError(f"unknown vehicle preset {name!r}; known: {', '.join(PRESETS)}") from None
