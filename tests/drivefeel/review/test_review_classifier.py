"""Classifier recordings: the training runs, centres, regions and cost, read back equal to the model's own outputs."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pandas as pd
import pytest

from drivefeel.review.classifier import (
    COST_Z,
    REGIONS_Z,
    classifier_blueprint,
    plane,
    record_classifier,
)
from drivefeel.review.recording import LABEL_RGB, ReviewError, colormap_rgb
from models import export
from models.classifiers import CLASSIFIERS
from models.training import read_dataset
from schemas.signals import INDEX_COLUMNS
from tests import rrd
from tests.support import views_of

X_INDEX, Y_INDEX = "ay_mps2", "lateral_jerk_mps3"
GRID = 120


@pytest.fixture(scope="module")
def runs_path(demo_store):
    """The committed demo sessions, ingested: runs.parquet holds their labelled runs."""
    return demo_store.runs


def write_model(runs_path, folder, name="minimum_risk_bayes", data_sha256=None):
    """An export FILE of ``name`` fitted on the runs, its provenance naming their hash (or ``data_sha256``)."""
    table, digest = read_dataset(runs_path)
    fitted = CLASSIFIERS[name]().fit(table[list(INDEX_COLUMNS)].to_numpy(dtype=float), table["label"].astype(str).to_numpy())
    path = folder / f"{name}.json"
    export.write(path, export.document(fitted, name, {"data_sha256": data_sha256 or digest}))
    return path


@pytest.fixture(scope="module")
def model_path(runs_path, tmp_path_factory):
    return write_model(runs_path, tmp_path_factory.mktemp("model"))


@pytest.fixture(scope="module")
def recording(model_path, runs_path, tmp_path_factory):
    return record_classifier(model_path, runs_path, tmp_path_factory.mktemp("rec") / "classifier.rrd")


@pytest.fixture(scope="module")
def table(runs_path):
    runs = pd.read_parquet(runs_path)
    return runs.dropna(subset=["label", *INDEX_COLUMNS]).assign(label=lambda t: t["label"].astype(str))


def expected_grid(table, x, y, n):
    """The plane the recording promises: the runs' range +- 10 % on each axis, n x n vertices, row-major over y."""
    axes = [np.linspace(table[c].min() - 0.1 * (table[c].max() - table[c].min()), table[c].max() + 0.1 * (table[c].max() - table[c].min()), n) for c in (x, y)]
    return np.meshgrid(*axes)


def plane_rows(doc, xx, yy, x, y):
    """Five raw indices per vertex: x and y varied, the others at the training data's mean (the model's)."""
    X = np.tile(doc["parameters"]["mean"], (xx.size, 1))
    X[:, INDEX_COLUMNS.index(x)] = xx.ravel()
    X[:, INDEX_COLUMNS.index(y)] = yy.ravel()
    return X


def test_the_layouts_entities_with_their_archetypes_under_the_models_id(recording, model_path, table):
    found = {e: a for e, a in rrd.archetypes(recording).items() if e != "/__properties"}
    expected = {"/": {"ViewCoordinates"}, "/classifier": {"Transform3D"}, "/classifier/info": {"TextDocument"}, "/classifier/centres": {"Points3D"}}
    expected |= {"/classifier/regions": {"Mesh3D"}, "/classifier/cost": {"Mesh3D"}}
    expected |= {f"/classifier/training/{label}": {"Points3D"} for label in ("good", "normal", "poor")}
    assert found == expected
    from rerun.chunk import RrdReader

    [entry] = RrdReader(recording).recordings()
    assert entry.recording_id == "classifier:" + hashlib.sha256(model_path.read_bytes()).hexdigest()[:12]


def test_the_training_points_are_the_runs_in_raw_units_coloured_by_label(static, table):
    for label, runs in table.groupby("label"):
        entity = f"/classifier/training/{label}"
        [positions] = rrd.column(static, entity, "Points3D:positions")
        assert np.allclose(positions, np.column_stack([runs[X_INDEX], runs[Y_INDEX], np.zeros(len(runs))]), rtol=1e-6, atol=0)
        assert rrd.column(static, entity, "Points3D:colors") == [rrd.packed(LABEL_RGB[label])]
        assert rrd.column(static, entity, "Points3D:labels") == [list(runs["session_id"] + "/" + runs["run_id"])]
    assert sum(len(p) for e, t in static.items() if e.startswith("/classifier/training/") for p in t.column("Points3D:positions").to_pylist()) == len(table) == 60


