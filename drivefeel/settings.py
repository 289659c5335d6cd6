"""The one settings tree: every setting of every stage, with its documented default.

``drivefeel.toml`` in the working directory (or ``--config FILE``) and ``--set key=value`` reach
every leaf (:func:`foundation.config.load`); ``drivefeel config`` prints the whole tree in effect.
Each stage defines its own table beside its code; this module only gathers them:

==============  ==========================================================================
``[ingest]``    :class:`pipeline.settings.IngestSettings`: run-log rules, the store's lock, the differentiator
``[dataset]``   :class:`pipeline.dataset.DatasetSettings`: questionnaire weights and label thresholds, run-level aggregates
``[models]``    :class:`models.settings.ModelSettings`: classifiers, cross-validation, champion rule, registry
``[simulate]``  :class:`fieldsim.settings.SimulationSettings`: the field-test simulator (drivers, logger, rater)
``[planner]``   :class:`planner.settings.PlannerConfig`: the driving style and the cost weights Q, S, L, R
``[loop]``      :class:`drivefeel.experiments.settings.LoopSettings`: replanning period, brakes, and its tables
                ``[loop.plant]``, ``[loop.planner]`` (horizon, limits, solver, with ``[loop.planner.fields]``,
                ``[loop.planner.limits]``) and ``[loop.tracker]``
``[suite]``     :class:`drivefeel.experiments.settings.SuiteSettings`: the paper suite's scenarios and sweeps
==============  ==========================================================================

Files of their own override a documented subset, and nothing else: a scenario file sets its
road, obstacles, ego and its weights (``[planner]`` overrides those weights, see
:mod:`planner.settings`); a sweep file sets its grid's axes (scenarios, speeds, styles, weights,
models) and ``plant``/``compile`` of ``[loop]`` (:mod:`drivefeel.experiments.sweep`); command
options such as ``--plant`` set ``loop.plant.model``. Every run records the tree it ran with.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from drivefeel.experiments.settings import LoopSettings, SuiteSettings
from fieldsim.settings import SimulationSettings
from foundation import config
from models.settings import ModelSettings
from pipeline.dataset import DatasetSettings
from pipeline.settings import IngestSettings
from planner.settings import PlannerConfig


@dataclass(frozen=True)
class Settings:
    """All of drivefeel's settings, one table per stage (see the module)."""

    ingest: IngestSettings = field(default_factory=IngestSettings)
    dataset: DatasetSettings = field(default_factory=DatasetSettings)
    models: ModelSettings = field(default_factory=ModelSettings)
    simulate: SimulationSettings = field(default_factory=SimulationSettings)
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    loop: LoopSettings = field(default_factory=LoopSettings)
    suite: SuiteSettings = field(default_factory=SuiteSettings)


def load_settings(path: Path | None = None, overrides: tuple[str, ...] = ()) -> Settings:
    """The defaults, then ``path`` (default ``./drivefeel.toml`` when it exists), then ``--set`` overrides."""
    return config.load(Settings(), path, overrides)
