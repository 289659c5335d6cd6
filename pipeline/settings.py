"""The ``[ingest]`` settings: the rules a run log must keep, the store's lock, the differentiator."""

from __future__ import annotations

from dataclasses import dataclass, field

from schemas.runlog import RunLogRules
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
    """

    rules: RunLogRules = field(default_factory=RunLogRules)
    lock_timeout_s: float = 600.0
    derivatives: DerivativeFilter = field(default_factory=DerivativeFilter)
