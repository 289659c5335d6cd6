"""Candidate indices beyond the five in Table 2 (``[models] extra_features``): their own rows,
the paired difference to the same classifier on the five, and never the champion."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import pytest

from models import evaluation
from models.settings import CrossValidation, ModelSettings
from models.training import (
    TrainingError,
    cross_validate,
    extra_row_name,
    with_candidates,
)
from schemas.signals import INDEX_COLUMNS

QUICK = ModelSettings(cv=CrossValidation(repeats=2, bootstrap=200))


def _runs(n_drivers: int = 8, runs_per_driver: int = 9, seed: int = 0) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Runs whose label one candidate decides, while the five indices are noise; and the candidates."""
    rng = np.random.default_rng(seed)
    rows, candidates = [], []
    for d in range(n_drivers):
        for r in range(runs_per_driver):
            value = rng.uniform(0, 3)
            rows.append({"session_id": "s", "run_id": f"r{d}-{r}", "driver_id": f"d{d}", "test": "turning", "target_speed_mps": 8.0, "label": ["good", "normal", "poor"][int(value)], **{c: rng.normal() + 5 for c in INDEX_COLUMNS}})
            candidates.append({"session_id": "s", "run_id": f"r{d}-{r}", "ax_mps2_peak_abs": value, "duration_s": rng.normal()})
    return pd.DataFrame(rows), pd.DataFrame(candidates)


def test_extra_features_are_checked_as_settings():
    assert ModelSettings().extra_features == ()  # the paper's five by default
    with pytest.raises(ValueError, match="extra_features: ay_mps2 already one of the five"):
        ModelSettings(extra_features=("ay_mps2",))
    with pytest.raises(ValueError, match="extra_features: duration_s named twice"):
        ModelSettings(extra_features=("duration_s", "duration_s"))
    with pytest.raises(ValueError, match="extra_features must be names"):
        ModelSettings(extra_features=("",))


def test_candidates_join_the_runs_or_the_training_says_why():
    table, candidates = _runs()
    table.attrs["aggregates"] = "kept"
    joined = with_candidates(table, candidates.iloc[::-1], ("ax_mps2_peak_abs",))  # joined by key, not by position
    assert joined["ax_mps2_peak_abs"].tolist() == candidates["ax_mps2_peak_abs"].tolist()
    assert joined[list(table.columns)].equals(table) and joined.attrs["aggregates"] == "kept"
    assert with_candidates(table, None, ()) is table
    with pytest.raises(TrainingError, match="models.extra_features.*none given"):
        with_candidates(table, None, ("ax_mps2_peak_abs",))
    with pytest.raises(TrainingError, match="steer_rate_radps_peak_abs not among the candidates given"):
        with_candidates(table, candidates, ("steer_rate_radps_peak_abs",))
    gappy = candidates.assign(duration_s=candidates["duration_s"].where(candidates.index > 2))
    with pytest.raises(TrainingError, match="no value for duration_s in 3 of 72 runs"):
        with_candidates(table, gappy, ("duration_s",))


def test_a_candidate_that_carries_the_label_helps_in_its_rows_but_the_champion_stays_five_wide():
    table, candidates = _runs()
    settings = dataclasses.replace(QUICK, extra_features=("ax_mps2_peak_abs",))
    validated = cross_validate(with_candidates(table, candidates, settings.extra_features), settings)
    scores, comparison, others = validated.scores, validated.comparison, validated.other_scores
    extra = comparison[comparison["kind"] == "extra"].set_index("classifier")
    assert list(extra.index) == [extra_row_name(name, settings.extra_features) for name in evaluation.SIMPLICITY]  # simplest first
    row = extra.loc["minimum_risk_bayes + ax_mps2_peak_abs"]
    assert row["reference"] == "minimum_risk_bayes"  # compared with itself on the five
    assert row["balanced_accuracy"] > 0.8 > scores["minimum_risk_bayes"].balanced_accuracy.point
    assert row["delta_balanced_accuracy"] == pytest.approx(row["balanced_accuracy"] - scores["minimum_risk_bayes"].balanced_accuracy.point)
    assert row["delta_balanced_accuracy_low"] > 0
    assert others["extra_minimum_risk_bayes"].balanced_accuracy.point == pytest.approx(row["balanced_accuracy"])
    champion = comparison.loc[comparison["champion"]]
    assert champion["kind"].item() == "classifier" and champion["classifier"].item() in scores
    text = evaluation.format_table(comparison)
    lines = text.splitlines()
    heading = next(i for i, line in enumerate(lines) if "the five indices + candidates" in line)
    assert lines[heading + 1].split()[0:3] == ["euclidean_centre", "+", "ax_mps2_peak_abs"]
    assert extra_row_name("mahalanobis", ("a", "b", "c")) == "mahalanobis + 3 candidates"


def test_extra_features_missing_from_the_table_are_an_error():
    table, _ = _runs()
    with pytest.raises(TrainingError, match="models.extra_features: duration_s not in the training table"):
        cross_validate(table, dataclasses.replace(QUICK, extra_features=("duration_s",)))


def test_the_paired_difference_shares_the_resamples_of_the_scores():
    rng = np.random.default_rng(1)
    y = np.array(["good", "normal", "poor"])[rng.integers(0, 3, 80)]
    a = np.where(rng.random((2, 80)) < 0.7, y, "good")
    b = a.copy()
    b[:, :8] = np.where(y[:8] == "poor", "good", "poor")  # b differs from a on 8 runs only
    cv = CrossValidation(bootstrap=500)
    same = evaluation.difference(y, a, a, cv)
    assert same == (0.0, 0.0, 0.0)
    delta = evaluation.difference(y, a, b, cv)
    point = evaluation.score_predictions(y, a, cv).balanced_accuracy.point - evaluation.score_predictions(y, b, cv).balanced_accuracy.point
    assert delta.point == pytest.approx(point)
    assert delta.low <= delta.point <= delta.high
    # paired: narrower than the two intervals side by side
    alone = evaluation.score_predictions(y, a, cv).balanced_accuracy
    assert delta.high - delta.low < alone.high - alone.low
    with pytest.raises(ValueError, match="metric"):
        evaluation.difference(y, a, b, cv, metric="recall")
