"""The monotonicity audit: does a classifier's cost ever reward a harder manoeuvre?

A planner that minimises the confidence cost steers wherever the cost falls. If the cost falls as
a lateral index grows (a_y, yaw rate, lateral jerk, yaw acceleration), the planner is paid to move
the car harder: the demo's champion cost 0.278 driving straight at 60 km/h and 0.081 at
a_y = -4 m/s². The audit sweeps each lateral index from 0 outwards, in both signs, at each of
:data:`SPEEDS_KMH`, with the other indices at 0 (straight driving at that speed), out to the
training domain's largest magnitude of that index, and reports which sweeps are non-decreasing in
the magnitude and which fall below straight driving. Evaluated through the exported CasADi
function itself (:mod:`models.cost`), so it audits what the planner gets.
"""

from __future__ import annotations

import numpy as np

from models import cost, envelope
from models.domain import magnitudes
from schemas.signals import INDEX_COLUMNS, LATERAL_INDICES
from schemas.units import KMH

SPEEDS_KMH = (30.0, 60.0, 80.0)
POINTS = 101
#: A fall smaller than this is numerical noise, not a reward.
TOLERANCE = 1e-9


def monotonicity(function, parameters: dict, cost_of=None, reach_factor: float = 1.0) -> dict:
    """The audit of the cost of ``function`` (``models.cost.build(parameters)``): one entry per
    sweep, and the counts ``sweeps``, ``monotone`` (non-decreasing in the magnitude) and
    ``rewarding`` (somewhere below straight driving at that speed). ``cost_of(X)`` gives the
    costs at rows ``X`` (default: the classifier's cost); each sweep reaches ``reach_factor``
    times the domain's largest magnitude."""
    domain = parameters["domain"]
    cost_of = cost_of or (lambda X: cost.evaluate(function, X)[2])
    details = []
    for speed_kmh in SPEEDS_KMH:
        for index in LATERAL_INDICES:
            column = INDEX_COLUMNS.index(index)
            reach = reach_factor * magnitudes(domain, column)[1]
            for sign in (1.0, -1.0):
                X = np.zeros((POINTS, len(INDEX_COLUMNS)))
                X[:, INDEX_COLUMNS.index("vx_mps")] = speed_kmh * KMH
                X[:, column] = sign * np.linspace(0.0, reach, POINTS)
                costs = cost_of(X)
                details.append(
                    {
                        "speed_kmh": speed_kmh,
                        "index": index,
                        "sign": int(sign),
                        "reach": reach,
                        "straight_cost": float(costs[0]),
                        "min_cost": float(costs.min()),
                        "monotone": bool(np.all(np.diff(costs) >= -TOLERANCE)),
                        "rewarding": bool(costs.min() < costs[0] - TOLERANCE),
                    }
                )
    return {"sweeps": len(details), "monotone": sum(d["monotone"] for d in details), "rewarding": sum(d["rewarding"] for d in details), "details": details}


#: The planner cost's sweeps go this far beyond the domain, where its conservative part acts.
PLANNER_REACH = 1.5


def both(parameters: dict, planner_cost: dict) -> dict:
    """The audits of the classifier's own cost (``monotonicity``) and of the planner's cost built
    from it (``planner_monotonicity``, out to :data:`PLANNER_REACH` times the domain)."""
    function = cost.build(parameters)
    planner, _ = envelope.build(parameters, planner_cost, function)

    def planner_costs(X):
        return np.array(planner.map(len(X))(X.T)).ravel()

    return {"monotonicity": monotonicity(function, parameters), "planner_monotonicity": monotonicity(function, parameters, planner_costs, PLANNER_REACH)}
