"""Trivial baselines for the comparison table: what a classifier must beat to be worth planning with.

Each is cross-validated on the same folds as the classifiers and scored the same way, but is never
a candidate for champion (it is not a model of the five indices the planner can use):

``majority_class``
    every held-out run gets the most frequent label of its training folds;
``test_and_speed``
    every held-out run gets the most frequent label, in its training folds, of the runs of the same
    test and target speed (the overall majority where its training folds have no such run). It
    knows only what the test plan says before anyone drives, so a classifier that does not beat it
    has learnt nothing from the indices.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

BASELINES = ("majority_class", "test_and_speed")


def _majority(labels: np.ndarray) -> str:
    values, counts = np.unique(labels, return_counts=True)
    return str(values[np.argmax(counts)])  # ties: the first label in sorted order


def out_of_fold(name: str, table: pd.DataFrame, fold_sets) -> np.ndarray:
    """Baseline ``name``'s held-out predictions ``(repeats, n)`` on ``fold_sets``."""
    y = table["label"].astype(str).to_numpy()
    cells = table["test"].astype(str) + "@" + table["target_speed_mps"].round(3).astype(str)
    predictions = np.empty((len(fold_sets), len(y)), dtype=y.dtype)
    for r, pairs in enumerate(fold_sets):
        for train, test in pairs:
            overall = _majority(y[train])
            if name == "majority_class":
                predictions[r, test] = overall
            elif name == "test_and_speed":
                by_cell = pd.Series(y[train]).groupby(cells.to_numpy()[train]).agg(lambda labels: _majority(labels.to_numpy()))
                predictions[r, test] = cells.iloc[test].map(by_cell).fillna(overall).to_numpy()
            else:
                raise ValueError(f"unknown baseline {name!r}; known: {', '.join(BASELINES)}")
    return predictions
