"""The path tracker: a linear time-varying MPC on the single-track error model, solved as a QP.

The planner hands over a path; the tracker turns it into road-wheel steering commands for the
plant (:mod:`vehicle.plant`). Each step it

1. projects the measured centre of gravity on the path (:class:`ReferencePath`), which gives the
   lateral error ``e_y`` (left of the path positive, ISO 8855) and the heading error ``e_psi``;
2. linearises the prediction model (:func:`planner.prediction.continuous`, by ``casadi.jacobian``)
   at the measured longitudinal speed and discretises it (:func:`error_model`);
3. looks up the path's curvature along the horizon at that speed and feeds it in as a known
   disturbance, so the tracker steers into a bend before an error builds up (feedforward);
4. solves a condensed QP for the steering increments with an active-set method (DAQP or qpOASES,
   both CasADi ``conic`` plugins) and commands the first step's steering angle.

The model is time-varying from step to step (speed) and along the horizon (curvature).

Error model. The states are ``[e_y, e_psi, vy, r, delta]``, the prediction model's states without
the position along the path, taken in the path's local (Frenet) frame. In that frame the model's
own ``y' = v sin psi + vy cos psi`` is exactly ``e_y'``, and ``e_psi' = r - kappa s'`` with
``s' ~ v``. The lateral block ``(vy, r, delta)`` is linear already, and the kinematics are
linearised at zero error. So the error model is the prediction model's Jacobian at the origin plus
``-v kappa`` on ``e_psi'``, and the bicycle's equations stay written once.

The input is the steering increment per step, ``Delta delta = delta_{k+1} - delta_k``. Within a
step the road-wheel angle ramps at ``Delta delta / dt``, which is the prediction model's
steering-rate input. Each step is discretised exactly (zero-order hold on the rate and on the
curvature) by the matrix exponential of the linear system, not by RK4 substeps. The lateral modes
stiffen as ``1 / v`` at low speed, and the exponential is exact at any speed and step.

The model's ``delta`` is the *commanded* road-wheel angle, carried over from the previous step, so
the angle and increment bounds hold on the command series the plant receives. The plant's
actuator lag (``PlantSettings.steer_lag_s``, 50 ms) is left to the feedback.

Cost. The tracker weights deviations from the steady state the curvature calls for, not the raw
states. On a bend the car needs a steady steering angle and, because of its sideslip, a steady
heading error (:func:`steady_state_per_curvature`). Weighting the raw angle and heading error
would pull the car off the path to save steering: 4.4 cm on a 50 m bend at 30 km/h, against
under 1 mm with the targets. The targets follow the curvature along the horizon. The increments
are weighted as they are, without a target: the steady angle's change as their target lags the
transient, and it made the error in a lane change on the multi-body plant 1.7 times larger.

QP. The QP is condensed: the N steering increments are the only unknowns. The increment bounds
are simple bounds. The angle bounds act on the increments' cumulative sums, through a constant
lower-triangular constraint matrix. The solver and its sparsity are built once; each step changes
only the numbers. The condensed prediction matrices and the Hessian depend on the speed alone,
so they are built once per speed (to the mm/s) and kept, with the Hessian's inverse.

Most steps need no active-set iteration. A strictly convex QP whose unconstrained minimiser
``-H^-1 g`` keeps every bound has that point as its solution, and it is where a dual active-set
method such as DAQP starts (an empty working set). So each step multiplies ``-g`` by the inverse
and calls the active-set solver only where that point breaks a bound. In the bundled
closed loops the bounds did not bind at any of 3244 steps (30, 80 and 10 km/h, the 30 m curve
with an obstacle), where the minimiser and DAQP's solution agreed to 7e-17 rad; the call into
the solver from Python took 0.11-0.15 ms a step, of which DAQP itself takes some 0.01 ms.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import casadi
import numpy as np
import scipy.linalg

from planner.prediction import INPUTS, STATES, continuous
from planner.reference import ReferencePath
from planner.settings import TrackerSettings
from vehicle.params import VehicleParams

#: The error model's states, in order.
ERROR_STATES = ("e_y_m", "e_psi_rad", "vy_mps", "yaw_rate_radps", "steer_rad")
#: The measured signals the tracker reads. The plant's ground-truth ``vy_mps`` stands in for a
#: state estimator's output.
MEASUREMENT_KEYS = ("x_m", "y_m", "psi_rad", "vx_mps", "vy_mps", "yaw_rate_radps")
#: The statuses of :class:`TrackerOutput`.
OPTIMAL, INVALID_MEASUREMENT, SOLVER_FAILED = "optimal", "invalid_measurement", "solver_failed"

# The error states are the prediction model's states from y_m on; x_m, the position along the
# path, drops out.
_ERROR_ROWS = slice(STATES.index("y_m"), len(STATES))
_E_PSI = ERROR_STATES.index("e_psi_rad")




#: Condensed predictions kept per tracker (one per speed, to the mm/s); a braking run passes through
#: many speeds, and the cache then starts afresh.
HORIZON_CACHE_SIZE = 512


@dataclass(frozen=True, eq=False)
class _Horizon:
    """The condensed prediction at one speed (see :meth:`PathTracker._condensed`)."""

    from_state: np.ndarray
    from_curvature: np.ndarray
    forced: np.ndarray
    weighted_forced: np.ndarray
    hessian: casadi.DM
    hessian_inverse: np.ndarray
    per_curvature: np.ndarray


@dataclass(frozen=True, eq=False)
class ErrorModel:
    """The discrete error model over one step, ``x+ = A x + B du + E kappa`` (see the module)."""

    a: np.ndarray
    b: np.ndarray
    e: np.ndarray


def _jacobians(vehicle: VehicleParams) -> casadi.Function:
    """``speed_mps -> (d xdot / d x, d xdot / d u)`` of the prediction model at the origin.

    The origin means on the path, straight ahead, with the wheels straight. Only the kinematic
    rows depend on the point: the lateral block is linear.
    """
    x = casadi.SX.sym("x", len(STATES))
    u = casadi.SX.sym("u", len(INPUTS))
    v = casadi.SX.sym("speed_mps")
    xdot = continuous(vehicle)(x, u, v)
    origin = casadi.DM.zeros(len(STATES) + len(INPUTS))
    a, b = (casadi.substitute(casadi.jacobian(xdot, w), casadi.vertcat(x, u), origin) for w in (x, u))
    return casadi.Function("tracker_jacobians", [v], [a, b], ["speed_mps"], ["a", "b"])


def _continuous_error_model(jacobians: casadi.Function, speed_mps: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B, E)`` of ``x' = A x + B u + E kappa``, where ``u`` is the steering rate."""
    a_full, b_full = (np.array(m) for m in jacobians(speed_mps))
    e = np.zeros(len(ERROR_STATES))
    e[_E_PSI] = -speed_mps
    return a_full[_ERROR_ROWS, _ERROR_ROWS], b_full[_ERROR_ROWS, 0], e


