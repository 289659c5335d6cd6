"""The controller's prediction model: a dynamic single-track model with linear tyres, in CasADi.

The planner predicts with its own model. It shares only the vehicle's parameters
(:class:`~vehicle.params.VehicleParams`) with the plant (:mod:`vehicle.plant`). The model is
written once, as CasADi expressions. The same :class:`casadi.Function` goes into the MPC's
optimisation problem (called with SX or MX) and serves numerical evaluation (called with numbers
or DM), so no numpy copy of it can drift away from it.

Model: the linear bicycle at a constant longitudinal speed ``v``, which is a parameter and not a
state, because the planner's manoeuvres steer at a held speed. The axes are ISO 8855 (x forward,
y left, z up). The states are :data:`STATES`: position of the centre of gravity, heading, the
lateral velocity of the centre of gravity in body axes, the yaw rate and the front road-wheel
angle. The input is the steering rate, so that the MPC can bound the rate as well as the angle.
The slip angles are small-angle, ``alpha_f = (vy + lf r) / v - delta`` and
``alpha_r = (vy - lr r) / v``, and the tyre forces are linear, ``F = -C alpha``. The dynamics are
then ``vy' = (Fyf + Fyr) / m - v r``, ``r' = (lf Fyf - lr Fyr) / Iz``,
``x' = v cos psi - vy sin psi``, ``y' = v sin psi + vy cos psi``, ``psi' = r`` and ``delta' = u``.

Outputs: the five indices that the confidence model (:mod:`models.cost`) rates, per point and in
its feature order (:data:`vehicle.indices.INDEX_COLUMNS`), plus the sideslip angle. The lateral
jerk is the time derivative of ``a_y`` along the dynamics, ``d(a_y)/dx . x'``. The model gives it
exactly, so it needs no finite differences. ``a_y`` does not depend on the input, so this
derivative has no input-rate term. The steering rate enters it through ``delta' = u``.

Discretisation (:func:`road_discrete`, what the planner uses, and :func:`discrete`, the same on a straight road): exact for the linear part and a
quadrature for the rest. At a held speed the heading, the lateral velocity, the yaw rate and the
steering angle form a linear system driven by the steering rate, held over each step, so their
step is the matrix exponential of that system (exact at any step length, stable at any speed);
the position integrates ``x'`` and ``y'`` along them by composite Simpson's rule, the lateral
states at each node again from the matrix exponential, with nodes at most
``quadrature_step_s`` apart. The planner plans in road-aligned coordinates
(:data:`ROAD_STATES`, :mod:`planner.reference`), so :func:`road_discrete` integrates the position as
progress along a road of curvature ``kappa`` (held over the step) and offset from it; on a
straight road the two are the same. It replaced RK4 substeps when the horizon grew coarse steps (0.25 s
at 60 km/h, 0.4 s at 10 km/h): RK4 needed up to 23 substeps per step there, each four
evaluations of the model.

:func:`rk4` remains for reference (the tests compare the two). The steering rate is held over
each step. The lateral modes stiffen
as the speed falls, because their eigenvalues go as ``(Cf + Cr) / (m v)`` and
``(lf^2 Cf + lr^2 Cr) / (Iz v)``. At 10 km/h the larger one is 78 1/s (``bmw_320i``) or 103 1/s
(``c_class_hatchback``), so one RK4 step of 0.1 s would be unstable below 28 or 36 km/h. Each step
is therefore split into substeps, enough that ``h |lambda|`` stays within ``stability_fraction`` of
RK4's real-axis bound for the stiffest mode. The eigenvalues come from the linear model's A
matrix, computed numerically (see :func:`stiffest_mode_1ps`), not from the bounds above.
"""

from __future__ import annotations

import math

import casadi
import numpy as np

from planner.settings import PredictionSettings
from schemas.signals import INDEX_COLUMNS
from vehicle.params import VehicleParams

