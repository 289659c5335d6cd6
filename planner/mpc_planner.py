"""The local path planner: a nonlinear MPC in CasADi, solved with IPOPT.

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
lateral acceleration, sideslip, yaw rate, the road edges, a keep-out beside each obstacle (the
field alone can be tunnelled through between prediction points), and the last point to steer: at
the first predicted point at or past the larger last point to steer
(:func:`planner.steering_point.required_onset_m`), the steering must point to the passing side.

Passing sides are decided before the solve, one per obstacle: the side with more room between
the obstacle and the road edge. A centred obstacle makes the side a saddle point of the cost (a
prototype flipped to "stay in lane" on a tiny change of the initial guess), so the keep-out is
one-sided: at every predicted point whose position along the road lies beside the obstacle
(combined half-length plus the longitudinal margin, judged on the warm start's positions), the
ego's centre must be on the passing side by the combined half-width plus the lateral margin. That
constraint is linear in y, so no solve can slip to the other side. The first initial guess is a
lane change to the first obstacle's side; later solves warm-start from the shifted previous
solution.

This module is the planner alone; the closed loop with the path tracker and the plant comes with
:mod:`planner.simulate`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import casadi
import numpy as np

from planner import fields, prediction
from planner.scenario import Scenario
from planner.steering_point import PhysicalLimits, lateral_offset_needed_m, required_onset_m
from planner.vehicle import VehicleParams


@dataclass(frozen=True)
class PlannerSettings:
    """The planner's horizon, limits and solver.

    Attributes
    ----------
    horizon_steps, dt_s : int, float
        N = 30 steps of at least 0.1 s: 3 s ahead, 67 m at 80 km/h, which sees the obstacle
        before the last point to steer at every test speed.
    min_horizon_m : float
        The steps lengthen at low speed so that the horizon spans at least this distance: at
        10 km/h, 3 s are 8.3 m, shorter than the space kept out beside an obstacle, and a plan
        that never saw the whole manoeuvre swerved to 0.7 rad of heading. 25 m gives 0.32 s
        steps at 10 km/h and leaves 30 km/h and above at 0.1 s.
    replan_period_s : float
        Time between two solves, by which the warm start is shifted.
    heading_weight, steer_rate_weight : float
        Inside ``J_track``, relative to the squared lateral offset (m^2). The heading's follows
        Bryson's rule: 0.2 rad of heading (a brisk lane change's) costs as much as 1 m of offset.
        With 1 instead, the cost made lane changes late and abrupt: 0.53 rad of heading at
        10 km/h, which the car overshot off the road in closed loop.
    max_lateral_acceleration_mps2, max_sideslip_rad, max_yaw_rate_radps : float
        Vehicle-state limits (soft).
    slack_weight : float
        Penalty per unit of slack on a soft constraint, linear and quadratic.
    onset_steer_rad : float
        At the last point to steer the steering must be at least this far towards the passing side.
    approach_heading_tolerance_rad : float
        Before it is beside an obstacle in its lane, the ego may head towards the closed side by
        at most this much.
    fields : fields.FieldSettings
        Shape of the potential fields and of the keep-out.
    limits : PhysicalLimits
        What the physical last point to steer assumes.
    max_iterations : int
        IPOPT's iteration limit.
    """

    horizon_steps: int = 30
    dt_s: float = 0.1
    min_horizon_m: float = 25.0
    replan_period_s: float = 0.1
    heading_weight: float = 25.0
    steer_rate_weight: float = 0.1
    max_lateral_acceleration_mps2: float = 8.0
    max_sideslip_rad: float = 0.1
    max_yaw_rate_radps: float = 0.8
    slack_weight: float = 1e3
    onset_steer_rad: float = 0.005
    approach_heading_tolerance_rad: float = 0.01
    fields: fields.FieldSettings = fields.FieldSettings()
    limits: PhysicalLimits = PhysicalLimits()
    max_iterations: int = 200


@dataclass
class Plan:
    """One solve: the predicted states (N+1 x 6), inputs (N), outputs and the solver's report."""

    states: np.ndarray
    inputs: np.ndarray
    success: bool
    status: str
    iterations: int
    solve_time_s: float
    cost: float


