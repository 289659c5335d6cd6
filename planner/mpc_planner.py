"""The local path planner: a nonlinear MPC in CasADi, solved with fatrop (or IPOPT).

Over a horizon of N steps of the prediction model (:mod:`planner.prediction`, the dynamic
single-track model at the car's speed) it minimises

``Q J_track + S J_obstacle + L J_road + R J_confidence``

- ``J_track``: squared offset from the original lane's centre and heading, plus a little
  steering rate (smoothness);
- ``J_obstacle``: the obstacles' potential field at every predicted point (:mod:`planner.fields`);
- ``J_road``: the road-edge field, flat inside the lane;
- ``J_confidence``: the confidence model's smooth cost (:mod:`models.cost`, loaded from the export
  JSON) of the predicted five indices at every point; absent (R = 0) without a model.

Constraints: the model's dynamics (multiple shooting), the steering angle and rate as bounds, and
as soft constraints (slack, heavily penalised; hard ones made solves infeasible in a prototype):
lateral acceleration, sideslip, yaw rate, the road edges (for the footprint's corners, less the
road field's edge margin, so that a plan pushed towards an edge by an obstacle's field still
keeps its corners on the road; on the centre and the width alone, a plan that ended heading back
across its lane at 0.26 rad, at 60 km/h with a confidence model, put a corner 0.2 m off it),
a keep-out beside each obstacle (the field alone can be tunnelled through between prediction
points), and the last point to steer: at the first predicted point at or past the larger last
point to steer (:func:`vehicle.steering_point.required_onset_m`), the steering must point to the
passing side. The slacks come in three groups per stage (:data:`SLACK_GROUPS`): the
vehicle-state limits, the road edges, and the avoidance constraints.

Passing sides are decided before the solve, one per obstacle: for an obstacle in the ego's
lane, the side with more room between the obstacle and the road edge; for one beside the lane,
the lane's side. A centred obstacle makes the side a saddle point of the cost (a
prototype flipped to "stay in lane" on a tiny change of the initial guess), so the keep-out is
one-sided: at every predicted point whose position along the road lies beside the obstacle
(combined half-length plus the longitudinal margin, judged on the warm start's positions), the
ego's near side, its heading included, must clear the obstacle grown by the margins on the
passing side, at both ends of the stretch of that side beside it (:meth:`PathPlanner._side_clearances`).
Those constraints are linear in y and the heading, so no solve can slip to the other side. The first initial guess is a
lane change to the first obstacle's side (on a bend, in steady cornering); later solves
warm-start from the previous solution, its states, inputs and slacks, moved on by the time since
it (:meth:`PathPlanner._warm_start`). fatrop takes only this primal start: CasADi's interface
hands it no multipliers, and fatrop starts every bound multiplier at one and the equality
multipliers at their least-squares estimate.

Solvers: the NLP is laid out stage by stage (see :meth:`PathPlanner._build`), which lets fatrop,
an interior-point method that factorises the KKT system by a Riccati recursion over the stages,
solve it 2-4 times faster than IPOPT's general sparse factorisation, to the same plan (closed
runs agree to 1.4e-4 m in position, 2.2e-4 m/s in lateral velocity on the long horizon). fatrop drops Hessian entries that couple two stages; the one such term is
the confidence cost at the last point (it reads the last input), so with a confidence model its
Newton steps there are inexact, while its gradients, and so the optimum, are exact. The NLP's
functions can be compiled to C (:mod:`planner.codegen`), which the planner does when
``PlannerSettings.compile`` is set, falling back to the interpreted functions whenever that fails.

Road-aligned coordinates: the planner plans in the frame of the ego lane's centre line
(:attr:`planner.scenario.Scenario.frame`: the road's exact reference curve offset to the lane
where the road was built from one, else a smoothing spline through the lane's polyline, both with
continuous curvature): arc length ``s``, offset ``d`` and heading error (:data:`planner.prediction.ROAD_STATES`),
with the road's curvature entering the prediction (each step's mean curvature, from the warm
start's positions along the road) and the tracking cost (the steady heading error a bend calls
for, and the steady steering that the last point to steer is measured from). The road's edges are
bounds on ``d`` at each predicted point's ``s`` (parameters of the solve), and the obstacles are
placed by their centre's ``(s, d)`` and their heading relative to the road there
(:meth:`PathPlanner.in_frame`), so the fields, keep-outs, sides and masks above read ``x`` as ``s``
and ``y`` as ``d``. On a straight road along x this is the Cartesian problem: ``s = x - x_start``,
``d = y - y_lane``. The plan's states come back in the plant's coordinates. Kept in the frame
rather than Cartesian: the road edges and the lane stay linear bounds and squares in ``d`` on any
bend, where in Cartesian coordinates each would need the projection onto the curve inside the NLP.

This module is the planner alone; the closed loop with the path tracker and the plant comes with
:mod:`drivefeel.experiments.closedloop`.
"""

from __future__ import annotations

import dataclasses
import math
import os
import subprocess
import time
from dataclasses import dataclass, field

import casadi
import numpy as np
import shapely

from planner import blasfeo, codegen, fields, prediction
from planner.mpc_tracker import steady_state_per_curvature
from planner.scenario import Scenario, StaticObstacle
from planner.settings import PlannerSettings
from schemas.signals import INDEX_COLUMNS, LATERAL_INDICES
from vehicle.params import VehicleParams
from vehicle.steering_point import lateral_offset_needed_m, required_onset_m

#: The soft constraints' groups; each stage has one slack per group, the group's largest violation
#: (an exact L-infinity penalty). fatrop counts slacks as controls, and its work grows with their
#: number: with one slack per constraint (8 a stage with two obstacles) its compiled median solve
#: was 3.0 ms at 30 and 60 km/h, with these three 2.4-2.5 ms, for the same paths to the millimetre.
SLACK_GROUPS = ("vehicle_state", "road_edge", "avoidance", "comfort")
#: The rows of :data:`SLACK_GROUPS` whose constraints are heavy (all but comfort).
HEAVY_GROUPS = [i for i, group in enumerate(SLACK_GROUPS) if group != "comfort"]
#: The status of a plan that IPOPT solved after fatrop failed (:meth:`PathPlanner.plan`).
RESCUED = "rescued by ipopt"
#: In the status of a plan solved a second time, insisting on the heavy constraints (:data:`HEAVY_INSISTS`).
SAFETY_INSISTED = "safety insisted"
#: The lateral indices whose peaks over the manoeuvre the confidence term reads (an epigraph).
PEAK_INDICES = LATERAL_INDICES
#: The parameters of each moving obstacle at each predicted point (:meth:`PathPlanner._moving_rows`).
MOVING_ROWS = 5
#: The goal's parameters at each predicted point (:meth:`PathPlanner._goal_rows`): whether the
#: point is the goal's deadline point, and the goal region's band of offsets there (low, high).
GOAL_ROWS = 3
#: Stations along the frame this far apart carry the goal region's band of offsets.
GOAL_STATION_STEP_M = 0.5
#: A plan that gave up more than this of a heavy soft constraint (the vehicle's limits, the road
#: edges, the keep-outs, the last point to steer, the goal; in their units: m/s^2, m, rad) is
#: solved again with the heavy slacks' penalty times :data:`HEAVY_INSISTS`.
HEAVY_SLACK_TOLERANCE = 1e-3
#: The heavy penalty's factor in that second solve: the heavy constraints held as near hard, while
#: comfort and the confidence term keep their weights against tracking and the fields, so the plan
#: stays as gentle as they allow. The heavy slacks' weight (1e3) is 10 times comfort's (1e2), not
#: enough where the comfort slacks a safe path needs are spread over many stages and a keep-out's
#: over a few (or where the confidence term weighs against it, with a model): ZAM_Over-1_1's
#: first plan gave up 1.13 m of the obstacle's keep-out at no vehicle slack and ran into it, so the
#: loop braked (the same solve with heavy weights of 1e4 gave up 0.62 m, with 1e5 none, within the
#: vehicle's limits). Cutting comfort's penalty instead (to 1 %) kept the keep-outs too but let
#: the plans swerve at will: a lateral jerk of 34 m/s^3 on ZAM_Over-1_1.
HEAVY_INSISTS = 1e2
#: The epigraph's tightening: this much confidence cost per peak the size of the model's
#: ``peak_scale`` (the training domain's largest), a thousandth of the class costs' range.
TIGHTENING = 1e-3


def _resampled(rows: np.ndarray, times_s: np.ndarray, at_s: np.ndarray) -> np.ndarray:
    """Each row of ``rows`` (given at ``times_s``) at the times ``at_s``, held beyond the ends."""
    return np.array([np.interp(at_s, times_s, row) for row in rows])


