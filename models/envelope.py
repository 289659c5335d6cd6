"""The planner's confidence cost: the classifier's cost made monotone and aware of its domain.

A planner minimises whatever it is given. The classifiers' own cost (:mod:`models.cost`) is
learnt from some sixty runs and rewards motion where it extrapolates: the demo's minimum-risk
Bayes champion cost 0.278 driving straight at 60 km/h and 0.081 at |a_y| = 4 m/s², so a planner
fed it weaved on an empty road. The planner therefore gets this cost instead, a function of the
manoeuvre's features (its mean speed and the peaks of the four lateral indices, as the training
rows define them) that is

- **non-decreasing in every lateral peak** at every speed: on a grid over the training domain
  (``speed_points`` speeds, ``index_points`` magnitudes per lateral index, each from its smallest
  to its largest training value) the classifier's cost is replaced by its *upper monotone
  envelope*, ``E(v, m) = max {c(v, m') : m' <= m}`` (a cumulative maximum along each lateral
  axis). It never lies below the classifier's cost at a node, so it is conservative: where the
  classifier says a harder manoeuvre feels better, the envelope stays at the gentler one's cost.
  A quadratic B-spline with the envelope's node values as control points makes it smooth (C¹); a
  B-spline with non-decreasing control points is non-decreasing, so the smoothing keeps the order.
  Quadratic rather than cubic: the planner evaluates the whole tensor of control points with its
  Hessian in every iteration (SX has no sparse look-up), and the cubic's two extra control points
  per axis made that 11^4 terms against 8^4, for 35-54 ms median solves against the planner's
  10-17 ms without the term.
- **conservative outside the domain**, never a reward: below the gentlest training value of an
  index the cost is flat (one grid step below it on, the gentlest run's cost; nothing is known of
  gentler runs, so nothing is promised); above the largest training value it rises without
  bound, ``c + c_max r`` with ``r = sum_j huber((|m_j| - high_j)_+ / scale_j)`` (quadratic for
  the first training standard deviation beyond, then linear: half the worst class cost at one
  standard deviation, one more per further deviation). Unbounded on purpose: a cost that levelled
  off at the worst class let IPOPT push the peaks to 1e5, where the term no longer depends on the
  path (2.5-7 times the cost of fatrop's plan). The speed is held to its training range (a
  planner does not choose its speed with this term; its speed only picks the slice).

The Mahalanobis part of the domain (:mod:`models.domain`) stays with the evaluation's count of
points outside the domain: a penalty on it could not be monotone (it also grows towards gentler
manoeuvres than the training runs').

A peak is a magnitude; a signed value is read by its magnitude, so the cost is even in each
lateral feature. Written once, over CasADi's SX or MX: the planner calls it with its speed as a
number, which CasADi folds into a four-dimensional slice of constants before the first symbol.
"""

from __future__ import annotations

import numpy as np

from models import cost
from models.domain import magnitudes
from schemas.signals import INDEX_COLUMNS

SPEED = INDEX_COLUMNS.index("vx_mps")
#: Control points beyond each end of a grid axis, equal to the end node's value: they make the
#: quadratic spline flat (value and slope) from half a grid step beyond the ends.
PADDING = 1
METHOD = "upper_monotone_envelope_quadratic_bspline"


def spec(speed_points: int = 5, index_points: int = 6) -> dict:
    """The export's description of the planner cost: the method and the grid's size.

    5 speeds and 6 magnitudes per lateral index (a_y every 1.2 m/s² on the demo's domain):
    6,480 evaluations of the classifier, 7 x 8^4 = 28,672 control points after padding; the
    planner's slice at its speed has 8^4.
    """
    if speed_points < 2 or index_points < 2:
        raise ValueError(f"the grid needs at least 2 points per axis, got {speed_points} speeds and {index_points} magnitudes")
    return {"method": METHOD, "speed_points": int(speed_points), "index_points": int(index_points)}


