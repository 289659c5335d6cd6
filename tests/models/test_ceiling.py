"""The ceiling rows of Table 2 from a simulation's truth: found only for simulated stores, read
from simulation.json as the simulator wrote it, cross-validated on the same folds, never champion."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pandas as pd
import pytest

from models import ceiling, evaluation
from models.settings import CrossValidation, ModelSettings
from models.training import cross_validate
from schemas.signals import INDEX_COLUMNS
from tests.support import DEMO_RAW

QUICK = ModelSettings(cv=CrossValidation(repeats=2, bootstrap=200))


@pytest.fixture(scope="module")
def demo_truth(demo_store):
    return ceiling.locate(demo_store.path, DEMO_RAW)


def test_the_demo_stores_truth_covers_every_run_with_the_simulators_numbers(demo_store, demo_truth):
    runs = pd.read_parquet(demo_store.runs)
    assert demo_truth and demo_truth.note == ""
    assert sorted(demo_truth.sources) == sorted(runs["session_id"].unique())
    matrices, note = ceiling.features(runs, demo_truth)
    assert note == "" and set(matrices) == set(ceiling.CEILINGS)
    assert matrices["true_strains"].shape == (len(runs), len(ceiling.STRAINS))
    assert matrices["per_driver_tolerance"].shape == (len(runs), len(INDEX_COLUMNS))
    # one run by hand, from the file the simulator wrote
    row = runs.iloc[-1]
    document = json.loads((DEMO_RAW / row["session_id"] / "simulation.json").read_text())
    strains = document["runs"][row["run_id"]]["strains"]
    assert matrices["true_strains"][-1] == pytest.approx([strains[s] for s in ceiling.STRAINS])
    driver = next(d for d in document["drivers"] if d["driver_id"] == row["driver_id"])
    expected = [row[c] / driver[ceiling.TOLERANCES[c]] if c in ceiling.TOLERANCES else row[c] for c in INDEX_COLUMNS]
    assert matrices["per_driver_tolerance"][-1] == pytest.approx(expected)
    assert matrices["per_driver_tolerance"][-1][INDEX_COLUMNS.index("vx_mps")] == pytest.approx(row["vx_mps"])  # speed has no tolerance


def test_no_truth_without_the_ingested_simulation_files(demo_store, tmp_path):
    missing = ceiling.locate(demo_store.path, tmp_path)
    assert not missing and "--raw" in missing.note and "not found" in missing.note
    # a simulation.json that is not the one ingested is refused, not silently used
    raw = tmp_path / "raw"
    shutil.copytree(DEMO_RAW, raw)
    path = raw / "sim2026-turning" / "simulation.json"
    document = json.loads(path.read_text())
    first = next(iter(document["runs"].values()))
    first["strains"]["lateral_acceleration"] += 1.0
    path.write_text(json.dumps(document))
    changed = ceiling.locate(demo_store.path, raw)
    assert not changed and "differs from the one ingested" in changed.note
    assert not ceiling.locate(tmp_path / "nowhere", DEMO_RAW) and "manifest.json not found" in ceiling.locate(tmp_path / "nowhere", DEMO_RAW).note


def _store_with(store, sessions: dict[str, dict]):
    """A store whose manifest lists these sessions' inputs (name -> content hash)."""
    store.mkdir()
    (store / "manifest.json").write_text(json.dumps({"sessions": {s: {"inputs": inputs} for s, inputs in sessions.items()}}))
    return store


def test_measured_sessions_give_no_ceiling_and_say_so(tmp_path):
    measured = _store_with(tmp_path / "measured", {"track-day-1": {"session.toml": "aa", "questionnaire.csv": "bb"}})
    truth = ceiling.locate(measured, DEMO_RAW)
    assert not truth and "measured data" in truth.note and "\n" not in truth.note
    mixed = _store_with(tmp_path / "mixed", {"track-day-1": {"session.toml": "aa"}, "sim2026-turning": {"simulation.json": "cc"}})
    truth = ceiling.locate(mixed, DEMO_RAW)
    assert not truth and "track-day-1" in truth.note and "every run" in truth.note


