"""Index screening: which run-level indices relate to the ratings, before a model is trained.

The paper chose its five indices by correlation analysis; this repeats it on the store's runs
over a wider set of candidates. Spearman's rank correlation is used because a rating only has to
rise or fall with an index, not linearly. Each correlation is reported per test and over all
runs, with scipy's p-value and a percentile bootstrap interval over the runs, so a candidate that
looks strong on a few runs shows a wide interval.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from foundation.catalog import Store
from schemas.signals import INDEX_COLUMNS
from vehicle.indices import (
    Aggregates,
    DerivativeFilter,
    aggregate,
    derivative,
    run_indices,
)

KEYS = ["session_id", "run_id"]
ALL = "all"
RESULT_COLUMNS = ("scope", "candidate", "n", "rho", "p_value", "ci_low", "ci_high", "rank", "in_model")
MIN_PAIRS = 3


def _peak_to_peak(values: pd.Series) -> float:
    return float(values.max() - values.min())


def _steer_rate_peak_abs(run: pd.DataFrame, derivatives: DerivativeFilter) -> float:
    """Peak steering-wheel rate, differentiated with the same filter as the model's two derivatives."""
    rate = derivative(run["t_s"].to_numpy(), run["steer_rad"].to_numpy(), derivatives)
    return aggregate(pd.Series(rate), "peak_abs")


def _lateral_offset_peak_abs(run: pd.DataFrame, derivatives: DerivativeFilter) -> float:
    """Largest displacement perpendicular to the initial heading: a lane change's offset, whichever
    way the track points."""
    dx = run["x_m"].to_numpy() - run["x_m"].iat[0]
    dy = run["y_m"].to_numpy() - run["y_m"].iat[0]
    psi0_rad = run["psi_rad"].iat[0]
    return aggregate(pd.Series(-dx * np.sin(psi0_rad) + dy * np.cos(psi0_rad)), "peak_abs")


#: Candidates beyond the five: name -> (the signals it needs, its value from one run's samples).
EXTRA_CANDIDATES = {
    "ax_mps2_peak_abs": (("ax_mps2",), lambda run, _: aggregate(run["ax_mps2"], "peak_abs")),
    "steer_rate_radps_peak_abs": (("t_s", "steer_rad"), _steer_rate_peak_abs),
    "ay_mps2_peak_to_peak": (("ay_mps2",), lambda run, _: _peak_to_peak(run["ay_mps2"])),
    "ay_mps2_rms": (("ay_mps2",), lambda run, _: aggregate(run["ay_mps2"], "rms")),
    "yaw_rate_radps_peak_to_peak": (("yaw_rate_radps",), lambda run, _: _peak_to_peak(run["yaw_rate_radps"])),
    "lateral_offset_m_peak_abs": (("x_m", "y_m", "psi_rad"), _lateral_offset_peak_abs),
    "duration_s": (("t_s",), lambda run, _: float(run["t_s"].iat[-1] - run["t_s"].iat[0])),
}
#: Every candidate, the model's five first.
CANDIDATES = (*INDEX_COLUMNS, *EXTRA_CANDIDATES)


def _run_candidates(run: pd.DataFrame, derivatives: DerivativeFilter) -> pd.Series:
    """The extra candidates of one run; NaN where a signal is not logged or not complete for the run
    (a peak over part of a run is not the run's peak)."""
    return pd.Series(
        {
            name: compute(run, derivatives) if all(s in run and run[s].notna().all() for s in signals) else math.nan
            for name, (signals, compute) in EXTRA_CANDIDATES.items()
        },
        dtype=float,
    )


def candidates(samples: pd.DataFrame, derivatives: DerivativeFilter, aggregates: Aggregates) -> pd.DataFrame:
    """Candidate run-level indices, one row per ``(session_id, run_id)`` of ``samples``.

    The five model indices come from :func:`vehicle.indices.run_indices`, so they are the values
    the dataset holds; the others are listed in :data:`EXTRA_CANDIDATES`.
    """
    grouped = samples.groupby(KEYS, observed=True, sort=True)
    extra = grouped.apply(lambda run: _run_candidates(run, derivatives)).reindex(columns=list(EXTRA_CANDIDATES))
    return run_indices(samples, aggregates).set_index(KEYS).join(extra).reset_index()


def _bootstrap_interval(x: np.ndarray, y: np.ndarray, resamples: int, seed: int, confidence: float) -> tuple[float, float]:
    """Percentile interval of Spearman's rho over resamples of the pairs (with replacement).

    Each candidate draws from a fresh generator, so its interval does not depend on which other
    candidates are screened. A resample where one side is constant has no rho and is dropped.
    """
    from scipy.stats import rankdata

    rows = np.random.default_rng(seed).integers(0, len(x), size=(resamples, len(x)))
    rx = rankdata(x[rows], axis=1)
    ry = rankdata(y[rows], axis=1)
    rx -= rx.mean(axis=1, keepdims=True)
    ry -= ry.mean(axis=1, keepdims=True)
    spread = np.sqrt((rx**2).sum(axis=1) * (ry**2).sum(axis=1))
    defined = spread > 0
    rho = (rx * ry).sum(axis=1)[defined] / spread[defined]
    if not len(rho):
        return math.nan, math.nan
    tail = 100 * (1 - confidence) / 2
    low, high = np.percentile(rho, [tail, 100 - tail])
    return float(low), float(high)


