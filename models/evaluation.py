"""Cross-validated comparison of the confidence classifiers: the paper's Table 2, with intervals.

Every classifier is scored on the same folds, so a difference between two classifiers comes
from the classifiers and not from the split. Folds are grouped by driver by default: a driver's
runs share that driver's tolerance and answer style, and a driver in both the training and the
test folds would let a classifier recognise the driver instead of rating the run. Grouped and
stratified folds are repeated with different shuffles and each metric is averaged over the
repeats, so one lucky split does not decide. Intervals are percentile bootstraps over the runs.

The champion is the simplest classifier that is not significantly worse (exact McNemar test)
than the one of highest balanced accuracy and reliably beats chance, so a difference within
noise does not crown the more complex model, and a small data set does not crown a poor one.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pandas as pd
from scipy.stats import binomtest
from sklearn.model_selection import LeaveOneOut, StratifiedGroupKFold, StratifiedKFold

from models.settings import CrossValidation

#: The classifiers of :data:`models.classifiers.CLASSIFIERS`, fewest fitted parameters first:
#: one mean per class; plus one shared covariance; plus a covariance and a prior per class;
#: every training run kept as a template.
SIMPLICITY = ("euclidean_centre", "mahalanobis", "minimum_risk_bayes", "template_matching")
#: Bootstrap resamples are drawn in blocks of about this many (resample, run) cells, so that
#: 1000 resamples of many thousand runs stay within a few tens of megabytes.
_BLOCK_CELLS = 2**22


class FoldSets(list):
    """Per repeat, the ``(train_idx, test_idx)`` pairs (positions in the table); a list that also
    says how the folds were made.

    Attributes
    ----------
    n_splits : int
        Folds per repeat actually made (the number of runs for leave-one-out).
    note : str
        Why the folds differ from the settings (fewer drivers than folds, leave-one-out run once);
        empty when they do not.
    """

    def __init__(self, repeats: list[list[tuple[np.ndarray, np.ndarray]]], n_splits: int, note: str = ""):
        super().__init__(repeats)
        self.n_splits = n_splits
        self.note = note


class Estimate(NamedTuple):
    """A metric: its value and the bounds of its bootstrap interval."""

    point: float
    low: float
    high: float


@dataclass(frozen=True)
class Scores:
    """One classifier's cross-validated metrics, each the mean over the repeats.

    ``recall`` maps each class to its recall; ``confusion`` holds ``"matrix"`` (mean counts, rows
    true, columns predicted, classes in the order of ``classes``) and its cell-wise ``"low"`` and
    ``"high"`` bounds.
    """

    classes: tuple[str, ...]
    accuracy: Estimate
    balanced_accuracy: Estimate
    macro_f1: Estimate
    recall: dict[str, Estimate]
    confusion: dict[str, np.ndarray]


class FoldError(ValueError):
    """Runs that cannot be split into the folds the settings ask for: one line, with the counts."""


#: Runs a class needs at least: with one, that run is held out whenever it is tested, so no
#: training fold has the class and its recall is 0 by construction, not by the classifier.
MIN_RUNS_PER_CLASS = 2


def _class_counts(labels: np.ndarray) -> str:
    names, counts = np.unique(labels, return_counts=True)
    return ", ".join(f"{name} {count}" for name, count in zip(names, counts))


def _check_classes(labels: np.ndarray, cv: CrossValidation, n_splits: int) -> str:
    """Refuse runs too few per label for the folds (:class:`FoldError`, one line with the counts
    and the fold setting); the note to give when the smallest label has fewer runs than there are
    folds (scikit-learn's warning, said once instead of once per repeat)."""
    names, counts = np.unique(labels, return_counts=True)
    made = "" if cv.scheme == "loo" or n_splits == cv.n_splits else f", {n_splits} made: one per driver"
    setting = f"models.cv.scheme = '{cv.scheme}'" + ("" if cv.scheme == "loo" else f", n_splits = {cv.n_splits}{made}")
    runs = f"{len(labels)} runs ({_class_counts(labels)})"
    if counts.min() < MIN_RUNS_PER_CLASS:
        raise FoldError(
            f"{runs} are too few for {setting}: every label needs at least {MIN_RUNS_PER_CLASS} runs, so that it is in a "
            f"training fold when one is tested ({names[counts.argmin()]} has {counts.min()}); ingest more runs"
        )
    if cv.scheme == "loo":
        return ""
    if counts.max() < n_splits:
        raise FoldError(f"{runs} are too few for {setting}: some label needs at least {n_splits} runs; ingest more runs, or set models.cv.n_splits lower or models.cv.scheme = 'loo'")
    if counts.min() < n_splits:
        return f"{names[counts.argmin()]} has {counts.min()} runs, fewer than the {n_splits} folds, so some test folds hold none ({_class_counts(labels)})"
    return ""


def _split(splitter, *arrays) -> list[tuple[np.ndarray, np.ndarray]]:
    """The splitter's folds, without the warning about a small class that :func:`_check_classes`
    has already turned into the folds' note."""
    import warnings

    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="The least populated class in y has only", category=UserWarning)
        return list(splitter.split(*arrays))


