"""Training speed: cross-validation, the classifiers against scikit-learn, and the CasADi cost per point.

``drivefeel train`` cross-validates the four confidence classifiers and crowns a champion, and the
planner will evaluate the champion's confidence cost many times per plan, so three figures bound
how the models scale. Everything is measured in one run of this script:

1. **Selection.** Wall (and CPU) time of :func:`models.training.cross_validate` followed by
   :func:`models.evaluation.champion`, with the default :class:`models.training.ModelSettings`
   (grouped 5-fold, 10 repeats, 1000 bootstrap resamples), on

   * the demo data set: ``data/raw`` ingested with :func:`pipeline.ingest.ingest` into a temporary
     store, its ``runs.parquet`` read as training reads it (best and median of ``--repeat``);
   * a synthetic set ``--copies`` times larger (default 100, i.e. 6000 runs): each demo driver is
     copied as ``--copies`` new drivers, each copy's runs resampled with replacement from that
     driver's runs (labels kept) and the five indices jittered by ``--jitter`` (3 %) of their
     standard deviation. One repeat is timed first; if the full repeats would take more than
     ``--budget-s`` (120 s) by that estimate, fewer repeats are run, and the output says so.
     Copies of one driver are near-duplicates in different groups, so the grouped folds do not
     hide a driver from itself here: the synthetic set's accuracies mean nothing, only its times;

   and of a full :func:`models.training.train` on the demo set, with MLflow tracking to a
   temporary ``sqlite:///.../mlflow.db`` and the experiment's artifacts under the same temporary
   directory, run twice: cold (the first ``log_model`` of the process imports and sets up much of
   MLflow) and warm, MLflow's warnings and notices on stderr swallowed. Its excess over the
   selection time is what the MLflow logging, the final fits, the exports and the registration
   cost; CPU time is this process's only, so the subprocess in which ``log_model`` infers each
   model's pip requirements shows as wall time without CPU time.

2. **Against scikit-learn.** On the synthetic set, standardised with ``StandardScaler``, the fit
   time and the predict time (all rows) of each classifier (as the default settings make it) and of
   its scikit-learn counterpart, best of ``--repeat``, and the ratio ours / scikit-learn:
   template matching vs ``KNeighborsClassifier(n_neighbors=1)``, the Euclidean centre vs
   ``NearestCentroid``, pooled Mahalanobis vs ``LinearDiscriminantAnalysis`` and minimum-risk Bayes
   vs ``QuadraticDiscriminantAnalysis``. The target is a ratio of 2 or less. Ours builds its
   CasADi function at fit time and computes scores, probabilities and the cost at predict time;
   the counterparts compute a label. ``agree`` is the share of rows both predict alike: the 1-NN and
   nearest-centre pairs are the same rule and must agree, the other two differ by design
   (shrinkage, loss matrix, priors).

3. **The cost per point.** For each classifier fitted on the demo set, the CasADi function of
   :func:`models.cost.build` evaluated at ``--calls`` points (demo-like, from the synthetic set):
   one point per call as a planner would call it, with a ``casadi.DM`` column and with a numpy
   column, and all points at once through ``function.map(n)``; microseconds per point, best of
   ``--repeat``. The target is 20 us per point.

Everything is timed in this process after a warm-up, so that importing pandas, scikit-learn,
CasADi and MLflow and creating the MLflow database are not counted. Every selection must return a
comparison of the four classifiers with finite metrics and a champion; both trainings must crown
the champion of the timed selection and register a new model version with its exports on disk;
the 1-NN and nearest-centre pairs must agree on at least 99 % of the rows; the single-point and
batched costs must agree with each other, lie in [0, 1] and pick the classes ``predict`` picks.
So a broken run cannot report a fast number. The exit code is 0 whatever the figures: a benchmark
reports, it does not fail.

Run from the repository root: ``.venv/bin/python bench/train.py``.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import io
import logging
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import casadi  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from sklearn.discriminant_analysis import (  # noqa: E402
    LinearDiscriminantAnalysis,
    QuadraticDiscriminantAnalysis,
)
from sklearn.neighbors import KNeighborsClassifier, NearestCentroid  # noqa: E402
from sklearn.preprocessing import StandardScaler  # noqa: E402

from bench.timing import timed  # noqa: E402
from models import cost, evaluation, training  # noqa: E402
from pipeline.ingest import ingest  # noqa: E402
from schemas.signals import INDEX_COLUMNS  # noqa: E402

COLUMNS = list(INDEX_COLUMNS)
RATIO_TARGET = 2.0
COST_TARGET_US = 20.0
#: Counterpart, its name, and whether it is the same decision rule (so must predict alike).
COUNTERPARTS = {
    "template_matching": (lambda: KNeighborsClassifier(n_neighbors=1), "KNeighbors(1)", True),
    "euclidean_centre": (NearestCentroid, "NearestCentroid", True),
    "mahalanobis": (LinearDiscriminantAnalysis, "LDA", False),
    "minimum_risk_bayes": (QuadraticDiscriminantAnalysis, "QDA", False),
}
MIN_AGREEMENT = 0.99


def demo_table(store: Path) -> pd.DataFrame:
    """Ingest ``data/raw`` into ``store`` and read its ``runs.parquet`` as training does."""
    result = ingest(ROOT / "data" / "raw", store)
    table, _ = training.read_dataset(store / "runs.parquet")
    runs = sum(o.runs_ingested for o in result.outcomes)
    if runs == 0 or len(table) != runs or table["driver_id"].nunique() < 2:
        raise RuntimeError(f"bad demo data: {runs} runs ingested, {len(table)} labelled, {table['driver_id'].nunique()} drivers")
    return table


def synthetic(table: pd.DataFrame, copies: int, jitter: float, seed: int) -> pd.DataFrame:
    """``copies`` new drivers per driver of ``table``, each with that driver's runs resampled with
    replacement and the indices jittered by ``jitter`` of each index's standard deviation."""
    rng = np.random.default_rng(seed)
    parts = []
    for driver, runs in table.groupby("driver_id", sort=True):
        for copy in range(copies):
            part = runs.iloc[rng.integers(0, len(runs), len(runs))].copy()
            part["driver_id"] = f"{driver}-{copy:03d}"
            parts.append(part)
    big = pd.concat(parts, ignore_index=True)
    spread = table[COLUMNS].std().to_numpy()
    big[COLUMNS] = big[COLUMNS].to_numpy(dtype=float) + rng.normal(0.0, jitter, (len(big), len(COLUMNS))) * spread
    return big


