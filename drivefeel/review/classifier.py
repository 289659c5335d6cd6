"""The classifier in Rerun: the training runs over two indices, the class centres, the decision
regions and the confidence cost on a plane through the five-index space.

The regions and the cost are the loaded export's own outputs (:meth:`ConfidenceModel.predict`,
:meth:`ConfidenceModel.evaluate`, the CasADi function of :mod:`models.cost`) at the vertices of a
grid; nothing here recomputes them. The plane varies two indices and holds the other three at the
training data's mean. The entity layout is :mod:`review`'s.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from drivefeel.review.recording import (
    LABEL_RGB,
    ReviewError,
    colormap_rgb,
    grid_mesh,
    top_down,
    write_recording,
)
from foundation.files import sha256
from models import export
from models.export import FEATURE_UNITS
from models.training import TrainingError, read_dataset
from schemas.signals import INDEX_COLUMNS

if TYPE_CHECKING:
    from models.export import ConfidenceModel

#: How far the grid reaches beyond the data, as a share of the data's range on each axis.
MARGIN = 0.1
#: The two heat maps sit beneath the points (z = 0), each at its own height, so they never fight
#: for the same pixels: a point is drawn as a disc facing the camera, and the half of it below a
#: mesh at its own height was hidden (the training runs showed as half discs over the regions).
REGIONS_Z = -0.02
COST_Z = -0.01


@dataclass(frozen=True)
class Plane:
    """The grid the model is evaluated on: ``X`` holds one row of five raw indices per vertex, row-major
    over ``y`` then ``x`` (vertex (i, j) at (x[j], y[i]), as :func:`drivefeel.review.recording.grid_mesh` lays them)."""

    x_index: str
    y_index: str
    x: np.ndarray
    y: np.ndarray
    X: np.ndarray


@dataclass(frozen=True)
class ClassifierData:
    """What a classifier recording shows, read and checked."""

    model_path: Path
    model_sha256: str
    document: dict
    model: ConfidenceModel
    runs_path: Path
    runs_sha256: str
    table: pd.DataFrame  # the labelled runs (models.training.read_dataset)


def read_classifier(model_path: Path, runs_path: Path) -> ClassifierData:
    """The export (its bytes' hash, document and loaded model) and the labelled runs, or a ReviewError."""

    model_path, runs_path = Path(model_path), Path(runs_path)
    try:
        data = model_path.read_bytes()
    except OSError as error:
        raise ReviewError(f"{model_path}: {error.strerror or error} (rule: model_file); write one with `drivefeel export`") from None
    try:
        document = json.loads(data.decode("utf-8"))
        model = export.load(document)
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ReviewError(f"{model_path}: not JSON: {error} (rule: model_export)") from None
    except export.ExportError as error:
        raise ReviewError(f"{model_path}: {error} (rule: model_export)") from None
    try:
        table, runs_sha256 = read_dataset(runs_path)
    except TrainingError as error:
        raise ReviewError(f"{error} (rule: training_data)") from None
    unknown = sorted((set(model.classes) | set(table["label"].astype(str))) - set(LABEL_RGB))
    if unknown:
        raise ReviewError(f"{model_path}, {runs_path}: label(s) {', '.join(unknown)} have no colour (rule: known_label); labels: {', '.join(LABEL_RGB)}")
    return ClassifierData(model_path, sha256(data), document, model, runs_path, runs_sha256, table.assign(label=table["label"].astype(str)))


def check_plane(model_path: Path, x: str, y: str, grid: int) -> None:
    """Two different indices of the five, and a grid of at least 2 x 2 vertices."""
    for axis, name in (("x", x), ("y", y)):
        if name not in INDEX_COLUMNS:
            raise ReviewError(f"{model_path}: {axis} index {name!r} is not a feature of the model (rule: known_index); indices: {', '.join(INDEX_COLUMNS)}")
    if x == y:
        raise ReviewError(f"{model_path}: x and y are both {x!r} (rule: distinct_indices); pick two of {', '.join(INDEX_COLUMNS)}")
    if isinstance(grid, bool) or not isinstance(grid, (int, np.integer)) or grid < 2:
        raise ReviewError(f"{model_path}: grid {grid!r} must be an integer >= 2 (rule: grid_size)")


def plane(table: pd.DataFrame, held: np.ndarray, x: str, y: str, grid: int) -> Plane:
    """The grid over the runs' range of ``x`` and ``y`` plus :data:`MARGIN`, the other indices at ``held``."""
    axes = []
    for name in (x, y):
        values = table[name].to_numpy(dtype=float)
        low, high = float(values.min()), float(values.max())
        pad = MARGIN * ((high - low) or max(abs(low), 1.0))  # a single value still gets a plane around it
        axes.append(np.linspace(low - pad, high + pad, grid))
    xx, yy = np.meshgrid(*axes)
    X = np.tile(np.asarray(held, float), (xx.size, 1))
    X[:, INDEX_COLUMNS.index(x)] = xx.ravel()
    X[:, INDEX_COLUMNS.index(y)] = yy.ravel()
    return Plane(x, y, axes[0], axes[1], X)


def class_centres(parameters: dict, table: pd.DataFrame, classes: tuple[str, ...]) -> tuple[np.ndarray, str]:
    """The class centres in raw units (classes x five indices) and where they come from.

    The distance and Bayes kinds store their centres standardised: de-standardised they are the
    classes' training means. A template model has none; then the class means of the runs stand in.
    """
    if "centres" in parameters:
        centres = np.asarray(parameters["centres"], float) * np.asarray(parameters["scale"], float) + np.asarray(parameters["mean"], float)
        return centres, "the model's class centres (de-standardised with its mean and scale)"
    means = table.groupby("label")[list(INDEX_COLUMNS)].mean().reindex(list(classes))
    return means.to_numpy(dtype=float), "the class means of the runs shown (a template model stores no centres)"


def _provenance_row(document: dict, runs_sha256: str) -> str:
    recorded = (document.get("provenance") or {}).get("data_sha256")
    if not recorded:
        return f"`{runs_sha256}`; the export records no data_sha256, so whether these are its training runs is unknown"
    if recorded == runs_sha256:
        return f"`{runs_sha256}`, the data_sha256 the export records: these are its training runs"
    return f"`{runs_sha256}`, **not** the export's data_sha256 `{recorded}`: these runs are not the ones it was trained on"


def classifier_markdown(data: ClassifierData, grid: Plane, held: np.ndarray, centres: np.ndarray, centres_from: str) -> str:
    """The ``/classifier/info`` document: which model, which data, and what the plane is a slice of."""

    p = data.document["parameters"]
    counts = data.table["label"].value_counts()
    others = [c for c in INDEX_COLUMNS if c not in (grid.x_index, grid.y_index)]
    ix, iy = INDEX_COLUMNS.index(grid.x_index), INDEX_COLUMNS.index(grid.y_index)
    lines = [
        f"# Classifier {data.document.get('classifier', '')} (kind {p['kind']})",
        "",
        "| | |",
        "| --- | --- |",
        f"| model file | {data.model_path} |",
        f"| file sha256 | `{data.model_sha256}` |",
        f"| parameters checksum | `{data.document['checksum']}` |",
        f"| classes | {', '.join(f'{c} (cost {u:g})' for c, u in zip(data.model.classes, p['class_costs']))} |",
        f"| training runs | {data.runs_path}: {len(data.table)} labelled runs ({', '.join(f'{c} {int(counts.get(c, 0))}' for c in data.model.classes)}) |",
        f"| runs file sha256 | {_provenance_row(data.document, data.runs_sha256)} |",
        "",
        "## The plane",
        "",
        (
            f"x: **{grid.x_index}** [{FEATURE_UNITS[grid.x_index]}], {grid.x[0]:.4g} to {grid.x[-1]:.4g}; "
            f"y: **{grid.y_index}** [{FEATURE_UNITS[grid.y_index]}], {grid.y[0]:.4g} to {grid.y[-1]:.4g} "
            f"(the runs' range plus {MARGIN:.0%} on each side, {len(grid.x)} x {len(grid.y)} vertices)."
        ),
        "",
        "The regions and the cost are the model's own outputs at the grid's vertices, with the other three "
        "indices held at the training data's mean (the model's standardisation mean): "
        + ", ".join(f"{c} = {held[INDEX_COLUMNS.index(c)]:.4g} {FEATURE_UNITS[c]}" for c in others)
        + ". A run is drawn at its own two indices; its other three are not the plane's, so it may sit in another class's region.",
        "",
        (
            f"The view is scaled by 1 / the model's standardisation scales ({p['scale'][ix]:.4g}, {p['scale'][iy]:.4g}) so that "
            "one standard deviation is as long on both axes; the logged values are in raw units."
        ),
        "",
        "Colours: regions, training runs and centres good green, normal amber, poor red; the cost heat map viridis from 0 (dark violet, at ease) to 1 (yellow, uneasy).",
        "",
        "## Class centres",
        "",
        f"From {centres_from}.",
        "",
        f"| class | {grid.x_index} | {grid.y_index} |",
        "| --- | --- | --- |",
        *(f"| {c} | {centre[ix]:.4g} | {centre[iy]:.4g} |" for c, centre in zip(data.model.classes, centres)),
    ]
    return "\n".join(lines) + "\n"


def classifier_blueprint(grid: Plane, scale: tuple[float, float]):
    """Two views from above on the scaled plane (the regions; the cost), both with the runs and the
    centres, beside the info document. The views' origin is the root, so the scale at ``/classifier`` applies.
    The side panels and the time panel start collapsed: the plane has no time, and the panels took
    two fifths of a 1280 px window from it."""
    import rerun.blueprint as rrb

    sx, sy = scale
    centre = ((grid.x[0] + grid.x[-1]) / 2 / sx, (grid.y[0] + grid.y[-1]) / 2 / sy)
    height = 1.3 * max((grid.x[-1] - grid.x[0]) / sx, (grid.y[-1] - grid.y[0]) / sy)
    common = ["/classifier/training/**", "/classifier/centres"]

    def view(layer: str, name: str):
        return rrb.Spatial3DView(origin="/", contents=[f"/classifier/{layer}", *common], name=name, eye_controls=top_down(centre, height), line_grid=False)

    return rrb.Blueprint(
        rrb.Horizontal(
            view("regions", f"decision regions: {grid.x_index} x {grid.y_index}"),
            view("cost", "confidence cost (0 at ease, 1 uneasy)"),
            rrb.TextDocumentView(origin="/classifier/info", name="classifier"),
            column_shares=[2, 2, 1],
        ),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="collapsed"),
    )