def folds(table: pd.DataFrame, cv: CrossValidation) -> FoldSets:
    """The folds of every repeat for the runs of ``table`` (columns ``label``, and ``driver_id``
    for the grouped scheme). Pass the result to :func:`out_of_fold` for every classifier, so all
    are tested on the same splits. Runs too few per label for the folds raise :class:`FoldError`;
    a label with fewer runs than folds is said in the note."""
    required = ["label", "driver_id"] if cv.scheme == "group" else ["label"]
    missing = [c for c in required if c not in table or table[c].isna().any()]
    if missing:
        raise FoldError(f"the {cv.scheme} scheme needs a value of {' and '.join(missing)} in every row: drop unlabelled runs first")
    labels = table["label"].to_numpy()
    runs = np.zeros((len(table), 1))  # the splitters take X only for its length
    if cv.scheme == "loo":
        _check_classes(labels, cv, len(table))
        note = f"leave-one-out is deterministic: 1 repeat, not {cv.repeats}" if cv.repeats > 1 else ""
        return FoldSets([list(LeaveOneOut().split(runs))], len(table), note)
    if cv.scheme == "stratified":
        small = _check_classes(labels, cv, cv.n_splits)
        splits = [StratifiedKFold(cv.n_splits, shuffle=True, random_state=cv.seed + r) for r in range(cv.repeats)]
        return FoldSets([_split(s, runs, labels) for s in splits], cv.n_splits, small)
    drivers = table["driver_id"].astype(str).to_numpy()
    n_drivers = len(np.unique(drivers))
    if n_drivers < 2:
        raise FoldError(f"grouped folds need at least 2 drivers, not {n_drivers}: use models.cv.scheme = 'stratified' or 'loo'")
    n_splits = min(cv.n_splits, n_drivers)
    small = _check_classes(labels, cv, n_splits)
    notes = [f"only {n_drivers} drivers: {n_splits} folds per repeat, not {cv.n_splits}" if n_splits < cv.n_splits else "", small]
    splits = [StratifiedGroupKFold(n_splits, shuffle=True, random_state=cv.seed + r) for r in range(cv.repeats)]
    return FoldSets([_split(s, runs, labels, drivers) for s in splits], n_splits, "; ".join(n for n in notes if n))


def out_of_fold(estimator_factory: Callable[[], object], X, y, fold_sets: list[list[tuple[np.ndarray, np.ndarray]]]) -> np.ndarray:
    """Each run's predicted label from the fold that held it out, per repeat: shape ``(repeats, n)``.

    ``estimator_factory`` makes a fresh unfitted estimator (a class of
    :data:`models.classifiers.CLASSIFIERS`, or a ``lambda`` with settings); one is fitted per
    fold, so nothing learnt on one fold leaks into another.
    """
    X, y = np.asarray(X, dtype=float), np.asarray(y)
    for r, pairs in enumerate(fold_sets):
        tested = np.bincount(np.concatenate([test for _, test in pairs]), minlength=len(y))
        if len(tested) != len(y) or not np.all(tested == 1):
            raise ValueError(f"repeat {r}: the test folds must hold every one of the {len(y)} runs exactly once")
    predictions = np.empty((len(fold_sets), len(y)), dtype=y.dtype)
    for r, pairs in enumerate(fold_sets):
        for train, test in pairs:
            if len(test):
                predictions[r, test] = estimator_factory().fit(X[train], y[train]).predict(X[test])
    return predictions