def test_the_centres_are_the_models_de_standardised_the_class_means(static, model_path, table):
    p = json.loads(model_path.read_text())["parameters"]
    centres = np.asarray(p["centres"]) * p["scale"] + p["mean"]
    ix, iy = INDEX_COLUMNS.index(X_INDEX), INDEX_COLUMNS.index(Y_INDEX)
    [positions] = rrd.column(static, "/classifier/centres", "Points3D:positions")
    assert np.allclose(positions, np.column_stack([centres[:, ix], centres[:, iy], np.zeros(3)]), rtol=1e-6, atol=0)
    means = table.groupby("label")[[X_INDEX, Y_INDEX]].mean().loc[p["classes"]].to_numpy()
    assert np.allclose(np.asarray(positions)[:, :2], means, rtol=1e-6, atol=0)
    assert rrd.column(static, "/classifier/centres", "Points3D:labels") == [p["classes"]]
    assert rrd.column(static, "/classifier/centres", "Points3D:colors") == [rrd.packed([LABEL_RGB[c] for c in p["classes"]])]


def test_the_regions_are_the_models_predictions_and_the_cost_its_cost_on_the_grid(static, model_path, table):
    doc = json.loads(model_path.read_text())
    model = export.load(model_path)
    xx, yy = expected_grid(table, X_INDEX, Y_INDEX, GRID)
    X = plane_rows(doc, xx, yy, X_INDEX, Y_INDEX)
    assert np.allclose(doc["parameters"]["mean"], table[list(INDEX_COLUMNS)].mean(), rtol=1e-12, atol=0)  # the training data's mean
    x, y, z, regions = rrd.heat_map(static, "/classifier/regions")
    assert np.allclose(x, xx[0], rtol=1e-6, atol=1e-6) and np.allclose(y, yy[:, 0], rtol=1e-6, atol=1e-6) and z == pytest.approx(REGIONS_Z)
    predicted = model.predict(X)
    assert len(set(predicted)) >= 2  # the plane crosses a border: the colours say something
    assert np.array_equal(regions.reshape(-1, 3), np.array([LABEL_RGB[c] for c in predicted], np.uint8))
    cost_x, cost_y, cost_z, cost_pixels = rrd.heat_map(static, "/classifier/cost")
    assert np.allclose(cost_x, x) and np.allclose(cost_y, y) and cost_z == pytest.approx(COST_Z) and COST_Z > REGIONS_Z
    _, _, cost = model.evaluate(X)
    assert np.array_equal(cost_pixels.reshape(-1, 3), colormap_rgb(cost, 0.0, 1.0).reshape(-1, 3))


def test_the_view_is_scaled_by_the_models_standardisation(static, model_path):
    scale = json.loads(model_path.read_text())["parameters"]["scale"]
    [[transform]] = rrd.column(static, "/classifier", "Transform3D:scale")
    assert np.allclose(transform, [1 / scale[INDEX_COLUMNS.index(X_INDEX)], 1 / scale[INDEX_COLUMNS.index(Y_INDEX)], 1.0], rtol=1e-6)


def test_the_info_names_the_model_its_data_and_where_the_plane_cuts(static, model_path, runs_path, table):
    doc = json.loads(model_path.read_text())
    [[text]] = rrd.column(static, "/classifier/info", "TextDocument:text")
    assert text.startswith("# Classifier minimum_risk_bayes (kind bayes)")
    assert hashlib.sha256(model_path.read_bytes()).hexdigest() in text and doc["checksum"] in text
    assert f"`{read_dataset(runs_path)[1]}`, the data_sha256 the export records: these are its training runs" in text
    assert "held at the training data's mean" in text
    for other in ("vx_mps", "yaw_rate_radps", "yaw_acc_radps2"):
        assert f"{other} = {table[other].mean():.4g}" in text
    assert "the model's class centres (de-standardised" in text


def test_the_blueprint_shows_regions_and_cost_from_above_beside_the_info(recording, model_path, table):
    p = json.loads(model_path.read_text())["parameters"]
    scale = (p["scale"][INDEX_COLUMNS.index(X_INDEX)], p["scale"][INDEX_COLUMNS.index(Y_INDEX)])
    blueprint = classifier_blueprint(plane(table, np.asarray(p["mean"]), X_INDEX, Y_INDEX, 5), scale)
    views = list(views_of(blueprint.root_container))
    assert [v.class_identifier for v in views] == ["3D", "3D", "TextDocument"]
    logged = set(rrd.archetypes(recording))
    for view, layer in zip(views, ("regions", "cost")):
        assert str(view.origin) == "/"  # the root, so that the scale at /classifier applies
        assert list(view.contents) == [f"/classifier/{layer}", "/classifier/training/**", "/classifier/centres"]
        assert {f"/classifier/{layer}", "/classifier/centres"} <= logged
    assert str(views[2].origin) == "/classifier/info"