def library_key(nlp: dict, own: dict[str, casadi.Function], solver: str, options: dict) -> str:
    """What determines the C source of the compiled solver (:meth:`PathPlanner._create_solver`),
    to name its library by: the NLP and the planner's own derivative functions as CasADi
    serializes them (the whole expression graphs with their constants, the same from one process
    to the next), the solver and its options, and CasADi's version, whose code generator and
    solver plugin derive the rest. Cheaper than the source, which a cached library then does not
    need: for planner B 0.23 s against 0.9 s of the symbolic solver and the code generator."""
    functions = [casadi.Function("nlp", [nlp["x"], nlp["p"]], [nlp["f"], nlp["g"]]), *(own[name] for name in sorted(own))]
    return "\0".join([casadi.__version__, solver, repr(sorted(options.items())), *(f.serialize() for f in functions)])


def _stage_derivatives(z, p, W, X_next, Q, stages, n_x: int) -> dict[str, casadi.Function]:
    """The NLP's objective and its gradient, the constraint Jacobian and the Lagrangian's Hessian
    (CasADi's ``nlp_f``, ``nlp_grad_f``, ``nlp_jac_g`` and ``nlp_hess_l``, same inputs and outputs)
    assembled from each stage's own, which its SX functions give in closed form (``stages``: the
    cost and its gradient, the Jacobian, the Hessian of each stage): stage k's constraints depend on
    its variables ``W[k]`` and the next state ``X_next[k]`` (which follow in z), its Lagrangian is
    quadratic in ``W[k]`` alone (the next state enters linearly). CasADi's AD of the MX graph
    instead runs 15 forward directions (the Jacobian's colours) and 6 forward-over-adjoint ones
    (the Hessian's) through every stage, and its objective evaluates the dynamics too."""
    costs = [cost(W[k], Q[k]) for k, (cost, _, _) in enumerate(stages)]
    lam_f = casadi.MX.sym("lam_f")
    jacobians = [jac(W[k], X_next[k], Q[k]) for k, (_, jac, _) in enumerate(stages)]
    sizes = [c.shape[0] for c, _ in jacobians]
    lam_g = casadi.MX.sym("lam_g", sum(sizes))
    rows = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
    n_z, g, blocks, gradients, hessians = z.shape[0], [], [], [], []
    for k, ((c, jacobian), (_, _, hess)) in enumerate(zip(jacobians, stages)):
        start = k * W[0].shape[0]
        blocks.append(casadi.horzcat(casadi.MX(c.shape[0], start), jacobian, casadi.MX(c.shape[0], n_z - start - jacobian.shape[1])))
        g.append(c)
        before = lam_g[rows[k - 1] : rows[k - 1] + n_x] if k else casadi.MX(0, 1)
        gradient, hessian = hess(W[k], X_next[k], Q[k], lam_f, lam_g[rows[k] : rows[k + 1]], before)
        gradients.append(gradient)
        hessians.append(hessian)
    return {
        "nlp_f": casadi.Function("nlp_f", [z, p], [sum(f for f, _ in costs)], ["x", "p"], ["f"]),
        "nlp_grad_f": casadi.Function("nlp_grad_f", [z, p], [casadi.vertcat(*[gradient for _, gradient in costs])], ["x", "p"], ["grad_f_x"]),
        "nlp_jac_g": casadi.Function("nlp_jac_g", [z, p], [casadi.vertcat(*g), casadi.vertcat(*blocks)], ["x", "p"], ["g", "jac_g_x"]),
        "nlp_hess_l": casadi.Function("nlp_hess_l", [z, p, lam_f, lam_g], [casadi.vertcat(*gradients), casadi.diagcat(*hessians)], ["x", "p", "lam_f", "lam_g"], ["grad_gamma_x", "hess_gamma_x_x"]),
    }


@dataclass
class Plan:
    """One solve: the predicted states (N+1 x 6), inputs (N), outputs and the solver's report; the
    largest comfort slack, and with a confidence model the epigraph's peaks of :data:`PEAK_INDICES`
    at the last stage (what the confidence term rated)."""

    states: np.ndarray
    inputs: np.ndarray
    success: bool
    status: str
    iterations: int  # of every solve the plan took: a failed one, the twin's, IPOPT's
    solve_time_s: float
    cost: float
    comfort_excess_mps2: float = 0.0
    peaks: np.ndarray = field(default_factory=lambda: np.zeros(0))
    safety_insisted: bool = False  # solved again with the heavy constraints insisted on (see HEAVY_INSISTS)


