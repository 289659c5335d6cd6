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
ego's centre must be on the passing side by the combined half-width plus the lateral margin. That
constraint is linear in y, so no solve can slip to the other side. The first initial guess is a
lane change to the first obstacle's side; later solves warm-start from the shifted previous
solution.

Solvers: the NLP is laid out stage by stage (see :meth:`PathPlanner._build`), which lets fatrop,
an interior-point method that factorises the KKT system by a Riccati recursion over the stages,
solve it 2-4 times faster than IPOPT's general sparse factorisation, to the same plan (closed
runs agree to 3e-7 m). fatrop drops Hessian entries that couple two stages; the one such term is
the confidence cost at the last point (it reads the last input), so with a confidence model its
Newton steps there are inexact, while its gradients, and so the optimum, are exact. The NLP's
functions can be compiled to C (:mod:`planner.codegen`), which the planner does when
``PlannerSettings.compile`` is set, falling back to the interpreted functions whenever that fails.

This module is the planner alone; the closed loop with the path tracker and the plant comes with
:mod:`drivefeel.experiments.closedloop`.
"""

from __future__ import annotations

import os
import subprocess
import time
from dataclasses import dataclass

import casadi
import numpy as np

from planner import codegen, fields, prediction
from planner.scenario import Scenario
from planner.settings import PlannerSettings
from vehicle.params import VehicleParams
from vehicle.steering_point import lateral_offset_needed_m, required_onset_m

#: The soft constraints' groups; each stage has one slack per group, the group's largest violation
#: (an exact L-infinity penalty). fatrop counts slacks as controls, and its work grows with their
#: number: with one slack per constraint (8 a stage with two obstacles) its compiled median solve
#: was 3.0 ms at 30 and 60 km/h, with these three 2.4-2.5 ms, for the same paths to the millimetre.
SLACK_GROUPS = ("vehicle_state", "road_edge", "avoidance")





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

    After construction, ``backend`` is "compiled" or "interpreted", ``backend_reason`` says why
    (the library's path, or why compiling was off or failed) and ``compile_time_s`` is the
    compiler's wall time (0 when it did not run).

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
        in_the_way = [i for i, o in enumerate(scenario.obstacles) if self.in_the_way(o)]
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
        """+1 (left) or -1 (right): the ego lane's side of an obstacle beside it; of one in the
        way, the side with more room between the obstacle and the road edge."""
        if not self.in_the_way(obstacle):
            return 1.0 if self.lane_y_m > obstacle.y_m else -1.0
        _, across = self._half_extents(obstacle)
        room_left = self.left_edge_y_m - (obstacle.y_m + across)
        room_right = (obstacle.y_m - across) - self.right_edge_y_m
        return 1.0 if room_left >= room_right else -1.0

    def in_the_way(self, obstacle) -> bool:
        """Whether ``obstacle`` overlaps the ego's lane-centre line, ego width included."""
        _, across = self._half_extents(obstacle)
        return abs(obstacle.y_m - self.lane_y_m) < across - self.settings.fields.lateral_margin_m

    def _build(self, confidence) -> None:
        """Assemble the NLP stage by stage and create its solver (see :attr:`backend`).

        The decision vector is ordered by stage, ``x_0, u_0, slack_0, x_1, ..., x_N, slack_N``,
        and the constraints too: ``x_{k+1} - F(x_k, u_k)`` first, then stage k's path constraints
        (stage 0's begin with ``x_0 = state``). fatrop needs that order to detect the OCP's
        structure; the other solvers do not mind it. One SX function holds a stage's cost and path
        constraints and the MX graph calls it N + 1 times, so the generated C stays small (the
        flat SX graph took 87-144 s of gcc against 3-6 s); the interpreted solver expands the
        graph back to SX, which CasADi's virtual machine runs 5-10 times faster than MX.
        """
        s, v, w = self.settings, self.vehicle, self.scenario.weights
        n = s.horizon_steps
        n_obstacles = len(self.scenario.obstacles)
        n_slack = len(SLACK_GROUPS)
        step = prediction.discrete(v, self.dt_s, self.speed_mps, s.prediction)
        out = prediction.outputs(v)
        use_confidence = confidence is not None and w.R > 0

        # one stage: its share of the cost and its path constraints, with their bounds
        xk, uk, sk = casadi.SX.sym("x", 6), casadi.SX.sym("u", 1), casadi.SX.sym("slack", n_slack)
        onset_k, approach_k, beside_k = casadi.SX.sym("onset"), casadi.SX.sym("approach"), casadi.SX.sym("beside", n_obstacles)
        indices, sideslip = out(xk, uk, self.speed_mps)
        px, py, psi = xk[0], xk[1], xk[2]
        j_track = (py - self.lane_y_m) ** 2 + s.heading_weight * psi**2 + s.steer_rate_weight * uk**2
        j_scene = fields.scene_field(list(self.scenario.obstacles), self.right_edge_y_m, self.left_edge_y_m, v.length_m, v.width_m, w.S, w.L, s.fields)(px, py)  # S J_obstacle + L J_road
        j_confidence = w.R * confidence.function(indices)[2] if use_confidence else 0
        penalty = s.slack_weight * (casadi.sum1(sk) + casadi.sumsqr(sk))
        g, lbg, ubg = [], [], []
        # the vehicle-state slack is in m/s^2 of lateral acceleration, scaled to each limit
        for value, bound in ((indices[1], s.max_lateral_acceleration_mps2), (sideslip, s.max_sideslip_rad), (indices[2], s.max_yaw_rate_radps)):
            sl = sk[0] * bound / s.max_lateral_acceleration_mps2
            g += [value - sl, value + sl]
            lbg += [-casadi.inf, -bound]
            ubg += [bound, casadi.inf]
        # the footprint's half-width across the road, its corners included: w/2 + L/2 |psi|, at
        # least the true w/2 cos psi + L/2 |sin psi|; |psi| as two linear rows per edge
        for corner in (v.length_m / 2 * psi, -v.length_m / 2 * psi):
            g += [py + v.width_m / 2 + corner - sk[1], py - v.width_m / 2 - corner + sk[1]]
            lbg += [-casadi.inf, self.right_edge_y_m + s.fields.edge_margin_m]
            ubg += [self.left_edge_y_m - s.fields.edge_margin_m, casadi.inf]
        for i, o in enumerate(self.scenario.obstacles):
            g.append(beside_k[i] * (self.obstacle_sides[i] * (py - o.y_m) - self._half_extents(o)[1]) + sk[2])
        g.append(onset_k * (self.side * xk[5] - s.onset_steer_rad) + sk[2])
        g.append(approach_k * (self.side * psi + s.approach_heading_tolerance_rad) + sk[2])
        lbg += [0.0] * (n_obstacles + 2)
        ubg += [casadi.inf] * (n_obstacles + 2)
        cost = w.Q * j_track + j_scene + j_confidence + penalty
        stage = casadi.Function("planner_stage", [xk, uk, sk, onset_k, approach_k, beside_k], [cost, casadi.vertcat(*g)])

        # the horizon: stage k < N holds (x_k, u_k, slack_k), stage N holds (x_N, slack_N)
        width = 6 + 1 + n_slack
        n_z = n * width + 6 + n_slack
        z = casadi.MX.sym("z", n_z)
        p = casadi.MX.sym("p", 6 + 2 * (n + 1) + n_obstacles * (n + 1))
        x0, onset_mask, approach = p[:6], p[6 : 7 + n], p[7 + n : 8 + 2 * n]
        beside = casadi.reshape(p[8 + 2 * n :], n_obstacles, n + 1)
        self._x_index = np.array([k * width + np.arange(6) for k in range(n + 1)]).T  # (6, N+1) rows of z
        self._u_index = (np.arange(n) * width + 6)[None, :]  # (1, N)
        slack_index = [k * width + 7 + np.arange(n_slack) for k in range(n)] + [n * width + 6 + np.arange(n_slack)]
        X = [z[self._x_index[:, k]] for k in range(n + 1)]
        U = [z[int(self._u_index[0, k])] for k in range(n)]
        S = [z[index] for index in slack_index]
        objective, constraints, lower, upper = 0, [], [], []
        for k in range(n + 1):
            if k < n:
                constraints.append(X[k + 1] - step(X[k], U[k]))
                lower += [0.0] * 6
                upper += [0.0] * 6
            if k == 0:
                constraints.append(X[0] - x0)
                lower += [0.0] * 6
                upper += [0.0] * 6
            # the last point has no input of its own: its steering rate (in J_track and in the
            # lateral jerk that J_confidence sees) is taken as zero. Reusing u_{N-1} there tied
            # two stages together, which fatrop's stage structure cannot hold: with a confidence
            # model it hit its iteration limit on the first solve.
            cost_k, g_k = stage(X[k], U[k] if k < n else casadi.MX(0), S[k], onset_mask[k], approach[k], beside[:, k])
            objective += cost_k
            constraints.append(g_k)
            lower += lbg
            upper += ubg
        self._n_z = n_z
        self._lbg, self._ubg = np.array(lower, float), np.array(upper, float)
        lbx, ubx = np.full(n_z, -np.inf), np.full(n_z, np.inf)
        lbx[self._x_index[5]], ubx[self._x_index[5]] = -v.max_steer_rad, v.max_steer_rad
        lbx[self._u_index[0]], ubx[self._u_index[0]] = -v.max_steer_rate_radps, v.max_steer_rate_radps
        lbx[np.concatenate(slack_index)] = 0.0
        self._lbx, self._ubx = lbx, ubx
        nlp = {"x": z, "p": p, "f": objective, "g": casadi.vertcat(*constraints)}
        self._solver, self.backend, self.backend_reason, self.compile_time_s = self._create_solver(nlp)

    def _solver_options(self) -> dict:
        """The chosen solver's options: quiet, at most ``max_iterations``, warm-started where it can be."""
        s = self.settings
        if s.solver == "ipopt":
            return {"print_time": False, "ipopt.print_level": 0, "ipopt.sb": "yes", "ipopt.max_iter": s.max_iterations, "ipopt.tol": s.tolerance, "ipopt.warm_start_init_point": "yes"}
        equality = [bool(e) for e in self._lbg == self._ubg]  # fatrop's structure detection needs them tagged
        return {"print_time": False, "structure_detection": "auto", "equality": equality, "fatrop": {"print_level": 0, "max_iter": s.max_iterations, "tol": s.tolerance, "mu_init": s.barrier_init}}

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
                try:
                    symbolic = casadi.nlpsol("planner", s.solver, nlp, options)
                    generator = casadi.CodeGenerator("planner_nlp")
                    generator.add(symbolic.oracle())
                    for name in symbolic.get_function():
                        generator.add(symbolic.get_function(name))
                    library = codegen.shared_library(generator.dump(), f"planner_{s.solver}", compiler, tuple(s.compile_flags))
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
        if self.side * (state[1] - self.lane_y_m) > 0.1:  # already moving over: onset is behind us
            return mask
        front = state[0] + self.vehicle.length_m / 2 + self.speed_mps * self.dt_s * np.arange(n + 1)
        for o in self.scenario.obstacles:
            if not self.in_the_way(o):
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
            if self.in_the_way(o):
                mask = np.maximum(mask, predicted_x_m < o.x_m - self._half_extents(o)[0])
        mask[0] = 0.0
        return mask

    def _initial_guess(self, state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Straight ahead at speed, drifting towards the passing side's lane: the side decided, seeded."""
        n, dt = self.settings.horizon_steps, self.dt_s
        X = np.zeros((6, n + 1))
        X[0] = state[0] + self.speed_mps * dt * np.arange(n + 1)
        target = self.lane_y_m + self.side * self.scenario.road.lanes[self.scenario.ego.lane].width_m
        in_the_way = any(self.in_the_way(o) for o in self.scenario.obstacles)
        X[1] = np.linspace(state[1], target if in_the_way else state[1], n + 1)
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
        """Solve from ``state`` (the prediction model's six states); never raises on a solver failure.

        A failed solve (the solver's report, an exception from it, or a non-finite solution)
        returns ``success=False`` and keeps the previous warm start. A non-finite ``state`` is
        refused before the solver sees it: fatrop does not fail on NaN data, it loops.
        """
        state = np.asarray(state, float)
        if self._guess is None:
            X, U = self._initial_guess(state)
        else:
            X, U = self._guess
        if not np.isfinite(state).all():
            return Plan(X.T, U.ravel(), False, "invalid state: not finite", 0, 0.0, float("nan"))
        z0 = np.zeros(self._n_z)
        z0[self._x_index], z0[self._u_index] = X, U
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
        X, U = z[self._x_index], z[self._u_index]
        success = bool(stats["success"]) and bool(np.isfinite(z).all())
        if success:
            self._guess = self._shifted(X, U)
            self._multipliers = np.array(result["lam_g"]).ravel()
        return Plan(X.T, U.ravel(), success, str(stats["return_status"]), int(stats.get("iter_count", 0)), elapsed, float(result["f"]))