def test_a_damaged_simulation_file_is_named(tmp_path):
    path = tmp_path / "simulation.json"
    document = json.loads((DEMO_RAW / "sim2026-turning" / "simulation.json").read_text())
    run_id = next(iter(document["runs"]))
    del document["runs"][run_id]["strains"]["dwell"]
    path.write_text(json.dumps(document))
    with pytest.raises(ceiling.TruthError, match=f"runs.{run_id}.strains"):
        ceiling.read("s", path)
    document = json.loads((DEMO_RAW / "sim2026-turning" / "simulation.json").read_text())
    document["drivers"][1]["yaw_rate_tolerance_radps"] = "high"
    path.write_text(json.dumps(document))
    with pytest.raises(ceiling.TruthError, match=r"drivers\[1\].yaw_rate_tolerance_radps"):
        ceiling.read("s", path)
    path.write_text(json.dumps({"simulated": False}))
    with pytest.raises(ceiling.TruthError, match="not a drivefeel simulation"):
        ceiling.read("s", path)


def _simulated(n_drivers: int = 8, runs_per_driver: int = 9, seed: int = 0):
    """Runs whose label is decided by one true strain, while the five indices are noise: the
    classifiers cannot learn it, the true-strain ceiling can."""
    rng = np.random.default_rng(seed)
    rows, strains = [], []
    for d in range(n_drivers):
        for r in range(runs_per_driver):
            strain = rng.uniform(0, 3)
            label = "good" if strain < 1 else "normal" if strain < 2 else "poor"
            rows.append({"session_id": "sim", "run_id": f"r{d}-{r}", "driver_id": f"d{d}", "test": "obstacle_avoidance", "target_speed_mps": 10.0, "label": label, **{c: rng.normal() + 5 for c in INDEX_COLUMNS}})
            strains.append({"session_id": "sim", "run_id": f"r{d}-{r}", **{f"strain_{s}": (strain if s == "dwell" else rng.normal()) for s in ceiling.STRAINS}})
    drivers = pd.DataFrame([{"session_id": "sim", "driver_id": f"d{d}", **{t: 1.0 + d for t in ceiling.TOLERANCES.values()}} for d in range(n_drivers)])
    return pd.DataFrame(rows), ceiling.Truth(pd.DataFrame(strains), drivers, {"sim": DEMO_RAW})


def test_the_ceiling_is_cross_validated_on_the_same_folds_and_never_wins():
    table, truth = _simulated()
    validated = cross_validate(table, QUICK, truth)
    comparison, note, others = validated.comparison, validated.ceiling_note, validated.other_scores
    assert note == ""
    rows = comparison[comparison["kind"] == "ceiling"]
    assert len(rows) == 2 and [name.split(" ")[0] for name in rows["classifier"]] == list(ceiling.CEILINGS)
    strains_row = rows.iloc[0]
    assert strains_row["balanced_accuracy"] > 0.8  # the label is a function of one true strain
    assert strains_row["delta_balanced_accuracy_low"] > 0  # and that beats every classifier of the noise indices, paired
    assert comparison.loc[comparison["champion"], "kind"].item() == "classifier"
    # the row is the best of the four classifiers on the strains, each logged
    four = {name: others[f"ceiling_true_strains_{name}"].balanced_accuracy.point for name in evaluation.SIMPLICITY}
    assert strains_row["balanced_accuracy"] == pytest.approx(max(four.values()))
    assert strains_row["classifier"] == f"true_strains ({max(four, key=four.get)})"
    text = evaluation.format_table(comparison)
    assert text.count("simulator truth (simulation only") == 1
    assert text.index("baselines (never champion)") < text.index("simulator truth") < text.index(strains_row["classifier"])


def test_runs_without_truth_give_a_note_not_rows():
    table, truth = _simulated()
    partial = ceiling.Truth(truth.runs.iloc[5:], truth.drivers, truth.sources)
    validated = cross_validate(table, QUICK, partial)
    comparison, note = validated.comparison, validated.ceiling_note
    assert "5 of 72 runs" in note and "sim/r0-0" in note
    assert "ceiling" not in set(comparison["kind"])
    fold_sets, _, comparison = validated = cross_validate(table, QUICK, ceiling.Truth(note="measured data"))
    note = validated.ceiling_note
    assert len(fold_sets) == QUICK.cv.repeats  # unpacks as (fold_sets, scores, comparison), as before
    assert note == "measured data" and "ceiling" not in set(comparison["kind"])