#: The prediction model's states, in order.
STATES = ("x_m", "y_m", "psi_rad", "vy_mps", "yaw_rate_radps", "steer_rad")
#: The same states in road-aligned coordinates (what the planner's :func:`road_discrete` steps): the arc
#: length along the road's reference line, the offset to its left and the heading relative to its
#: tangent, in place of ``x, y, psi``; on a straight road along x they are ``x, y - y_line, psi``.
ROAD_STATES = ("s_m", "d_m", "heading_error_rad", "vy_mps", "yaw_rate_radps", "steer_rad")
#: Its input.
INPUTS = ("steer_rate_radps",)
#: RK4 is stable for |h lambda| up to this value on the negative real axis. It is a property of
#: the method, so the controller keeps its own copy of the constant rather than import the plant's.
RK4_STABILITY_BOUND = 2.78




def _expressions(vehicle: VehicleParams):
    """Symbols (x, u, v) and the model's expressions: the state derivative, indices and sideslip."""
    x = casadi.SX.sym("x", len(STATES))
    u = casadi.SX.sym("u", len(INPUTS))
    v = casadi.SX.sym("speed_mps")
    psi, vy, r, delta = x[2], x[3], x[4], x[5]
    m, iz = vehicle.mass_kg, vehicle.yaw_inertia_kgm2
    lf, lr = vehicle.cog_to_front_axle_m, vehicle.cog_to_rear_axle_m
    alpha_f = (vy + lf * r) / v - delta
    alpha_r = (vy - lr * r) / v
    fyf = -vehicle.cornering_stiffness_front_npr * alpha_f
    fyr = -vehicle.cornering_stiffness_rear_npr * alpha_r
    vy_dot = (fyf + fyr) / m - v * r
    r_dot = (lf * fyf - lr * fyr) / iz
    xdot = casadi.vertcat(v * casadi.cos(psi) - vy * casadi.sin(psi), v * casadi.sin(psi) + vy * casadi.cos(psi), r, vy_dot, r_dot, u)
    ay = vy_dot + v * r  # the body's lateral acceleration, what an accelerometer on it reads
    indices = {
        "vx_mps": v,
        "ay_mps2": ay,
        "yaw_rate_radps": r,
        "lateral_jerk_mps3": casadi.mtimes(casadi.jacobian(ay, x), xdot),
        "yaw_acc_radps2": r_dot,
    }
    return x, u, v, xdot, casadi.vertcat(*[indices[name] for name in INDEX_COLUMNS]), casadi.atan2(vy, v)


def continuous(vehicle: VehicleParams) -> casadi.Function:
    """The state derivative, ``(x, u, speed_mps) -> xdot``. It is the one formula of the model."""
    x, u, v, xdot, _, _ = _expressions(vehicle)
    return casadi.Function("prediction_continuous", [x, u, v], [xdot], ["x", "u", "speed_mps"], ["xdot"])


def outputs(vehicle: VehicleParams) -> casadi.Function:
    """``(x, u, speed_mps) -> (indices, sideslip_rad)``, for the confidence cost at each point.

    ``indices`` holds ``vx_mps, ay_mps2, yaw_rate_radps, lateral_jerk_mps3, yaw_acc_radps2``, in
    the order of :data:`vehicle.indices.INDEX_COLUMNS`, so it feeds the exported confidence
    function as it is.
    """
    x, u, v, _, indices, sideslip = _expressions(vehicle)
    return casadi.Function("prediction_outputs", [x, u, v], [indices, sideslip], ["x", "u", "speed_mps"], ["indices", "sideslip_rad"])


def stiffest_mode_1ps(vehicle: VehicleParams, speed_mps: float) -> float:
    """Largest |eigenvalue| of the model's A matrix (d xdot / d x) at ``speed_mps``.

    The lateral block ``(vy, r)`` is linear, so its eigenvalues do not depend on the state. The
    kinematic states ``x, y, psi, delta`` add only zero eigenvalues. The A matrix is therefore
    taken at the origin. Above the lowest speed, |lambda| falls with speed: the terms go as 1/v,
    and the complex pair of an understeering car tends to ``sqrt((lr Cr - lf Cf) / Iz)``.
    """
    if not speed_mps > 0:
        raise ValueError(f"the prediction model needs a positive speed, got {speed_mps}")
    x, u, v, xdot, _, _ = _expressions(vehicle)
    a_matrix = casadi.Function("a_matrix", [x, u, v], [casadi.jacobian(xdot, x)])
    a = np.array(a_matrix(casadi.DM.zeros(len(STATES)), casadi.DM.zeros(len(INPUTS)), speed_mps))
    return float(np.abs(np.linalg.eigvals(a)).max())