def _correlation(x: pd.Series, y: pd.Series, bootstrap: int, seed: int, confidence: float) -> dict:
    """Spearman's rho of one candidate with the target over their complete pairs."""
    from scipy.stats import spearmanr

    pairs = pd.DataFrame({"x": x, "y": y}).dropna()
    n = len(pairs)
    xs, ys = pairs["x"].to_numpy(float), pairs["y"].to_numpy(float)
    if n < MIN_PAIRS or np.ptp(xs) == 0 or np.ptp(ys) == 0:
        return {"n": n, "rho": math.nan, "p_value": math.nan, "ci_low": math.nan, "ci_high": math.nan}
    result = spearmanr(xs, ys)
    low, high = _bootstrap_interval(xs, ys, bootstrap, seed, confidence)
    return {"n": n, "rho": float(result.statistic), "p_value": float(result.pvalue), "ci_low": low, "ci_high": high}


def screen(table: pd.DataFrame, candidate_columns: list[str], target: str = "score", bootstrap: int = 1000, seed: int = 0, confidence: float = 0.95) -> pd.DataFrame:
    """Spearman correlation of each candidate with ``target``, over all runs and per ``test``.

    Returns one row per (scope, candidate) with the columns of :data:`RESULT_COLUMNS`, each scope's
    rows ranked by ``|rho|`` (1 = strongest). A candidate with fewer than three complete pairs, or
    constant within a scope, has NaN ``rho`` and no rank. The same ``seed`` gives the same intervals.
    """
    if not 0 < confidence < 1 or bootstrap < 1:
        raise ValueError(f"confidence must be in (0, 1) and bootstrap >= 1, not {confidence} and {bootstrap}")
    scopes = [(ALL, table)] + [(str(test), rows) for test, rows in sorted(table.groupby("test", observed=True), key=lambda item: str(item[0]))]
    blocks = []
    for scope, rows in scopes:
        block = pd.DataFrame(
            [{"scope": scope, "candidate": c, **_correlation(rows[c], rows[target], bootstrap, seed, confidence)} for c in candidate_columns],
            columns=list(RESULT_COLUMNS[:-2]),
        )
        block["rank"] = block["rho"].abs().rank(ascending=False, method="min").astype("Int64")
        block["in_model"] = block["candidate"].isin(INDEX_COLUMNS)
        blocks.append(block.sort_values("rank", kind="stable", na_position="last"))
    return pd.concat(blocks, ignore_index=True).astype({"n": int})


def store_candidates(store: Path, derivatives: DerivativeFilter, aggregates: Aggregates) -> pd.DataFrame:
    """Every candidate (:data:`CANDIDATES`) of every run in the processed ``store``'s samples, one
    row per ``(session_id, run_id)`` (:func:`candidates` of each session's samples): what
    ``drivefeel screen`` ranks, and what ``drivefeel train`` joins to the runs for
    ``[models] extra_features``."""
    paths = sorted(Store(store).samples_dir.glob("*.parquet"))
    if not paths:
        raise FileNotFoundError(f"{Store(store).samples_dir} holds no samples: run `drivefeel ingest` first")
    return pd.concat([candidates(pd.read_parquet(path), derivatives, aggregates) for path in paths], ignore_index=True).astype({"session_id": str, "run_id": str})


def screen_store(store: Path, derivatives: DerivativeFilter, aggregates: Aggregates, bootstrap: int = 1000, seed: int = 0) -> pd.DataFrame:
    """Screen the candidates of every run in the processed ``store`` against its score."""
    runs_path = Store(store).runs
    if not runs_path.exists():
        raise FileNotFoundError(f"{runs_path} does not exist: run `drivefeel ingest` first to build the labelled runs")
    runs = pd.read_parquet(runs_path, columns=[*KEYS, "test", "score"]).astype({"session_id": str, "run_id": str})
    table = store_candidates(store, derivatives, aggregates).merge(runs, on=KEYS, how="inner", validate="one_to_one")
    return screen(table, list(CANDIDATES), bootstrap=bootstrap, seed=seed)


def _number(value: float, spec: str) -> str:
    return "-" if pd.isna(value) else format(value, spec)


def format_table(result: pd.DataFrame) -> str:
    """One ranked plain-text table per scope; ``*`` marks the model's five indices."""
    width = max(len("candidate"), *(len(c) for c in result["candidate"]))
    header = f"{'rank':>4}    {'candidate':<{width}}  {'n':>5}  {'rho':>6}  {'p-value':>8}  CI"
    lines = []
    for scope, rows in result.groupby("scope", sort=False):
        lines += [f"{scope}:", header]
        for row in rows.itertuples():
            ci = "-" if pd.isna(row.ci_low) else f"[{row.ci_low:+.3f}, {row.ci_high:+.3f}]"
            rank = "-" if pd.isna(row.rank) else str(row.rank)
            lines.append(
                f"{rank:>4}  {'*' if row.in_model else ' '} {row.candidate:<{width}}  {row.n:>5}  {_number(row.rho, '+.3f'):>6}  {_number(row.p_value, '.1e'):>8}  {ci}"
            )
        lines.append("")
    lines.append("* one of the model's five indices")
    return "\n".join(lines)


def as_json(result: pd.DataFrame) -> list[dict]:
    """The result as records for ``--json``: plain Python values, NaN (and no rank) as ``None``."""
    return [{key: None if pd.isna(value) else value for key, value in row.items()} for row in result.to_dict("records")]