class PathPlanner:
    """The MPC planner of one scenario (its road, obstacles, speed and weights).

    Parameters
    ----------
    scenario : Scenario
        Straight road along x (lane 0 centred on y = 0), static obstacles, ego speed, weights.
    vehicle : VehicleParams
        The prediction model's vehicle.
    confidence : models.export.ConfidenceModel or None
        The champion's export; ``None`` (or weight R = 0) leaves ``J_confidence`` out.
    settings : PlannerSettings
    """

    def __init__(self, scenario: Scenario, vehicle: VehicleParams, confidence=None, settings: PlannerSettings = PlannerSettings()):
        self.scenario, self.vehicle, self.settings = scenario, vehicle, settings
        self.speed_mps = scenario.ego.speed_mps
        self.dt_s = max(settings.dt_s, settings.min_horizon_m / (settings.horizon_steps * self.speed_mps))
        lane = scenario.road.lanes[scenario.ego.lane]
        self.lane_y_m = float(lane.centre_xy_m[0][1])
        self.right_edge_y_m = float(scenario.road.right_edge_xy_m[0][1])
        self.left_edge_y_m = float(scenario.road.left_edge_xy_m[0][1])
        self.obstacle_sides = np.array([self._passing_side(o) for o in scenario.obstacles])
        in_the_way = [i for i, o in enumerate(scenario.obstacles) if self._in_the_way(o)]
        first = min(in_the_way, key=lambda i: scenario.obstacles[i].x_m, default=None)
        self.side = float(self.obstacle_sides[first]) if first is not None else 1.0
        self._build(confidence)
        self._guess: tuple[np.ndarray, np.ndarray] | None = None
        self._multipliers: np.ndarray | None = None

    def _half_extents(self, obstacle) -> tuple[float, float]:
        """Half-extents along x and y of the space the ego's centre keeps out of beside ``obstacle``."""
        c, s, f = abs(np.cos(obstacle.psi_rad)), abs(np.sin(obstacle.psi_rad)), self.settings.fields
        along = c * obstacle.length_m / 2 + s * obstacle.width_m / 2 + self.vehicle.length_m / 2 + f.longitudinal_margin_m
        across = s * obstacle.length_m / 2 + c * obstacle.width_m / 2 + self.vehicle.width_m / 2 + f.lateral_margin_m
        return along, across

    def _passing_side(self, obstacle) -> float:
        """+1 (left) or -1 (right): the side with more room between the obstacle and the road edge."""
        _, across = self._half_extents(obstacle)
        room_left = self.left_edge_y_m - (obstacle.y_m + across)
        room_right = (obstacle.y_m - across) - self.right_edge_y_m
        return 1.0 if room_left >= room_right else -1.0

    def _in_the_way(self, obstacle) -> bool:
        """Whether ``obstacle`` overlaps the ego's lane-centre line, ego width included."""
        _, across = self._half_extents(obstacle)
        return abs(obstacle.y_m - self.lane_y_m) < across - self.settings.fields.lateral_margin_m

    def _build(self, confidence) -> None:
        s, v, w = self.settings, self.vehicle, self.scenario.weights
        n = s.horizon_steps
        step = prediction.discrete(v, self.dt_s, self.speed_mps)
        out = prediction.outputs(v)
        X = casadi.SX.sym("X", 6, n + 1)
        U = casadi.SX.sym("U", 1, n)
        n_obstacles = len(self.scenario.obstacles)
        slack = casadi.SX.sym("slack", 6 + n_obstacles, n + 1)  # ay, sideslip, yaw rate, road, onset, approach, keep-out per obstacle
        x0 = casadi.SX.sym("x0", 6)
        onset_mask = casadi.SX.sym("onset_mask", n + 1)
        approach = casadi.SX.sym("approach", n + 1)
        beside = casadi.SX.sym("beside", n_obstacles, n + 1)
        use_confidence = confidence is not None and w.R > 0
        g, lbg, ubg = [X[:, 0] - x0], [0.0] * 6, [0.0] * 6
        j_track = j_obstacle = j_road = j_confidence = casadi.SX(0)
        for k in range(n + 1):
            xk = X[:, k]
            uk = U[:, min(k, n - 1)]
            if k < n:
                g.append(step(xk, U[:, k]) - X[:, k + 1])
                lbg += [0.0] * 6
                ubg += [0.0] * 6
            indices, sideslip = out(xk, uk, self.speed_mps)
            px, py, psi = xk[0], xk[1], xk[2]
            j_track += (py - self.lane_y_m) ** 2 + s.heading_weight * psi**2 + s.steer_rate_weight * uk**2
            j_obstacle += sum((fields.obstacle_potential(px, py, o, v.length_m, v.width_m, s.fields) for o in self.scenario.obstacles), casadi.SX(0))
            j_road += fields.road_potential(py, self.right_edge_y_m, self.left_edge_y_m, v.width_m, s.fields)
            if use_confidence:
                j_confidence += confidence.function(indices)[2]
            limits = (
                (indices[1], s.max_lateral_acceleration_mps2, slack[0, k]),
                (sideslip, s.max_sideslip_rad, slack[1, k]),
                (indices[2], s.max_yaw_rate_radps, slack[2, k]),
            )
            for value, bound, sl in limits:
                g += [value - sl, value + sl]
                lbg += [-casadi.inf, -bound]
                ubg += [bound, casadi.inf]
            g += [py + v.width_m / 2 - slack[3, k], py - v.width_m / 2 + slack[3, k]]
            lbg += [-casadi.inf, self.right_edge_y_m]
            ubg += [self.left_edge_y_m, casadi.inf]
            for i, o in enumerate(self.scenario.obstacles):
                g.append(beside[i, k] * (self.obstacle_sides[i] * (py - o.y_m) - self._half_extents(o)[1]) + slack[6 + i, k])
                lbg.append(0.0)
                ubg.append(casadi.inf)
            g.append(onset_mask[k] * (self.side * xk[5] - s.onset_steer_rad) + slack[4, k])
            g.append(approach[k] * (self.side * psi + s.approach_heading_tolerance_rad) + slack[5, k])
            lbg += [0.0, 0.0]
            ubg += [casadi.inf, casadi.inf]
        penalty = s.slack_weight * (casadi.sum1(casadi.sum2(slack)) + casadi.sumsqr(slack))
        objective = w.Q * j_track + w.S * j_obstacle + w.L * j_road + (w.R * j_confidence if use_confidence else 0) + penalty
        z = casadi.veccat(X, U, slack)
        parameters = casadi.veccat(x0, onset_mask, approach, beside)
        self._terms = casadi.Function("terms", [z, parameters], [j_track, j_obstacle, j_road, j_confidence])
        self._n_slack = slack.numel()
        self._n_x = X.numel()
        self._n_u = U.numel()
        options = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.max_iter": s.max_iterations, "ipopt.warm_start_init_point": "yes"}
        self._solver = casadi.nlpsol("planner", "ipopt", {"x": z, "p": parameters, "f": objective, "g": casadi.vertcat(*g)}, options)
        self._lbg, self._ubg = np.array(lbg, float), np.array(ubg, float)
        steer_max, rate_max = v.max_steer_rad, v.max_steer_rate_radps
        lbx = np.full(z.numel(), -np.inf)
        ubx = np.full(z.numel(), np.inf)
        steer_rows = np.arange(5, self._n_x, 6)
        lbx[steer_rows], ubx[steer_rows] = -steer_max, steer_max
        lbx[self._n_x : self._n_x + self._n_u], ubx[self._n_x : self._n_x + self._n_u] = -rate_max, rate_max
        lbx[self._n_x + self._n_u :] = 0.0
        self._lbx, self._ubx = lbx, ubx

    def _onset_mask(self, state: np.ndarray) -> np.ndarray:
        """1 at the first predicted point at or past the last point to steer, while steering has not begun."""
        n, s = self.settings.horizon_steps, self.settings
        mask = np.zeros(n + 1)
        if self.side * (state[1] - self.lane_y_m) > 0.1:  # already moving over: onset is behind us
            return mask
        front = state[0] + self.vehicle.length_m / 2 + self.speed_mps * self.dt_s * np.arange(n + 1)
        for o in self.scenario.obstacles:
            if not self._in_the_way(o):
                continue
            near_face = o.x_m - o.length_m / 2
            offset = lateral_offset_needed_m(o.y_m, o.width_m, self.lane_y_m, self.vehicle.width_m, s.limits.clearance_m)
            onset = near_face - required_onset_m(self.speed_mps, offset, s.limits)
            due = np.flatnonzero((front >= onset) & (front < near_face))
            if len(due):
                mask[due[0]] = 1.0
        return mask

    def _beside(self, predicted_x_m: np.ndarray) -> np.ndarray:
        """1 where a predicted point's position along the road lies beside an obstacle (obstacles x points)."""
        rows = [np.abs(predicted_x_m - o.x_m) <= self._half_extents(o)[0] for o in self.scenario.obstacles]
        return np.array(rows, float).reshape(len(rows), predicted_x_m.size)

    def _approach(self, predicted_x_m: np.ndarray) -> np.ndarray:
        """1 at the predicted points (after the first) still short of an obstacle in the ego's lane.

        There the heading must not turn to the closed side. Without this, the straight path is a
        saddle of the cost as the obstacle nears, and a solve could start to the wrong side, or
        meet the onset constraint with a wiggle (away, then back at the last point to steer).
        """
        mask = np.zeros(predicted_x_m.size)
        for o in self.scenario.obstacles:
            if self._in_the_way(o):
                mask = np.maximum(mask, predicted_x_m < o.x_m - self._half_extents(o)[0])
        mask[0] = 0.0
        return mask

    def _initial_guess(self, state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Straight ahead at speed, drifting towards the passing side's lane: the side decided, seeded."""
        n, dt = self.settings.horizon_steps, self.dt_s
        X = np.zeros((6, n + 1))
        X[0] = state[0] + self.speed_mps * dt * np.arange(n + 1)
        target = self.lane_y_m + self.side * self.scenario.road.lanes[self.scenario.ego.lane].width_m
        X[1] = np.linspace(state[1], target if self.scenario.obstacles else state[1], n + 1)
        return X, np.zeros((1, n))

    def _shifted(self, X: np.ndarray, U: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The warm start: a solution moved on by one replanning period, its end held (x at speed)."""
        n, dt, shift = self.settings.horizon_steps, self.dt_s, self.settings.replan_period_s
        t_states, t_inputs = dt * np.arange(n + 1), dt * np.arange(n)
        X_next = np.array([np.interp(t_states + shift, t_states, row) for row in X])
        X_next[0] += self.speed_mps * np.maximum(t_states + shift - t_states[-1], 0.0)
        U_next = np.array([np.interp(t_inputs + shift, t_inputs, row) for row in U])
        return X_next, U_next

    def plan(self, state: np.ndarray) -> Plan:
        """Solve from ``state`` (the prediction model's six states); never raises on a solver failure."""
        n = self.settings.horizon_steps
        state = np.asarray(state, float)
        if self._guess is None:
            X, U = self._initial_guess(state)
        else:
            X, U = self._guess
        z0 = np.concatenate([X.ravel(order="F"), U.ravel(order="F"), np.zeros(self._n_slack)])
        predicted_x = X[0] - X[0, 0] + state[0]  # the warm start's progress, from where the car is now
        p = np.concatenate([state, self._onset_mask(state), self._approach(predicted_x), self._beside(predicted_x).ravel(order="F")])
        arguments = {"x0": z0, "p": p, "lbx": self._lbx, "ubx": self._ubx, "lbg": self._lbg, "ubg": self._ubg}
        if self._multipliers is not None:
            arguments["lam_g0"] = self._multipliers
        start = time.perf_counter()
        try:
            result = self._solver(**arguments)
        except RuntimeError as error:
            return Plan(X.T, U.ravel(), False, f"solver error: {error}", 0, time.perf_counter() - start, float("nan"))
        elapsed = time.perf_counter() - start
        stats = self._solver.stats()
        z = np.array(result["x"]).ravel()
        X = z[: self._n_x].reshape((6, n + 1), order="F")
        U = z[self._n_x : self._n_x + self._n_u].reshape((1, n), order="F")
        success = bool(stats["success"])
        if success:
            self._guess = self._shifted(X, U)
            self._multipliers = np.array(result["lam_g"]).ravel()
        return Plan(X.T, U.ravel(), success, str(stats["return_status"]), int(stats["iter_count"]), elapsed, float(result["f"]))
