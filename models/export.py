"""The planner export: a fitted classifier as a versioned JSON document, and its one loader.

The document is plain data: the classifier's parameters (scaler, centres, covariances as
precision matrices, templates, priors, loss matrix, temperature, class costs, training domain),
the feature order with units and aggregates, how the signals were conditioned and differentiated
before the indices were taken (``signals``: the ingestion's ``[ingest.conditioning]`` and
``[ingest.derivatives]`` the training rows were made with, so that the closed loop makes its
planner's past and its judges' indices the same way), how the planner's cost is made of the classifier's
(``planner_cost``, :mod:`models.envelope`), the monotonicity audits of both, and a SHA-256
checksum of the parameters and the planner cost's description. :func:`load` rebuilds the CasADi
confidence function and the planner's cost from the document alone: no MLflow, no pickle, no
scikit-learn. It refuses a document of
another format or version, of the wrong shape, or whose parameters do not match their checksum
(an edited or truncated file), naming the field.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from foundation.files import atomic_write
from models import audit, cost, domain, envelope
from schemas.labels import GENTLER_THAN_DOMAIN, OUT_OF_DOMAIN
from schemas.signals import INDEX_COLUMNS, LATERAL_INDICES
from vehicle.conditioning import Conditioning
from vehicle.indices import AGGREGATES, Aggregates, DerivativeFilter

FORMAT = "drivefeel-confidence-model"
VERSION = 4
#: The features the planner feeds in, in this order, in these units.
FEATURE_UNITS = {"vx_mps": "m/s", "ay_mps2": "m/s^2", "yaw_rate_radps": "rad/s", "lateral_jerk_mps3": "m/s^3", "yaw_acc_radps2": "rad/s^2"}


class ExportError(ValueError):
    """A document that is not a valid drivefeel confidence-model export."""


def _checksum(parameters: dict, planner_cost: dict) -> str:
    return hashlib.sha256(json.dumps({"parameters": parameters, "planner_cost": planner_cost}, sort_keys=True, allow_nan=False).encode()).hexdigest()


def document(
    classifier,
    name: str,
    provenance: dict | None = None,
    aggregates: Aggregates = Aggregates(),
    planner_cost: dict | None = None,
    conditioning: Conditioning = Conditioning(),
    derivatives: DerivativeFilter = DerivativeFilter(),
) -> dict:
    """The export of a fitted classifier of :mod:`models.classifiers` (``name``: its CLASSIFIERS key),
    with its features' definition (each index's aggregate over a manoeuvre, and the signals'
    conditioning and differentiator, as its training rows had them), its training domain (in the parameters), the planner cost's description
    (:func:`models.envelope.spec`) and the monotonicity audits (:mod:`models.audit`) of the
    classifier's cost and of the planner's."""
    parameters = classifier.parameters()
    planner_cost = planner_cost or envelope.spec()
    if parameters["class_costs"] is None:
        raise ExportError(f"classes {parameters['classes']} have no confidence cost: the planner needs one per class")
    if classifier.n_features_in_ != len(INDEX_COLUMNS):
        raise ExportError(f"the classifier takes {classifier.n_features_in_} features; the planner feeds {len(INDEX_COLUMNS)}")
    return {
        "format": FORMAT,
        "version": VERSION,
        "classifier": name,
        "features": [{"name": n, "unit": FEATURE_UNITS[n], "aggregate": getattr(aggregates, n)} for n in INDEX_COLUMNS],
        "signals": {"conditioning": asdict(conditioning), "derivatives": asdict(derivatives)},
        "parameters": parameters,
        "planner_cost": planner_cost,
        "checksum": _checksum(parameters, planner_cost),
        "audit": audit.both(parameters, planner_cost),
        "provenance": provenance or {},
    }


def write(path: Path, doc: dict) -> None:
    """Write ``doc`` atomically (temporary file, then rename)."""
    text = json.dumps(doc, indent=1, sort_keys=True, allow_nan=False) + "\n"
    atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


@dataclass(frozen=True)
class ConfidenceModel:
    """A loaded export: the CasADi function ``x -> (scores, probabilities, cost)``, the planner's
    cost (``planner_function``, of a manoeuvre's features) and what they mean."""

    function: Any
    planner_function: Any
    domain_function: Any
    classes: tuple[str, ...]
    features: tuple[str, ...]
    aggregates: Aggregates
    classifier: str
    provenance: dict
    planner_points: np.ndarray
    document: dict
    conditioning: Conditioning
    derivatives: DerivativeFilter

    @property
    def parameters(self) -> dict:
        return self.document["parameters"]

    @property
    def planner_spec(self) -> dict:
        """The planner cost's description (:func:`models.envelope.spec`)."""
        return self.document["planner_cost"]

    def planner_cost(self, features):
        """The planner's cost of ``features`` (a CasADi column or expression): the same formula as
        ``planner_function``, built on the caller's symbols (the planner's SX, its speed a number)."""
        return envelope.expression(self.parameters, self.planner_spec, self.planner_points, features)

    @property
    def peak_scale(self) -> list[float]:
        """Each lateral index's largest training magnitude (the domain's reach), in peak order."""
        return [max(domain.magnitudes(self.parameters["domain"], j)[1], 1e-9) for j, name in enumerate(INDEX_COLUMNS) if name != "vx_mps"]

    def planner_costs(self, X) -> np.ndarray:
        """The planner's cost at the rows of ``X`` (manoeuvre features, SI)."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        return np.array(self.planner_function.map(len(X))(X.T)).ravel() if len(X) else np.zeros(0)

    def evaluate(self, X):
        """Scores, probabilities (n x classes) and costs (n) at the rows of ``X`` (raw indices, SI)."""
        return cost.evaluate(self.function, X)

    def predict(self, X):
        """The class at each row of ``X``: the smallest score, as the classifiers decide."""
        scores, _, _ = self.evaluate(X)
        return np.asarray(self.classes)[np.argmin(scores, axis=1)]

    def _excesses(self, X) -> np.ndarray:
        """Per row of ``X``: its excess outside the training domain and its excess when merely
        gentler (:func:`models.domain.gentler_excess`), as a 2 x n array."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        return np.array(self.domain_function.map(len(X))(X.T)).reshape(2, -1) if len(X) else np.zeros((2, 0))

    def domain_excess(self, X) -> np.ndarray:
        """How far each row of ``X`` lies outside the training domain (:mod:`models.domain`), 0 inside."""
        return self._excesses(X)[0]

    def in_domain(self, X) -> np.ndarray:
        return self.domain_excess(X) <= 0

    def point_categories(self, X) -> np.ndarray:
        """What each row of ``X`` (manoeuvre features, SI) counts as: the classifier's label inside
        the training domain, :data:`~schemas.labels.GENTLER_THAN_DOMAIN` outside it where only
        gentleness puts it there (:func:`models.domain.gentler_excess`), else
        :data:`~schemas.labels.OUT_OF_DOMAIN`."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if not len(X):
            return np.zeros(0, dtype=str)
        excess = self._excesses(X)
        outside = excess[0] > 0
        categories = self.predict(X).astype(object)
        categories[outside] = np.where(excess[1, outside] > 0, OUT_OF_DOMAIN, GENTLER_THAN_DOMAIN)
        return categories.astype(str)


def _fail(field: str, message: str):
    raise ExportError(f"{field}: {message}")


def _matrix(value, field: str, shape: tuple[int | None, ...]) -> list:
    """``value`` as nested lists of finite numbers of ``shape`` (None: any length), or an ExportError."""

    def check(v, dims, where):
        if not dims:
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                _fail(where, f"must be a finite number, got {v!r}")
            return
        if not isinstance(v, list) or (dims[0] is not None and len(v) != dims[0]):
            _fail(where, f"must be a list of {dims[0] if dims[0] is not None else 'any number of'} entries")
        for i, item in enumerate(v):
            check(item, dims[1:], f"{where}[{i}]")

    check(value, shape, field)
    return value


def validate(doc: Any) -> dict:
    """The document's parameters, checked field by field (see the module docstring)."""
    if not isinstance(doc, dict):
        _fail("document", "must be a JSON object")
    if doc.get("format") != FORMAT:
        _fail("format", f"must be {FORMAT!r}, got {doc.get('format')!r}")
    if doc.get("version") != VERSION:
        _fail("version", f"this drivefeel reads version {VERSION}, the document is version {doc.get('version')!r}")
    features = doc.get("features")
    expected = [{"name": n, "unit": u} for n, u in FEATURE_UNITS.items()]
    if not isinstance(features, list) or [{k: f.get(k) for k in ("name", "unit")} if isinstance(f, dict) else f for f in features] != expected:
        _fail("features", f"must be {', '.join(f'{n} [{u}]' for n, u in FEATURE_UNITS.items())} in this order, got {features!r}")
    try:
        Aggregates(**{f["name"]: f.get("aggregate") for f in features})
    except (TypeError, ValueError) as error:
        _fail("features", f"each needs its aggregate ({', '.join(AGGREGATES)}): {error}")
    _signals(doc.get("signals"))
    p = doc.get("parameters")
    if not isinstance(p, dict):
        _fail("parameters", "must be an object")
    planner_cost = doc.get("planner_cost")
    if not isinstance(planner_cost, dict) or planner_cost.get("method") != envelope.METHOD:
        _fail("planner_cost", f"must describe the planner's cost with method {envelope.METHOD!r}, got {planner_cost!r}")
    try:
        envelope.spec(planner_cost.get("speed_points"), planner_cost.get("index_points"))
    except (TypeError, ValueError) as error:
        _fail("planner_cost", f"speed_points and index_points must be integers >= 2: {error}")
    if doc.get("checksum") != _checksum(p, planner_cost):
        _fail("checksum", "does not match the parameters: the file was edited or damaged")
    kind = p.get("kind")
    if kind not in cost.KINDS:
        _fail("parameters.kind", f"must be one of {', '.join(cost.KINDS)}, got {kind!r}")
    classes = p.get("classes")
    if not isinstance(classes, list) or not classes or not all(isinstance(c, str) for c in classes) or len(set(classes)) != len(classes):
        _fail("parameters.classes", "must be a non-empty list of distinct names")
    k, n = len(classes), len(INDEX_COLUMNS)
    _matrix(p.get("mean"), "parameters.mean", (n,))
    _matrix(p.get("scale"), "parameters.scale", (n,))
    if any(s <= 0 for s in p["scale"]):
        _fail("parameters.scale", "every entry must be > 0")
    _matrix(p.get("class_costs"), "parameters.class_costs", (k,))
    if kind != "bayes":
        _matrix(p.get("temperature"), "parameters.temperature", ())
        if p["temperature"] <= 0:
            _fail("parameters.temperature", "must be > 0")
    if kind == "template":
        templates = _matrix(p.get("templates"), "parameters.templates", (None, n))
        owners = p.get("template_class")
        if not isinstance(owners, list) or len(owners) != len(templates) or not all(isinstance(o, int) and not isinstance(o, bool) and 0 <= o < k for o in owners):
            _fail("parameters.template_class", f"must give each of the {len(templates)} templates a class index below {k}")
        if set(owners) != set(range(k)):
            _fail("parameters.template_class", "every class needs at least one template")
    else:
        _matrix(p.get("centres"), "parameters.centres", (k, n))
    if kind in ("mahalanobis", "bayes"):
        _matrix(p.get("precisions"), "parameters.precisions", (k, n, n))
        for c, precision in enumerate(p["precisions"]):
            if any(abs(precision[i][j] - precision[j][i]) > 1e-9 * (1 + abs(precision[i][j])) for i in range(n) for j in range(n)):
                _fail(f"parameters.precisions[{c}]", "must be symmetric")
    found = p.get("domain")
    if not isinstance(found, dict):
        _fail("parameters.domain", "must be an object: the training domain (low, high, centre, precision, radius)")
    _matrix(found.get("low"), "parameters.domain.low", (n,))
    _matrix(found.get("high"), "parameters.domain.high", (n,))
    _matrix(found.get("centre"), "parameters.domain.centre", (n,))
    _matrix(found.get("precision"), "parameters.domain.precision", (n, n))
    _matrix(found.get("radius"), "parameters.domain.radius", ())
    if any(lo > hi for lo, hi in zip(found["low"], found["high"])) or found["radius"] < 0:
        _fail("parameters.domain", "low must not exceed high, and the radius must be >= 0")
    if kind == "bayes":
        _matrix(p.get("log_dets"), "parameters.log_dets", (k,))
        _matrix(p.get("log_priors"), "parameters.log_priors", (k,))
        _matrix(p.get("loss"), "parameters.loss", (k, k))
    return p


def load(source: Path | dict) -> ConfidenceModel:
    """The confidence model of an export file (or an already parsed document)."""
    if isinstance(source, dict):
        doc = source
    else:
        try:
            doc = json.loads(Path(source).read_text(encoding="utf-8"))
        except OSError as error:
            raise ExportError(f"{source}: {error.strerror or error}") from None
        except json.JSONDecodeError as error:
            raise ExportError(f"{source}: not JSON: {error}") from None
    parameters = validate(doc)
    aggregates = Aggregates(**{f["name"]: f["aggregate"] for f in doc["features"]})
    function = cost.build(parameters)
    planner_function, points = envelope.build(parameters, doc["planner_cost"], function)
    conditioning, derivatives = _signals(doc["signals"])
    return ConfidenceModel(function, planner_function, _domain_function(parameters), tuple(parameters["classes"]), tuple(INDEX_COLUMNS), aggregates, doc.get("classifier", ""), doc.get("provenance") or {}, points, doc, conditioning, derivatives)


def _signals(value: Any) -> tuple[Conditioning, DerivativeFilter]:
    """The document's ``signals``: the conditioning and the differentiator of the training rows."""
    try:
        return Conditioning(**value["conditioning"]), DerivativeFilter(**value["derivatives"])
    except (TypeError, KeyError, ValueError) as error:
        _fail("signals", f"must give the training rows' conditioning and derivatives settings ({', '.join(Conditioning.__dataclass_fields__)}; {', '.join(DerivativeFilter.__dataclass_fields__)}): {error!r}")


def _domain_function(parameters: dict):
    import casadi

    x = casadi.SX.sym("x", len(INDEX_COLUMNS))
    lateral = [name in LATERAL_INDICES for name in INDEX_COLUMNS]
    excesses = casadi.vertcat(domain.excess(parameters, x), domain.gentler_excess(parameters, x, lateral))
    return casadi.Function("domain_excess", [x], [excesses], ["x"], ["excess_and_gentler_excess"])
