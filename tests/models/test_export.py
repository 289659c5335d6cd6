"""The planner export: plain JSON that reloads into the same CasADi function, and refuses damage."""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest

from models import export
from models.classifiers import CLASSIFIERS
from tests.support import LABELS, REPO, labelled_indices


@pytest.fixture(params=list(CLASSIFIERS))
def fitted(request):
    X, y = labelled_indices()
    return request.param, CLASSIFIERS[request.param]().fit(X, y)


def test_export_reloads_into_the_same_outputs(fitted, tmp_path):
    name, clf = fitted
    path = tmp_path / "model.json"
    export.write(path, export.document(clf, name, {"mlflow_run_id": "abc"}))
    doc = json.loads(path.read_text())
    assert doc["format"] == export.FORMAT and doc["version"] == export.VERSION
    assert [f["name"] for f in doc["features"]] == list(export.FEATURE_UNITS)
    model = export.load(path)
    assert model.classes == ("good", "normal", "poor") and model.classifier == name and model.provenance == {"mlflow_run_id": "abc"}
    X, _ = labelled_indices(n=40, seed=1)
    scores, probabilities, costs = model.evaluate(X)
    assert np.array_equal(LABELS[np.argmin(scores, axis=1)], clf.predict(X))
    assert np.allclose(probabilities, clf.predict_proba(X), rtol=0, atol=1e-12)
    assert np.allclose(costs, clf.confidence_cost(X), rtol=0, atol=1e-12)
    assert not list(tmp_path.glob(".*.tmp"))  # written through a temporary file, nothing left over


def tamper(doc, change):
    broken = copy.deepcopy(doc)
    change(broken)
    return broken


def test_a_damaged_or_foreign_export_is_refused(fitted, tmp_path):
    name, clf = fitted
    doc = export.document(clf, name)
    cases = {
        "format": lambda d: d.update(format="something-else"),
        "version": lambda d: d.update(version=export.VERSION + 1),
        "features": lambda d: d["features"].reverse(),
        "checksum": lambda d: d["parameters"]["mean"].__setitem__(0, d["parameters"]["mean"][0] + 1.0),
        "signals": lambda d: d.pop("signals"),
    }
    for field, change in cases.items():
        with pytest.raises(export.ExportError, match=field):
            export.load(tamper(doc, change))


def test_shape_errors_name_the_field(tmp_path):
    X, y = labelled_indices()
    doc = export.document(CLASSIFIERS["mahalanobis"]().fit(X, y), "mahalanobis")

    def resealed(change):
        broken = tamper(doc, change)
        broken["checksum"] = export._checksum(broken["parameters"], broken["planner_cost"])  # a consistent but wrong document
        return broken

    for field, change in {
        "parameters.scale": lambda d: d["parameters"]["scale"].__setitem__(2, -1.0),
        "parameters.centres": lambda d: d["parameters"]["centres"].pop(),
        "parameters.precisions[1]": lambda d: d["parameters"]["precisions"][1][0].__setitem__(1, 99.0),
        "parameters.kind": lambda d: d["parameters"].update(kind="forest"),
        "parameters.temperature": lambda d: d["parameters"].update(temperature=0.0),
        "parameters.class_costs": lambda d: d["parameters"].update(class_costs=[0.0, "x", 1.0]),
    }.items():
        with pytest.raises(export.ExportError, match=field.replace("[", r"\[").replace("]", r"\]")):
            export.load(resealed(change))


def test_unreadable_files_are_named(tmp_path):
    with pytest.raises(export.ExportError, match="missing.json"):
        export.load(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "drivefeel-confidence-model", "version": 1,')
    with pytest.raises(export.ExportError, match="not JSON"):
        export.load(bad)


def test_only_a_classifier_with_costs_and_the_five_indices_exports():
    X, y = labelled_indices()
    with pytest.raises(export.ExportError, match="no confidence cost"):
        export.document(CLASSIFIERS["euclidean_centre"]().fit(X, np.arange(len(y)) % 2), "euclidean_centre")
    with pytest.raises(export.ExportError, match="5"):
        export.document(CLASSIFIERS["euclidean_centre"]().fit(X[:, :3], y), "euclidean_centre")


def test_the_loader_needs_no_mlflow_sklearn_or_pickle(fitted, tmp_path):
    name, clf = fitted
    path = tmp_path / "model.json"
    export.write(path, export.document(clf, name))
    import subprocess
    import sys

    probe = "import sys, json; from models import export; export.load(sys.argv[1]); print(json.dumps([m for m in ('mlflow', 'sklearn') if m in sys.modules]))"
    done = subprocess.run([sys.executable, "-c", probe, str(path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout) == []
    # and nothing on the loader's path unpickles (pyarrow imports pickle modules itself; we never call them)
    for module in ("models/export.py", "models/cost.py"):
        source = (REPO / module).read_text()
        assert "pickle" not in source.replace("no pickle", "") and "joblib" not in source


def test_the_export_carries_how_its_training_rows_signals_were_conditioned_and_differentiated(fitted):
    from vehicle.conditioning import Conditioning
    from vehicle.indices import DerivativeFilter

    name, clf = fitted
    conditioning, derivatives = Conditioning(cutoff_hz=2.0, order=2), DerivativeFilter(window_s=0.3)
    model = export.load(export.document(clf, name, conditioning=conditioning, derivatives=derivatives))
    assert model.conditioning == conditioning and model.derivatives == derivatives
    broken = export.document(clf, name)
    broken["signals"]["conditioning"]["cutoff_hz"] = -1.0
    with pytest.raises(export.ExportError, match="signals"):
        export.load(broken)
