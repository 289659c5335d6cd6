"""Session recordings: every run's signals, path, answers and documents, read back equal to the store;
runs grouped by test and speed, coloured by label, aligned on the obstacle."""

from __future__ import annotations

import shutil

import numpy as np
import pandas as pd
import pytest

from drivefeel.review.recording import LABEL_RGB, LATERAL_SCALE, ReviewError
from drivefeel.review.session import (
    read_session,
    record_session,
    session_blueprint,
    session_groups,
)
from foundation.catalog import Store
from schemas.signals import INDEX_COLUMNS
from tests import rrd
from tests.support import views_of
from vehicle.params import vehicle
from vehicle.steering_point import (
    PhysicalLimits,
    lateral_offset_needed_m,
    physical_last_point_to_steer_m,
    psychological_last_point_to_steer_m,
)

SESSION = "sim2026-obstacle"  # 40 runs
OTHER = "sim2026-turning"  # 20 runs


@pytest.fixture(scope="module")
def store(demo_store):
    """The committed demo sessions, ingested (the shared ``demo_store``: read-only)."""
    return demo_store.path


@pytest.fixture(scope="module")
def source(store):
    """The store's tables for SESSION, read directly: what the recording must show."""
    sessions = pd.read_parquet(store / "sessions.parquet")
    runs = pd.read_parquet(store / "runs.parquet")
    answers = pd.read_parquet(store / "questionnaire.parquet")
    samples = pd.read_parquet(store / "samples" / f"{SESSION}.parquet")
    return {
        "sessions": sessions[sessions["session_id"] == SESSION],
        "runs": runs[runs["session_id"] == SESSION].set_index("run_id"),
        "answers": answers[answers["session_id"] == SESSION].set_index("run_id"),
        "samples": {str(r): s for r, s in samples.groupby("run_id", observed=True)},
    }


@pytest.fixture(scope="module")
def recording(store, tmp_path_factory):
    return record_session(store, SESSION, tmp_path_factory.mktemp("rec") / "session.rrd")


SIGNALS = ("vx_mps", "ay_mps2", "yaw_rate_radps", "psi_rad", "ax_mps2", "steer_rad", "lateral_jerk_mps3", "yaw_acc_radps2")  # x_m and y_m: the path and the position
SPEEDS_KMH = (10, 30, 60, 80)


def test_every_run_has_the_layouts_entities_with_their_archetypes(recording, source):
    found = rrd.archetypes(recording)
    run_ids = list(source["sessions"]["run_id"])
    assert len(run_ids) == 40
    expected = {"/session": {"TextDocument"}, "/runs": {"ViewCoordinates"}, "/": {"ViewCoordinates"}, "/lateral_x5": {"Transform3D", "ViewCoordinates"}}
    for r in run_ids:
        expected |= {f"/runs/{r}/info": {"TextDocument"}, f"/runs/{r}/questionnaire": {"BarChart"}, f"/runs/{r}/path": {"LineStrips3D"}, f"/runs/{r}/position": {"Points3D"}, f"/runs/{r}/obstacle": {"LineStrips3D"}}
        expected |= {f"/lateral_x5/runs/{r}/path": {"LineStrips3D"}, f"/lateral_x5/runs/{r}/obstacle": {"LineStrips3D"}}
        expected |= {f"/runs/{r}/signals/{c}": {"Scalars", "SeriesLines"} for c in SIGNALS}
    for speed in SPEEDS_KMH:
        group = f"/groups/obstacle_avoidance_{speed}_km_h"
        expected |= {f"{group}/last_points": {"Points3D"}, f"/lateral_x5{group}/last_points": {"Points3D"}, f"{group}/markers/psychological": {"Scalars", "SeriesPoints"}, f"{group}/markers/physical": {"Scalars", "SeriesPoints"}}
    assert {e: a for e, a in found.items() if e != "/__properties"} == expected
    assert set(INDEX_COLUMNS) <= set(SIGNALS)