def test_the_same_input_gives_the_same_recording_and_rerun_verifies_it(recording, model_path, runs_path, tmp_path):
    again = record_classifier(model_path, runs_path, tmp_path / "again.rrd")
    assert rrd.content(again) == rrd.content(recording)
    result = rrd.verify(recording)
    assert result.returncode == 0, result.stderr


def test_a_template_model_shows_the_class_means_and_other_indices_their_plane(runs_path, tmp_path, table):
    model = write_model(runs_path, tmp_path, "template_matching", data_sha256="0" * 64)
    path = record_classifier(model, runs_path, tmp_path / "t.rrd", x="vx_mps", y="yaw_rate_radps", grid=30)
    static = rrd.tables(path, static=True)
    [positions] = rrd.column(static, "/classifier/centres", "Points3D:positions")
    means = table.groupby("label")[["vx_mps", "yaw_rate_radps"]].mean().loc[["good", "normal", "poor"]].to_numpy()
    assert np.allclose(np.asarray(positions)[:, :2], means, rtol=1e-6, atol=0)
    [[text]] = rrd.column(static, "/classifier/info", "TextDocument:text")
    assert "the class means of the runs shown (a template model stores no centres)" in text
    assert f"**not** the export's data_sha256 `{'0' * 64}`" in text
    xx, yy = expected_grid(table, "vx_mps", "yaw_rate_radps", 30)
    x, y, _, regions = rrd.heat_map(static, "/classifier/regions")
    assert np.allclose(x, xx[0], rtol=1e-6, atol=1e-6) and np.allclose(y, yy[:, 0], rtol=1e-6, atol=1e-6)
    predicted = export.load(model).predict(plane_rows(json.loads(model.read_text()), xx, yy, "vx_mps", "yaw_rate_radps"))
    assert np.array_equal(regions.reshape(-1, 3), np.array([LABEL_RGB[c] for c in predicted], np.uint8))


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"x": "speed"}, r"x index 'speed' is not a feature of the model \(rule: known_index\); indices: vx_mps, ay_mps2, yaw_rate_radps, lateral_jerk_mps3, yaw_acc_radps2"),
        ({"y": "jerk"}, r"y index 'jerk' is not a feature of the model \(rule: known_index\)"),
        ({"x": "vx_mps", "y": "vx_mps"}, r"x and y are both 'vx_mps' \(rule: distinct_indices\)"),
        ({"grid": 1}, r"grid 1 must be an integer >= 2 \(rule: grid_size\)"),
    ],
)
def test_a_bad_plane_is_named_and_nothing_is_written(model_path, runs_path, tmp_path, kwargs, message):
    with pytest.raises(ReviewError, match=message):
        record_classifier(model_path, runs_path, tmp_path / "bad.rrd", **kwargs)
    assert not list(tmp_path.iterdir())


def test_a_missing_or_damaged_export_and_missing_runs_are_named(model_path, runs_path, tmp_path):
    out = tmp_path / "out" / "bad.rrd"
    with pytest.raises(ReviewError, match=r"absent\.json: .*\(rule: model_file\)"):
        record_classifier(tmp_path / "absent.json", runs_path, out)
    damaged = tmp_path / "damaged.json"
    doc = json.loads(model_path.read_text())
    doc["parameters"]["mean"][0] += 1.0
    damaged.write_text(json.dumps(doc))
    with pytest.raises(ReviewError, match=r"damaged\.json: checksum: does not match the parameters.*\(rule: model_export\)"):
        record_classifier(damaged, runs_path, out)
    (tmp_path / "text.json").write_text("not json")
    with pytest.raises(ReviewError, match=r"text\.json: not JSON"):
        record_classifier(tmp_path / "text.json", runs_path, out)
    with pytest.raises(ReviewError, match=r"nothing\.parquet: .*\(rule: training_data\)"):
        record_classifier(model_path, tmp_path / "nothing.parquet", out)
    assert not out.parent.exists()