def select(table: pd.DataFrame, settings: training.ModelSettings):
    """What training does before it logs anything: cross-validation, then the champion."""
    fold_sets, _, comparison = training.cross_validate(table, settings)
    name, _ = evaluation.champion(comparison, settings.cv)
    return fold_sets, comparison, name


def check_selection(outcome, table: pd.DataFrame, repeats: int) -> str:
    """Raise unless the selection covered every run in each repeat and compared four classifiers."""
    fold_sets, comparison, name = outcome
    comparison = comparison[comparison["kind"] == "classifier"]  # the baselines, extras and ceilings are rows too
    metrics = comparison[["accuracy", "balanced_accuracy", "macro_f1"]].to_numpy(dtype=float)
    tested = [sum(len(test) for _, test in pairs) for pairs in fold_sets]
    if (
        len(fold_sets) != repeats
        or any(t != len(table) for t in tested)
        or sorted(comparison["classifier"]) != sorted(evaluation.SIMPLICITY)
        or not np.all(np.isfinite(metrics) & (metrics >= 0) & (metrics <= 1))
        or name not in evaluation.SIMPLICITY
    ):
        raise RuntimeError(f"bad selection: {len(fold_sets)} repeats of {repeats}, runs tested {tested} of {len(table)}, classifiers {list(comparison['classifier'])}, champion {name!r}")
    return name


def quiet_mlflow() -> None:
    """MLflow's database set-up notices would bury the tables (its logger is set up on import)."""
    import os

    os.environ.setdefault("MLFLOW_ENABLE_ARTIFACTS_PROGRESS_BAR", "false")
    import mlflow  # noqa: F401

    for logger in ("mlflow", "alembic"):
        logging.getLogger(logger).setLevel(logging.WARNING)