def substeps(vehicle: VehicleParams, dt_s: float, speed_mps: float, settings: PredictionSettings = PredictionSettings()) -> int:
    """RK4 substeps per step of ``dt_s`` that keep the stiffest mode at ``speed_mps`` stable."""
    limit = settings.stability_fraction * RK4_STABILITY_BOUND
    return max(1, math.ceil(dt_s * stiffest_mode_1ps(vehicle, speed_mps) / limit))


def rk4(vehicle: VehicleParams, dt_s: float, n_substeps: int) -> casadi.Function:
    """``(x, u, speed_mps) -> x_next``: ``n_substeps`` RK4 steps over ``dt_s``, with ``u`` held.

    The caller chooses the substeps. :func:`discrete` and :func:`discrete_parametric` choose them
    for stability.
    """
    if n_substeps < 1:
        raise ValueError(f"RK4 needs at least one substep, got {n_substeps}")
    f = continuous(vehicle)
    x = casadi.SX.sym("x", len(STATES))
    u = casadi.SX.sym("u", len(INPUTS))
    v = casadi.SX.sym("speed_mps")
    h = dt_s / n_substeps
    x_next = x
    for _ in range(n_substeps):
        k1 = f(x_next, u, v)
        k2 = f(x_next + h / 2 * k1, u, v)
        k3 = f(x_next + h / 2 * k2, u, v)
        k4 = f(x_next + h * k3, u, v)
        x_next = x_next + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return casadi.Function("prediction_rk4", [x, u, v], [x_next], ["x", "u", "speed_mps"], ["x_next"])


#: The states of the linear part (heading, lateral velocity, yaw rate, steering angle), by index.
LINEAR = (2, 3, 4, 5)


def linear_part(vehicle: VehicleParams, speed_mps: float) -> tuple[np.ndarray, np.ndarray]:
    """``(A, B)`` of the linear part at ``speed_mps``: ``d(LINEAR)/dt = A LINEAR + B u``, exact
    (the model is linear in these states at a held speed; the Jacobian is taken at the origin)."""
    x, u, v, xdot, _, _ = _expressions(vehicle)
    rows = casadi.vertcat(*[xdot[i] for i in LINEAR])
    jac = casadi.Function("linear_part", [x, u, v], [casadi.jacobian(rows, x)[:, list(LINEAR)], casadi.jacobian(rows, u)])
    a, b = jac(casadi.DM.zeros(len(STATES)), casadi.DM.zeros(len(INPUTS)), speed_mps)
    return np.array(a), np.array(b)


def discrete(vehicle: VehicleParams, dt_s: float, speed_mps: float, settings: PredictionSettings = PredictionSettings()) -> casadi.Function:
    """``(x, u) -> x_next`` in the plant's coordinates (:data:`STATES`): :func:`road_discrete` on
    a straight road along x."""
    x = casadi.SX.sym("x", len(STATES))
    u = casadi.SX.sym("u", len(INPUTS))
    return casadi.Function("prediction_discrete", [x, u], [road_discrete(vehicle, dt_s, speed_mps, settings)(x, u, 0.0)], ["x", "u"], ["x_next"])


