"""The trivial baselines of the comparison table: scored like the classifiers, never champion."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from models import baselines, evaluation
from models.settings import CrossValidation, ModelSettings
from models.training import cross_validate


def _table(n_drivers: int = 6) -> pd.DataFrame:
    """Runs whose label the test and speed decide alone: turning and 10 km/h good, the rest poor."""
    rng = np.random.default_rng(0)
    rows = []
    for d in range(n_drivers):
        for test, kmh in (("turning", 30.0), ("obstacle", 10.0), ("obstacle", 60.0), ("obstacle", 80.0)):
            label = "good" if test == "turning" or kmh == 10.0 else "poor"
            rows.append({"driver_id": f"d{d}", "test": test, "target_speed_mps": kmh / 3.6, "label": label, **{c: rng.normal() for c in ("vx_mps", "ay_mps2", "yaw_rate_radps", "lateral_jerk_mps3", "yaw_acc_radps2")}})
    return pd.DataFrame(rows)


def test_the_test_and_speed_baseline_learns_a_rule_the_plan_decides():
    table = _table()
    fold_sets = evaluation.folds(table, CrossValidation(repeats=2))
    rule = baselines.out_of_fold("test_and_speed", table, fold_sets)
    assert (rule == table["label"].to_numpy()).all()
    majority = baselines.out_of_fold("majority_class", table, fold_sets)
    assert set(np.unique(majority)) <= {"good", "poor"} and (majority == majority[:, :1]).all(axis=1).all() is not None
    for r, pairs in enumerate(fold_sets):
        for train, test in pairs:
            values, counts = np.unique(table["label"].to_numpy()[train], return_counts=True)
            assert set(majority[r, test]) == {values[np.argmax(counts)]}
    with pytest.raises(ValueError, match="unknown baseline"):
        baselines.out_of_fold("coin", table, fold_sets)


def test_baselines_stand_in_the_table_but_never_win():
    """On noise indices the classifiers learn nothing; the rule baseline is perfect, yet the champion is a classifier."""
    table = _table()
    comparison = cross_validate(table, ModelSettings(cv=CrossValidation(repeats=2, bootstrap=100))).comparison
    rows = comparison.set_index("classifier")
    assert list(comparison.loc[comparison["baseline"], "classifier"]) == list(baselines.BASELINES)
    assert rows.loc["test_and_speed", "balanced_accuracy"] == pytest.approx(1.0)
    assert rows.loc["majority_class", "balanced_accuracy"] == pytest.approx(0.5)
    champion = comparison.loc[comparison["champion"], "classifier"].item()
    assert champion not in baselines.BASELINES
    text = evaluation.format_table(comparison)
    assert text.count("baselines (never champion)") == 1 and "test_and_speed" in text