def quiet_train(data_path: Path, settings: training.ModelSettings, uri: str) -> training.TrainResult:
    """:func:`models.training.train` with its stderr swallowed: ``mlflow.pyfunc.log_model`` resets
    the warning filters (each model logged warns about type hints) and the registry prints its
    notices. An exception still propagates."""
    with contextlib.redirect_stderr(io.StringIO()):
        return training.train(data_path, settings, uri)


def mlflow_store(tmp: Path, settings: training.ModelSettings) -> str:
    """A fresh sqlite tracking store under ``tmp`` with the experiment's artifacts there too."""
    import mlflow

    uri = f"sqlite:///{tmp / 'mlflow.db'}"
    mlflow.set_tracking_uri(uri)
    mlflow.create_experiment(settings.experiment, artifact_location=(tmp / "artifacts").as_uri())
    return uri


def check_training(result: training.TrainResult, champion: str, version: int, artifacts: Path) -> None:
    """Raise unless training crowned the selection's champion and registered version ``version``."""
    exports = len(list(artifacts.rglob(training.EXPORT_FILE)))
    if result.champion != champion or result.model_version != str(version) or len(result.table) != 4 or exports < 4 * version:
        raise RuntimeError(f"bad training: champion {result.champion!r} (selection {champion!r}), version {result.model_version} of {version}, {exports} exports on disk")


def best_fit_predict(factory, Z: np.ndarray, y: np.ndarray, repeat: int):
    """Best wall seconds of fit and of predict (all rows) over ``repeat`` rounds, and the predictions."""
    fits, predicts = [], []
    for _ in range(repeat):
        model, seconds, _ = timed(lambda: factory().fit(Z, y))
        fits.append(seconds)
        predicted, seconds, _ = timed(model.predict, Z)
        predicts.append(seconds)
    if len(predicted) != len(y) or not set(np.unique(predicted)) <= set(np.unique(y)):
        raise RuntimeError(f"bad predictions: {len(predicted)} of {len(y)}, labels {sorted(set(np.unique(predicted)))}")
    return min(fits), min(predicts), np.asarray(predicted)


def single_calls(function, points: list) -> list:
    return [function(x) for x in points]


def check_costs(model, points: np.ndarray, single: list, batched) -> None:
    """Raise unless the one-point and batched evaluations agree, the costs lie in [0, 1] and the
    scores pick the classes ``predict`` picks."""
    scores, _, costs = (np.array(out) for out in batched)
    single_costs = np.array([float(out[2]) for out in single])
    chosen = model.classes_[np.argmin(scores, axis=0)]
    costs = costs.ravel()
    if (
        not np.all(np.isfinite(costs) & (costs >= 0) & (costs <= 1))
        or not np.allclose(single_costs, costs[: len(single_costs)], rtol=0, atol=1e-9)
        or not np.array_equal(chosen, model.predict(points))
    ):
        raise RuntimeError("bad cost evaluation: costs outside [0, 1], one-point and batched disagree, or scores disagree with predict")