def road_discrete(vehicle: VehicleParams, dt_s: float, speed_mps: float, settings: PredictionSettings = PredictionSettings()) -> casadi.Function:
    """``(x, u, curvature_1pm) -> x_next`` in road-aligned coordinates (:data:`ROAD_STATES`), at a
    speed fixed when it is built: the linear part by its matrix exponential, the progress along the
    road and the offset from it by Simpson's rule (see the module and :data:`ROAD_STATES`).

    The road's curvature ``kappa`` is held over the step. The car's heading relative to the road's
    tangent at the step's start, ``phi``, follows the linear part (``phi' = r``); the heading error
    at a node is ``phi - kappa sigma``, where the road has turned by ``kappa sigma`` over the
    progress ``sigma ~ v tau / (1 - kappa d(tau))`` (the offset carried on from the step's start
at its starting rate), and the
    Frenet kinematics ``s' = (v cos e - vy sin e) / (1 - kappa d)``, ``d' = v sin e + vy cos e``
    are integrated over the nodes; the step's heading error is ``phi(dt) - kappa Delta s``. With
    ``kappa = 0`` this is the Cartesian model on a road along x (``s = x``, ``d = y``,
    ``e = psi``), term for term. Against the Cartesian model measured on an exact circle, one step
    from 1-1.5 m off the line errs by at most 0.4 % of the distance travelled along the road
    (1.4 cm in a 0.4 s step at 30 km/h on a 30 m bend), 0.06 % across it and 0.5 mrad in heading.
    """
    import scipy.linalg

    if not speed_mps > 0:
        raise ValueError(f"the prediction model needs a positive speed, got {speed_mps}")
    a, b = linear_part(vehicle, speed_mps)
    n = len(LINEAR)
    augmented = np.zeros((n + 1, n + 1))
    augmented[:n, :n], augmented[:n, n:] = a, b
    panels = max(1, math.ceil(dt_s / settings.quadrature_step_s - 1e-9))
    nodes = np.linspace(0.0, dt_s, 2 * panels + 1)
    weights = np.ones(nodes.size)
    weights[1:-1:2], weights[2:-1:2] = 4.0, 2.0
    weights *= (nodes[1] - nodes[0]) / 3
    x = casadi.SX.sym("x", len(ROAD_STATES))
    u = casadi.SX.sym("u", len(INPUTS))
    kappa = casadi.SX.sym("curvature_1pm")
    start = casadi.vertcat(*[x[i] for i in LINEAR], u)
    drift = speed_mps * casadi.sin(x[2]) + x[3] * casadi.cos(x[2])  # d' at the step's start
    ds, dd = 0, 0
    for tau, weight in zip(nodes, weights):
        heading_and_vy = casadi.mtimes(casadi.DM(scipy.linalg.expm(augmented * tau)[:2, :]), start)  # LINEAR's first two
        # ds/d(arc of the car's foot) at the node, the offset carried on at its starting rate
        stretch = 1 / (1 - kappa * (x[1] + drift * tau))
        e = heading_and_vy[0] - kappa * speed_mps * tau * stretch
        vy = heading_and_vy[1]
        ds += weight * (speed_mps * casadi.cos(e) - vy * casadi.sin(e)) * stretch
        dd += weight * (speed_mps * casadi.sin(e) + vy * casadi.cos(e))
    after = casadi.mtimes(casadi.DM(scipy.linalg.expm(augmented * dt_s)[:n, :]), start)
    x_next = casadi.vertcat(x[0] + ds, x[1] + dd, after[0] - kappa * ds, after[1:])
    return casadi.Function("prediction_road_discrete", [x, u, kappa], [x_next], ["x", "u", "curvature_1pm"], ["x_next"])


def discrete_parametric(vehicle: VehicleParams, dt_s: float, min_speed_mps: float, settings: PredictionSettings = PredictionSettings()) -> casadi.Function:
    """``(x, u, speed_mps) -> x_next`` for any speed from ``min_speed_mps`` up.

    The speed stays symbolic, so one function serves every speed. The substeps are fixed at the
    number that ``min_speed_mps`` needs, which also suffices at higher speeds, where the modes are
    slower. Below ``min_speed_mps`` the result is not guaranteed to be stable.
    """
    return rk4(vehicle, dt_s, substeps(vehicle, dt_s, min_speed_mps, settings))