def test_each_signal_is_the_runs_samples_on_the_time_timeline(temporal, static, source):
    for r, samples in source["samples"].items():
        n = int(source["sessions"].set_index("run_id").at[r, "n_samples"])
        for column in SIGNALS:
            t_s, values = rrd.scalars(temporal, f"/runs/{r}/signals/{column}")
            assert len(values) == len(samples) == n
            assert np.allclose(t_s, samples["t_s"], rtol=0, atol=2e-9)  # nanoseconds on the timeline
            assert np.array_equal(values, samples[column].to_numpy())
            assert rrd.column(static, f"/runs/{r}/signals/{column}", "SeriesLines:names") == [[f"{r} {column}"]]


def test_every_series_is_in_its_runs_label_colour_and_on_the_distance_past_the_obstacle(temporal, static, source):
    meta = source["sessions"].set_index("run_id")
    for r, samples in source["samples"].items():
        label = str(source["runs"].at[r, "label"])
        past = np.round((samples["x_m"].to_numpy() - meta.at[r, "obstacle_x_m"]) * 100)
        for column in SIGNALS:
            assert rrd.column(static, f"/runs/{r}/signals/{column}", "SeriesLines:colors") == [rrd.packed(LABEL_RGB[label])]
            assert np.array_equal(temporal[f"/runs/{r}/signals/{column}"].column("past_obstacle_cm").to_numpy(), past)
        assert past[0] < 0 < past[-1]  # from before the obstacle to past it


def test_each_speeds_last_points_to_steer_are_marked_on_the_distance_and_on_the_lane(temporal, static, source):
    meta = source["sessions"]
    for speed in SPEEDS_KMH:
        runs = meta[np.isclose(meta["target_speed_mps"] * 3.6, speed)]
        assert len(runs) == 10
        width, obstacle_x = float(runs["obstacle_width_m"].iloc[0]), float(runs["obstacle_x_m"].iloc[0])
        offset = lateral_offset_needed_m(0.0, width, 0.0, vehicle().width_m, PhysicalLimits().clearance_m)
        expected = {"psychological": psychological_last_point_to_steer_m(speed / 3.6), "physical": physical_last_point_to_steer_m(speed / 3.6, offset)}
        group = f"/groups/obstacle_avoidance_{speed}_km_h"
        for point, metres in expected.items():
            assert temporal[f"{group}/markers/{point}"].column("past_obstacle_cm").to_pylist() == [round(-metres * 100)]
        positions = np.array(rrd.column(static, f"{group}/last_points", "Points3D:positions")[0])
        assert np.allclose(positions[:, 0], [obstacle_x - m for m in expected.values()], atol=1e-4) and np.allclose(positions[:, 1:], 0)


def test_the_path_and_the_position_are_the_runs_x_and_y(temporal, static, source):
    for r, samples in source["samples"].items():
        xyz = np.column_stack([samples["x_m"], samples["y_m"], np.zeros(len(samples))])
        [[strip]] = rrd.column(static, f"/runs/{r}/path", "LineStrips3D:strips")
        assert np.allclose(strip, xyz, rtol=0, atol=1e-4)  # stored as float32
        positions = rrd.column(temporal, f"/runs/{r}/position", "Points3D:positions")
        assert [len(p) for p in positions] == [1] * len(samples)
        assert np.allclose(np.array(positions)[:, 0], xyz, rtol=0, atol=1e-4)
        assert np.allclose(temporal[f"/runs/{r}/position"].column("time").cast("int64").to_numpy() / 1e9, samples["t_s"], rtol=0, atol=2e-9)  # nanoseconds on the timeline
        label = str(source["runs"].at[r, "label"])
        assert rrd.column(static, f"/runs/{r}/path", "LineStrips3D:colors") == [rrd.packed(LABEL_RGB[label])]
    assert rrd.column(static, "/runs", "ViewCoordinates:xyz") == [[[5, 4, 1]]]  # F, L, U: ISO 8855
    assert [[1.0, LATERAL_SCALE, 1.0]] in rrd.column(static, "/lateral_x5", "Transform3D:scale")
    for r in source["samples"]:
        assert rrd.Rows(static[f"/lateral_x5/runs/{r}/path"]) == rrd.Rows(static[f"/runs/{r}/path"])  # the same path, stretched by the transform


