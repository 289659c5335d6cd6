"""The sweep file (format in :mod:`drivefeel.experiments.sweep`): its checked form and its reader."""

from __future__ import annotations

import dataclasses
import json
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from drivefeel.experiments.settings import LoopSettings
from planner.scenario import FileChecks, RuleError, read_toml
from planner.settings import DRIVING_STYLES

#: The weight axes, in the grid's order.
WEIGHTS = ("Q", "S", "L", "R")
#: The axes of the grid, outermost first.
AXES = ("scenarios", "speeds_kmh", "styles", *WEIGHTS, "models")
PLANTS = ("mb", "st")
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")


class SweepError(RuleError):
    """A sweep that cannot run as written; says which file (or folder, or scheduler), key and rule."""


@dataclass(frozen=True)
class Grid:
    """The sweep's axes; ``None`` leaves an axis out (the scenario's own value, no style)."""

    scenarios: tuple[str, ...]
    speeds_kmh: tuple[float, ...] | None = None
    styles: tuple[str, ...] | None = None
    Q: tuple[float, ...] | None = None
    S: tuple[float, ...] | None = None
    L: tuple[float, ...] | None = None
    R: tuple[float, ...] | None = None
    models: tuple[str, ...] = ("none",)

    def axes(self) -> list[tuple]:
        """Each axis's values in :data:`AXES` order, ``(None,)`` for one left out."""
        return [getattr(self, name) or (None,) for name in AXES]

    def size(self) -> int:
        return math.prod(len(axis) for axis in self.axes())


@dataclass(frozen=True)
class SweepSpec:
    """A sweep file, checked (:func:`load_sweep`).

    Attributes
    ----------
    name : str
        Names the output folder ``<out>/<name>/``.
    grid : Grid
    plant : {"mb", "st"}
    compile : bool
        :attr:`planner.mpc_planner.PlannerSettings.compile`: about 4 s of gcc per distinct
        problem (every scenario, speed and weight is one), cached per machine; it pays only
        for long runs of few distinct problems.
    description : str
    source : str
        The file it was read from (for messages).
    """

    name: str
    grid: Grid
    plant: str = "mb"
    compile: bool = False
    description: str = ""
    source: str = ""

    def loop_settings(self, base: LoopSettings = LoopSettings()) -> LoopSettings:
        """The closed loop's settings every point of the sweep runs with (on top of ``base``)."""
        return loop_settings(self.plant, self.compile, base)


def loop_settings(plant: str, compile: bool, base: LoopSettings = LoopSettings()) -> LoopSettings:
    """The closed loop's settings of a sweep: ``base`` (the defaults unless given) with the sweep's
    plant model (``base.plant.model``) and compile flag (``base.planner.compile``)."""
    return dataclasses.replace(base, plant=dataclasses.replace(base.plant, model=plant), planner=dataclasses.replace(base.planner, compile=compile))


def spec_document(spec: SweepSpec) -> dict:
    """The spec as plain data (``sweep.json``, MLflow)."""
    return json.loads(json.dumps(dataclasses.asdict(spec)))


class _Reader(FileChecks):
    """Checks of one sweep file's values; each failure names the file, the key and the rule."""

    error = SweepError

    def values(self, key: str, value: Any, check: Callable[[str, Any], Any]) -> tuple:
        """A non-empty list of distinct values, each checked by ``check(key[i], value)`` (1-based)."""
        if not isinstance(value, list):
            self.fail(key, "list", f"must be a list, got {value!r}")
        if not value:
            self.fail(key, "non_empty", "must hold at least one value (leave the axis out to keep the scenario's own)")
        checked = tuple(check(f"{key}[{i}]", v) for i, v in enumerate(value, start=1))
        for i, v in enumerate(checked, start=1):
            if v in checked[: i - 1]:
                self.fail(f"{key}[{i}]", "unique", f"{v!r} is already on the axis; every point must differ")
        return checked

    def text(self, key: str, value: Any) -> str:
        if not isinstance(value, str) or not value:
            self.fail(key, "text", f"must be non-empty text, got {value!r}")
        return value

    def numbers(self, rule: str) -> Callable[[str, Any], float]:
        """The check of one number on an axis: finite, and ``rule`` (``positive``, ``non_negative``)."""
        return lambda key, value: self.number(key, value, rule)

    def style(self, key: str, value: Any) -> str:
        if value not in DRIVING_STYLES:
            self.fail(key, "known_style", f"unknown driving style {value!r}; known: {', '.join(DRIVING_STYLES)}")
        return value

    def spec(self, document: dict) -> SweepSpec:
        top = self.table("", document, {"name", "grid"}, {"description", "plant", "compile"})
        name = self.text("name", top["name"])
        if not _NAME.fullmatch(name):
            self.fail("name", "id_pattern", f"must match {_NAME.pattern}, got {name!r}")
        plant = top.get("plant", "mb")
        if plant not in PLANTS:
            self.fail("plant", "known_plant", f"must be one of {', '.join(PLANTS)}, got {plant!r}")
        compile_ = top.get("compile", False)
        if not isinstance(compile_, bool):
            self.fail("compile", "boolean", f"must be true or false, got {compile_!r}")
        description = top.get("description", "")
        if not isinstance(description, str):
            self.fail("description", "text", f"must be text, got {description!r}")
        grid = self.table("grid", top["grid"], {"scenarios"}, set(AXES) - {"scenarios"})
        axes: dict[str, Any] = {"scenarios": self.values("grid.scenarios", grid["scenarios"], self.text)}
        if "speeds_kmh" in grid:
            axes["speeds_kmh"] = self.values("grid.speeds_kmh", grid["speeds_kmh"], self.numbers("positive"))
        if "styles" in grid:
            axes["styles"] = self.values("grid.styles", grid["styles"], self.style)
        for weight in WEIGHTS:
            if weight in grid:
                axes[weight] = self.values(f"grid.{weight}", grid[weight], self.numbers("non_negative"))
        if "models" in grid:
            axes["models"] = self.values("grid.models", grid["models"], self.text)
        return SweepSpec(name=name, grid=Grid(**axes), plant=plant, compile=compile_, description=description, source=str(self.path))


def load_sweep(path: Path | str) -> SweepSpec:
    """Read a sweep file (format in :mod:`drivefeel.experiments.sweep`), checking every key and value.

    Raises :class:`SweepError` naming the file, the key (``grid.S[2]`` is the second value of
    the S axis) and the rule.
    """
    path = Path(path)
    return _Reader(path).spec(read_toml(path, SweepError))
