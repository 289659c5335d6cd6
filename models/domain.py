"""The training domain of a classifier: where its cost was learnt from data, and how far a point lies outside.

A classifier fitted on 60 runs knows nothing of a point beyond them, and a soft-min or a Gaussian
posterior far from the data says whatever its formula extrapolates (P(normal) tends to 1 far out).
The domain is learnt at ``fit`` and travels in the export's parameters:

- ``low``/``high``: each index's range in the training runs;
- ``precision`` and ``radius``: the pooled (shrunk) precision of the standardised training runs
  and the largest of their Mahalanobis distances from the training mean that :data:`QUANTILE`
  of the runs stay within.

``excess(x)`` (one CasADi expression, for the planner and for numeric use) is 0 inside the domain
and grows with the distance outside it: the largest of each index's overshoot of its range, in
standard deviations of the training runs, and the Mahalanobis distance's overshoot of ``radius``.

A point can lie outside in two ways that mean opposite things to a passenger. ``gentler_excess(x)``
is the excess of ``x`` with each lateral magnitude that lies below the typical training run at
the point's speed raised to it (the typical run: the Gaussian conditional mean of the lateral
indices given the speed, the spine of the Mahalanobis ellipse). It is 0 when the point is outside
only because its manoeuvre is gentler than the training runs in some lateral index, so that the
evaluation counts those points apart from points that are harsher, faster or stranger than
anything the classifier was fitted on. Measured on the demo: planner B's 30 km/h lane change peaks
at a yaw rate of 0.18 rad/s against the gentlest training run's 0.19, so every point of its path
lay outside; and at the start of a 60 km/h run, peaks near 0 at 60 km/h lie beyond the radius
even when raised to the gentlest run's values (those came from 10 km/h runs), hence the typical
run at the point's own speed rather than the smallest values overall.
"""

from __future__ import annotations

import numpy as np

#: The share of training runs the Mahalanobis radius encloses.
QUANTILE = 0.99


def learn(X: np.ndarray, mean: np.ndarray, scale: np.ndarray, pseudo_count: float) -> dict:
    """The domain of the training rows ``X`` (raw indices), standardised by ``mean`` and ``scale``."""
    Z = (X - mean) / scale
    n, p = Z.shape
    centred = Z - Z.mean(axis=0)
    precision = np.linalg.inv((centred.T @ centred + pseudo_count * np.eye(p)) / (n + pseudo_count))
    distances = np.sqrt(np.einsum("ij,jk,ik->i", centred, precision, centred))
    return {
        "low": X.min(axis=0).tolist(),
        "high": X.max(axis=0).tolist(),
        "centre": Z.mean(axis=0).tolist(),
        "precision": precision.tolist(),
        "radius": float(np.quantile(distances, QUANTILE)),
    }


def excess(params: dict, x):
    """How far the raw indices ``x`` (a CasADi column) lie outside the domain of ``params``, 0 inside."""
    import casadi

    DM = casadi.DM
    domain = params["domain"]
    scale = DM(params["scale"])
    below = (DM(domain["low"]) - x) / scale
    above = (x - DM(domain["high"])) / scale
    z = (x - DM(params["mean"])) / scale - DM(domain["centre"])
    mahalanobis = casadi.sqrt(casadi.bilin(DM(domain["precision"]), z, z) + 1e-12)
    return casadi.fmax(0, casadi.mmax(casadi.vertcat(below, above, mahalanobis - domain["radius"])))


def magnitudes(domain: dict, j: int) -> tuple[float, float]:
    """The smallest and the largest magnitude of feature ``j`` over the training runs of ``domain``."""
    low, high = domain["low"][j], domain["high"][j]
    return (min(abs(low), abs(high)) if low * high > 0 else 0.0), max(abs(low), abs(high))


def gentler_excess(params: dict, x, lateral: list[bool]):
    """:func:`excess` of ``x`` with every lateral magnitude (``lateral[j]``) raised to at least the
    typical training run's at the speed of ``x``: 0 where a point out of the domain is merely gentler."""
    import casadi

    domain = params["domain"]
    mean, scale = np.asarray(params["mean"]), np.asarray(params["scale"])
    precision, centre = np.asarray(domain["precision"]), np.asarray(domain["centre"])
    side = np.flatnonzero(lateral)
    given = np.flatnonzero(~np.asarray(lateral))
    # the Gaussian conditional mean of the lateral z given the others: c_L - P_LL^-1 P_LG (z_G - c_G)
    slope = -np.linalg.solve(precision[np.ix_(side, side)], precision[np.ix_(side, given)])
    z_given = (casadi.vertcat(*[x[j] for j in given]) - mean[given]) / scale[given] - centre[given]
    typical = mean[side] + scale[side] * (centre[side] + casadi.mtimes(casadi.DM(slope), z_given))
    raised = [x[j] for j in range(len(lateral))]
    for k, j in enumerate(side):
        raised[j] = casadi.fmax(casadi.fabs(x[j]), typical[k])
    return excess(params, casadi.vertcat(*raised))