def test_answers_score_label_and_indices_are_the_runs(static, source):
    for r, run in source["runs"].iterrows():
        [[chart]] = rrd.column(static, f"/runs/{r}/questionnaire", "BarChart:values")
        assert chart["buffer"] == [float(v) for v in source["answers"].loc[r, ["q1", "q2", "q3", "q4", "q5"]]]
        [[info]] = rrd.column(static, f"/runs/{r}/info", "TextDocument:text")
        assert f"**Label: {run['label']}** · AHP score {run['score']:.4g}" in info
        assert f"| driver | {run['driver_id']} |" in info and f"| test | {run['test']} |" in info
        for index in INDEX_COLUMNS:
            assert f"| {index} | {run[index]:.4g} |" in info
        assert source["sessions"].set_index("run_id").at[r, "source_sha256"] in info


def test_the_session_document_says_simulated_first(static, source):
    assert source["sessions"]["simulated"].all()
    [[text]] = rrd.column(static, "/session", "TextDocument:text")
    assert text.startswith(f"# SIMULATED session {SESSION}\n") and "**SIMULATED**" in text
    assert "## Runs (40)" in text and all(f"| {r} | " in text for r in source["runs"].index)
    for r, run in source["runs"].iterrows():  # every run's answers in one table, as the blueprint has no tab per run
        answers = " | ".join(f"{v:.4g}" for v in source["answers"].loc[r, ["q1", "q2", "q3", "q4", "q5"]])
        assert f"| {run['label']} | {run['score']:.4g} | {answers} |" in text


def test_the_blueprint_has_a_tab_per_test_and_speed_overlaying_its_runs_by_label_without_legends(store, recording, source):
    data = read_session(store, SESSION)
    blueprint = session_blueprint(session_groups(data))
    tabs = blueprint.root_container.contents
    assert [tab.name for tab in tabs] == [f"obstacle_avoidance {speed} km/h (10 runs)" for speed in SPEEDS_KMH] + ["session and runs"]
    assert blueprint.time_panel.timeline == "past_obstacle_cm"
    views = list(views_of(blueprint.root_container))
    assert len(views) == len(SPEEDS_KMH) * (2 + len(SIGNALS)) + 1  # 487 with a tab per run
    logged = set(rrd.archetypes(recording))
    for view in views:
        listed = [view.contents] if isinstance(view.contents, str) else view.contents
        assert all(str(c) in logged for c in listed if str(c) != "$origin/**")
    meta = source["sessions"]
    for speed, tab in zip(SPEEDS_KMH, tabs):
        runs = list(meta.loc[np.isclose(meta["target_speed_mps"] * 3.6, speed), "run_id"])
        group = f"obstacle_avoidance {speed} km/h"
        scenes = [v for v in views_of(tab) if v.class_identifier == "3D"]
        assert [str(v.name) for v in scenes] == [f"{group}: paths from above, lateral ×5", f"{group}: paths from above, true scale"]
        assert [str(c) for c in scenes[0].contents][:2] == [f"/lateral_x5/runs/{runs[0]}/path", f"/lateral_x5/runs/{runs[0]}/obstacle"]
        series = [v for v in views_of(tab) if v.class_identifier == "TimeSeries"]
        assert [str(v.name) for v in series] == [f"{c}, {group}, colour = label: green good, amber normal, red poor" for c in SIGNALS]
        for view, column in zip(series, SIGNALS):
            key = f"obstacle_avoidance_{speed}_km_h"
            markers = [] if column == "vx_mps" else [f"/groups/{key}/markers/psychological", f"/groups/{key}/markers/physical"]
            assert list(view.contents) == [f"/runs/{r}/signals/{column}" for r in runs] + markers
            assert view.properties["PlotLegend"].visible.as_arrow_array().to_pylist() == [False]
            assert view.properties["TimeAxis"].view_range.as_arrow_array().to_pylist() == [{"start": None, "end": None}]
    other = session_blueprint(session_groups(read_session(store, OTHER)))
    assert other.time_panel.timeline == "time" and all(str(c).startswith("turning") for c in [t.name for t in other.root_container.contents][:-1])


