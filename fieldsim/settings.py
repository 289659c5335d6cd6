"""What the field-test simulator simulates: the test design, the drivers, the logger, the rater.

Every number here is a modelling choice documented in ``docs/simulated-data.md``; they are
settings so that a test engineer can plan a track day ("what if we ran 50 m curves too?") with
``drivefeel.toml``'s ``[simulate]`` table or ``--set simulate.…``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from vehicle.plant import PlantSettings


@dataclass(frozen=True)
class TestDesign:
    """The two field tests.

    Attributes
    ----------
    curve_radii_m : tuple of float
        Turning test: the radius of each curve every driver drives (one run per radius).
    curve_angle_deg : float
        How far the curve turns (to the left).
    curve_road_width_m : float
        Width of the curve's road, centred on the curve (the driver aims for its centre line).
    lead_in_s, run_out_s : float
        Straight driving before the curve (at the chosen speed) and after it.
    curve_transition_s : float
        The curve is entered and left through clothoids (curvature changing linearly) this long at
        the chosen speed, as test-track curves are built; the arc between has the radius.
    obstacle_speeds_kmh : tuple of float
        Obstacle-avoidance test: the instructed speeds (one run per speed per driver).
    obstacle_length_m, obstacle_width_m : float
        The obstacle (a box standing in the middle of the driver's lane).
    lane_width_m : float
        Two lanes of this width; the driver starts in the centre of the right one (y = 0).
    approach_s, approach_extra_m : float
        The obstacle's near face stands ``approach_s`` seconds at the instructed speed plus
        ``approach_extra_m`` ahead of the start.
    settle_s : float
        Straight driving after the return to the original lane.
    """

    curve_radii_m: tuple[float, ...] = (30.0, 50.0)
    curve_angle_deg: float = 180.0
    curve_road_width_m: float = 7.0
    lead_in_s: float = 2.0
    run_out_s: float = 2.0
    curve_transition_s: float = 1.5
    obstacle_speeds_kmh: tuple[float, ...] = (10.0, 30.0, 60.0, 80.0)
    obstacle_length_m: float = 4.0
    obstacle_width_m: float = 1.8
    lane_width_m: float = 3.5
    approach_s: float = 3.0
    approach_extra_m: float = 30.0
    settle_s: float = 2.0


@dataclass(frozen=True)
class Population:
    """How simulated drivers differ. Ranges are (low, high) of a uniform draw.

    Each driver has a latent boldness b in [0, 1]; their tolerances sit at
    ``low + (high - low) * clip(b + N(0, tolerance_scatter))`` of each range, so a bold driver is
    tolerant of everything, with some scatter.

    Attributes
    ----------
    lateral_acceleration_tolerance_mps2, lateral_jerk_tolerance_mps3, yaw_rate_tolerance_radps, yaw_acceleration_tolerance_radps2 : tuple of float
        What the driver accepts before feeling uneasy.
    tolerance_scatter : float
        Scatter of each tolerance about the driver's boldness.
    speed_judgement_sd : float
        Relative error (log-normal sd) of the speed a driver believes matches their tolerance.
    preview_time_s, steering_gain, reaction_delay_s : tuple of float
        The preview steering controller: the time over which the driver corrects a path error
        (sets the feedback's bandwidth), the gain on the anticipated curvature, and the reaction
        delay.
    steering_noise_curvature_1pm : tuple of float
        Sd of the driver's random steering corrections, as path curvature (1/m).
    own_last_point_factor_sd : float
        A driver's own last point to steer is the paper's distance times a log-normal factor
        with this sd, smaller for bolder drivers.
    onset_factor_median, onset_factor_sd : float
        Per run, steering starts at the driver's own last point to steer times a log-normal
        factor: median above 1 (most start before their last point), sd for the spread.
    lane_change_time_s : tuple of float
        The lane-change duration a driver prefers; shorter when the obstacle leaves no room.
    min_lane_change_length_m : float
        No driver plans a lane change shorter than this (at low speed a time-based length would be
        a sharp turn, not a lane change).
    clearance_margin_m : tuple of float
        Lateral margin the driver wants beside the obstacle.
    return_margin_m : tuple of float
        How far past the obstacle the driver waits before steering back.
    max_planned_acceleration_mps2 : float
        No driver plans a manoeuvre above this lateral acceleration, nor one that needs the steering
        faster than the plant's steering-rate limit (a run beyond either would be aborted on the
        track); a driver who would start too late starts at the latest feasible point instead.
    """

    lateral_acceleration_tolerance_mps2: tuple[float, float] = (2.5, 6.5)
    lateral_jerk_tolerance_mps3: tuple[float, float] = (5.0, 25.0)
    yaw_rate_tolerance_radps: tuple[float, float] = (0.25, 0.6)
    yaw_acceleration_tolerance_radps2: tuple[float, float] = (1.0, 4.0)
    tolerance_scatter: float = 0.15
    speed_judgement_sd: float = 0.1
    preview_time_s: tuple[float, float] = (0.7, 1.2)
    steering_gain: tuple[float, float] = (0.85, 1.15)
    reaction_delay_s: tuple[float, float] = (0.15, 0.35)
    steering_noise_curvature_1pm: tuple[float, float] = (0.0002, 0.0008)
    own_last_point_factor_sd: float = 0.15
    onset_factor_median: float = 1.2
    onset_factor_sd: float = 0.3
    lane_change_time_s: tuple[float, float] = (2.0, 4.0)
    min_lane_change_length_m: float = 15.0
    clearance_margin_m: tuple[float, float] = (0.2, 0.6)
    return_margin_m: tuple[float, float] = (1.0, 4.0)
    max_planned_acceleration_mps2: float = 8.0


@dataclass(frozen=True)
class Logger:
    """The data logger: rate, channel noise and bias (sd), quantisation, file formats.

    Noise and quantisation are in the logger's own units (km/h, g, deg/s, deg, m). Each session's
    logger draws its biases once (uniform within ± the given bias).

    Attributes
    ----------
    rate_hz : float
        Sample rate of every CSV channel and of the MDF4 dynamics group.
    gnss_rate_hz : float
        Rate of the position and heading group in MDF4 files (a GNSS receiver).
    mdf_every : int
        Every ``mdf_every``-th run of a session is written as MDF4, the others as CSV.
    steering_ratio : float
        Steering-wheel angle per road-wheel angle (the logger records the steering wheel).
    speed_noise_kmh, speed_quantum_kmh : float
    acceleration_noise_g, acceleration_bias_g, acceleration_quantum_g : float
    yaw_rate_noise_degps, yaw_rate_bias_degps, yaw_rate_quantum_degps : float
    steering_wheel_noise_deg, steering_wheel_quantum_deg : float
    position_noise_m, position_quantum_m : float
    heading_noise_deg, heading_quantum_deg : float
    """

    rate_hz: float = 100.0
    gnss_rate_hz: float = 20.0
    mdf_every: int = 4
    steering_ratio: float = 16.0
    speed_noise_kmh: float = 0.05
    speed_quantum_kmh: float = 0.01
    acceleration_noise_g: float = 0.002
    acceleration_bias_g: float = 0.003
    acceleration_quantum_g: float = 0.0001
    yaw_rate_noise_degps: float = 0.05
    yaw_rate_bias_degps: float = 0.1
    yaw_rate_quantum_degps: float = 0.01
    steering_wheel_noise_deg: float = 0.2
    steering_wheel_quantum_deg: float = 0.1
    position_noise_m: float = 0.02
    position_quantum_m: float = 0.001
    heading_noise_deg: float = 0.1
    heading_quantum_deg: float = 0.01


@dataclass(frozen=True)
class Rater:
    """How a simulated driver answers the five questionnaire items (see ``docs/simulated-data.md``).

    Each answer is ``top - sum_k s_ik * h(u_k) + leniency + mood + noise``, rounded and clipped to
    the scale, where u_k are the run's strains relative to the driver's tolerances and
    h(u) = u^2 up to the tolerance (u = 1), 2u - 1 beyond (unease grows steadily, not explosively).

    Attributes
    ----------
    top : float
        The answer to a run with no strain at all.
    sensitivity : tuple of tuple of float
        Row i: item i's sensitivity to each strain, in the order of ``STRAINS``
        (``fieldsim.rater``).
    sensitivity_sd : float
        Log-normal sd of each driver's personal factor on each item's sensitivities.
    leniency_sd, mood_sd, answer_noise_sd : float
        A driver's answer style (per driver), their state on one run (per run, all items), and
        each answer's own noise.
    comfortable_clearance_m : float
        Lateral clearance to the obstacle below which a driver feels the near miss.
    dwell_fraction, dwell_tolerance_s : float
        Time with |a_y| above ``dwell_fraction`` of the driver's tolerance is a strain, 1 at
        ``dwell_tolerance_s``.
    """

    top: float = 9.6
    sensitivity: tuple[tuple[float, ...], ...] = (
        (1.6, 0.3, 0.5, 0.2, 1.0, 0.5, 0.5),
        (2.5, 0.5, 0.3, 0.2, 0.3, 1.0, 0.2),
        (0.5, 2.0, 0.3, 1.5, 0.5, 0.3, 0.2),
        (0.8, 0.5, 2.0, 1.0, 0.5, 0.3, 0.3),
        (1.2, 0.8, 0.8, 0.6, 3.0, 0.6, 2.0),
    )
    sensitivity_sd: float = 0.25
    leniency_sd: float = 0.7
    mood_sd: float = 0.4
    answer_noise_sd: float = 0.6
    comfortable_clearance_m: float = 1.0
    dwell_fraction: float = 0.7
    dwell_tolerance_s: float = 10.0


@dataclass(frozen=True)
class SimulationSettings:
    """Everything ``drivefeel simulate-sessions`` uses.

    Attributes
    ----------
    vehicle : str
        Vehicle preset (``vehicle.params.PRESETS``).
    plant : PlantSettings
        The plant the simulated drivers drive: CommonRoad's multi-body model, with the steering
        rate a human reaches in an evasive manoeuvre (0.9 rad/s at the road wheels, about
        800 deg/s at the steering wheel) instead of a steering motor's limit.
    first_date : str
        ISO date of the first simulated track day; the obstacle test is the day after.
    design, population, logger, rater
        See the classes.
    """

    vehicle: str = "bmw_320i"
    plant: PlantSettings = field(default_factory=lambda: PlantSettings(steer_rate_limit_radps=0.9))
    first_date: str = "2026-11-23"
    design: TestDesign = field(default_factory=TestDesign)
    population: Population = field(default_factory=Population)
    logger: Logger = field(default_factory=Logger)
    rater: Rater = field(default_factory=Rater)