def log_classifier(stream, data: ClassifierData, grid: Plane, held: np.ndarray) -> None:
    """Log :mod:`review`'s classifier layout; every entity is static (the plane has no time)."""
    import rerun as rr

    p = data.document["parameters"]
    ix, iy = INDEX_COLUMNS.index(grid.x_index), INDEX_COLUMNS.index(grid.y_index)
    centres, centres_from = class_centres(p, data.table, data.model.classes)
    shape = (len(grid.y), len(grid.x))

    stream.log("/", rr.ViewCoordinates.FLU, static=True)
    stream.log("/classifier", rr.Transform3D(scale=[1.0 / p["scale"][ix], 1.0 / p["scale"][iy], 1.0]), static=True)
    stream.log("/classifier/info", rr.TextDocument(classifier_markdown(data, grid, held, centres, centres_from), media_type=rr.MediaType.MARKDOWN), static=True)
    for label, runs in data.table.groupby("label", sort=True):
        positions = np.column_stack([runs[grid.x_index].to_numpy(dtype=float), runs[grid.y_index].to_numpy(dtype=float), np.zeros(len(runs))])
        names = (runs["session_id"].astype(str) + "/" + runs["run_id"].astype(str)).tolist()
        stream.log(f"/classifier/training/{label}", rr.Points3D(positions, colors=[LABEL_RGB[label]], labels=names, show_labels=False, radii=rr.components.Radius.ui_points(4.0)), static=True)
    stream.log(
        "/classifier/centres",
        rr.Points3D(
            np.column_stack([centres[:, ix], centres[:, iy], np.zeros(len(centres))]),
            colors=[LABEL_RGB[c] for c in data.model.classes],
            labels=list(data.model.classes),
            show_labels=True,
            radii=rr.components.Radius.ui_points(9.0),
        ),
        static=True,
    )
    predicted = data.model.predict(grid.X)
    _, _, cost = data.model.evaluate(grid.X)
    regions_rgb = np.array([LABEL_RGB[c] for c in predicted], np.uint8).reshape(*shape, 3)
    stream.log("/classifier/regions", grid_mesh(grid.x, grid.y, regions_rgb, z=REGIONS_Z), static=True)
    stream.log("/classifier/cost", grid_mesh(grid.x, grid.y, colormap_rgb(cost.reshape(shape), 0.0, 1.0), z=COST_Z), static=True)


def record_classifier(model_path: Path, runs_path: Path, out: Path, x: str = "ay_mps2", y: str = "lateral_jerk_mps3", grid: int = 120) -> Path:
    """Write the classifier's recording to ``out``: the export at ``model_path`` over the runs at ``runs_path``.

    Raises
    ------
    ReviewError
        When an index is not one of the five, or the export or the runs cannot be used, naming which.
    """
    check_plane(Path(model_path), x, y, grid)
    data = read_classifier(model_path, runs_path)
    parameters = data.document["parameters"]
    held = np.asarray(parameters["mean"], float)
    sampled = plane(data.table, held, x, y, int(grid))
    scale = (parameters["scale"][INDEX_COLUMNS.index(x)], parameters["scale"][INDEX_COLUMNS.index(y)])
    return write_recording(
        out,
        f"classifier:{data.model_sha256[:12]}",
        f"classifier {data.document.get('classifier', '')} over {x} x {y}",
        classifier_blueprint(sampled, scale),
        lambda stream: log_classifier(stream, data, sampled, held),
    )
