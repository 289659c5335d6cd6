"""The experiments' settings: the closed loop (``[loop]``) and the paper suite (``[suite]``).

Light on purpose (dataclasses only): :mod:`drivefeel.settings` gathers them into the settings
tree, which loading must not pay CasADi or pandas for.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from planner.settings import PlannerSettings, TrackerSettings
from vehicle.plant import PlantSettings


@dataclass(frozen=True)
class LoopSettings:
    """How the closed loop runs.

    Attributes
    ----------
    planner_period_s : float
        Replanning period: 10 Hz, within the 10-20 Hz the method asks for.
    plant : PlantSettings
        The plant the loop drives (CommonRoad multi-body by default).
    comfortable_brake_mps2, max_brake_mps2 : float
        Deceleration of the lane-keeping brake: the comfortable one, and the most it uses when
        an obstacle ahead in the lane needs more (about the tyres' limit on a dry road).
    stop_speed_mps : float
        The braking fallback ends the run at this speed (the plant's models are singular at
        standstill).
    planner, tracker : PlannerSettings, TrackerSettings
        The tracker's step is the loop's control period.
    stitch_lateral_m, stitch_longitudinal_m : float
        Trajectory stitching: a replan starts from the previous accepted plan's own state at the
        replanning time while the car is within these distances of it (across and along the plan),
        else from the measured state. Apollo's planner does the same, with these thresholds
        (``replan_lateral_distance_threshold`` 0.5 m, ``replan_longitudinal_distance_threshold``
        2.5 m). Planning from the measured state each period let the plan's own corrections be
        postponed period after period: at 10 km/h the tracker executes a tenth of a plan's
        steering unwind in the 0.1 s the plan is in force, the next plan starts from the unwound
        state and schedules it again, and planner B drove 0.6 m further across than any of its
        plans meant, off the road. Set ``stitch_lateral_m = 0`` to plan from the measured state.
    comfortable_acceleration_mps2 : float
        How fast the speed reference rises towards the target speed (from rest, or after a brake):
        1.5 m/s^2, within nuPlan's comfortable longitudinal acceleration (at most 2.40 m/s^2) with
        room for the speed holder's overshoot.
    speed_band_mps : float
        The planner predicts at the speed it measures, held over its horizon; the loop keeps one
        planner per band of this width from the start speed (built on first use), so a run at a
        held speed keeps one planner at exactly its speed.
    cruise_speed_mps : float
        The speed a run from rest speeds up to when its goal gives no speed interval: 50 km/h,
        the usual urban limit.
    min_planning_speed_mps : float
        Below this speed (a start from rest) the car follows its lane's centre without a plan:
        10 km/h, the lowest speed of the paper's psychological last point to steer (the planner's
        onset constraint is not defined below it) and of the bundled scenarios.
    """

    planner_period_s: float = 0.1
    plant: PlantSettings = field(default_factory=PlantSettings)
    comfortable_brake_mps2: float = 4.0
    max_brake_mps2: float = 8.0
    stop_speed_mps: float = 1.0
    planner: PlannerSettings = field(default_factory=PlannerSettings)
    tracker: TrackerSettings = field(default_factory=TrackerSettings)
    stitch_lateral_m: float = 0.5
    stitch_longitudinal_m: float = 2.5
    comfortable_acceleration_mps2: float = 1.5
    speed_band_mps: float = 1.0
    cruise_speed_mps: float = 50.0 / 3.6
    min_planning_speed_mps: float = 10.0 / 3.6

    def __post_init__(self):
        if self.stitch_lateral_m < 0 or self.stitch_longitudinal_m < 0:
            raise ValueError("the stitching distances must be >= 0")
        if not self.planner_period_s >= self.tracker.dt_s > 0:
            raise ValueError("the planner's period must be at least the tracker's step")
        if not 0 < self.comfortable_brake_mps2 <= self.max_brake_mps2:
            raise ValueError("the brake decelerations must satisfy 0 < comfortable <= max")
        if not (self.comfortable_acceleration_mps2 > 0 and self.speed_band_mps > 0 and self.min_planning_speed_mps > self.stop_speed_mps):
            raise ValueError("comfortable_acceleration_mps2 and speed_band_mps must be > 0, min_planning_speed_mps above stop_speed_mps")


@dataclass(frozen=True)
class SuiteSettings:
    """Which scenarios the paper's suite runs, and how.

    Attributes
    ----------
    ab_scenario : str
        The A/B comparison's scenario (bundled name; runs ``A`` and ``B``), and the sweep's and
        the dynamics'.
    ab_extra_scenarios : tuple of str
        Further scenarios A and B are compared on (runs ``A_<name>`` and the speeds' run of
        ``<name>``, else ``B_<name>``): at 60 km/h the paths reach the a_y and jerk of the
        field tests' normal and poor runs, which the 30 km/h paths do not.
    sweep_S : tuple of float
        The obstacle-field weights of the sweep: the paper's 30 to 80.
    sweep_horizon_s : tuple of float
        The horizons' longest times (``[loop.planner] max_horizon_s``) the sweep runs each S
        with: 3 s (25 m at 30 km/h, the planner's horizon before it had a perception range) and
        the default 6 s (50 m, beyond where the largest S starts steering).
    double_scenario : str
        The two cross-distributed obstacles (S = 20 in the scenario file).
    speed_scenarios : tuple of str
        One obstacle at each of the paper's four test speeds.
    variations : int
        Table 3 over scenario variations: A and B on this many variations of each speed scenario
        and of the double obstacle (0 leaves it out), each variation drawn from ``variation_seed``:
        every obstacle moved along the road by up to ``obstacle_shift_m`` and across it by up to
        ``obstacle_offset_m``, the ego's speed changed by up to ``speed_delta_kmh`` (uniform, both
        ways). A and B drive the same variations, so their judges are compared pair by pair.
    variation_plant : {"st", "mb"}
        The plant of the variations' closed loops: the single-track one by default, 20 times
        faster than the multi-body one, so that 20 variations per scenario fit a suite run.
    interval_confidence, interval_bootstrap : float, int
        The paired differences' percentile-bootstrap intervals (95 %, 2000 resamples).

    The closed loop every run uses and the driving style and weights are the settings tree's
    ``[loop]`` and ``[planner]`` (:class:`drivefeel.settings.Settings`); the sweep sets S on top.
    """

    ab_scenario: str = "single_obstacle_30kmh"
    ab_extra_scenarios: tuple[str, ...] = ("single_obstacle_60kmh",)
    sweep_S: tuple[float, ...] = (30.0, 40.0, 50.0, 60.0, 70.0, 80.0)
    sweep_horizon_s: tuple[float, ...] = (3.0, 6.0)
    double_scenario: str = "double_obstacle_30kmh"
    speed_scenarios: tuple[str, ...] = ("single_obstacle_10kmh", "single_obstacle_30kmh", "single_obstacle_60kmh", "single_obstacle_80kmh")
    variations: int = 20
    variation_seed: int = 2026
    obstacle_shift_m: float = 10.0
    obstacle_offset_m: float = 0.3
    speed_delta_kmh: float = 3.0
    variation_plant: str = "st"
    interval_confidence: float = 0.95
    interval_bootstrap: int = 2000

    def __post_init__(self):
        if self.variations < 0 or self.interval_bootstrap < 1 or not 0 < self.interval_confidence < 1:
            raise ValueError("variations must be >= 0, interval_bootstrap >= 1 and interval_confidence in (0, 1)")
        if self.variation_plant not in ("st", "mb"):
            raise ValueError(f"variation_plant must be 'st' or 'mb', not {self.variation_plant!r}")
