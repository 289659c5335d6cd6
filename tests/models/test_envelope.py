"""The planner's cost (models.envelope): monotone in every lateral peak, conservative, never a reward."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from models import audit, cost, envelope, export
from models.classifiers import CLASSIFIERS
from schemas.signals import INDEX_COLUMNS, LATERAL_INDICES
from tests.support import fixture_champion_document, labelled_indices

SPEED = INDEX_COLUMNS.index("vx_mps")


@pytest.fixture(scope="module")
def champion():
    return export.load(fixture_champion_document())


def _point(draw, parameters: dict) -> np.ndarray:
    """A manoeuvre's features from the speed's training range out to twice each index's largest
    magnitude, either sign (a peak is a magnitude; the cost reads the sign away)."""
    low, high = parameters["domain"]["low"], parameters["domain"]["high"]
    row = [draw(st.floats(low[SPEED], high[SPEED]))]
    row += [draw(st.floats(-2 * max(abs(low[j]), abs(high[j])), 2 * max(abs(low[j]), abs(high[j])))) for j in range(1, len(INDEX_COLUMNS))]
    return np.array(row)


@settings(max_examples=300, deadline=None)
@given(data=st.data())
def test_the_planner_cost_never_falls_as_a_lateral_peak_grows_at_any_speed_or_sign(champion, data):
    # 300 examples x 4 indices x 8 steps: 9,600 pairs of points of the exported function
    x = _point(data.draw, champion.parameters)
    for name in LATERAL_INDICES:
        j = INDEX_COLUMNS.index(name)
        rows = np.repeat(x[None, :], 9, axis=0)
        rows[:, j] = np.sign(x[j] or 1.0) * (abs(x[j]) + np.linspace(0, 2 * champion.parameters["scale"][j], 9))
        costs = champion.planner_costs(rows)
        assert np.all(np.diff(costs) >= -1e-12), (name, rows[:, j], costs)
        assert champion.planner_costs(rows * np.where(np.arange(len(x)) == j, -1, 1))[0] == pytest.approx(costs[0], abs=1e-12)  # even in the sign


def test_the_planner_cost_lies_on_or_above_the_classifier_at_the_grid_and_rises_past_the_worst_class_far_out(champion):
    p, spec = champion.parameters, champion.planner_spec
    grid = envelope.axes(p, spec)
    mesh = np.column_stack([m.ravel() for m in np.meshgrid(*grid, indexing="ij")])
    raw = cost.evaluate(champion.function, mesh)[2]
    envelope_at_nodes = champion.planner_points[(slice(envelope.PADDING, -envelope.PADDING),) * len(INDEX_COLUMNS)].ravel()
    assert np.all(envelope_at_nodes >= raw - 1e-12)  # the envelope never says a manoeuvre feels better than the classifier does
    far = np.array([grid[SPEED][2], *[10 * g[-1] for g in grid[1:]]])
    farther = np.array([grid[SPEED][2], *[20 * g[-1] for g in grid[1:]]])
    assert max(p["class_costs"]) < champion.planner_costs(far)[0] < champion.planner_costs(farther)[0]  # no level to escape to
    below = np.array([grid[SPEED][2], *[0.0 for _ in grid[1:]]])
    gentlest = np.array([grid[SPEED][2], *[g[0] for g in grid[1:]]])
    assert champion.planner_costs(below)[0] <= champion.planner_costs(gentlest)[0] + 1e-12  # gentler than any run: no penalty, and no promise


def test_the_planner_can_build_the_same_cost_on_its_own_symbols_with_the_speed_a_number(champion):
    import casadi

    peaks = casadi.SX.sym("peaks", len(LATERAL_INDICES))
    speed = champion.parameters["domain"]["high"][SPEED] * 0.7
    slice_at_speed = casadi.Function("slice", [peaks], [champion.planner_cost(casadi.vertcat(speed, peaks))])
    rng = np.random.default_rng(1)
    for _ in range(20):
        m = np.abs(rng.normal(0, 2, len(LATERAL_INDICES)))
        assert float(slice_at_speed(m)) == pytest.approx(champion.planner_costs(np.r_[speed, m])[0], abs=1e-12)


@pytest.mark.parametrize("name", sorted(CLASSIFIERS))
def test_every_classifier_s_planner_cost_passes_its_own_audit_and_the_export_records_both(name):
    X, y = labelled_indices()
    doc = export.document(CLASSIFIERS[name]().fit(X, y), name)
    planner = doc["audit"]["planner_monotonicity"]
    assert planner["monotone"] == planner["sweeps"] == 2 * len(audit.SPEEDS_KMH) * len(LATERAL_INDICES)
    assert planner["rewarding"] == 0
    assert all(d["reach"] > 0 for d in planner["details"])
    assert doc["audit"]["monotonicity"]["sweeps"] == planner["sweeps"]
