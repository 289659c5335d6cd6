"""The grid's points: the sweep expanded into :class:`SweepPoint`, each keyed by its parameters,
its inputs' content hashes and the settings it runs with."""

from __future__ import annotations

import dataclasses
import itertools
import json
import re
from dataclasses import dataclass
from pathlib import Path

from drivefeel.experiments.settings import LoopSettings
from drivefeel.experiments.sweep.spec import WEIGHTS, SweepError, SweepSpec
from foundation.catalog import SweepFolder
from foundation.files import sha256
from foundation.tracking import quiet_mlflow
from models.export import ExportError
from planner.scenario import bundled
from vehicle.params import vehicle

#: The version of what a point means (the grid's semantics, the record's fields); part of every key.
FORMAT = 1


@dataclass(frozen=True)
class SweepPoint:
    """One point of the grid, as the client hands it to a worker.

    ``scenario``, ``model`` and the axes are as written in the sweep file (``None`` for an axis
    left out); ``scenario_source`` and ``model_file`` are what the worker reads (an absolute
    path, or a bundled scenario's name), checked against the client's hashes. ``loop`` is the
    closed loop's settings the point runs with (the sweep's plant and compile flag on the base
    the sweep was given), which ``settings_sha256`` covers.
    """

    index: int
    key: str
    scenario: str
    speed_kmh: float | None
    style: str | None
    Q: float | None
    S: float | None
    L: float | None
    R: float | None
    model: str
    plant: str
    compile: bool
    scenario_source: str
    scenario_sha256: str
    model_file: str | None
    model_sha256: str | None
    settings_sha256: str
    loop: LoopSettings

    def params(self) -> dict:
        """The point's parameters as written in the grid (what its key hashes besides the inputs)."""
        return {"scenario": self.scenario, "speed_kmh": self.speed_kmh, "style": self.style, **{w: getattr(self, w) for w in WEIGHTS}, "model": self.model, "plant": self.plant, "compile": self.compile}

    def label(self) -> str:
        """A short readable name: ``single_obstacle_30kmh v60 S30 R10 model``."""
        parts = [Path(self.scenario).stem if ("/" in self.scenario or "." in self.scenario) else self.scenario]
        parts += [f"v{self.speed_kmh:g}"] if self.speed_kmh is not None else []
        parts += [self.style] if self.style is not None else []
        parts += [f"{w}{getattr(self, w):g}" for w in WEIGHTS if getattr(self, w) is not None]
        parts.append("none" if self.model == "none" else Path(self.model.removeprefix("models:/")).stem)
        return " ".join(parts)


def _canonical(document) -> bytes:
    return json.dumps(document, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False).encode()


def settings_sha256(spec: SweepSpec, base: LoopSettings = LoopSettings()) -> str:
    """Hash of everything a point runs with besides its parameters and inputs: the closed loop's
    settings (``base`` with the sweep's plant and compile flag, every field), the vehicle and
    :data:`FORMAT`."""
    return sha256(_canonical({"format": FORMAT, "loop": dataclasses.asdict(spec.loop_settings(base)), "vehicle": dataclasses.asdict(vehicle())}))


def _is_file_reference(reference: str) -> bool:
    """Whether a scenario reference names a file (as :func:`drivefeel.experiments.closedloop.resolve_scenario` decides)."""
    path = Path(reference)
    return path.suffix.lower() in (".xml", ".toml") or path.exists()


def _file_input(spec: SweepSpec, key: str, path: Path, what: str, reference: str) -> tuple[str, str]:
    """(the absolute path the worker reads, the content hash) of an input file; refused if missing."""
    try:
        return str(path.resolve()), sha256(path.read_bytes())
    except FileNotFoundError:
        raise SweepError(spec.source, key, "file_exists", f"no such {what} file {reference!r}") from None
    except OSError as error:
        raise SweepError(spec.source, key, "readable", f"{reference}: {error.strerror or error}") from None


def _scenario_input(spec: SweepSpec, i: int, reference: str) -> tuple[str, str]:
    """(what the worker resolves, the content hash) of a scenario reference; refused if missing."""
    key = f"grid.scenarios[{i}]"
    if _is_file_reference(reference):
        return _file_input(spec, key, Path(reference), "scenario", reference)
    known = {p.stem: p for p in bundled()}
    if reference not in known:
        raise SweepError(spec.source, key, "known_scenario", f"{reference!r} is neither a file nor a bundled scenario; bundled: {', '.join(known)}")
    return reference, sha256(known[reference].read_bytes())


def _model_input(spec: SweepSpec, i: int, reference: str, folder: Path, tracking_uri: str | None, exported: dict) -> tuple[str | None, str | None]:
    """(the export file the worker reads, its hash) of a model reference; a registered model is
    exported into ``folder/models/`` once; refused if missing."""
    key = f"grid.models[{i}]"
    if reference == "none":
        return None, None
    if reference.startswith("models:/"):
        if reference not in exported:
            # heavy: scikit-learn, and MLflow when called
            from models.training import export_model

            mlflow = quiet_mlflow()
            path = SweepFolder(folder).models / (re.sub(r"[^A-Za-z0-9_.@-]+", "-", reference.removeprefix("models:/")).strip("-") + ".json")
            try:
                export_model(reference, path, tracking_uri)
            except (ExportError, OSError, mlflow.exceptions.MlflowException) as error:
                raise SweepError(spec.source, key, "registered_model", f"{reference}: {error}") from None
            exported[reference] = path
        path = exported[reference]
    else:
        path = Path(reference)
    return _file_input(spec, key, path, "model", reference)


def expand(spec: SweepSpec, folder: Path | str, tracking_uri: str | None = None, loop: LoopSettings = LoopSettings()) -> list[SweepPoint]:
    """The grid's points in grid order, each with its key.

    Hashes every input (so a missing one is a :class:`~drivefeel.experiments.sweep.spec.SweepError`
    here, before anything runs) and exports each ``models:/`` reference to ``folder/models/``
    (MLflow at ``tracking_uri``). ``loop`` is the base of the closed loop's settings
    (:meth:`SweepSpec.loop_settings`).
    """
    folder = Path(folder)
    settings = spec.loop_settings(loop)
    settings_hash = settings_sha256(spec, loop)
    scenarios = {ref: _scenario_input(spec, i, ref) for i, ref in enumerate(spec.grid.scenarios, start=1)}
    exported: dict[str, Path] = {}
    models = {ref: _model_input(spec, i, ref, folder, tracking_uri, exported) for i, ref in enumerate(spec.grid.models, start=1)}
    points = []
    for index, (scenario, speed, style, Q, S, L, R, model) in enumerate(itertools.product(*spec.grid.axes())):
        source, scenario_hash = scenarios[scenario]
        model_file, model_hash = models[model]
        params = {"scenario": scenario, "speed_kmh": speed, "style": style, "Q": Q, "S": S, "L": L, "R": R, "model": model, "plant": spec.plant, "compile": spec.compile}
        key = sha256(_canonical({"params": params, "inputs": {"scenario_sha256": scenario_hash, "model_sha256": model_hash}, "settings_sha256": settings_hash}))
        points.append(SweepPoint(index, key, scenario, speed, style, Q, S, L, R, model, spec.plant, spec.compile, source, scenario_hash, model_file, model_hash, settings_hash, settings))
    return points
