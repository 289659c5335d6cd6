"""Cross-validation, metrics with intervals, McNemar and the champion rule of models.evaluation."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from sklearn.metrics import (
    accuracy_score,
    balanced_accuracy_score,
    confusion_matrix,
    f1_score,
    recall_score,
)

from models import evaluation
from models.classifiers import CLASSIFIERS
from models.evaluation import CrossValidation
from schemas.signals import INDEX_COLUMNS

LABELS = np.array(["good", "normal", "poor"])


def labelled_runs(n_drivers=6, runs_per_driver=9, seed=0):
    """A stand-in for runs.parquet: each driver rates every class equally often, and the five
    indices rise with the label, the same way for every driver."""
    rng = np.random.default_rng(seed)
    n = n_drivers * runs_per_driver
    label = LABELS[np.arange(n) % 3]
    level = np.searchsorted(LABELS, label).astype(float)
    table = pd.DataFrame({"driver_id": [f"d{i // runs_per_driver:02d}" for i in range(n)], "test": "obstacle_avoidance", "label": label})
    centre = np.array([12.0, 2.0, 0.2, 5.0, 0.5])
    step = np.array([0.5, 2.0, 0.1, 5.0, 0.5])
    noise = np.array([2.0, 0.5, 0.04, 1.5, 0.15])
    table[list(INDEX_COLUMNS)] = centre + level[:, None] * step + rng.normal(size=(n, 5)) * noise
    return table


def partition(pairs):
    """The test folds of one repeat as a set of sets, blind to the order of folds and of runs."""
    return frozenset(frozenset(test.tolist()) for _, test in pairs)


def assert_partition(pairs, n):
    tested = np.concatenate([test for _, test in pairs])
    assert sorted(tested.tolist()) == list(range(n))
    for train, test in pairs:
        assert not set(train.tolist()) & set(test.tolist()) and len(train) + len(test) == n


def test_settings_are_validated():
    for field, bad in [("scheme", "kfold"), ("n_splits", 1), ("bootstrap", 0), ("confidence", 1.0), ("significance", 0)]:
        with pytest.raises(ValueError, match=field):
            CrossValidation(**{field: bad})


def test_group_folds_never_put_a_driver_in_training_and_test():
    table = labelled_runs(n_drivers=12, runs_per_driver=6)
    cv = CrossValidation(n_splits=5, repeats=4)
    fold_sets = evaluation.folds(table, cv)
    assert len(fold_sets) == 4 and fold_sets.n_splits == 5 and fold_sets.note == ""
    drivers = table["driver_id"].to_numpy()
    for pairs in fold_sets:
        assert len(pairs) == 5
        assert_partition(pairs, len(table))
        for train, test in pairs:
            assert not set(drivers[train]) & set(drivers[test])


def test_folds_repeat_for_a_seed_and_change_with_another():
    table = labelled_runs(n_drivers=12, runs_per_driver=6)
    for scheme in ("group", "stratified"):
        cv = CrossValidation(scheme=scheme, repeats=3, seed=7)
        first = [partition(p) for p in evaluation.folds(table, cv)]
        assert first == [partition(p) for p in evaluation.folds(table, cv)]
        assert first != [partition(p) for p in evaluation.folds(table, CrossValidation(scheme=scheme, repeats=3, seed=8))]
        assert len(set(first)) > 1  # the repeats are shuffled differently


def test_fewer_drivers_than_splits_uses_one_fold_per_driver_and_says_so():
    table = labelled_runs(n_drivers=3, runs_per_driver=6)
    fold_sets = evaluation.folds(table, CrossValidation(n_splits=5, repeats=2))
    assert fold_sets.n_splits == 3 and "3 drivers" in fold_sets.note
    drivers = table["driver_id"].to_numpy()
    for pairs in fold_sets:
        assert_partition(pairs, len(table))
        assert sorted(len(set(drivers[test])) for _, test in pairs) == [1, 1, 1]
    with pytest.raises(ValueError, match="at least 2 drivers"):
        evaluation.folds(table.assign(driver_id="d00"), CrossValidation())


def test_unlabelled_runs_are_refused():
    table = labelled_runs()
    table.loc[3, "label"] = None
    with pytest.raises(ValueError, match="label"):
        evaluation.folds(table, CrossValidation())


def test_stratified_and_leave_one_out_schemes():
    table = labelled_runs(n_drivers=6, runs_per_driver=10)  # 20 runs of each class
    stratified = evaluation.folds(table, CrossValidation(scheme="stratified", n_splits=5, repeats=2))
    assert len(stratified) == 2
    for pairs in stratified:
        assert_partition(pairs, 60)
        for _, test in pairs:
            assert table["label"].iloc[test].value_counts().to_dict() == {"good": 4, "normal": 4, "poor": 4}
    loo = evaluation.folds(table, CrossValidation(scheme="loo"))
    assert len(loo) == 1 and loo.n_splits == 60 and "1 repeat" in loo.note
    assert_partition(loo[0], 60)
    assert all(len(test) == 1 for _, test in loo[0])


def test_metrics_of_one_repeat_equal_scikit_learn():
    y = np.array(["good"] * 6 + ["normal"] * 3 + ["poor"] * 4)
    predicted = np.array(["good", "good", "good", "normal", "poor", "good", "normal", "good", "normal", "poor", "poor", "normal", "good"])
    scores = evaluation.score_predictions(y, predicted[None, :], CrossValidation(bootstrap=50))
    assert scores.classes == ("good", "normal", "poor")
    assert scores.accuracy.point == accuracy_score(y, predicted)
    assert scores.balanced_accuracy.point == balanced_accuracy_score(y, predicted)
    assert scores.macro_f1.point == f1_score(y, predicted, average="macro")
    assert [scores.recall[c].point for c in LABELS] == recall_score(y, predicted, average=None, labels=LABELS).tolist()
    assert np.array_equal(scores.confusion["matrix"], confusion_matrix(y, predicted, labels=LABELS))


def test_metrics_of_several_repeats_are_the_mean_over_repeats():
    rng = np.random.default_rng(3)
    y = LABELS[rng.integers(0, 3, 40)]
    oof = np.where(rng.random((4, 40)) < 0.6, y, LABELS[rng.integers(0, 3, (4, 40))])
    scores = evaluation.score_predictions(y, oof, CrossValidation(bootstrap=50))
    assert scores.balanced_accuracy.point == pytest.approx(np.mean([balanced_accuracy_score(y, p) for p in oof]), abs=1e-12)
    assert scores.macro_f1.point == pytest.approx(np.mean([f1_score(y, p, average="macro") for p in oof]), abs=1e-12)
    assert np.allclose(scores.confusion["matrix"], np.mean([confusion_matrix(y, p, labels=LABELS) for p in oof], axis=0))
    with pytest.raises(ValueError, match="not in y"):
        evaluation.score_predictions(y, np.where(oof == "poor", "awful", oof), CrossValidation(bootstrap=50))


def test_bootstrap_interval_contains_the_estimate_and_narrows_with_more_runs():
    rng = np.random.default_rng(1)
    y = LABELS[np.arange(60) % 3]
    oof = np.where(rng.random((10, 60)) < 0.7, y, np.roll(y, 1))
    cv = CrossValidation()
    small = evaluation.score_predictions(y, oof, cv)
    large = evaluation.score_predictions(np.tile(y, 100), np.tile(oof, (1, 100)), cv)
    again = evaluation.score_predictions(y, oof, cv)  # the same seed, the same intervals
    assert (again.accuracy, again.recall) == (small.accuracy, small.recall) and np.array_equal(again.confusion["low"], small.confusion["low"])
    for scores in (small, large):
        for estimate in (scores.accuracy, scores.balanced_accuracy, scores.macro_f1, *scores.recall.values()):
            assert estimate.low <= estimate.point <= estimate.high
        assert np.all(scores.confusion["low"] <= scores.confusion["matrix"]) and np.all(scores.confusion["matrix"] <= scores.confusion["high"])
    assert large.accuracy.point == pytest.approx(small.accuracy.point)
    # every repeat sees the same resample: a repeat twice over has the interval of the repeat once
    once, twice = (evaluation.score_predictions(y, predictions, cv) for predictions in (oof[:1], oof[[0, 0]]))
    assert twice.balanced_accuracy == pytest.approx(once.balanced_accuracy) and np.allclose(twice.confusion["low"], once.confusion["low"])
    for metric in ("accuracy", "balanced_accuracy", "macro_f1"):
        small_width = getattr(small, metric).high - getattr(small, metric).low
        large_width = getattr(large, metric).high - getattr(large, metric).low
        assert 0 < large_width < small_width / 5  # ~ 1 / sqrt(100)


def test_modal_prediction_breaks_ties_by_the_earliest_repeat():
    oof = np.array([
        ["good", "poor", "normal", "good"],
        ["poor", "poor", "good", "normal"],
        ["poor", "good", "poor", "normal"],
    ])  # fmt: skip
    # run 0: poor twice; run 1: poor twice; run 2: a three-way tie, the first repeat's; run 3: normal twice
    assert evaluation.modal_prediction(oof).tolist() == ["poor", "poor", "normal", "normal"]
    tie_without_the_first = np.array([["good"], ["poor"], ["normal"], ["normal"], ["poor"]])
    assert evaluation.modal_prediction(tie_without_the_first).tolist() == ["poor"]


def test_mcnemar_is_the_exact_binomial_test_of_the_discordant_runs():
    # 7 runs only a gets right, 2 only b, 11 both, 5 neither
    a = np.array([True] * 7 + [False] * 2 + [True] * 11 + [False] * 5)
    b = np.array([False] * 7 + [True] * 2 + [True] * 11 + [False] * 5)
    by_hand = 2 * sum(math.comb(9, k) for k in range(3)) / 2**9  # two-sided: P(X <= 2) + P(X >= 7), X ~ Bin(9, 1/2)
    result = evaluation.mcnemar(a, b)
    assert result == {"only_a_correct": 7, "only_b_correct": 2, "p_value": pytest.approx(by_hand, rel=1e-12)}
    assert evaluation.mcnemar(b, a)["p_value"] == pytest.approx(by_hand, rel=1e-12)
    assert evaluation.mcnemar(a, a) == {"only_a_correct": 0, "only_b_correct": 0, "p_value": 1.0}


def compared(oof: dict[str, np.ndarray], y: np.ndarray):
    cv = CrossValidation(bootstrap=200)
    results = {name: evaluation.score_predictions(y, predictions, cv) for name, predictions in oof.items()}
    return evaluation.compare(results, oof, y, cv)


def wrong_on(y: np.ndarray, runs) -> np.ndarray:
    """``y`` with the runs at ``runs`` given the next label instead, as one repeat."""
    predicted = y.copy()
    predicted[runs] = np.roll(LABELS, -1)[np.searchsorted(LABELS, y[runs])]
    return predicted[None, :]


def test_champion_is_the_simpler_classifier_when_the_difference_is_within_noise():
    y = LABELS[np.arange(60) % 3]
    mahalanobis_wrong = np.arange(0, 60, 5)  # 12 runs
    oof = {"mahalanobis": wrong_on(y, mahalanobis_wrong), "euclidean_centre": wrong_on(y, np.r_[mahalanobis_wrong, 1, 2, 3])}
    table = compared(oof, y)
    assert table["classifier"].tolist() == ["euclidean_centre", "mahalanobis"]  # simplest first
    p = table.set_index("classifier")["mcnemar_p"]
    assert math.isnan(p["mahalanobis"]) and p["euclidean_centre"] == pytest.approx(0.25)  # 3 discordant runs, all mahalanobis's
    name, reason = evaluation.champion(table, CrossValidation())
    assert name == "euclidean_centre" and table.set_index("classifier")["champion"].to_dict() == {"euclidean_centre": True, "mahalanobis": False}
    assert reason.startswith("euclidean_centre:") and "mahalanobis" in reason and "p=0.25" in reason


def test_champion_is_the_better_classifier_when_the_difference_is_large():
    y = LABELS[np.arange(60) % 3]
    oof = {
        "euclidean_centre": wrong_on(y, np.arange(0, 60, 2)),  # 30 wrong
        "mahalanobis": wrong_on(y, np.arange(0, 60, 3)),  # 20 wrong
        "minimum_risk_bayes": wrong_on(y, np.arange(0, 60, 30)),  # 2 wrong
    }
    table = compared(oof, y)
    name, reason = evaluation.champion(table, CrossValidation())
    assert name == "minimum_risk_bayes" and reason.startswith("minimum_risk_bayes: highest balanced accuracy")
    assert (table.set_index("classifier")["mcnemar_p"].drop("minimum_risk_bayes") < 0.05).all()
    # p against euclidean_centre is 2 / 2**28, against mahalanobis 2 / 2**18: at a level between
    # the two, mahalanobis is not significantly worse and simpler
    assert evaluation.champion(table, CrossValidation(significance=1e-7))[0] == "mahalanobis"


def test_the_candidate_has_the_highest_balanced_accuracy_not_accuracy():
    y = np.array(["good"] * 40 + ["normal"] * 10 + ["poor"] * 10)
    majority = np.array(["good"] * 40 + ["good"] * 9 + ["normal"] + ["good"] * 9 + ["poor"])  # accuracy 0.70, balanced 0.40
    balanced = y.copy()
    balanced[:20] = "normal"  # accuracy 0.67, balanced 0.83
    table = compared({"template_matching": majority[None, :], "minimum_risk_bayes": balanced[None, :]}, y)
    by_name = table.set_index("classifier")
    assert by_name.loc["template_matching", "accuracy"] > by_name.loc["minimum_risk_bayes", "accuracy"]
    assert math.isnan(by_name.loc["minimum_risk_bayes", "mcnemar_p"])
    name, reason = evaluation.champion(table, CrossValidation())
    assert name == "minimum_risk_bayes" and reason.startswith("minimum_risk_bayes: highest balanced accuracy 0.83")


def test_out_of_fold_with_a_real_classifier():
    table = labelled_runs(n_drivers=6, runs_per_driver=9)
    X, y = table[list(INDEX_COLUMNS)].to_numpy(), table["label"].to_numpy()
    fold_sets = evaluation.folds(table, CrossValidation(n_splits=3, repeats=2))
    oof = evaluation.out_of_fold(CLASSIFIERS["euclidean_centre"], X, y, fold_sets)
    assert oof.shape == (2, len(y)) and set(oof.ravel()) <= set(LABELS)
    assert np.mean(oof == y) > 0.6  # the classes are separable for a driver not trained on (chance is 1/3)
    with pytest.raises(ValueError, match="exactly once"):
        evaluation.out_of_fold(CLASSIFIERS["euclidean_centre"], X, y, [fold_sets[0][:2]])


def test_format_table_names_every_classifier_and_marks_the_champion():
    table = labelled_runs(n_drivers=6, runs_per_driver=6)
    X, y = table[list(INDEX_COLUMNS)].to_numpy(), table["label"].to_numpy()
    cv = CrossValidation(n_splits=3, repeats=2, bootstrap=200)
    fold_sets = evaluation.folds(table, cv)
    oof = {name: evaluation.out_of_fold(factory, X, y, fold_sets) for name, factory in CLASSIFIERS.items()}
    comparison = evaluation.compare({name: evaluation.score_predictions(y, o, cv) for name, o in oof.items()}, oof, y, cv)
    text = evaluation.format_table(comparison)
    name, _ = evaluation.champion(comparison, cv)
    rows = {line[2:].split()[0]: line for line in text.splitlines()[1:5]}
    assert sorted(rows) == sorted(CLASSIFIERS)
    assert [n for n, line in rows.items() if line.startswith("*")] == [name]
    accuracy = comparison.set_index("classifier").loc[name, "accuracy"]
    assert f"{100 * accuracy:.1f}" in rows[name]