class PathPlanner:
    """The MPC planner of one scenario (its road, obstacles, speed and weights).

    After construction, ``backend`` is "compiled" or "interpreted", ``backend_reason`` says why
    (the library's path, or why compiling was off or failed), ``compile_time_s`` is the
    compiler's wall time (0 when it did not run) and ``linear_algebra`` says which BLASFEO fatrop
    runs on (:func:`planner.blasfeo.load`; "" for IPOPT). ``confidence_term`` is R J_confidence
    as the NLP poses it, a CasADi function of the last stage's peaks (None without a model), for
    restatements of the problem to pose the same term.

    Parameters
    ----------
    scenario : Scenario
        Road (straight or curved), static obstacles, ego speed, weights.
    vehicle : VehicleParams
        The prediction model's vehicle.
    confidence : models.export.ConfidenceModel or None
        The champion's export; ``None`` (or weight R = 0) leaves ``J_confidence`` out.
    settings : PlannerSettings
    """

    def __init__(self, scenario: Scenario, vehicle: VehicleParams, confidence=None, settings: PlannerSettings = PlannerSettings()):
        self.scenario, self.vehicle, self.settings = scenario, vehicle, settings
        self.speed_mps = scenario.ego.speed_mps
        self.step_times_s = settings.step_times_s(self.speed_mps)
        self.times_s = np.concatenate([[0.0], np.cumsum(self.step_times_s)])  # of the N + 1 predicted points
        self.horizon_m = float(self.times_s[-1] * self.speed_mps)
        self.uses_confidence = confidence is not None and scenario.weights.R > 0
        if self.uses_confidence:
            wrong = {name: getattr(confidence.aggregates, name) for name in PEAK_INDICES if getattr(confidence.aggregates, name) != "peak_abs"}
            if wrong:
                raise ValueError(f"the planner reads a manoeuvre's lateral indices as peaks (peak_abs); the confidence model aggregates {', '.join(f'{k} as {v}' for k, v in wrong.items())}")
        self.frame = scenario.frame
        self._edges_d_m = tuple(self._along_frame(edge) for edge in (scenario.road.right_edge_xy_m, scenario.road.left_edge_xy_m))
        self.obstacles = tuple(self.in_frame(o) for o in scenario.obstacles)
        self.moving = scenario.moving
        steady = steady_state_per_curvature(vehicle, self.speed_mps)
        self._heading_per_curvature, self._steer_per_curvature = float(steady[1]), float(steady[4])
        self._steady_per_curvature = np.asarray(steady, float)[1:]  # heading error, vy, yaw rate, steering (LINEAR)
        self.obstacle_sides = np.array([self._passing_side(o) for o in self.obstacles])
        in_the_way = [i for i, o in enumerate(self.obstacles) if self.in_the_way(o)]
        first = min(in_the_way, key=lambda i: self.obstacles[i].x_m, default=None)
        self.side = float(self.obstacle_sides[first]) if first is not None else 1.0
        heavy, comfort = max(settings.slack_weight, 1.0), max(settings.comfort.slack_weight, 1.0)
        self._slack_scale = np.array([heavy, heavy, heavy, comfort])  # per SLACK_GROUPS (see _build)
        self._goal_band = self._goal_in_frame()
        self._confidence, self._twin, self._built_s = confidence, None, 0.0
        self._insisting = False  # whether the next plan starts with the twin (_insisted)
        self._build(confidence)
        self._solution: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None  # the last success's states, inputs and slacks
        self._solved_at_s = 0.0  # and the scenario time it planned from
        self._multipliers: np.ndarray | None = None

    def _densified_in_frame(self, line, step_m: float, least: int) -> tuple[np.ndarray, np.ndarray]:
        """``(s, d)`` in the frame of points along the shapely ``line`` every ``step_m`` or so (at least ``least``)."""
        xy = shapely.get_coordinates(shapely.line_interpolate_point(line, np.linspace(0.0, line.length, max(least, int(line.length / step_m) + 1))))
        return self.frame.to_frenet(xy[:, 0], xy[:, 1])

    def _along_frame(self, points_xy_m) -> tuple[np.ndarray, np.ndarray]:
        """A road edge as offsets along the frame: ``(s, d)`` of its points, densified, by s."""
        s, d = self._densified_in_frame(shapely.LineString(points_xy_m), 0.5, 2)
        order = np.argsort(s)
        return s[order], d[order]

    def _goal_in_frame(self) -> tuple[float, float, np.ndarray, np.ndarray, np.ndarray] | None:
        """A goal with a time window as ``(t0, t1, s, low, high)``: the goal region's band of
        offsets ``low..high`` across the road at stations ``s`` every :data:`GOAL_STATION_STEP_M`
        along the frame (NaN where the region is not beside the frame's line); None without such
        a goal. The region is read as the goal reads it: the car's centre inside it."""
        goal = self.scenario.goal
        if goal is None or goal.time_s is None:
            return None
        outlines = []
        for points in goal.outline_xy_m:
            outlines.append(shapely.Polygon(np.column_stack(self._densified_in_frame(shapely.LineString([*points, points[0]]), 0.25, 8))).buffer(0))
        region = shapely.union_all(outlines)
        s_low, _, s_high, _ = region.bounds
        stations = np.arange(s_low, s_high + GOAL_STATION_STEP_M, GOAL_STATION_STEP_M)
        low, high = np.full(stations.size, np.nan), np.full(stations.size, np.nan)
        for i, station in enumerate(stations):
            cut = region.intersection(shapely.LineString([(station, -1e3), (station, 1e3)]))
            if not cut.is_empty:
                _, low[i], _, high[i] = cut.bounds
        return goal.time_s[0], goal.time_s[1], stations, low, high

    def _goal_rows(self, predicted_x_m: np.ndarray, time_s: float) -> np.ndarray:
        """Per predicted point (:data:`GOAL_ROWS` rows, points as columns): 1 at the goal's
        deadline point, the last one in the goal's time window whose position along the road lies
        beside the goal region, and the region's band of offsets there; all 0 where no point is
        both (without a goal, before the region is in reach). One point, not every point beside the
        region: CommonRoad's goal is reached at one time step, and a band on every point beside
        the region asked for the return by its near end instead of its far one."""
        if self._goal_band is None:
            return np.zeros((0, predicted_x_m.size))
        rows = np.zeros((GOAL_ROWS, predicted_x_m.size))
        t0, t1, stations, low, high = self._goal_band
        lo = np.interp(predicted_x_m, stations, low, left=np.nan, right=np.nan)
        hi = np.interp(predicted_x_m, stations, high, left=np.nan, right=np.nan)
        t = time_s + self.times_s
        candidates = np.flatnonzero((t >= t0) & (t <= t1) & np.isfinite(lo) & np.isfinite(hi))
        if len(candidates):
            k = candidates[-1]
            rows[:, k] = 1.0, lo[k], hi[k]
        return rows

    def edges_at(self, s_m) -> tuple[np.ndarray, np.ndarray]:
        """The road's right and left edges as offsets from the frame's line at arc lengths ``s_m``."""
        return tuple(np.interp(s_m, s, d) for s, d in self._edges_d_m)

    def in_frame(self, obstacle):
        """``obstacle`` in the planner's frame: its centre as ``(s, d)`` in ``x_m, y_m`` and its
        heading relative to the road's tangent there. On a curve the obstacle's rectangle is kept
        as it is in these coordinates, which bend with the road: its sides along the road are
        arcs, off the true sides by ``length^2 / (8 R)`` (6 cm for a 6 m obstacle on a 50 m bend)."""
        s, d = self.frame.to_frenet(obstacle.x_m, obstacle.y_m)
        relative = math.remainder(obstacle.psi_rad - float(self.frame.heading_at(s)), 2 * math.pi)
        return dataclasses.replace(obstacle, x_m=float(s), y_m=float(d), psi_rad=relative)

    @staticmethod
    def _moving_box(obstacle, s_m, d_m) -> StaticObstacle:
        """A moving obstacle's rectangle at ``(s, d)`` of the frame, taken along the road (moving
        traffic follows its lane), as the fields and keep-outs read it; ``s_m``, ``d_m`` may be symbols."""
        return StaticObstacle(s_m, d_m, obstacle.length_m, obstacle.width_m, 0.0, obstacle.name)

    def moving_in_frame(self, obstacle, t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A moving obstacle's ``(s, d)`` in the frame at the times ``t_s``, and whether it is there."""
        x, y, _ = obstacle.trajectory.pose_at(t_s)
        s, d = self.frame.to_frenet(x, y)
        return s, d, obstacle.trajectory.present(t_s).astype(float)

    def to_frame(self, state: np.ndarray) -> np.ndarray:
        """A state of the prediction model (:data:`planner.prediction.STATES`) in the frame's coordinates (:data:`planner.prediction.ROAD_STATES`)."""
        s, d = self.frame.to_frenet(state[0], state[1])
        heading = math.remainder(state[2] - float(self.frame.heading_at(s)), 2 * math.pi)
        return np.concatenate([[float(s), float(d), heading], state[3:6]])

    def from_frame(self, X: np.ndarray) -> np.ndarray:
        """Predicted states in the frame (6 x M) back in the plant's coordinates, as rows (M x 6)."""
        x, y = self.frame.to_cartesian(X[0], X[1])
        return np.column_stack([x, y, X[2] + self.frame.heading_at(X[0]), X[3:6].T])

    def _half_extents(self, obstacle) -> tuple[float, float]:
        """Half-extents along x and y of the space the ego's centre keeps out of beside ``obstacle``."""
        c, s, f = abs(np.cos(obstacle.psi_rad)), abs(np.sin(obstacle.psi_rad)), self.settings.fields
        along = c * obstacle.length_m / 2 + s * obstacle.width_m / 2 + self.vehicle.length_m / 2 + f.longitudinal_margin_m
        across = s * obstacle.length_m / 2 + c * obstacle.width_m / 2 + self.vehicle.width_m / 2 + f.lateral_margin_m
        return along, across

    def _side_clearances(self, obstacle, side, d_m, heading_rad, station_m) -> list:
        """How far the ego's near side clears ``obstacle``'s keep-out across the road (>= 0 is
        clear), at the two ends of the stretch of that side which lies beside the obstacle.

        The space kept out is the obstacle's rectangle (its extents along and across the road)
        grown by the margins; the ego is a rectangle at offset ``d`` with heading error ``psi``. A
        point of its near side ``l`` ahead of its centre lies ``l sin(psi)`` across from the centre
        and its side ``w/2 cos(psi)``; taken as ``l psi`` and ``w/2``, conservative while
        ``w/2 (1 - cos psi) >= l (psi - sin psi)`` (beyond 1 rad for this car). The clearance is
        linear along the side, so its least is at an end of the stretch beside the obstacle, which is
        read from the warm start (``station``, where ``s`` was, as the keep-out's mask is): both
        ends of the car when it is wholly beside, its front and the obstacle's rear (grown) when
        it is coming up to it. With the heading zero both rows are the centre's ``side (d - y) >=
        across`` (the combined half-width and the margin), the keep-out before: it asked too much
        of a car heading out at the obstacle's start and too little of one heading back beside it."""
        along, across = self._half_extents(obstacle)
        half_length = self.vehicle.length_m / 2
        relative = obstacle.x_m - station_m
        ends = (casadi.fmax(-half_length, relative - (along - half_length)), casadi.fmin(half_length, relative + (along - half_length)))
        return [side * (d_m - obstacle.y_m + end * heading_rad) - across for end in ends]

    def _passing_side(self, obstacle) -> float:
        """+1 (left) or -1 (right): the ego lane's side of an obstacle beside it; of one in the
        way, the side with more room between the obstacle and the road edge (in the frame)."""
        if not self.in_the_way(obstacle):
            return 1.0 if obstacle.y_m < 0.0 else -1.0
        _, across = self._half_extents(obstacle)
        right, left = self.edges_at(obstacle.x_m)
        room_left = left - (obstacle.y_m + across)
        room_right = (obstacle.y_m - across) - right
        return 1.0 if room_left >= room_right else -1.0

    def in_the_way(self, obstacle) -> bool:
        """Whether ``obstacle`` (in the frame, :meth:`in_frame`) overlaps the ego lane's centre line, ego width included."""
        _, across = self._half_extents(obstacle)
        return abs(obstacle.y_m) < across - self.settings.fields.lateral_margin_m

    def _build(self, confidence) -> None:
        """Assemble the NLP stage by stage and create its solver (see :attr:`backend`).

        The decision vector is ordered by stage, ``x_0, u_0, slack_0, x_1, ..., x_N, slack_N``,
        and the constraints too: ``x_{k+1} - F(x_k, u_k)`` first, then stage k's path constraints
        (stage 0's begin with ``x_0 = state``). fatrop needs that order to detect the OCP's
        structure; the other solvers do not mind it. One SX function per kind of stage holds a
        stage's cost and its block of constraints and the MX graph calls one per stage, so the
        generated C stays small (the flat SX graph took 87-144 s of gcc against 3-6 s); the
        interpreted solver expands the graph back to SX, which CasADi's virtual machine runs 5-10
        times faster than MX. The compiled fatrop solver takes the constraint Jacobian and the
        Lagrangian's Hessian from each stage's SX function in closed form
        (:func:`_stage_derivatives`), not from CasADi's AD of the MX graph: on
        single_obstacle_30kmh's receding-horizon run (callgrind, planner A) the Jacobian and the
        Hessian took 0.50M instructions per fatrop iteration instead of 1.46M (5.26M to 4.42M in
        all), the same values to rounding; the objective and its gradient come from the stages too
        (the MX graph's evaluated the dynamics as well).

        With a confidence model, each stage's state also carries the manoeuvre's peaks of the four
        lateral indices (an epigraph): ``peak_{k+1} = peak_k``, ``|index_k| <= peak_k`` at every
        stage and ``peak_0 >=`` the executed past's peaks (a parameter), so ``peak_N`` is the
        peak of the whole manoeuvre, past and predicted, where the cost increases in it (the
        planner cost is non-decreasing in every peak, :mod:`models.envelope`; where it is flat,
        the peak may float above without changing the cost). The cost reads it at the last stage
        only, and every constraint stays within its stage, as fatrop needs.
        """
        s, v, w = self.settings, self.vehicle, self.scenario.weights
        n = s.horizon_steps
        n_obstacles = len(self.obstacles)
        n_slack = len(SLACK_GROUPS)
        n_peaks = len(PEAK_INDICES) if self.uses_confidence else 0
        n_x = 6 + n_peaks
        dts = np.asarray(self.step_times_s)
        steps = {dt: prediction.road_discrete(v, dt, self.speed_mps, s.prediction) for dt in sorted(set(dts.tolist()))}
        out = prediction.outputs(v)
        stage_weights = dts / dts.mean()  # the stage costs as an integral over time, 1 on a uniform horizon
        comfort = s.comfort

        # one stage: its share of the cost and its path constraints, with their bounds
        # the decision variables are the slacks times their penalty weights, so that their bounds'
        # multipliers are of order one at the optimum, where fatrop starts them (it takes no dual
        # warm start): unscaled, the first solves' dual infeasibility was the weight itself (1e3)
        xk, uk, scaled_sk = casadi.SX.sym("x", n_x), casadi.SX.sym("u", 1), casadi.SX.sym("slack", n_slack)
        sk = scaled_sk / casadi.DM(self._slack_scale)
        onset_k, approach_k, beside_k, seen = casadi.SX.sym("onset"), casadi.SX.sym("approach"), casadi.SX.sym("beside", n_obstacles), casadi.SX.sym("seen", n_obstacles)
        weight_k = casadi.SX.sym("weight")
        # the road where the stage is: its edges as offsets, and its curvature's steady heading and steering
        right_k, left_k, kappa_k = casadi.SX.sym("right_edge_d"), casadi.SX.sym("left_edge_d"), casadi.SX.sym("curvature")
        station_k = casadi.SX.sym("station")  # the stage's position along the road on the warm start
        # each moving obstacle where it will be at the stage's time: s, d, its field's weight (there
        # and seen), its keep-out's mask and the side it is passed on there
        n_moving = len(self.moving)
        moving_k = casadi.SX.sym("moving", MOVING_ROWS * n_moving)
        moving_boxes = [self._moving_box(o, moving_k[MOVING_ROWS * i], moving_k[MOVING_ROWS * i + 1]) for i, o in enumerate(self.moving)]
        n_goal = GOAL_ROWS if self._goal_band is not None else 0
        goal_k = casadi.SX.sym("goal", n_goal)  # the deadline point's mask, and the goal region's band there
        indices, sideslip = out(xk[:6], uk, self.speed_mps)
        px, py, psi = xk[0], xk[1], xk[2]  # s, d and the heading error (planner.prediction.ROAD_STATES)
        psi_steady, steer_steady = self._heading_per_curvature * kappa_k, self._steer_per_curvature * kappa_k
        j_track = py**2 + s.heading_weight * (psi - psi_steady) ** 2 + s.steer_rate_weight * uk**2
        obstacle_field = sum((seen[i] * fields.obstacle_potential(px, py, o, v.length_m, v.width_m, s.fields) for i, o in enumerate(self.obstacles)), casadi.SX(0))
        obstacle_field += sum((moving_k[MOVING_ROWS * i + 2] * fields.obstacle_potential(px, py, box, v.length_m, v.width_m, s.fields) for i, box in enumerate(moving_boxes)), casadi.SX(0))
        j_scene = w.S * obstacle_field + w.L * fields.road_potential(py, right_k, left_k, v.width_m, s.fields)
        penalty = s.slack_weight * (casadi.sum1(sk[:3]) + casadi.sumsqr(sk[:3])) + comfort.slack_weight * (sk[3] + sk[3] ** 2)
        g, lbg, ubg = [], [], []
        # the slacks of the vehicle state and of comfort are in m/s^2 of lateral acceleration, scaled to each limit
        tiers = (
            (0, s.max_lateral_acceleration_mps2, ((indices[1], s.max_lateral_acceleration_mps2), (sideslip, s.max_sideslip_rad), (indices[2], s.max_yaw_rate_radps))),
            (3, comfort.lateral_acceleration_mps2, ((indices[1], comfort.lateral_acceleration_mps2), (indices[2], comfort.yaw_rate_radps), (indices[3], comfort.lateral_jerk_mps3), (indices[4], comfort.yaw_acceleration_radps2))),
        )
        for group, unit, limits in tiers:
            for value, bound in limits:
                sl = sk[group] * bound / unit
                g += [value - sl, value + sl]
                lbg += [-casadi.inf, -bound]
                ubg += [bound, casadi.inf]
        # the footprint's half-width across the road, its corners included: w/2 + L/2 |psi|, at
        # least the true w/2 cos psi + L/2 |sin psi|; |psi| as two linear rows per edge
        for corner in (v.length_m / 2 * psi, -v.length_m / 2 * psi):
            g += [py + v.width_m / 2 + corner - sk[1] - (left_k - s.fields.edge_margin_m), py - v.width_m / 2 - corner + sk[1] - (right_k + s.fields.edge_margin_m)]
            lbg += [-casadi.inf, 0.0]
            ubg += [0.0, casadi.inf]
        # a masked-out row (its mask 0) is left one unit clear instead of reading slack >= 0, the
        # slack's own bound again: as such a duplicate it shared that bound's multiplier, scaled by
        # the penalty weight (some 320 each), which fatrop, starting every multiplier of an
        # inequality at one, took iterations to reach (a spike of the dual infeasibility to 4e2 in
        # the third); the closed loops of the bundled scenarios took 5-17 % fewer iterations
        # (planner A; B 10 % on single_obstacle_30kmh's receding-horizon run), paths within 3.4 mm
        if n_goal:  # at the goal's deadline point the centre is inside the goal region's band, in the road-edge group (metres across the road, heavy)
            g += [goal_k[0] * (py - goal_k[2]) - sk[1] - (1 - goal_k[0]), goal_k[0] * (goal_k[1] - py) - sk[1] - (1 - goal_k[0])]
            lbg += [-casadi.inf] * 2
            ubg += [0.0] * 2
        keep_outs = [(beside_k[i], self.obstacle_sides[i], o) for i, o in enumerate(self.obstacles)]
        keep_outs += [(moving_k[MOVING_ROWS * i + 3], moving_k[MOVING_ROWS * i + 4], box) for i, box in enumerate(moving_boxes)]
        for mask, side, box in keep_outs:
            g += [mask * clear + sk[2] + (1 - mask) for clear in self._side_clearances(box, side, py, psi, station_k)]
        g.append(onset_k * (self.side * (xk[5] - steer_steady) - s.onset_steer_rad) + sk[2] + (1 - onset_k))
        g.append(approach_k * (self.side * (psi - psi_steady) + s.approach_heading_tolerance_rad) + sk[2] + (1 - approach_k))
        lbg += [0.0] * (2 * len(keep_outs) + 2)
        ubg += [casadi.inf] * (2 * len(keep_outs) + 2)
        if n_peaks:  # the epigraph of the manoeuvre's peaks
            lateral = casadi.vertcat(*[indices[INDEX_COLUMNS.index(name)] for name in PEAK_INDICES])
            g += [xk[6:] - lateral, xk[6:] + lateral]
            lbg += [0.0] * (2 * n_peaks)
            ubg += [casadi.inf] * (2 * n_peaks)
        # each row one-sided (its bound moved into it: row <= 0 or row >= 0) and times its dual
        # start (a parameter): fatrop starts every inequality's multiplier at one, which in these
        # units is the row's multiplier in the last solve (:meth:`_dual_start`)
        g = casadi.vertsplit(casadi.vertcat(*g))
        upper_row = np.isfinite(np.array(ubg, float))
        dual_k = casadi.SX.sym("dual_start", len(g))
        g = [dual_k[i] * (row - (ubg[i] if upper_row[i] else lbg[i])) for i, row in enumerate(g)]
        lbg = [-casadi.inf if upper else 0.0 for upper in upper_row]
        ubg = [0.0 if upper else casadi.inf for upper in upper_row]
        n_rows = len(g)
        cost = weight_k * (w.Q * j_track + j_scene) + penalty
        stage = casadi.Function("planner_stage", [xk, uk, scaled_sk, onset_k, approach_k, beside_k, seen, weight_k, right_k, left_k, kappa_k, station_k, moving_k, goal_k, dual_k], [cost, casadi.vertcat(*g)])
        if n_peaks:
            # J_confidence: the manoeuvre's cost, borne at every predicted point (N + 1 of them), so
            # R weighs it on the scale of the other terms, which are sums over the points
            peaks_N = casadi.SX.sym("peaks", n_peaks)
            features = casadi.vertcat(*[self.speed_mps if name == "vx_mps" else peaks_N[PEAK_INDICES.index(name)] for name in INDEX_COLUMNS])
            # plus a thousandth of a class cost per domain-high peak: where the cost is flat (below
            # the gentlest training run) it holds the epigraph at the true peak, which otherwise
            # floats free there and left fatrop without curvature (status 1, then plans off the road)
            tight = TIGHTENING * casadi.sum1(peaks_N / casadi.DM(confidence.peak_scale))
            confidence_term = casadi.Function("planner_confidence", [peaks_N], [w.R * (n + 1) * (confidence.planner_cost(features) + tight)])
        self.confidence_term = confidence_term if n_peaks else None

        # the horizon: stage k < N holds (x_k, u_k, slack_k), stage N holds (x_N, slack_N)
        width = n_x + 1 + n_slack
        n_z = n * width + n_x + n_slack
        z = casadi.MX.sym("z", n_z)
        p = casadi.MX.sym("p", 6 + n_peaks + 6 * (n + 1) + n + n_obstacles * (n + 1) + n_obstacles + (MOVING_ROWS * n_moving + n_goal + n_rows) * (n + 1))
        x0, past = p[:6], p[6 : 6 + n_peaks]
        rest = p[6 + n_peaks :]
        onset_mask, approach = rest[: n + 1], rest[n + 1 : 2 * n + 2]
        right_edge, left_edge, curvature = rest[2 * n + 2 : 3 * n + 3], rest[3 * n + 3 : 4 * n + 4], rest[4 * n + 4 : 5 * n + 5]
        station = rest[5 * n + 5 : 6 * n + 6]
        step_curvature = rest[6 * n + 6 : 7 * n + 6]  # each step's mean curvature: the road's turn over it by its length
        beside = casadi.reshape(rest[7 * n + 6 : 7 * n + 6 + n_obstacles * (n + 1)], n_obstacles, n + 1)
        visible = rest[7 * n + 6 + n_obstacles * (n + 1) : 7 * n + 6 + n_obstacles * (n + 2)]
        moving_start = 7 * n + 6 + n_obstacles * (n + 2)
        moving = casadi.reshape(rest[moving_start : moving_start + MOVING_ROWS * n_moving * (n + 1)], MOVING_ROWS * n_moving, n + 1)
        goal_start = moving_start + MOVING_ROWS * n_moving * (n + 1)
        goal = casadi.reshape(rest[goal_start : goal_start + n_goal * (n + 1)], n_goal, n + 1)
        dual_start = casadi.reshape(rest[goal_start + n_goal * (n + 1) :], n_rows, n + 1)
        self._x_index = np.array([k * width + np.arange(n_x) for k in range(n + 1)]).T  # (n_x, N+1) rows of z
        self._u_index = (np.arange(n) * width + n_x)[None, :]  # (1, N)
        self._slack_index = np.array([k * width + n_x + 1 + np.arange(n_slack) for k in range(n)] + [n * width + n_x + np.arange(n_slack)]).T

        # one SX function per kind of stage (the first, a step of each length, the last): from the
        # stage's variables w_k, the next state and the stage's parameters, its cost and its block
        # of constraints: x_{k+1} - F(x_k, u_k) first (stage 0 then x_0 = state), then the path
        # constraints. The MX graph calls one per stage; the compiled solver also takes their
        # costs, Jacobians and Hessians from these functions (_stage_derivatives)
        n_q = 2 + 2 * n_obstacles + 4 + MOVING_ROWS * n_moving + n_goal + n_rows  # onset, approach, beside, seen, edges, curvature, station, moving, goal, dual start
        blocks, lower, upper = {}, [], []

        def block(k: int) -> tuple[casadi.Function, casadi.Function, casadi.Function]:
            """Stage k's function, its Jacobian's and its Lagrangian's Hessian's (one of each per kind of stage)."""
            last, first = k == n, k == 0
            key = (first, last, None if last else float(dts[k]))
            if key in blocks:
                return blocks[key]
            w = casadi.SX.sym("w", n_x + n_slack + (0 if last else 1))
            x_next = casadi.SX.sym("x_next", 0 if last else n_x)
            q = casadi.SX.sym("q", n_q + (0 if last else 1) + (6 + n_peaks if first else 0))
            xk, uk, slack = w[:n_x], (casadi.SX(0) if last else w[n_x]), w[n_x + (0 if last else 1) :]
            rows = []
            if not last:
                following = steps[float(dts[k])](xk[:6], uk, q[n_q])
                rows.append(x_next - (casadi.vertcat(following, xk[6:]) if n_peaks else following))
            if first:
                rows.append(xk - q[n_q + 1 :])  # x_0 = state; with a model, peaks_0 - past >= 0
            cuts = np.cumsum([1, 1, n_obstacles, n_obstacles, 1, 1, 1, 1, MOVING_ROWS * n_moving, n_goal])
            onset_q, approach_q, beside_q, seen_q, right_q, left_q, kappa_q, station_q, moving_q, goal_q, dual_q = casadi.vertsplit(q[:n_q], [0, *cuts.tolist(), n_q])
            # the last point has no input of its own: its steering rate (in J_track and in the
            # lateral jerk) is taken as zero. Reusing u_{N-1} there tied two stages together,
            # which fatrop's stage structure cannot hold: with a confidence model it hit its
            # iteration limit on the first solve.
            cost_k, g_k = stage(xk, uk, slack, onset_q, approach_q, beside_q, seen_q, float(stage_weights[min(k, n - 1)]), right_q, left_q, kappa_q, station_q, moving_q, goal_q, dual_q)
            if last and n_peaks:
                cost_k += confidence_term(xk[6:])
            rows.append(g_k)
            c = casadi.vertcat(*rows)
            name = f"planner_stage_{'first' if first else 'last' if last else f'step_{len(blocks)}'}"
            lam_f, lam, lam_before = casadi.SX.sym("lam_f"), casadi.SX.sym("lam", c.shape[0]), casadi.SX.sym("lam_before", 0 if first else n_x)
            lagrangian = lam_f * cost_k + casadi.dot(lam, c)
            hessian, gradient = casadi.hessian(lagrangian, w)
            if not first:  # the previous stage's x_k - F(x_{k-1}, u_{k-1}) is linear in x_k
                gradient += casadi.vertcat(lam_before, casadi.SX(w.shape[0] - n_x, 1))
            blocks[key] = (
                casadi.Function(name, [w, x_next, q], [cost_k, c]),
                casadi.Function(f"{name}_cost", [w, q], [cost_k, casadi.gradient(cost_k, w)]),
                casadi.Function(f"{name}_jac", [w, x_next, q], [c, casadi.jacobian(c, casadi.vertcat(w, x_next))]),
                casadi.Function(f"{name}_hess", [w, x_next, q, lam_f, lam, lam_before], [gradient, hessian]),
            )
            return blocks[key]

        W = [z[k * width : (k + 1) * width] for k in range(n)] + [z[n * width :]]
        X_next = [z[(k + 1) * width : (k + 1) * width + n_x] for k in range(n)] + [casadi.MX(0, 1)]
        Q = []
        for k in range(n + 1):
            q = [onset_mask[k], approach[k], beside[:, k], visible, right_edge[k], left_edge[k], curvature[k], station[k], moving[:, k], goal[:, k], dual_start[:, k]]
            Q.append(casadi.vertcat(*q, *([] if k == n else [step_curvature[k]]), *([x0, past] if k == 0 else [])))
        objective, constraints, inequality_rows = 0, [], []
        for k in range(n + 1):
            cost_k, c_k = block(k)[0](W[k], X_next[k], Q[k])
            objective += cost_k
            constraints.append(c_k)
            if k < n:
                lower += [0.0] * n_x
                upper += [0.0] * n_x
            if k == 0:
                lower += [0.0] * (6 + n_peaks)
                upper += [0.0] * 6 + [casadi.inf] * n_peaks
            inequality_rows.append(len(lower) + np.arange(n_rows))
            lower += lbg
            upper += ubg
        self._row_index = np.array(inequality_rows).T  # (rows, N+1): each stage's inequality rows in g
        self._dual_scale = np.ones(self._row_index.shape)  # each row's dual start, at the last success's times
        self._derivatives = _stage_derivatives(z, p, W, X_next, Q, [block(k)[1:] for k in range(n + 1)], n_x)
        self._n_z = n_z
        self._lbg, self._ubg = np.array(lower, float), np.array(upper, float)
        lbx, ubx = np.full(n_z, -np.inf), np.full(n_z, np.inf)
        lbx[self._x_index[5]], ubx[self._x_index[5]] = -v.max_steer_rad, v.max_steer_rad
        lbx[self._u_index[0]], ubx[self._u_index[0]] = -v.max_steer_rate_radps, v.max_steer_rate_radps
        lbx[self._slack_index.ravel()] = 0.0
        self._lbx, self._ubx = lbx, ubx
        # the bounds as CasADi matrices once: converting them from numpy at every call took 0.44 ms
        # of a solve's wall time (x0 and p, which change, 0.17 ms)
        self._bounds = {name: casadi.DM(bound) for name, bound in (("lbx", lbx), ("ubx", ubx), ("lbg", self._lbg), ("ubg", self._ubg))}
        nlp = {"x": z, "p": p, "f": objective, "g": casadi.vertcat(*constraints)}
        self._nlp = nlp
        self._rescue = None  # IPOPT on the same NLP, built at fatrop's first failure
        self.linear_algebra = blasfeo.load() if s.solver == "fatrop" else ""  # before fatrop is loaded
        self._solver, self.backend, self.backend_reason, self.compile_time_s = self._create_solver(nlp)

    def _solver_options(self, solver: str | None = None) -> dict:
        """The options of ``solver`` (default: the chosen one): quiet, at most ``max_iterations``, warm-started where it can be."""
        s = self.settings
        if (solver or s.solver) == "ipopt":
            return {"print_time": False, "ipopt.print_level": 0, "ipopt.sb": "yes", "ipopt.max_iter": s.max_iterations, "ipopt.tol": s.tolerance, "ipopt.warm_start_init_point": "yes"}
        equality = [bool(e) for e in self._lbg == self._ubg]  # fatrop's structure detection needs them tagged
        fatrop = {"print_level": 0, "max_iter": s.max_iterations, "tol": s.tolerance, "mu_init": s.barrier_init}
        return {"print_time": False, "structure_detection": "auto", "equality": equality, "fatrop": fatrop}

    def _create_solver(self, nlp: dict) -> tuple[casadi.Function, str, str, float]:
        """The solver, compiled if asked and possible, else interpreted: (solver, backend, reason, compile seconds).

        Compiling generates C for the NLP's functions (objective, constraints and their
        derivatives) and loads them from a cached shared library (:mod:`planner.codegen`). Any
        failure on the way (no compiler, a compiler error, a library that does not load) falls
        back to the interpreted solver and says why, so compiling never breaks a run.
        """
        s, options = self.settings, self._solver_options()
        reason = "compile is off"
        if s.compile:
            compiler = codegen.find_compiler(s.compiler)
            if compiler is None:
                reason = f"no C compiler found ({s.compiler or os.environ.get(codegen.COMPILER_ENV) or ' / '.join(codegen.DEFAULT_COMPILERS)})"
            else:
                own = self._derivatives if s.solver == "fatrop" else {}  # IPOPT's Hessian is another function (its upper triangle)

                def source() -> str:
                    symbolic = casadi.nlpsol("planner", s.solver, nlp, options)
                    generator = casadi.CodeGenerator("planner_nlp")
                    generator.add(symbolic.oracle())
                    for name in symbolic.get_function():
                        generator.add(own.get(name, symbolic.get_function(name)))
                    return generator.dump()

                try:
                    library = codegen.shared_library(source, f"planner_{s.solver}", compiler, tuple(s.compile_flags), key=library_key(nlp, own, s.solver, options))
                    solver = casadi.nlpsol("planner", s.solver, str(library.path), options)
                    how = f"compiled with {compiler} {' '.join(s.compile_flags)} in {library.compile_time_s:.1f} s" if library.compiled else "loaded from the cache"
                    return solver, "compiled", f"{how}: {library.path}", library.compile_time_s
                except (OSError, subprocess.SubprocessError, RuntimeError) as error:
                    detail = error.stderr.decode(errors="replace")[-500:] if isinstance(error, subprocess.CalledProcessError) else str(error)
                    reason = f"compilation failed ({detail.strip()})"
        return casadi.nlpsol("planner", s.solver, nlp, {**options, "expand": True}), "interpreted", reason, 0.0

    def _onset_mask(self, state: np.ndarray) -> np.ndarray:
        """1 at the first predicted point at or past the last point to steer, while steering has not begun."""
        n, s = self.settings.horizon_steps, self.settings
        mask = np.zeros(n + 1)
        if self.side * state[1] > 0.1:  # already moving over: onset is behind us
            return mask
        front = state[0] + self.vehicle.length_m / 2 + self.speed_mps * self.times_s
        for o, seen in zip(self.obstacles, self._visible(state)):
            if not self.in_the_way(o) or not seen:
                continue
            near_face = o.x_m - o.length_m / 2
            offset = lateral_offset_needed_m(o.y_m, o.width_m, 0.0, self.vehicle.width_m, s.limits.clearance_m)
            onset = near_face - required_onset_m(self.speed_mps, offset, s.limits)
            due = np.flatnonzero((front >= onset) & (front < near_face))
            if len(due):
                mask[due[0]] = 1.0
        return mask

    def _visible(self, state: np.ndarray) -> np.ndarray:
        """1 for each obstacle within the perception range (its near face from the car's front), or beside or behind the car."""
        front = state[0] + self.vehicle.length_m / 2
        return np.array([o.x_m - o.length_m / 2 - front <= self.settings.perception_range_m for o in self.obstacles], float)

    def _beside(self, predicted_x_m: np.ndarray) -> np.ndarray:
        """1 where a predicted point's position along the road lies beside an obstacle (obstacles x points)."""
        rows = [np.abs(predicted_x_m - o.x_m) <= self._half_extents(o)[0] for o in self.obstacles]
        return np.array(rows, float).reshape(len(rows), predicted_x_m.size)

    def _moving_rows(self, state: np.ndarray, predicted_x_m: np.ndarray, time_s: float) -> np.ndarray:
        """Per moving obstacle and predicted point (:data:`MOVING_ROWS` rows each, points as
        columns): its ``s`` and ``d`` at the point's time, its field's weight (1 where it exists
        and its near face is within the perception range of the car's front now), its keep-out's
        mask (1 where the predicted point lies beside it then) and the side it is passed on there
        (:meth:`_passing_side` of where it is then: a car that changes lanes is passed on the side
        it has left)."""
        rows = []
        front = state[0] + self.vehicle.length_m / 2
        for o in self.moving:
            s, d, present = self.moving_in_frame(o, time_s + self.times_s)
            along = self._half_extents(self._moving_box(o, 0.0, 0.0))[0]
            weight = present * (s - o.length_m / 2 - front <= self.settings.perception_range_m)
            sides = [self._passing_side(self._moving_box(o, float(sk), float(dk))) for sk, dk in zip(s, d)]
            rows += [s, d, weight, weight * (np.abs(predicted_x_m - s) <= along), sides]
        return np.array(rows, float).reshape(MOVING_ROWS * len(self.moving), predicted_x_m.size)

    def _approach(self, predicted_x_m: np.ndarray, visible: np.ndarray) -> np.ndarray:
        """1 at the predicted points (after the first) still short of an obstacle in the ego's lane.

        There the heading must not turn to the closed side. Without this, the straight path is a
        saddle of the cost as the obstacle nears, and a solve could start to the wrong side, or
        meet the onset constraint with a wiggle (away, then back at the last point to steer).
        """
        mask = np.zeros(predicted_x_m.size)
        for o, seen in zip(self.obstacles, visible):
            if self.in_the_way(o) and seen:
                mask = np.maximum(mask, predicted_x_m < o.x_m - self._half_extents(o)[0])
        mask[0] = 0.0
        return mask

    def _initial_guess(self, state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Along the road at speed, drifting towards the passing side's lane: the side decided,
        seeded; on a bend, in its steady cornering (heading error, lateral velocity, yaw rate and
        steering of the curvature at each point)."""
        n = self.settings.horizon_steps
        X = np.zeros((6, n + 1))
        X[0] = state[0] + self.speed_mps * self.times_s
        X[2:6] = np.outer(self._steady_per_curvature, self.frame.curvature_at(X[0]))
        target = self.side * self.scenario.road.lanes[self.scenario.ego.lane].width_m
        in_the_way = any(self.in_the_way(o) and seen for o, seen in zip(self.obstacles, self._visible(state)))
        X[1] = np.linspace(state[1], target if in_the_way else state[1], n + 1)
        return X, np.zeros((1, n))

    def _shifted(self, X: np.ndarray, U: np.ndarray, shift_s: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """The warm start: a solution moved on by ``shift_s`` (default one replanning period), its end held (x at speed)."""
        shift = self.settings.replan_period_s if shift_s is None else shift_s
        t_states, t_inputs = self.times_s, self.times_s[:-1]
        X_next = _resampled(X, t_states, t_states + shift)
        X_next[0] += self.speed_mps * np.maximum(t_states + shift - t_states[-1], 0.0)
        U_next = _resampled(U, t_inputs, t_inputs + shift)
        return X_next, U_next

    def _dual_start(self, time_s: float) -> np.ndarray:
        """Each inequality row's scale for a solve at ``time_s``: the last success's multiplier of
        the row, moved on as :meth:`_warm_start` moves its plan, at least ``dual_start_floor`` and
        at most its reciprocal (as far above fatrop's own start of one as the floor is below
        it); ones before the first success. fatrop takes no dual start and starts every
        inequality's multiplier at one; a row times its scale starts it at the last solve's
        multiplier instead. The barrier (a logarithm of each row) and so the central path and the
        optimum do not depend on a row's scale: only where fatrop starts and how it measures a
        row's residual. Uncapped, the rows of a wall across the road took multipliers far above
        one, and a solve of the braking fallback's closed loop ran in fatrop's restoration phase
        for over 20 minutes; capped at one, planner B took 29 % more iterations at 60 km/h (1347
        against 1042) and 9.8 % more over the twelve bundled and shared closed loops, where rows
        reach the cap of 100 (docs/planner.md)."""
        if self._solution is None:
            return self._dual_scale
        return _resampled(self._dual_scale, self.times_s, self.times_s + self._shift_s(time_s))

    def _shift_s(self, time_s: float) -> float:
        """How far the last success's plan moves on for a solve at ``time_s`` (:meth:`_warm_start`)."""
        elapsed = time_s - self._solved_at_s
        return elapsed if elapsed > 0 else self.settings.replan_period_s

    def _warm_start(self, time_s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """States, inputs and slacks of the last successful solve moved on to ``time_s``: by the
        time since it, where the caller gives times and some has passed (a planner left for
        another speed band's and come back to, or a failed solve in between), else by one
        replanning period. The slacks too: fatrop takes no dual start, only this primal one, and
        slacks started at zero cost ZAM_Over-1_1, whose plans use their soft constraints, 22 %
        more iterations (764 against 624; the elapsed time's shift took it on to 481)."""
        if self._solution is None:
            return None
        X, U, S = self._solution
        shift = self._shift_s(time_s)
        X_next, U_next = self._shifted(X, U, shift)
        S_next = _resampled(S, self.times_s, self.times_s + shift)
        return X_next, U_next, S_next

    def continue_from(self, other: PathPlanner) -> None:
        """Warm-start from ``other``'s last successful solve: a planner of the same scenario at
        another speed (the closed loop keeps one per speed band), its solution read on this
        planner's steps, beyond its horizon's end held (progress at this planner's speed), unless
        this planner's own is as recent. Without it, the first solve of each band starts from
        :meth:`_initial_guess`: on ZAM_Over-1_1, four bands' first solves took 140 of the run's
        471 iterations, 442 in all when each band's planner continued from the last one's."""
        newer = other._solution is not None and (self._solution is None or other._solved_at_s > self._solved_at_s)
        if not newer or other._x_index.shape != self._x_index.shape:
            return
        X, U, S = other._solution
        t, beyond = other.times_s, np.maximum(self.times_s - other.times_s[-1], 0.0)
        X_here = _resampled(X, t, self.times_s)
        X_here[0] += self.speed_mps * beyond
        U_here = _resampled(U, t[:-1], self.times_s[:-1])
        self._solution = (X_here, U_here, _resampled(S, t, self.times_s))
        self._solved_at_s = other._solved_at_s
        if other._dual_scale.shape == self._dual_scale.shape:
            self._dual_scale = _resampled(other._dual_scale, t, self.times_s)

    def plan(self, state: np.ndarray, past_peaks: np.ndarray | None = None, time_s: float = 0.0) -> Plan:
        """Solve from ``state`` (the prediction model's six states, :data:`planner.prediction.STATES`);
        never raises on a solver failure. The plan's states are in the same coordinates; the solve's
        are the frame's (:meth:`to_frame`).

        ``past_peaks``: the executed manoeuvre's peaks of :data:`PEAK_INDICES` so far (zeros if
        not given), from which the confidence term's epigraph starts. ``time_s``: the scenario's
        time of ``state``, where the moving obstacles' trajectories are read from. A failed solve (the
        solver's report, an exception from it, or a non-finite solution) returns
        ``success=False`` and keeps the previous warm start. A non-finite ``state`` is refused
        before the solver sees it: fatrop does not fail on NaN data, it loops.
        """
        state = np.asarray(state, float)
        if not np.isfinite(state).all():
            n = self.settings.horizon_steps
            return Plan(np.full((n + 1, 6), np.nan), np.zeros(n), False, "invalid state: not finite", 0, 0.0, float("nan"))
        state = self.to_frame(state)
        n_peaks = self._x_index.shape[0] - 6
        past = np.zeros(n_peaks) if past_peaks is None or not n_peaks else np.abs(np.asarray(past_peaks, float))
        warm = self._warm_start(time_s)
        if warm is None:
            (X, U), S = self._initial_guess(state), None
        else:
            X, U, S = warm
        if not np.isfinite(past).all():
            return Plan(self.from_frame(X[:6]), U.ravel(), False, "invalid state: not finite", 0, 0.0, float("nan"))
        if n_peaks:  # the epigraph's start: at least the past's peaks
            peaks = np.maximum(X[6:, 0], past) if len(X) > 6 else past
            X = np.vstack([X[:6], np.repeat(peaks[:, None], X.shape[1], axis=1)])
        z0 = np.zeros(self._n_z)
        z0[self._x_index], z0[self._u_index] = X, U
        if S is not None:
            z0[self._slack_index] = S
        dual_start = self._dual_start(time_s)
        predicted_x = X[0] - X[0, 0] + state[0]  # the warm start's progress along the road, from where the car is now
        visible = self._visible(state)
        beside = self._beside(predicted_x) * visible[:, None]
        right, left = self.edges_at(predicted_x)
        heading = self.frame.heading_at(predicted_x)
        step_curvature = np.diff(heading) / np.maximum(np.diff(predicted_x), 1e-9)
        road = [right, left, self.frame.curvature_at(predicted_x), predicted_x, step_curvature]
        p = np.concatenate([state, past, self._onset_mask(state), self._approach(predicted_x, visible), *road, beside.ravel(order="F"), visible, self._moving_rows(state, predicted_x, time_s).ravel(order="F"), self._goal_rows(predicted_x, time_s).ravel(order="F"), dual_start.ravel(order="F")])
        arguments = {"x0": z0, "p": p, **self._bounds}
        if self._multipliers is not None and self.settings.solver == "ipopt":  # fatrop takes no dual start
            lam = self._multipliers.copy()
            lam[self._row_index] *= self._solved_scale / dual_start  # the rows' multipliers in this solve's scales
            arguments["lam_g0"] = lam
        start, built_before = time.perf_counter(), self._construction_s()
        result, stats, status, iterations, insisted = self._solve_safely(arguments, z0)
        elapsed = time.perf_counter() - start - (self._construction_s() - built_before)  # one-off constructions are not the solve
        if result is None:
            return Plan(self.from_frame(X[:6]), U.ravel(), False, status, 0, elapsed, float("nan"))
        z = np.array(result["x"]).ravel()
        X, U = z[self._x_index], z[self._u_index]
        success = self._succeeded(result, stats)
        if success:
            self._solution, self._solved_at_s = (X, U, z[self._slack_index]), time_s
            self._multipliers, self._solved_scale = np.array(result["lam_g"]).ravel(), dual_start
            # each row's multiplier in its own units (the solve's, times the scale it was solved in)
            floor = self.settings.dual_start_floor
            self._dual_scale = np.clip(np.abs(self._multipliers[self._row_index]) * dual_start, floor, 1.0 / floor)
        group = SLACK_GROUPS.index("comfort")
        comfort = float(z[self._slack_index[group]].max()) / self._slack_scale[group]
        return Plan(self.from_frame(X[:6]), U.ravel(), success, status, iterations, elapsed, float(result["f"]), comfort, X[6:, -1].copy(), insisted)

    def _solve_safely(self, arguments: dict, z0: np.ndarray):
        """``(result, stats, status, iterations, insisted)``: the chosen solver's solve, solved
        again by the insistent twin where it failed or gave up a heavy constraint, and by IPOPT
        where it failed and the twin did not help; the twin first where the last plan showed that
        the planner's own weight would not hold the heavy constraints (:meth:`_insisted`).

        A failed solve goes to the twin before IPOPT: of ZAM_Over-1_1's plans, four whose first
        solve fatrop failed (at its 200-iteration limit) were rescued by IPOPT in 195-421 ms, gave
        up safety there, and were solved again by the twin in 10-15 ms each. Where the planner's
        own optimum keeps every heavy constraint, the twin's (its penalty is exact, and heavier)
        is the same plan."""
        iterations, twin_first = 0, self._insisting
        if twin_first:
            taken, twin_iterations = self._insisted(arguments, z0)
            iterations += twin_iterations
            if taken is not None:
                return (*taken, iterations, True)
        result, stats, status = self._solve(self._solver, arguments)
        iterations += int(stats.get("iter_count", 0))
        failed = result is None or not self._succeeded(result, stats)
        if not twin_first and (failed or self._gave_up_safety(np.array(result["x"]).ravel())):
            taken, twin_iterations = self._insisted(arguments, z0, status if failed else None)
            iterations += twin_iterations
            if taken is not None:
                return (*taken, iterations, True)
        self._insisting = False
        if failed:
            result, stats, status, rescue_iterations = self._rescued(arguments, result, stats, status)
            iterations += rescue_iterations
        return result, stats, status, iterations, False

    def _insisted(self, arguments: dict, z0: np.ndarray, first_status: str | None = None):
        """The twin's ``(result, stats, status)`` in this planner's scaling where its plan keeps
        every heavy constraint, else None; and its iterations. Sets whether the next plan starts
        with the twin: where the heavy constraints pulled on their slacks with more than this
        planner's weight, a share ``1 / HEAVY_INSISTS`` of the twin's (each slack's bound
        multiplier, in units of its penalty's slope, is the share left unused), this planner's
        solve would give them up again. On ZAM_Over-1_1 every plan that insisted pulled with
        0.17-1.0 of the twin's weight; each first solve it spared cost 25-200 iterations."""
        insistent = self._insistent_twin()
        z_first = z0.copy()
        z_first[self._slack_index] *= (insistent._slack_scale / self._slack_scale)[:, None]
        retry, stats, status = insistent._solve_rescued({k: v for k, v in arguments.items() if k != "lam_g0"} | {"x0": z_first})
        iterations = int(stats.get("iter_count", 0))
        self._insisting = False
        z = None if retry is None else np.array(retry["x"]).ravel()
        # taken only where it keeps every heavy constraint: one that still gives some up is no
        # safer for it (18 m ahead of an obstacle at 20 m/s such plans kept clear of it on paper,
        # so the loop, which checks the footprints, took them, and the car hit it at speed;
        # the first plan, refused, had braked it to 13 m/s first)
        if z is None or not self._succeeded(retry, stats) or insistent._gave_up_safety(z):
            return None, iterations
        self._insisting = bool((1.0 + np.array(retry["lam_x"]).ravel()[self._slack_index[HEAVY_GROUPS]]).max() > 1.0 / HEAVY_INSISTS)
        z[self._slack_index] *= (self._slack_scale / insistent._slack_scale)[:, None]
        note = f"; first solve: {first_status}" if first_status is not None else ""
        return ({"x": z, "f": retry["f"], "lam_g": retry["lam_g"]}, stats, f"{status} ({SAFETY_INSISTED}{note})"), iterations

    def _insistent_twin(self) -> PathPlanner:
        """This planner with the heavy slacks' weight times :data:`HEAVY_INSISTS`, built at the
        first plan that needs it (its construction is left out of the plan's solve time:
        compiled, a second library, 3.3 s on the overtaking curve, which the closed loop's solve
        times had counted as one solve).

        The slacks' scaling grows with the weight, so fatrop's duals start near theirs (with the
        weight alone raised, its solves hit the iteration limit), and so does the tolerance: the
        twin's objective is :data:`HEAVY_INSISTS` times the planner's in the heavy terms, which
        dominate it, and fatrop's dual infeasibility is in the objective's units, unscaled. With
        the planner's 1e-4, 10 of ZAM_Over-1_1's twin solves hit the 200-iteration limit with the
        dual infeasibility stuck at 0.006-0.8 (objectives 6e3-1.3e5) and went on to IPOPT."""
        if self._twin is None:
            built = time.perf_counter()
            s = self.settings
            insistent = dataclasses.replace(s, slack_weight=s.slack_weight * HEAVY_INSISTS, tolerance=s.tolerance * HEAVY_INSISTS)
            self._twin = PathPlanner(self.scenario, self.vehicle, self._confidence, insistent)
            self._built_s += time.perf_counter() - built
        return self._twin

    def _construction_s(self) -> float:
        """Seconds spent so far building solvers after this planner's own (the twin, IPOPT's rescues), its twin's included."""
        return self._built_s + (self._twin._construction_s() if self._twin is not None else 0.0)

    def _gave_up_safety(self, z: np.ndarray) -> bool:
        """Whether a solution gave up more than :data:`HEAVY_SLACK_TOLERANCE` of a heavy soft constraint."""
        heavy = z[self._slack_index[HEAVY_GROUPS]] / self._slack_scale[HEAVY_GROUPS, None]
        return bool(heavy.max() > HEAVY_SLACK_TOLERANCE)

    def _solve_rescued(self, arguments: dict):
        """``(result, stats, status)`` of the chosen solver, or of IPOPT where fatrop failed.

        fatrop's Riccati steps drop what couples stages and can stall where IPOPT's full
        factorisation converges (a 60 km/h slalom: fatrop hit its iteration limit, the loop braked
        into the second obstacle; IPOPT planned it, clearance 1.26 m)."""
        result, stats, status = self._solve(self._solver, arguments)
        if result is None or not self._succeeded(result, stats):
            result, stats, status, _ = self._rescued(arguments, result, stats, status)
        return result, stats, status

    def _rescued(self, arguments: dict, result, stats: dict, status: str):
        """IPOPT's ``(result, stats, status)`` on the problem that fatrop failed, where IPOPT
        succeeds, else the failed solve's; and IPOPT's iterations (none where fatrop was not the
        solver)."""
        if self.settings.solver != "fatrop":
            return result, stats, status, 0
        if self._rescue is None:
            built = time.perf_counter()
            self._rescue = casadi.nlpsol("planner_rescue", "ipopt", self._nlp, {**self._solver_options("ipopt"), "expand": True})
            self._built_s += time.perf_counter() - built
        rescued, rescue_stats, _ = self._solve(self._rescue, {k: v for k, v in arguments.items() if k != "lam_g0"})
        if rescued is not None and self._succeeded(rescued, rescue_stats):
            return rescued, rescue_stats, f"{RESCUED} (fatrop: {status})", int(rescue_stats.get("iter_count", 0))
        return result, stats, status, int(rescue_stats.get("iter_count", 0))

    @staticmethod
    def _solve(solver, arguments: dict):
        """``(result, stats, status)`` of one call; ``result`` None on the solver's exception."""
        try:
            result = solver(**arguments)
        except RuntimeError as error:
            return None, {}, f"solver error: {error}"
        stats = solver.stats()
        return result, stats, str(stats["return_status"])

    @staticmethod
    def _succeeded(result, stats: dict) -> bool:
        return bool(stats.get("success")) and bool(np.isfinite(np.array(result["x"])).all())
