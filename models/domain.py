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