def axes(parameters: dict, planner_cost: dict) -> list[np.ndarray]:
    """The grid's nodes per feature, in :data:`INDEX_COLUMNS` order, over the training domain."""
    domain = parameters["domain"]
    out = []
    for j, name in enumerate(INDEX_COLUMNS):
        low, high = (domain["low"][j], domain["high"][j]) if name == "vx_mps" else magnitudes(domain, j)
        points = planner_cost["speed_points"] if name == "vx_mps" else planner_cost["index_points"]
        high = max(high, low + 1e-9)
        out.append(np.linspace(low, high, points))
    return out


def control_points(function, parameters: dict, planner_cost: dict) -> np.ndarray:
    """The envelope at every node (the classifier's cost, cumulative maxima along the lateral axes),
    padded by :data:`PADDING` copies of each end."""
    grid = axes(parameters, planner_cost)
    mesh = np.meshgrid(*grid, indexing="ij")
    costs = cost.evaluate(function, np.column_stack([m.ravel() for m in mesh]))[2].reshape(mesh[0].shape)
    for j, name in enumerate(INDEX_COLUMNS):
        if name != "vx_mps":
            costs = np.maximum.accumulate(costs, axis=j)
    return np.pad(costs, PADDING, mode="edge")


def _basis(casadi, u, n_nodes: int):
    """The uniform quadratic B-spline's basis at grid coordinate ``u`` (node i at u = i): one value
    per control point, from :data:`PADDING` before the first node to as many after the last."""
    u = casadi.fmin(casadi.fmax(u, -0.5), n_nodes - 0.5)  # the spline is flat beyond: the clamp is smooth
    values = []
    for i in range(-PADDING, n_nodes + PADDING):
        a = casadi.fabs(u - i)
        values.append(casadi.fmax(0, 1.5 - a) ** 2 / 2 - 1.5 * casadi.fmax(0, 0.5 - a) ** 2)
    return casadi.vertcat(*values)


def expression(parameters: dict, planner_cost: dict, points: np.ndarray, x):
    """The planner cost of the features ``x`` (a CasADi column, :data:`INDEX_COLUMNS` order) from the
    padded ``points`` (:func:`control_points`)."""
    import casadi

    grid = axes(parameters, planner_cost)
    magnitude = [x[j] if name == "vx_mps" else casadi.fabs(x[j]) for j, name in enumerate(INDEX_COLUMNS)]
    bases = [_basis(casadi, (magnitude[j] - nodes[0]) / (nodes[1] - nodes[0]), len(nodes)) for j, nodes in enumerate(grid)]
    # contract the speed first: a planner's speed is a number, so this folds to constants.
    # Column-major flattening matches CasADi's reshape: each step contracts the leading axis.
    order = [SPEED] + [j for j in range(len(INDEX_COLUMNS)) if j != SPEED]
    tensor = np.transpose(points, order)
    value = casadi.mtimes(bases[order[0]].T, casadi.DM(np.reshape(tensor, (tensor.shape[0], -1), order="F")))
    for j in order[1:]:
        value = casadi.mtimes(bases[j].T, casadi.reshape(value, bases[j].numel(), -1))
    scale = parameters["scale"]
    worst = max(parameters["class_costs"])
    beyond = 0
    for j, name in enumerate(INDEX_COLUMNS):
        if name != "vx_mps":
            t = casadi.fmax(0, magnitude[j] - grid[j][-1]) / scale[j]
            beyond += casadi.if_else(t <= 1, t**2 / 2, t - 0.5)
    return value + worst * beyond


def build(parameters: dict, planner_cost: dict, function=None):
    """The planner cost as a CasADi function ``features (5 x 1) -> cost`` (on MX: the full
    five-dimensional table is large; the planner builds its SX slice with :func:`expression`)."""
    import casadi

    points = control_points(function if function is not None else cost.build(parameters), parameters, planner_cost)
    x = casadi.MX.sym("x", len(INDEX_COLUMNS))
    return casadi.Function("planner_cost", [x], [expression(parameters, planner_cost, points, x)], ["x"], ["cost"]), points
