"""Training's guardrails: too few runs per label for the folds is one line, not a traceback; a
label smaller than the folds is said once, not in one scikit-learn warning per repeat; runs of one
test type or one driver are warned of."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from models import evaluation
from models.evaluation import CrossValidation
from models.training import coverage_warnings
from tests.support import mlflow_copy, runs_subset

#: Quick cross-validation for the trainings here: what is checked does not depend on the repeats.
QUICK = ["--set", "models.cv.repeats=2", "--set", "models.cv.bootstrap=100"]


def drivefeel(*args, cwd):
    return subprocess.run([sys.executable, "-m", "drivefeel.cli", *args], capture_output=True, text=True, cwd=cwd)


def labelled(counts: dict[str, int], drivers: int = 6) -> pd.DataFrame:
    labels = [label for label, n in counts.items() for _ in range(n)]
    return pd.DataFrame({"label": labels, "driver_id": [f"d{k % drivers}" for k in range(len(labels))], "test": "turning"})


def one_per_label(frame: pd.DataFrame) -> pd.DataFrame:
    return frame.groupby("label").head(1)


def small_poor(frame: pd.DataFrame) -> pd.DataFrame:
    """41 runs, 4 of them poor: fewer poor runs than the default 5 folds."""
    return pd.concat([frame[frame["label"] == "good"].head(22), frame[frame["label"] == "normal"].head(15), frame[frame["label"] == "poor"].head(4)])


def test_three_runs_are_refused_in_one_line_with_the_counts_and_the_folds(demo_store, tmp_path, mlflow_template):
    data = runs_subset(demo_store.runs, tmp_path / "three.parquet", one_per_label)
    done = drivefeel("train", "--data", str(data), "--tracking-uri", mlflow_copy(mlflow_template, tmp_path / "mlflow"), cwd=tmp_path)
    assert done.returncode == 2
    lines = done.stderr.splitlines()
    assert len(lines) == 1, done.stderr
    assert "3 runs (good 1, normal 1, poor 1)" in lines[0] and "models.cv.scheme = 'group', n_splits = 5" in lines[0]
    assert "Traceback" not in done.stderr and done.stdout == ""


def test_a_label_smaller_than_the_folds_is_one_note_and_no_library_warning(demo_store, tmp_path, mlflow_template):
    data = runs_subset(demo_store.runs, tmp_path / "forty-one.parquet", small_poor)
    done = drivefeel(*QUICK, "train", "--data", str(data), "--tracking-uri", mlflow_copy(mlflow_template, tmp_path / "mlflow"), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "Warning" not in done.stderr + done.stdout and "warnings.warn" not in done.stderr
    notes = [line for line in done.stdout.splitlines() if line.startswith("folds:")]
    assert notes == ["folds: poor has 4 runs, fewer than the 5 folds, so some test folds hold none (good 22, normal 15, poor 4)"]


def test_runs_of_one_test_type_are_warned_of(demo_store, tmp_path, mlflow_template):
    data = runs_subset(demo_store.runs, tmp_path / "turning.parquet", lambda frame: frame[frame["test"] == "turning"])
    done = drivefeel(*QUICK, "train", "--data", str(data), "--tracking-uri", mlflow_copy(mlflow_template, tmp_path / "mlflow"), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    warned = [line for line in done.stderr.splitlines() if line.startswith("warning:")]
    assert warned == ["warning: only turning runs (20): the model has seen no obstacle_avoidance run and rates those from turning alone"]


def test_coverage_warnings_name_a_single_test_type_and_a_single_driver():
    both = labelled({"good": 3, "normal": 3, "poor": 3}, drivers=1)
    found = coverage_warnings(both)
    assert len(found) == 2 and found[0].startswith("only turning runs (9)") and found[1].startswith("only one driver (d0, 9 runs)")
    mixed = pd.concat([both, both.assign(test="obstacle_avoidance", driver_id="d1")])
    assert coverage_warnings(mixed) == ()


@pytest.mark.parametrize(
    ("cv", "counts", "message"),
    [
        (CrossValidation(), {"good": 1, "normal": 5, "poor": 5}, r"11 runs \(good 1, normal 5, poor 5\) are too few for models.cv.scheme = 'group', n_splits = 5: every label needs at least 2 runs, .*\(good has 1\); ingest more runs$"),
        (CrossValidation(scheme="stratified"), {"good": 4, "normal": 3, "poor": 2}, r"9 runs \(good 4, normal 3, poor 2\) are too few for models.cv.scheme = 'stratified', n_splits = 5: some label needs at least 5 runs"),
        (CrossValidation(), {"good": 3, "normal": 2, "poor": 2}, r"7 runs \(good 3, normal 2, poor 2\) are too few for models.cv.scheme = 'group', n_splits = 5: some label needs at least 5 runs; ingest more runs, or set models.cv.n_splits lower"),
        (CrossValidation(scheme="loo"), {"good": 4, "normal": 4, "poor": 1}, r"models.cv.scheme = 'loo': every label needs at least 2 runs"),
    ],
)
def test_folds_refuse_too_few_runs_per_label(cv, counts, message):
    with pytest.raises(evaluation.FoldError, match=message):
        evaluation.folds(labelled(counts), cv)


def test_fewer_drivers_than_folds_is_said_in_the_refusal():
    with pytest.raises(evaluation.FoldError, match=r"n_splits = 5, 3 made: one per driver: some label needs at least 3 runs"):
        evaluation.folds(labelled({"good": 2, "normal": 2, "poor": 2}, drivers=3), CrossValidation())


def test_a_small_label_is_noted_once_and_the_folds_still_hold_every_run(recwarn):
    table = labelled({"good": 12, "normal": 9, "poor": 3})
    fold_sets = evaluation.folds(table, CrossValidation(scheme="stratified", repeats=4))
    assert fold_sets.note == "poor has 3 runs, fewer than the 5 folds, so some test folds hold none (good 12, normal 9, poor 3)"
    assert not [w for w in recwarn if "least populated" in str(w.message)]
    for pairs in fold_sets:
        assert sorted(np.concatenate([test for _, test in pairs]).tolist()) == list(range(len(table)))