def _discretise(a: np.ndarray, b: np.ndarray, e: np.ndarray, dt_s: float) -> ErrorModel:
    """Exact zero-order-hold discretisation, by the exponential of the augmented matrix.

    The increment ``du`` is held as the rate ``du / dt_s``, so ``B`` enters divided by ``dt_s``.
    """
    n = a.shape[0]
    augmented = np.zeros((n + 2, n + 2))
    augmented[:n, :n] = a
    augmented[:n, n] = b / dt_s
    augmented[:n, n + 1] = e
    phi = scipy.linalg.expm(augmented * dt_s)
    return ErrorModel(a=phi[:n, :n], b=phi[:n, n], e=phi[:n, n + 1])


def _steady_state(a: np.ndarray, e: np.ndarray) -> np.ndarray:
    """Solve ``A x + E = 0`` for ``x = [0, e_psi, vy, r, delta]``, with the steering rate zero."""
    unknowns = slice(1, len(ERROR_STATES))
    rows = slice(0, len(ERROR_STATES) - 1)  # the last row, delta' = u, holds with u = 0
    x = np.zeros(len(ERROR_STATES))
    x[unknowns] = np.linalg.solve(a[rows, unknowns], -e[rows])
    return x


def error_model(vehicle: VehicleParams, speed_mps: float, dt_s: float) -> ErrorModel:
    """The error model at ``speed_mps`` over ``dt_s``, the input being the steering increment."""
    return _discretise(*_continuous_error_model(_jacobians(vehicle), speed_mps), dt_s)


def steady_state_per_curvature(vehicle: VehicleParams, speed_mps: float) -> np.ndarray:
    """The error model's equilibrium per unit curvature (1/m) with ``e_y = 0``, ``[0, e_psi, vy, r, delta]``.

    ``delta`` is the steady steering angle, ``L + K v^2`` for the linear bicycle. ``e_psi`` is
    ``-vy / v``: the car holds its sideslip against the path's tangent on a bend.
    """
    a, _, e = _continuous_error_model(_jacobians(vehicle), speed_mps)
    return _steady_state(a, e)


