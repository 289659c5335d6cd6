"""The ``[ingest]`` settings: the rules a run log must keep, the store's lock, the differentiator,
the signal conditioning and the plausibility rules."""

from __future__ import annotations

from dataclasses import dataclass, field

from pipeline.plausibility import Plausibility
from schemas.runlog import RunLogRules
from vehicle.conditioning import Conditioning
from vehicle.indices import DerivativeFilter


@dataclass(frozen=True)
class IngestSettings:
    """How ``drivefeel ingest`` works.

    Attributes
    ----------
    rules : RunLogRules
        The limits a run log must keep.
    lock_timeout_s : float
        How long to wait for another ingest holding the store's lock before giving up.
    derivatives : DerivativeFilter
        The smoothing differentiator for the per-sample lateral jerk and yaw acceleration.
    conditioning : Conditioning
        The low-pass applied to the canonical signals before the indices (``[ingest.conditioning]``,
        default a 4th-order zero-phase Butterworth at 3 Hz).
    plausibility : Plausibility
        The rules that compare signals with each other and with the metadata
        (``[ingest.plausibility]``), their tolerances and severities.
    """

    rules: RunLogRules = field(default_factory=RunLogRules)
    lock_timeout_s: float = 600.0
    derivatives: DerivativeFilter = field(default_factory=DerivativeFilter)
    conditioning: Conditioning = field(default_factory=Conditioning)
    plausibility: Plausibility = field(default_factory=Plausibility)
