"""The training domain and the monotonicity audit, as the export carries them."""

from __future__ import annotations

import json

import numpy as np
import pytest

from models import audit, export
from models.classifiers import CLASSIFIERS
from schemas.signals import INDEX_COLUMNS, LATERAL_INDICES


def _data(n: int = 90, seed: int = 0):
    rng = np.random.default_rng(seed)
    X = np.column_stack([rng.uniform(2, 23, n), rng.normal(0, 2, n), rng.normal(0, 0.3, n), rng.normal(0, 5, n), rng.normal(0, 1, n)])
    y = np.where(np.abs(X[:, 1]) > 2, "poor", np.where(np.abs(X[:, 1]) > 1, "normal", "good"))
    return X, y


@pytest.mark.parametrize("name", sorted(CLASSIFIERS))
def test_the_domain_holds_the_training_runs_and_not_what_lies_far_beyond(name):
    X, y = _data()
    model = export.load(export.document(CLASSIFIERS[name]().fit(X, y), name))
    inside = model.in_domain(X)
    assert inside.mean() >= 0.98  # the radius encloses 99 % of the runs; the ranges all of them
    far = X.mean(axis=0) + np.eye(len(INDEX_COLUMNS)) * 5 * X.std(axis=0)
    assert not model.in_domain(far).any()
    excess = model.domain_excess(X.mean(axis=0) + np.outer(np.linspace(0, 8, 9), X.std(axis=0) * np.eye(5)[1]))
    assert excess[0] == 0 and np.all(np.diff(excess[excess > 0]) > 0)  # it grows with the distance out


def test_an_export_without_its_domain_is_refused_naming_the_field():
    X, y = _data()
    doc = export.document(CLASSIFIERS["euclidean_centre"]().fit(X, y), "euclidean_centre")
    del doc["parameters"]["domain"]
    doc["checksum"] = export._checksum(doc["parameters"], doc["planner_cost"])
    with pytest.raises(export.ExportError, match=r"parameters\.domain"):
        export.load(doc)
    old = json.loads(json.dumps(doc)) | {"version": 1}
    with pytest.raises(export.ExportError, match="version"):
        export.load(old)


def test_the_audit_finds_a_cost_that_rewards_motion_and_passes_one_that_does_not():
    X, y = _data()
    fitted = CLASSIFIERS["minimum_risk_bayes"]().fit(X, y)
    doc = export.document(fitted, "minimum_risk_bayes")
    found = doc["audit"]["monotonicity"]
    assert found["sweeps"] == len(audit.SPEEDS_KMH) * len(LATERAL_INDICES) * 2 == len(found["details"])
    assert found == audit.monotonicity(export.load(doc).function, doc["parameters"])  # the document records what the function does
    import casadi

    x = casadi.SX.sym("x", len(INDEX_COLUMNS))
    rising = casadi.Function("f", [x], [casadi.DM.zeros(3), casadi.DM.zeros(3), casadi.sumsqr(x[1:])])
    falling = casadi.Function("f", [x], [casadi.DM.zeros(3), casadi.DM.zeros(3), casadi.exp(-casadi.sumsqr(x[1:]))])
    assert audit.monotonicity(rising, doc["parameters"])["monotone"] == found["sweeps"]
    assert audit.monotonicity(rising, doc["parameters"])["rewarding"] == 0
    assert audit.monotonicity(falling, doc["parameters"])["rewarding"] == found["sweeps"]


def test_a_point_out_of_the_domain_is_gentler_or_out_and_never_both():
    """Gentler than every training run (peaks near 0 at a trained speed) is its own category;
    harsher than every run, or at an untrained speed, is out of the domain."""
    X, y = _data()
    X[:, 1:] = np.abs(X[:, 1:]) + np.array([0.5, 0.05, 1.0, 0.1])  # peaks, as the training rows have them
    model = export.load(export.document(CLASSIFIERS["minimum_risk_bayes"]().fit(X, y), "minimum_risk_bayes"))
    speed = np.median(X[:, 0])
    gentle = np.array([[speed, 0.0, 0.0, 0.0, 0.0], [speed, 0.01, 0.001, 0.02, 0.002]])
    harsh = np.array([[speed, 3 * X[:, 1].max(), 0.1, 1.0, 0.1], [X[:, 0].max() * 1.5, 1.0, 0.1, 1.0, 0.1]])
    assert not model.in_domain(np.vstack([gentle, harsh])).any()
    assert list(model.point_categories(gentle)) == ["gentler_than_domain"] * 2
    assert list(model.point_categories(harsh)) == ["out_of_domain"] * 2
    inside = model.in_domain(X)
    assert np.array_equal(model.point_categories(X)[inside], model.predict(X)[inside])
    assert len(model.point_categories(np.zeros((0, 5)))) == 0