def test_the_same_input_gives_the_same_recording(store, tmp_path):
    first = record_session(store, OTHER, tmp_path / "a.rrd")
    second = record_session(store, OTHER, tmp_path / "b.rrd")
    assert rrd.content(first) == rrd.content(second)
    assert rrd.verify(first).returncode == 0


def test_a_recording_passes_rerun_verify(recording):
    result = rrd.verify(recording)
    assert result.returncode == 0, result.stderr


def test_run_records_only_that_run(store, tmp_path, source):
    path = record_session(store, SESSION, tmp_path / "one.rrd", run_id="r007")
    runs = {e.split("/")[2] for e in rrd.archetypes(path) if e.startswith("/runs/")}
    assert runs == {"r007"}
    _, values = rrd.scalars(rrd.tables(path), "/runs/r007/signals/ay_mps2")
    assert np.array_equal(values, source["samples"]["r007"]["ay_mps2"].to_numpy())
    [[text]] = rrd.column(rrd.tables(path, static=True), "/session", "TextDocument:text")
    assert "## Runs (1 of 40)" in text


@pytest.mark.parametrize(
    "session_id, run_id, message",
    [
        ("nope", None, rf"sessions\.parquet: session_id 'nope' not found \(rule: known_session\); sessions: {SESSION}, {OTHER}$"),
        (SESSION, "r999", r"sessions\.parquet: run_id 'r999' not found in session 'sim2026-obstacle' \(rule: known_run\); runs: r001, r002"),
    ],
)
def test_an_unknown_session_or_run_is_named_and_nothing_is_written(store, tmp_path, session_id, run_id, message):
    out = tmp_path / "bad.rrd"
    with pytest.raises(ReviewError, match=message):
        record_session(store, session_id, out, run_id=run_id)
    assert not out.exists() and not list(tmp_path.iterdir())


def test_a_missing_store_file_is_named(tmp_path):
    with pytest.raises(ReviewError, match=r"sessions\.parquet: not found \(rule: store_file\)"):
        record_session(tmp_path / "empty", SESSION, tmp_path / "x.rrd")
    assert not (tmp_path / "x.rrd").exists()


def test_runs_without_positions_have_no_path_or_position(store, tmp_path):
    """A session logged without x_m / y_m, and a run whose positions are all missing (NaN)."""
    copy = tmp_path / "store"
    shutil.copytree(store, copy)
    samples = pd.read_parquet(Store(copy).samples(SESSION))
    samples.loc[samples["run_id"] == "r002", ["x_m", "y_m"]] = np.nan
    samples.to_parquet(Store(copy).samples(SESSION), index=False)
    found = rrd.archetypes(record_session(copy, SESSION, tmp_path / "nan.rrd"))
    assert "/runs/r002/path" not in found and "/runs/r002/position" not in found
    assert "/runs/r001/path" in found and "/runs/r001/signals/x_m" not in found  # its path holds x and y
    assert "/runs/r002/signals/x_m" not in found and "/runs/r002/signals/ay_mps2" in found

    other = pd.read_parquet(Store(copy).samples(OTHER)).drop(columns=["x_m", "y_m"])
    other.to_parquet(Store(copy).samples(OTHER), index=False)
    found = rrd.archetypes(record_session(copy, OTHER, tmp_path / "none.rrd"))
    assert not [e for e in found if e.endswith(("/path", "/position", "/x_m", "/y_m"))]
    assert "/runs/r001/signals/ay_mps2" in found