def _metrics(confusion: np.ndarray) -> dict[str, np.ndarray]:
    """Metrics of confusion counts ``(..., repeats, K, K)``, each averaged over the repeats.

    A class absent from a bootstrap resample has no recall (NaN) and, like scikit-learn, is left
    out of the balanced accuracy and, when also never predicted, of the macro F1.
    """
    hits = np.diagonal(confusion, axis1=-2, axis2=-1)
    true_counts, predicted_counts = confusion.sum(axis=-1), confusion.sum(axis=-2)
    with np.errstate(divide="ignore", invalid="ignore"):
        recall = hits / true_counts
        f1 = 2 * hits / (true_counts + predicted_counts)
    return {
        "accuracy": (hits.sum(axis=-1) / true_counts.sum(axis=-1)).mean(axis=-1),
        "balanced_accuracy": np.nanmean(recall, axis=-1).mean(axis=-1),
        "macro_f1": np.nanmean(f1, axis=-1).mean(axis=-1),
        "recall": recall.mean(axis=-2),
        "confusion": confusion.mean(axis=-3),
    }


def _bootstrap(y, oof: np.ndarray, cv: CrossValidation) -> tuple[np.ndarray, dict[str, np.ndarray], dict[str, np.ndarray]]:
    """The classes, every metric of :func:`_metrics` on all runs, and the same on each of the
    ``cv.bootstrap`` resamples (stacked along the first axis).

    The resamples depend only on ``cv.seed``, ``cv.bootstrap`` and the number of runs, so two
    predictions of the same runs see the same resamples: their per-resample metrics are paired
    (:func:`difference`).
    """
    y, oof = np.asarray(y), np.atleast_2d(np.asarray(oof))
    if oof.ndim != 2 or oof.shape[1] != len(y):
        raise ValueError(f"oof must have shape (repeats, {len(y)}), not {oof.shape}")
    classes = np.unique(y)
    n_classes, (n_repeats, n_runs) = len(classes), oof.shape
    predicted = np.searchsorted(classes, oof).clip(max=n_classes - 1)
    if np.any(classes[predicted] != oof):
        raise ValueError(f"oof holds labels that are not in y: {sorted(set(oof[classes[predicted] != oof].tolist()))}")
    # One indicator column per (repeat, true class, predicted class): a weighted sum over the
    # runs gives every repeat's confusion counts at once, for any resample's run weights.
    cells = n_classes * n_classes
    column = np.arange(n_repeats)[:, None] * cells + np.searchsorted(classes, y) * n_classes + predicted
    indicator = np.zeros((n_runs, n_repeats * cells))
    indicator[np.arange(n_runs), column] = 1.0

    def metrics(weights: np.ndarray) -> dict[str, np.ndarray]:
        return _metrics((weights @ indicator).reshape(len(weights), n_repeats, n_classes, n_classes))

    point = {name: value[0] for name, value in metrics(np.ones((1, n_runs))).items()}
    rng = np.random.default_rng(cv.seed)
    block = max(1, _BLOCK_CELLS // n_runs)
    resampled = []
    for start in range(0, cv.bootstrap, block):
        size = min(block, cv.bootstrap - start)
        draws = rng.integers(0, n_runs, size=(size, n_runs)) + n_runs * np.arange(size)[:, None]
        resampled.append(metrics(np.bincount(draws.ravel(), minlength=size * n_runs).reshape(size, n_runs).astype(float)))
    return classes, point, {name: np.concatenate([r[name] for r in resampled]) for name in point}


def score_predictions(y, oof: np.ndarray, cv: CrossValidation) -> Scores:
    """Accuracy, balanced accuracy, macro F1, recall per class and the confusion matrix of the
    out-of-fold predictions ``oof`` ``(repeats, n)`` against the labels ``y``.

    Each is the mean over the repeats of the metric of that repeat's predictions. Its interval
    resamples the runs with replacement (``cv.bootstrap`` times, from ``cv.seed``), applies the
    same resample to every repeat, and takes the percentiles of the per-resample means. The
    classes are the sorted labels of ``y``.
    """
    classes, point, resampled = _bootstrap(y, oof, cv)
    tail = 100 * (1 - cv.confidence) / 2
    low, high = ({name: np.nanpercentile(values, q, axis=0) for name, values in resampled.items()} for q in (tail, 100 - tail))

    def estimate(name: str, *at: int) -> Estimate:
        return Estimate(float(point[name][at]), float(low[name][at]), float(high[name][at]))

    labels = tuple(str(c) for c in classes)
    return Scores(
        classes=labels,
        accuracy=estimate("accuracy"),
        balanced_accuracy=estimate("balanced_accuracy"),
        macro_f1=estimate("macro_f1"),
        recall={c: estimate("recall", k) for k, c in enumerate(labels)},
        confusion={"matrix": point["confusion"], "low": low["confusion"], "high": high["confusion"]},
    )


def _paired(delta: np.ndarray, point: float, cv: CrossValidation) -> Estimate:
    tail = 100 * (1 - cv.confidence) / 2
    low, high = np.nanpercentile(delta, [tail, 100 - tail])
    return Estimate(float(point), float(low), float(high))


def difference(y, oof_a: np.ndarray, oof_b: np.ndarray, cv: CrossValidation, metric: str = "balanced_accuracy") -> Estimate:
    """``metric`` of ``oof_a`` minus that of ``oof_b`` (both ``(repeats, n)`` of the same runs),
    with the percentile interval of the difference over the same resamples of the runs as
    :func:`score_predictions` draws: a paired interval, far narrower than the two intervals
    side by side when the two predict most runs alike. An interval above 0 says ``a`` is better
    on these runs."""
    if metric not in ("accuracy", "balanced_accuracy", "macro_f1"):
        raise ValueError(f"metric must be accuracy, balanced_accuracy or macro_f1, not {metric!r}")
    _, point_a, resampled_a = _bootstrap(y, oof_a, cv)
    _, point_b, resampled_b = _bootstrap(y, oof_b, cv)
    return _paired(resampled_a[metric] - resampled_b[metric], point_a[metric] - point_b[metric], cv)


def modal_prediction(oof: np.ndarray) -> np.ndarray:
    """Each run's most frequent prediction over the repeats ``(repeats, n)``: one prediction per run
    for a paired test. A tie goes to the tied label predicted in the earliest repeat (the first
    repeat's, when it is one of them)."""
    oof = np.atleast_2d(np.asarray(oof))
    runs = np.arange(oof.shape[1])
    labels, codes = np.unique(oof, return_inverse=True)
    codes = codes.reshape(oof.shape)
    counts = np.stack([(codes == k).sum(axis=0) for k in range(len(labels))], axis=1)
    tied = counts == counts.max(axis=1, keepdims=True)
    first_tied_repeat = np.argmax(tied[runs, codes], axis=0)
    return oof[first_tied_repeat, runs]


def mcnemar(correct_a: np.ndarray, correct_b: np.ndarray) -> dict:
    """Exact McNemar test of two classifiers on the same runs, from whether each got each run right.

    Only the discordant runs carry information: under the null each is as likely to be one
    classifier's as the other's, so their split is tested against Binomial(b + c, 1/2), two-sided.
    Returns ``{"only_a_correct": b, "only_b_correct": c, "p_value": p}``; p is 1 without discordant runs.
    """
    a, b = np.asarray(correct_a, dtype=bool), np.asarray(correct_b, dtype=bool)
    if a.shape != b.shape:
        raise ValueError(f"correct_a and correct_b must be over the same runs, not shapes {a.shape} and {b.shape}")
    only_a, only_b = int(np.sum(a & ~b)), int(np.sum(~a & b))
    p = binomtest(only_a, only_a + only_b, 0.5).pvalue if only_a + only_b else 1.0
    return {"only_a_correct": only_a, "only_b_correct": only_b, "p_value": float(p)}


def _simplicity_order(names, simplicity: tuple[str, ...]) -> list[str]:
    unknown = sorted(set(names) - set(simplicity))
    if unknown:
        raise ValueError(f"no simplicity rank for {', '.join(unknown)}: give simplicity, the classifiers simplest first")
    return sorted(names, key=simplicity.index)


def _best(table: pd.DataFrame) -> str:
    """The classifier of highest balanced accuracy; of tied ones the simplest (the table's first)."""
    return str(table.loc[table["balanced_accuracy"].idxmax(), "classifier"])


def _row(name: str, scores: Scores) -> dict:
    row = {"classifier": name}
    for metric in ("accuracy", "balanced_accuracy", "macro_f1"):
        row[metric], row[f"{metric}_low"], row[f"{metric}_high"] = getattr(scores, metric)
    return row | {f"recall_{c}": estimate.point for c, estimate in scores.recall.items()}


#: The kinds of row of a :func:`compare` table, in table order: the four classifiers of the five
#: indices (the champion's candidates); the same classifiers given candidate indices beyond the
#: five; the trivial baselines; the ceiling from a simulation's truth.
KINDS = ("classifier", "extra", "baseline", "ceiling")
#: What each kind's section of :func:`format_table` says; the classifiers' rows have no heading.
SECTIONS = {
    "extra": "the five indices + candidates of `drivefeel screen` (never champion: the planner feeds the five):",
    "baseline": "baselines (never champion):",
    "ceiling": "simulator truth (simulation only; never champion: the planner cannot know it):",
}


class Row(NamedTuple):
    """A row beyond the four classifiers: its scores, its out-of-fold predictions ``(repeats, n)``
    and the classifier of the five its difference is taken against (``None``: the best one)."""

    scores: Scores
    oof: np.ndarray
    reference: str | None = None


def compare(
    results: dict[str, Scores],
    oof: dict[str, np.ndarray],
    y,
    cv: CrossValidation,
    simplicity: tuple[str, ...] = SIMPLICITY,
    baselines: dict[str, tuple[Scores, np.ndarray]] | None = None,
    extras: dict[str, Row] | None = None,
    ceilings: dict[str, Row] | None = None,
) -> pd.DataFrame:
    """The comparison table (the paper's Table 2): one row per classifier, simplest first, then
    one per classifier with extra indices, per baseline (:mod:`models.baselines`: scores and
    out-of-fold predictions) and per ceiling (:mod:`models.ceiling`), all on the same runs.

    Columns: ``classifier`` (the row's name); ``kind`` (one of :data:`KINDS`); ``accuracy``,
    ``balanced_accuracy``, ``macro_f1``, each with ``_low`` and ``_high``; ``recall_<class>`` per
    class; ``mcnemar_p``, the exact McNemar test of the classifier of highest balanced accuracy
    against this row on the per-run modal predictions (NaN on its own row); ``reference`` and
    ``delta_balanced_accuracy`` (with ``_low``, ``_high``), the row's balanced accuracy minus the
    reference's with a paired bootstrap interval (:func:`difference`): the reference is the
    classifier an extra row extends and, for every other row, the best classifier (NaN on its
    own row); ``baseline``, True on a baseline's row; ``champion``, True on the row
    :func:`champion` picks (always a classifier of the five).
    """
    if set(results) != set(oof):
        raise ValueError(f"results and oof must name the same classifiers, not {sorted(results)} and {sorted(oof)}")
    y = np.asarray(y)
    others = {"extra": extras or {}, "baseline": {name: Row(*row) for name, row in (baselines or {}).items()}, "ceiling": ceilings or {}}
    names = [name for rows in others.values() for name in rows]
    clashes = sorted({n for n in names if names.count(n) > 1 or n in results})
    if clashes:
        raise ValueError(f"row names must be unique, not {', '.join(clashes)} twice")
    for kind, rows in others.items():
        unknown = sorted({row.reference for row in rows.values() if row.reference is not None} - set(results))
        if unknown:
            raise ValueError(f"{kind} rows refer to {', '.join(unknown)}, not a classifier of the table")
    table = pd.DataFrame([_row(name, results[name]) for name in _simplicity_order(results, simplicity)]).assign(kind="classifier")
    best = _best(table)
    blocks = [table] + [pd.DataFrame([_row(name, row.scores) for name, row in rows.items()]).assign(kind=kind) for kind, rows in others.items() if rows]
    table = pd.concat(blocks, ignore_index=True)
    predictions = oof | {name: row.oof for rows in others.values() for name, row in rows.items()}
    reference = {name: row.reference or best for rows in others.values() for name, row in rows.items()} | {name: best for name in results}
    correct = {name: modal_prediction(predictions[name]) == y for name in table["classifier"]}
    table["mcnemar_p"] = [math.nan if name == best else mcnemar(correct[best], correct[name])["p_value"] for name in table["classifier"]]
    table["reference"] = [None if name == best else reference[name] for name in table["classifier"]]
    balanced = {}  # each row's balanced accuracy on all runs and on every resample, computed once

    def resampled(name: str) -> tuple[float, np.ndarray]:
        if name not in balanced:
            _, point, samples = _bootstrap(y, predictions[name], cv)
            balanced[name] = (point["balanced_accuracy"], samples["balanced_accuracy"])
        return balanced[name]

    def delta(name: str) -> Estimate:
        (point, samples), (reference_point, reference_samples) = resampled(name), resampled(reference[name])
        return _paired(samples - reference_samples, point - reference_point, cv)

    deltas = [Estimate(math.nan, math.nan, math.nan) if name == best else delta(name) for name in table["classifier"]]
    table["delta_balanced_accuracy"], table["delta_balanced_accuracy_low"], table["delta_balanced_accuracy_high"] = (list(v) for v in zip(*deltas))
    table["baseline"] = table["kind"] == "baseline"
    name, _ = champion(table, cv, simplicity)
    table["champion"] = table["classifier"] == name
    return table


def _candidates(table: pd.DataFrame) -> pd.DataFrame:
    """The rows that may be champion: the classifiers of the five (every row of a table without ``kind``
    but its baselines)."""
    if "kind" in table:
        return table[table["kind"] == "classifier"]
    return table[~table["baseline"].astype(bool)] if "baseline" in table else table


def champion(table: pd.DataFrame, cv: CrossValidation, simplicity: tuple[str, ...] = SIMPLICITY) -> tuple[str, str]:
    """The champion of a :func:`compare` table and a one-line reason.

    The candidate has the highest balanced accuracy (the labels are imbalanced; accuracy would
    favour a classifier that calls most runs the majority class). A simpler classifier whose
    McNemar p-value against it is at least ``cv.significance`` is not significantly worse and is
    preferred, the simplest such one winning, provided it reliably beats chance: the lower end of
    its balanced-accuracy interval above 1 / (number of classes). Without that guard a small data
    set, where McNemar has little power, would crown the simplest classifier however poor.
    """
    table = _candidates(table)
    table = table.set_index("classifier").loc[_simplicity_order(table["classifier"], simplicity)].reset_index()
    best = _best(table)
    best_balanced = table.loc[table["classifier"] == best, "balanced_accuracy"].item()
    simpler = table[table["classifier"].map(simplicity.index) < simplicity.index(best)]
    chance = 1.0 / sum(c.startswith("recall_") for c in table.columns)
    within_noise = simpler[(simpler["mcnemar_p"] >= cv.significance) & (simpler["balanced_accuracy_low"] > chance)]
    if len(within_noise):
        winner = within_noise.iloc[0]
        return str(winner["classifier"]), (
            f"{winner['classifier']}: balanced accuracy {winner['balanced_accuracy']:.2f}, not significantly worse than "
            f"{best} (highest, {best_balanced:.2f}; McNemar p={winner['mcnemar_p']:.2g}) and simpler"
        )
    if not len(simpler):
        return best, f"{best}: highest balanced accuracy {best_balanced:.2f}, and no classifier compared is simpler"
    worse = ", ".join(f"{row.classifier} p={row.mcnemar_p:.2g}, lower bound {row.balanced_accuracy_low:.2f}" for row in simpler.itertuples())
    return best, (
        f"{best}: highest balanced accuracy {best_balanced:.2f}; every simpler classifier is significantly worse by McNemar "
        f"or not reliably above chance {chance:.2f} ({worse})"
    )


def _percent(point: float, low: float, high: float) -> str:
    return f"{100 * point:5.1f} [{100 * low:5.1f}, {100 * high:5.1f}]"


def _signed(point: float, low: float, high: float) -> str:
    if pd.isna(point):
        return "-"
    return f"{100 * point:+5.1f} [{100 * low:+5.1f}, {100 * high:+5.1f}]"


def format_table(table: pd.DataFrame) -> str:
    """The :func:`compare` table as plain text in the layout of the paper's Table 2, percentages
    with their intervals, ``*`` marking the champion; the rows beyond the four classifiers under
    a heading per kind (:data:`SECTIONS`)."""
    recall_columns = [c for c in table.columns if c.startswith("recall_")]
    width = max(len("classifier"), *(len(n) for n in table["classifier"]))
    interval_width = len(_percent(0, 0, 0))
    headers = [f"{h:<{interval_width}}" for h in ("accuracy %", "balanced acc. %", "macro F1 %")]
    recall_headers = [f"recall {c.removeprefix('recall_')} %" for c in recall_columns]
    has_delta = "delta_balanced_accuracy" in table
    delta_header = f"{'Δ bal. acc. pp':<{len(_signed(0, 0, 0))}}  vs"
    lines = ["  ".join([f"  {'classifier':<{width}}", *headers, *recall_headers, "McNemar p", *([delta_header] if has_delta else [])])]
    kinds = table["kind"] if "kind" in table else table.get("baseline", pd.Series(False, index=table.index)).map({True: "baseline", False: "classifier"})
    shown = set()
    for kind, row in zip(kinds, table.to_dict("records")):
        if kind in SECTIONS and kind not in shown:
            lines.append(f"  {SECTIONS[kind]}")
            shown.add(kind)
        cells = [_percent(row[m], row[f"{m}_low"], row[f"{m}_high"]) for m in ("accuracy", "balanced_accuracy", "macro_f1")]
        cells += [f"{100 * row[c]:>{len(h)}.1f}" for c, h in zip(recall_columns, recall_headers)]
        cells.append(f"{'-' if pd.isna(row['mcnemar_p']) else format(row['mcnemar_p'], '.3f'):>9}")
        if has_delta:
            delta = _signed(row["delta_balanced_accuracy"], row["delta_balanced_accuracy_low"], row["delta_balanced_accuracy_high"])
            reference = "" if pd.isna(row["reference"]) else row["reference"]
            cells.append(f"{delta:<{len(_signed(0, 0, 0))}}  {reference}".rstrip())
        lines.append("  ".join([f"{'*' if row['champion'] else ' '} {row['classifier']:<{width}}", *cells]))
    best = _best(_candidates(table))
    lines += [
        "",
        "Means over the repeats of out-of-fold predictions; [low, high]: percentile bootstrap interval over the runs.",
        f"McNemar p: exact test of {best} (highest balanced accuracy) against each row, on per-run modal predictions.",
    ]
    if has_delta:
        lines.append("Δ bal. acc.: the row's balanced accuracy minus that of the classifier after 'vs' (the one an extra row extends, else the best), percentage points, paired bootstrap interval.")
    lines.append(f"* champion: the simplest classifier of the five indices not significantly worse than {best} and reliably above chance (see the reason).")
    return "\n".join(lines)


def format_confusion(scores: Scores) -> str:
    """The confusion matrix (rows: true class, columns: predicted), mean counts with intervals."""
    classes = list(scores.classes)
    width = max(len(c) for c in classes) + 2
    cell = 20
    corner = "true / predicted"
    lines = [f"{corner:<{width + 8}}" + "".join(f"{c:>{cell}}" for c in classes)]
    matrix, low, high = (np.asarray(scores.confusion[k]) for k in ("matrix", "low", "high"))
    for i, name in enumerate(classes):
        cells = "".join(f"{f'{matrix[i, j]:.1f} [{low[i, j]:.0f}, {high[i, j]:.0f}]':>{cell}}" for j in range(len(classes)))
        lines.append(f"{name:<{width + 8}}{cells}")
    return "\n".join(lines)