def met(value: float, target: float) -> str:
    return "met" if value <= target else "NOT met"


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--copies", type=int, default=100, help="new drivers per demo driver in the synthetic set (default 100: 6000 runs)")
    parser.add_argument("--jitter", type=float, default=0.03, help="jitter of the synthetic indices, as a share of each index's standard deviation (default 0.03)")
    parser.add_argument("--budget-s", type=float, default=120.0, help="longest the synthetic set's selection may take; fewer repeats beyond (default 120)")
    parser.add_argument("--calls", type=int, default=2000, help="points of the cost evaluation (default 2000)")
    parser.add_argument("--repeat", type=int, default=3, help="timed rounds of the shorter measurements; the best is reported (default 3)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the synthetic set (default 0)")
    args = parser.parse_args(argv)
    if args.repeat < 1 or args.copies < 1 or args.calls < 1 or args.budget_s <= 0 or not 0 <= args.jitter < 1:
        parser.error("--repeat, --copies and --calls must be at least 1, --budget-s positive and --jitter in [0, 1)")

    settings = training.ModelSettings()
    cv = settings.cv
    quiet_mlflow()
    with tempfile.TemporaryDirectory(prefix="drivefeel-bench-train-") as scratch:
        tmp = Path(scratch)
        demo = demo_table(tmp / "store")
        big = synthetic(demo, args.copies, args.jitter, args.seed)
        n_demo, n_big = len(demo), len(big)
        # Warm-up: a one-repeat selection on the demo set imports and exercises everything timed.
        select(demo, dataclasses.replace(settings, cv=dataclasses.replace(cv, repeats=1)))
        uri = mlflow_store(tmp, settings)

        print(
            f"training benchmark: demo {n_demo} runs of {demo['driver_id'].nunique()} drivers (data/raw); synthetic {n_big} runs of "
            f"{big['driver_id'].nunique()} drivers ({args.copies} copies of each driver, runs resampled, indices jittered by {args.jitter:.0%} of their sd)"
        )

        # 1. Selection and training.
        print(f"\n1. cross-validation + champion, default settings ({cv.scheme} {cv.n_splits}-fold x {cv.repeats} repeats, {cv.bootstrap} bootstrap resamples)")
        print(f"  {'data':<10} {'runs':>6} {'repeats':>7}  {'wall':>17} {'cpu':>8}  champion")
        walls, cpus = [], []
        for _ in range(args.repeat):
            outcome, seconds, cpu = timed(select, demo, settings)
            demo_champion = check_selection(outcome, demo, cv.repeats)
            walls.append(seconds)
            cpus.append(cpu)
        demo_wall = min(walls)
        print(f"  {'demo':<10} {n_demo:>6,} {cv.repeats:>7}  {demo_wall:>6.2f} s ({statistics.median(walls):6.2f} s) {min(cpus):>6.2f} s  {demo_champion}")

        probe_settings = dataclasses.replace(settings, cv=dataclasses.replace(cv, repeats=1))
        outcome, probe_wall, probe_cpu = timed(select, big, probe_settings)
        check_selection(outcome, big, 1)
        estimate = probe_wall * cv.repeats
        repeats = cv.repeats if estimate <= args.budget_s else max(1, int(args.budget_s // probe_wall))
        print(f"  {'synthetic':<10} {n_big:>6,} {1:>7}  {probe_wall:>6.2f} s {'':>10} {probe_cpu:>6.2f} s  (probe: {cv.repeats} repeats estimated at {estimate:.0f} s)")
        big_settings = dataclasses.replace(settings, cv=dataclasses.replace(cv, repeats=repeats))
        outcome, big_wall, big_cpu = timed(select, big, big_settings)
        big_champion = check_selection(outcome, big, repeats)
        print(f"  {'synthetic':<10} {n_big:>6,} {repeats:>7}  {big_wall:>6.2f} s {'':>10} {big_cpu:>6.2f} s  {big_champion}")
        if repeats < cv.repeats:
            print(f"  REDUCED: the synthetic set ran {repeats} repeats, not {cv.repeats} (estimated {estimate:.0f} s > budget {args.budget_s:g} s);")
            print(f"  {cv.repeats} repeats would take about {big_wall / repeats * cv.repeats:.0f} s")
        per_repeat = [demo_wall / cv.repeats, big_wall / repeats]
        print(f"  per repeat: demo {per_repeat[0]:.3f} s, synthetic {per_repeat[1]:.2f} s: {per_repeat[1] / per_repeat[0]:.0f}x for {n_big / n_demo:.0f}x the runs")

        print(f"\n  drivefeel train on the demo set (MLflow {uri.replace(scratch, '<tmp>')}, artifacts under <tmp>/artifacts)")
        print(f"  {'round':<10} {'wall':>8} {'cpu':>8}  {'beyond selection':>16}  champion (version)")
        for version, label in ((1, "cold"), (2, "warm")):
            result, seconds, cpu = timed(quiet_train, tmp / "store" / "runs.parquet", settings, uri)
            check_training(result, demo_champion, version, tmp / "artifacts")
            print(f"  {label:<10} {seconds:>6.2f} s {cpu:>6.2f} s  {seconds - demo_wall:>14.2f} s  {result.champion} ({result.model_version})")
        print("  beyond selection: train wall minus the demo selection's best wall (MLflow logging, final fits, exports, registration)")

        # 2. Against scikit-learn.
        X, y = big[COLUMNS].to_numpy(dtype=float), big["label"].astype(str).to_numpy()
        Z = StandardScaler().fit_transform(X)
        print(f"\n2. fit and predict on the synthetic set ({n_big:,} runs, StandardScaler; predict all rows), best of {args.repeat}; target ours / sklearn <= {RATIO_TARGET:g}")
        print(f"  {'classifier':<18} {'sklearn':<15} {'fit ours':>9} {'sklearn':>9} {'ratio':>8}  {'predict ours':>12} {'sklearn':>9} {'ratio':>8}  {'agree':>6}  target")
        factories = settings.factories()
        for name in evaluation.SIMPLICITY:
            counterpart, label, same_rule = COUNTERPARTS[name]
            fit_ours, predict_ours, ours = best_fit_predict(factories[name], Z, y, args.repeat)
            fit_theirs, predict_theirs, theirs = best_fit_predict(counterpart, Z, y, args.repeat)
            agreement = float(np.mean(ours == theirs))
            if same_rule and agreement < MIN_AGREEMENT:
                raise RuntimeError(f"{name} and {label} are the same rule but agree on {agreement:.1%} of the rows")
            fit_ratio, predict_ratio = fit_ours / fit_theirs, predict_ours / predict_theirs
            verdict = "met" if max(fit_ratio, predict_ratio) <= RATIO_TARGET else "NOT met (" + ", ".join(
                part for part, ratio in (("fit", fit_ratio), ("predict", predict_ratio)) if ratio > RATIO_TARGET
            ) + ")"
            print(
                f"  {name:<18} {label:<15} {fit_ours * 1e3:>6.1f} ms {fit_theirs * 1e3:>6.1f} ms {fit_ratio:>7.1f}x  "
                f"{predict_ours * 1e3:>9.1f} ms {predict_theirs * 1e3:>6.1f} ms {predict_ratio:>7.1f}x  {agreement:>6.1%}  {verdict}"
            )
        print("  agree: share of rows predicted alike (1-NN and nearest centre are the same rule; LDA and QDA differ by design)")

        # 3. The cost per point.
        X_demo, y_demo = demo[COLUMNS].to_numpy(dtype=float), demo["label"].astype(str).to_numpy()
        points = X[: args.calls]
        as_dm = [casadi.DM(p) for p in points]
        as_numpy = [p.reshape(-1, 1) for p in points]
        print(f"\n3. CasADi cost, classifiers fitted on the demo set ({n_demo} runs), {len(points):,} points, best of {args.repeat}; target <= {COST_TARGET_US:g} us per point")
        print(f"  {'classifier':<18} {'one point, DM':>14} {'one point, numpy':>17} {'map(n), per point':>18}  target (DM / numpy / map)")
        for name in evaluation.SIMPLICITY:
            model = factories[name]().fit(X_demo, y_demo)
            function = cost.build(model.parameters())
            batch = function.map(len(points))
            single_calls(function, as_dm[:10])  # warm-up
            timings = {"dm": [], "numpy": [], "map": []}
            for _ in range(args.repeat):
                single, seconds, _ = timed(single_calls, function, as_dm)
                timings["dm"].append(seconds)
                _, seconds, _ = timed(single_calls, function, as_numpy)
                timings["numpy"].append(seconds)
                batched, seconds, _ = timed(batch, points.T)
                timings["map"].append(seconds)
            check_costs(model, points, single, batched)
            us = {mode: min(values) / len(points) * 1e6 for mode, values in timings.items()}
            print(
                f"  {name:<18} {us['dm']:>11.2f} us {us['numpy']:>14.2f} us {us['map']:>15.2f} us  "
                + " / ".join(met(us[mode], COST_TARGET_US) for mode in ("dm", "numpy", "map"))
            )
        print("  one point: f(x) called once per point from Python, x a DM or a (5, 1) numpy column; map(n): f.map(n) on all points at once")


if __name__ == "__main__":
    main()
