"""The MPC's settings: the driving styles and weights (``[planner]``), the planner's horizon,
limits and solver, the tracker's, and the prediction model's discretisation.

Light on purpose (dataclasses only, no CasADi): :mod:`drivefeel.settings` gathers them into the
one settings tree, and loading the settings must not import a solver.

A style sets the obstacle-field weight S and the confidence weight R of every run; weights given
one by one (``--set planner.S=60``) override the style's; the S sweep varies S on top of both.
The ``default`` style changes nothing, so each scenario keeps its own weights (the
double-obstacle scenario its S = 20).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from planner.fields import FieldSettings
from vehicle.steering_point import PhysicalLimits

#: The NLP solvers the planner can use (CasADi ``nlpsol`` plugins).
PLANNER_SOLVERS = ("fatrop", "ipopt")
#: The tracker's active-set QP solvers (CasADi ``conic`` plugins).
TRACKER_SOLVERS = ("daqp", "qpoases")


@dataclass(frozen=True)
class DrivingStyle:
    """A named pair of weights for the planner's cost (``None``: the scenario's own)."""

    S: float | None
    R: float | None
    description: str


#: The named driving styles. The paper finds that a larger S suits prudent drivers (they steer
#: earlier and pass wider) and sweeps S from 30 to 80; the styles take the ends of that sweep and
#: weigh the occupant's confidence more (prudent) or less (brisk) than the default R = 10.
DRIVING_STYLES = {
    "prudent": DrivingStyle(S=80.0, R=20.0, description="passes wider and steers earlier, as far as the planner's horizon lets it (S = 80, the top of the paper's sweep); confidence weighs twice the default (R = 20)"),
    "default": DrivingStyle(S=None, R=None, description="each scenario's own weights (S = 50 and R = 10 unless the scenario says otherwise)"),
    "brisk": DrivingStyle(S=30.0, R=5.0, description="passes closer and steers later, as far as the planner's horizon lets it (S = 30, the bottom of the paper's sweep); confidence weighs half the default (R = 5)"),
}


@dataclass(frozen=True)
class PlannerConfig:
    """The ``[planner]`` settings: a driving style and weights that override it.

    Attributes
    ----------
    style : str
        One of :data:`DRIVING_STYLES`.
    Q, S, L, R : float or None
        Tracking, obstacle field, road field and confidence weights; ``None`` keeps the style's
        (or, for the default style, the scenario's).
    """

    style: str = "default"
    Q: float | None = None
    S: float | None = None
    L: float | None = None
    R: float | None = None

    def __post_init__(self):
        if self.style not in DRIVING_STYLES:
            raise ValueError(f"unknown driving style {self.style!r}; known: {', '.join(DRIVING_STYLES)}")
        for name in ("Q", "S", "L", "R"):
            value = getattr(self, name)
            if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0):
                raise ValueError(f"weight {name} must be a number >= 0, got {value!r}")

    def overrides(self) -> dict[str, float]:
        """The weights this configuration sets: the style's, then the ones given one by one."""
        style = DRIVING_STYLES[self.style]
        chosen = {"S": style.S, "R": style.R} | {name: getattr(self, name) for name in ("Q", "S", "L", "R") if getattr(self, name) is not None}
        return {name: float(value) for name, value in chosen.items() if value is not None}


@dataclass(frozen=True)
class PredictionSettings:
    """How the prediction model is discretised.

    Attributes
    ----------
    stability_fraction : float
        Fraction of RK4's stability bound allowed for ``h |lambda|`` of the stiffest mode (RK4
        substeps, the reference discretisation). Below 1 the discretisation has a margin, and it
        also keeps the damping of the fast modes close to the exact damping.
    quadrature_step_s : float
        Largest spacing of Simpson's nodes for the position in :func:`planner.prediction.discrete`
        (0.05 s: 5 nodes per 0.1 s step).
    """

    stability_fraction: float = 0.5
    quadrature_step_s: float = 0.05


@dataclass(frozen=True)
class ComfortLimits:
    """The comfort tier of the planner's state limits: soft, beneath the vehicle's.

    The defaults are nuPlan's ``ego_is_comfortable`` thresholds (nuplan-devkit,
    ``nuplan/planning/metrics/evaluation_metrics/common/ego_*``; the planner's prediction model
    holds its speed, so the longitudinal ones do not apply): lateral acceleration 4.89 m/s², jerk
    8.37 m/s³ (here the lateral jerk), yaw rate 0.95 rad/s and yaw acceleration 1.93 rad/s². A
    plan may go beyond them where the road and the obstacles leave no gentler way, at
    ``slack_weight`` per unit (linear and quadratic, in m/s² of lateral acceleration, each limit
    scaled to it), a tenth of the vehicle limits' weight, so the vehicle's limits give way last.
    The closed loop's summary counts the plans that used more than comfort.
    """

    lateral_acceleration_mps2: float = 4.89
    lateral_jerk_mps3: float = 8.37
    yaw_rate_radps: float = 0.95
    yaw_acceleration_radps2: float = 1.93
    slack_weight: float = 1e2

    def __post_init__(self):
        if min(self.lateral_acceleration_mps2, self.lateral_jerk_mps3, self.yaw_rate_radps, self.yaw_acceleration_radps2) <= 0 or self.slack_weight < 0:
            raise ValueError("the comfort limits must be > 0 and their slack weight >= 0")


@dataclass(frozen=True)
class PlannerSettings:
    """The planner's horizon, limits and solver.

    Attributes
    ----------
    horizon_steps, dt_s, fine_steps : int, float, int
        N = 30 steps; the first ``fine_steps`` (10) are ``dt_s`` (0.1 s) long, where the tracker
        follows the plan and the manoeuvre is shaped; the rest share what is left of the
        horizon's time, never shorter than ``dt_s`` (a uniform horizon when that is all it needs).
    perception_range_m : float
        How far ahead the planner sees (100 m): an obstacle whose near face is farther than this
        from the car's front is not in its problem (no field, no keep-out, no last point to
        steer). The horizon reaches this distance at speed (see ``max_horizon_s``): at 80 and
        60 km/h it spans 4.5 and 6 s (coarse steps of 0.18 and 0.25 s).
    max_horizon_s : float
        The horizon's longest time (6 s): below 60 km/h it ends short of the perception range
        (50 m at 30 km/h, 25 m, the minimum, at 10 km/h in 9 s), where 100 m would take 12 and
        36 s of coarse steps, and the coarse steps made solves slow (12 s at 30 km/h: 35 ms
        median with RK4 substeps).
    min_horizon_m : float
        The horizon spans at least this distance: at 10 km/h, 3 s are 8.3 m, shorter than the
        space kept out beside an obstacle, and a plan that never saw the whole manoeuvre swerved
        to 0.7 rad of heading.
    replan_period_s : float
        Time between two solves, by which the warm start is shifted.
    heading_weight, steer_rate_weight : float
        Inside ``J_track``, relative to the squared lateral offset (m^2). The heading's follows
        Bryson's rule: 0.2 rad of heading (a brisk lane change's) costs as much as 1 m of offset.
        With 1 instead, the cost made lane changes late and abrupt: 0.53 rad of heading at
        10 km/h, which the car overshot off the road in closed loop.
    max_lateral_acceleration_mps2, max_sideslip_rad, max_yaw_rate_radps : float
        Vehicle-state limits (soft, heavy: ``slack_weight``).
    comfort : ComfortLimits
        The comfort tier beneath them (soft, lighter).
    slack_weight : float
        Penalty per unit of slack on a soft constraint, linear and quadratic.
    onset_steer_rad : float
        At the last point to steer the steering must be at least this far towards the passing side.
    approach_heading_tolerance_rad : float
        Before it is beside an obstacle in its lane, the ego may head towards the closed side by
        at most this much.
    fields : FieldSettings
        Shape of the potential fields and of the keep-out.
    limits : PhysicalLimits
        What the physical last point to steer assumes.
    prediction : PredictionSettings
        How the prediction model is discretised.
    max_iterations : int
        The solver's iteration limit.
    tolerance : float
        The solver's convergence tolerance: 1e-4 (both solvers default to 1e-8). The plans are
        in metres and radians. Against 1e-6, measured on the receding-horizon runs of
        ``bench/planner.py`` (fatrop, 130-190 solves each): planner A's iterations fell by a third
        (30 km/h 1271 to 842 in all, 60 km/h 901 to 646, the obstacle in the 50 m curve 1453 to
        1033, the overtaking curve 1605 to 1129), its paths moved by at most 3.2 mm and its
        median plan cost by at most 0.02 %; planner B's (the bench's stand-in champion) fell by a
        quarter, its paths moved by at most 10 mm (5 mm on the straight roads) and its median
        cost by at most 0.2 %.
    barrier_init : float
        fatrop's initial barrier parameter: 1e-3 instead of its 1e-1, since every solve but the
        first starts from the shifted previous solution, close to the new one. With the
        tolerance above it took fatrop from 8-9 to 6-7 iterations and its median solve down by
        a quarter (6.1 to 4.9 ms at 30 km/h, 4.7 to 3.7 ms at 60 km/h, interpreted). With the
        dual start (``dual_start_floor``), 1e-5 cuts planner B's iterations further (docs/planner.md:
        five bundled closed loops 8448 against 6428, 10 km/h 3624 against 1539) but not A's
        (3730 against 3872), and its cold first solve on ZAM_Over-1_1 failed in fatrop and its
        twin (IPOPT took over); 1e-4 gave 4196 and 7161.
    dual_start_floor : float
        The least scale of an inequality row in the dual start (:meth:`PathPlanner._dual_start`),
        in (0, 1]: each row is multiplied by its multiplier in the last solve, at least this and
        at most its reciprocal (uncapped, a wall across the road hung fatrop). fatrop ends a
        solve when each row's residual is below ``tolerance`` in the row's scaled units, so a row
        at the floor may end up to ``tolerance / dual_start_floor`` (here 1e-2 m, m/s^2 or rad)
        beyond its bound in its own units; measured on the five closed loops, at most 1e-5.
        Their iterations (planner A, B; 4561 and 9045 without the dual start): floor 1e-1 4076
        and 8399, 1e-2 3730 and 8448, 1e-3 3552 and 8226; 1e-3 would allow 0.1 m.
    solver : str
        "fatrop" or "ipopt". Measured on this 2-core machine (``bench/planner.py``, a
        receding-horizon run of 130 solves at 30 km/h and 110 at 60 km/h), median / p95 per
        solve: fatrop 3.9 / 6.6 ms and 2.9 / 5.0 ms interpreted, 2.4 / 4.1 ms and 2.4 / 3.7 ms
        compiled, in 6 iterations (16 at most); IPOPT 12.1 / 16.5 ms and 9.3 / 13.9 ms
        interpreted, 8.6 / 13.7 ms and 9.0 / 15.2 ms compiled (its own linear algebra dominates
        it), in 8-9 iterations. Both give the same plan (to 2.5e-7 m). ``sqpmethod`` was tried
        and left out: with qrqp it failed on most solves (up to 67 s each), with OSQP it took
        80 ms, and with DAQP it failed every solve (the exact Hessian is indefinite).
    compile : bool
        Generate C for the NLP's functions, compile it and load it from the cache
        (:mod:`planner.codegen`). It costs gcc once per distinct problem (the obstacles, road
        and weights are constants in the source, so every scenario and every weight has its own
        library): on single_obstacle_30kmh 4.5 s without a confidence model and 28 s with the
        bench's stand-in (9.5 and 56 s while the library held CasADi's AD of the NLP instead of
        the stages' own derivatives), and saves 6-9 ms per closed-loop solve against the
        interpreted solver (``bench/scenarios.py``, single_obstacle_30kmh and
        curve_30m_41kmh_obstacle, planner A, on a loaded 2-core machine), so it pays after some
        750 solves without a model and 5000 with one (5 and 35 closed-loop runs of one
        scenario). Off by default, so that a test run or a one-off evaluation does not wait for
        the compiler; the benchmark and repeated
        evaluations turn it on. The cold first solve (4-9 ms) is below 50 ms either way; the
        compile is not part of it.
    compiler : str
        The C compiler (a name on PATH or a path); empty: ``$DRIVEFEEL_CC``, else gcc, cc or
        clang. A missing or failing one falls back to the interpreted solver.
    compile_flags : tuple of str
        -O1: gcc takes 5.5 s against 8.8 s at -O2 and 9.4 s at -O3, for solves within the
        machine's noise of theirs (3.6-4.4 ms at -O1, 3.4-4.9 ms at -O2 and -O3).
    """

    horizon_steps: int = 30
    dt_s: float = 0.1
    fine_steps: int = 10
    perception_range_m: float = 100.0
    max_horizon_s: float = 6.0
    min_horizon_m: float = 25.0
    replan_period_s: float = 0.1
    heading_weight: float = 25.0
    steer_rate_weight: float = 0.1
    max_lateral_acceleration_mps2: float = 8.0
    max_sideslip_rad: float = 0.1
    max_yaw_rate_radps: float = 0.8
    comfort: ComfortLimits = ComfortLimits()
    slack_weight: float = 1e3
    onset_steer_rad: float = 0.005
    approach_heading_tolerance_rad: float = 0.01
    fields: FieldSettings = FieldSettings()
    limits: PhysicalLimits = PhysicalLimits()
    prediction: PredictionSettings = PredictionSettings()
    max_iterations: int = 200
    tolerance: float = 1e-4
    barrier_init: float = 1e-3
    dual_start_floor: float = 1e-2
    solver: str = "fatrop"
    compile: bool = False
    compiler: str = ""
    compile_flags: tuple[str, ...] = ("-O1",)

    def __post_init__(self):
        if self.solver not in PLANNER_SOLVERS:
            raise ValueError(f"solver must be one of {PLANNER_SOLVERS}, got {self.solver!r}")
        if not (1 <= self.fine_steps <= self.horizon_steps) or not (self.dt_s > 0 and self.perception_range_m > 0 and self.max_horizon_s > 0 and 0 < self.dual_start_floor <= 1):
            raise ValueError("fine_steps must be in [1, horizon_steps]; dt_s, perception_range_m and max_horizon_s must be > 0, dual_start_floor in (0, 1]")

    def step_times_s(self, speed_mps: float):
        """The horizon's step lengths at ``speed_mps`` (``horizon_steps`` of them; see above)."""
        distance = max(self.min_horizon_m, self.perception_range_m)
        total = max(min(distance / speed_mps, self.max_horizon_s), self.min_horizon_m / speed_mps, self.horizon_steps * self.dt_s)
        coarse = self.horizon_steps - self.fine_steps
        fine_dt = self.dt_s if coarse else total / self.horizon_steps
        coarse_dt = (total - self.fine_steps * fine_dt) / coarse if coarse else fine_dt
        return (fine_dt,) * self.fine_steps + (max(coarse_dt, fine_dt),) * coarse


@dataclass(frozen=True)
class TrackerSettings:
    """Horizon, weights and solver of the path tracker.

    The weights follow Bryson's rule: each is one over the square of the deviation that is worth
    one unit of cost, which puts a metre of lateral error and a radian of steering on one scale.

    Attributes
    ----------
    horizon_steps : int
        Steps of the prediction horizon, N.
    dt_s : float
        Step of the horizon and period of the control loop: 0.02 s (50 Hz, as the method asks of
        a tracker). With N = 50 the horizon previews 1 s, 17 m at 60 km/h. The preview matters
        more than the step: with N = 20 at 0.02 s (0.4 s) the tracker cut a 50 m bend at 30 km/h
        by 7 cm instead of 3 cm and overshot a 0.5 m offset at 130 km/h by 9 cm instead of 5 cm,
        and N = 25 (0.5 s, 1.4 m at 10 km/h) ran the 10 km/h avoidance off the road in closed
        loop. The exact discretisation puts no bound on the step.
    lateral_error_weight_1pm2 : float
        Weight on ``e_y``: 1 / (0.2 m)^2.
    heading_error_weight_1prad2 : float
        Weight on ``e_psi`` minus its steady value: 1 / (0.05 rad)^2.
    steer_rate_weight_s2prad2 : float
        Weight on the steering rate: 1 / (0.2 rad/s)^2, half the actuator's limit. The cost sums
        the increments per step, so each weighs this over ``dt_s``^2 (1e4 per rad^2 at 0.05 s):
        the cost then means the same at any step. It must be positive, which keeps the QP
        strictly convex.
    steer_weight_1prad2 : float
        Weight on the steering angle minus the steady angle: 1 / (1 rad)^2, a light regulariser.
    solver : {"daqp", "qpoases"}
        The active-set QP solver (a CasADi ``conic`` plugin). DAQP is the default. On the
        tracker's QPs it took half of qpOASES's time inside the solver (median 12 vs 24 us),
        with the same solutions. CasADi's DAQP interface reports no iteration count, and qpOASES
        prints its licence banner for every solver it builds.
    """

    horizon_steps: int = 50
    dt_s: float = 0.02
    lateral_error_weight_1pm2: float = 25.0
    heading_error_weight_1prad2: float = 400.0
    steer_rate_weight_s2prad2: float = 25.0
    steer_weight_1prad2: float = 1.0
    solver: Literal["daqp", "qpoases"] = "daqp"

    def __post_init__(self):
        if self.horizon_steps < 1 or not self.dt_s > 0:
            raise ValueError("the horizon needs at least one step and a positive dt_s")
        if min(self.lateral_error_weight_1pm2, self.heading_error_weight_1prad2, self.steer_weight_1prad2) < 0 or not self.steer_rate_weight_s2prad2 > 0:
            raise ValueError("the weights must be >= 0, the steering rate's > 0")
        if self.solver not in TRACKER_SOLVERS:
            raise ValueError(f"unknown tracker solver {self.solver!r}; known: {', '.join(TRACKER_SOLVERS)}")