@dataclass(frozen=True)
class TrackerOutput:
    """One step of the tracker.

    Attributes
    ----------
    steer_cmd_rad : float
        The road-wheel angle to command; on a failure, the previous command.
    status : str
        ``"optimal"``, or on a failure ``"invalid_measurement"`` (a non-finite value or a
        non-positive speed, caught before the QP) or ``"solver_failed"`` (the QP solver did not
        succeed, or returned a non-finite solution).
    iterations : int or None
        Active-set iterations as the solver reports them. For qpOASES these are working-set
        changes, 0 when its hot start keeps the previous working set. DAQP's CasADi interface
        reports none, so they are ``None``. They are 0 if no solver ran.
    solve_time_s : float
        Wall time of the QP solver's call from Python, 0 if it did not run.
    predicted_errors : array, shape (N + 1, 2)
        Predicted ``[e_y, e_psi]`` from now to the horizon's end; NaN on a failure.
    """

    steer_cmd_rad: float
    status: str
    iterations: int | None
    solve_time_s: float
    predicted_errors: np.ndarray


class PathTracker:
    """Steers the plant along a :class:`ReferencePath` (see the module for the formulation).

    Parameters
    ----------
    vehicle : VehicleParams
        The vehicle: the prediction model's parameters and the steering limits
        (``max_steer_rad``, and ``max_steer_rate_radps * dt_s`` per step).
    settings : TrackerSettings
        Horizon, weights and solver.
    initial_steer_rad : float
        The command in force before the first step. The first increment starts from it.
    """

    def __init__(self, vehicle: VehicleParams, settings: TrackerSettings = TrackerSettings(), *, initial_steer_rad: float = 0.0):
        self.vehicle = vehicle
        self.settings = settings
        self.steer_cmd_rad = float(initial_steer_rad)
        n = settings.horizon_steps
        self._jacobians = _jacobians(vehicle)
        self._steer_max = vehicle.max_steer_rad
        self._increment_max = vehicle.max_steer_rate_radps * settings.dt_s
        self._q = np.array([settings.lateral_error_weight_1pm2, settings.heading_error_weight_1prad2, 0.0, 0.0, settings.steer_weight_1prad2])
        lag = np.subtract.outer(np.arange(n), np.arange(n))  # k - j: steps since increment j
        self._causal, self._lag = lag >= 0, np.maximum(lag, 0)
        self._a = casadi.sparsify(casadi.DM(np.tril(np.ones((n, n)))))  # the angles' cumulative sums
        options = {"error_on_fail": False} | ({"printLevel": "none"} if settings.solver == "qpoases" else {})
        self._solver = casadi.conic("path_tracker", settings.solver, {"h": casadi.Sparsity.dense(n, n), "a": self._a.sparsity()}, options)
        self._horizons: dict[float, _Horizon] = {}

    def step(self, measurement: dict[str, float], reference: ReferencePath) -> TrackerOutput:
        """One control step: the steering command for ``measurement`` on ``reference``.

        ``measurement`` holds :data:`MEASUREMENT_KEYS` (the plant's :meth:`~vehicle.plant.Plant.measure`
        does). A failure never raises: the output holds the previous command and says why.
        """
        n, dt = self.settings.horizon_steps, self.settings.dt_s
        values = [float(measurement[key]) for key in MEASUREMENT_KEYS]
        x_m, y_m, psi_rad, speed, vy, yaw_rate = values
        if not all(math.isfinite(v) for v in values) or speed <= 0:
            return self._failure(INVALID_MEASUREMENT, 0, 0.0)
        s0, e_y, e_psi = reference.frenet(x_m, y_m, psi_rad)
        horizon = self._horizon(speed)
        # the curvature over each step, taken at its middle; the targets, at the steps' ends
        kappa = reference.curvature_at(s0 + speed * dt * (np.arange(n) + 0.5))
        x_target = reference.curvature_at(s0 + speed * dt * np.arange(1, n + 1))[:, None] * horizon.per_curvature[None, :]
        x0 = np.array([e_y, e_psi, vy, yaw_rate, self.steer_cmd_rad])
        free = horizon.from_state @ x0 + horizon.from_curvature @ kappa  # x_1..x_N (flat) without increments
        # cost sum_k |x_k - target_k|^2_Q + r du_k^2, where x = free + forced du
        gradient = 2 * horizon.weighted_forced.T @ (free - x_target.ravel())
        start = time.perf_counter()
        lower, upper = -self._steer_max - self.steer_cmd_rad, self._steer_max - self.steer_cmd_rad
        increments, iterations = self._unconstrained(horizon, gradient, lower, upper), 0
        if increments is None:
            try:
                solution = self._solver(h=horizon.hessian, g=gradient, a=self._a, lbx=-self._increment_max, ubx=self._increment_max, lba=lower, uba=upper)
            except RuntimeError:
                return self._failure(SOLVER_FAILED, 0, time.perf_counter() - start)
            stats = self._solver.stats()
            iterations = stats["iter_count"] if stats["iter_count"] >= 0 else None
            increments = np.array(solution["x"]).ravel()
            # DAQP reports success on NaN data, so the solution's finiteness is checked as well
            if not stats["success"] or not np.isfinite(increments).all():
                return self._failure(SOLVER_FAILED, iterations, time.perf_counter() - start)
        solve_time = time.perf_counter() - start
        self.steer_cmd_rad = float(self.steer_cmd_rad + increments[0])
        errors = np.vstack([[e_y, e_psi], (free + horizon.forced @ increments).reshape(n, -1)[:, :2]])
        return TrackerOutput(self.steer_cmd_rad, OPTIMAL, iterations, solve_time, errors)

    def _unconstrained(self, horizon: _Horizon, gradient: np.ndarray, lower: float, upper: float) -> np.ndarray | None:
        """The QP's solution where its unconstrained minimiser keeps every bound (the increments',
        and the angles' through their cumulative sums within ``[lower, upper]``), else None."""
        increments = horizon.hessian_inverse @ -gradient
        angles = np.cumsum(increments)
        if np.isfinite(increments).all() and np.abs(increments).max() <= self._increment_max and lower <= angles.min() and angles.max() <= upper:
            return increments
        return None

    def _horizon(self, speed_mps: float) -> _Horizon:
        """The condensed prediction at ``speed_mps``, built once per millimetre per second of speed
        (the car holds its speed, so building the QP costs a few matrix-vector products per step)."""
        key = round(speed_mps, 3)
        if key not in self._horizons:
            if len(self._horizons) >= HORIZON_CACHE_SIZE:
                self._horizons.clear()
            self._horizons[key] = self._condensed(key)
        return self._horizons[key]

    def _condensed(self, speed_mps: float) -> _Horizon:
        """States ``x_1..x_N`` (flattened) ``= from_state x0 + from_curvature kappa + forced du``.

        ``forced`` row block k, column j is ``A^(k-j) B`` for ``j <= k``, the response to the
        increment ``j``; ``from_curvature`` likewise with ``E``. Both are block Toeplitz, so they are
        built from the N impulse responses.
        """
        n, dt = self.settings.horizon_steps, self.settings.dt_s
        a_c, b_c, e_c = _continuous_error_model(self._jacobians, speed_mps)
        model = _discretise(a_c, b_c, e_c, dt)
        powers = np.empty((n + 1, len(ERROR_STATES), len(ERROR_STATES)))
        powers[0] = np.eye(len(ERROR_STATES))
        for k in range(n):
            powers[k + 1] = model.a @ powers[k]

        def toeplitz(column: np.ndarray) -> np.ndarray:
            impulse = powers[:n] @ column  # (n, 5): A^i column
            blocks = np.where(self._causal[:, None, :], impulse[self._lag].transpose(0, 2, 1), 0.0)
            return blocks.reshape(n * len(ERROR_STATES), n)

        forced = toeplitz(model.b)
        weighted = np.tile(self._q, n)[:, None] * forced
        r = self.settings.steer_rate_weight_s2prad2 / dt**2
        hessian = 2 * (forced.T @ weighted + r * np.eye(n))
        return _Horizon(
            from_state=powers[1:].reshape(n * len(ERROR_STATES), -1),
            from_curvature=toeplitz(model.e),
            forced=forced,
            weighted_forced=weighted,
            hessian=casadi.DM(hessian),  # converted once
            hessian_inverse=scipy.linalg.cho_solve(scipy.linalg.cho_factor(hessian), np.eye(n)),
            per_curvature=_steady_state(a_c, e_c),
        )

    def _failure(self, status: str, iterations: int | None, solve_time_s: float) -> TrackerOutput:
        """Hold the previous command and say why."""
        return TrackerOutput(self.steer_cmd_rad, status, iterations, solve_time_s, np.full((self.settings.horizon_steps + 1, 2), np.nan))
