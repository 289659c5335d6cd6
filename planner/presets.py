"""Driving styles and the ``[planner]`` settings: the cost weights an evaluation's runs use.

Light on purpose (dataclasses only): :mod:`pipeline.settings` reads it to build ``drivefeel.toml``
and ``--set planner.S=60``, and ``drivefeel --help`` must not import CasADi.

A style sets the obstacle-field weight S and the confidence weight R of every run; weights given
one by one (``--set planner.S=60``) override the style's; the S sweep varies S on top of both.
The ``default`` style changes nothing, so each scenario keeps its own weights (the
double-obstacle scenario its S = 20).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class DrivingStyle:
    """A named pair of weights for the planner's cost (``None``: the scenario's own)."""

    S: float | None
    R: float | None
    description: str


#: The named driving styles. The paper finds that a larger S suits prudent drivers (they steer
#: earlier and pass wider) and sweeps S from 30 to 80; the styles take the ends of that sweep and
#: weigh the occupant's confidence more (prudent) or less (brisk) than the default R = 10.
DRIVING_STYLES = {
    "prudent": DrivingStyle(S=80.0, R=20.0, description="passes wider and steers earlier, as far as the planner's horizon lets it (S = 80, the top of the paper's sweep); confidence weighs twice the default (R = 20)"),
    "default": DrivingStyle(S=None, R=None, description="each scenario's own weights (S = 50 and R = 10 unless the scenario says otherwise)"),
    "brisk": DrivingStyle(S=30.0, R=5.0, description="passes closer and steers later, as far as the planner's horizon lets it (S = 30, the bottom of the paper's sweep); confidence weighs half the default (R = 5)"),
}


@dataclass(frozen=True)
class PlannerConfig:
    """The ``[planner]`` settings: a driving style and weights that override it.

    Attributes
    ----------
    style : str
        One of :data:`DRIVING_STYLES`.
    Q, S, L, R : float or None
        Tracking, obstacle field, road field and confidence weights; ``None`` keeps the style's
        (or, for the default style, the scenario's).
    """

    style: str = "default"
    Q: float | None = None
    S: float | None = None
    L: float | None = None
    R: float | None = None

    def __post_init__(self):
        if self.style not in DRIVING_STYLES:
            raise ValueError(f"unknown driving style {self.style!r}; known: {', '.join(DRIVING_STYLES)}")
        for name in ("Q", "S", "L", "R"):
            value = getattr(self, name)
            if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0):
                raise ValueError(f"weight {name} must be a number >= 0, got {value!r}")

    def overrides(self) -> dict[str, float]:
        """The weights this configuration sets: the style's, then the ones given one by one."""
        style = DRIVING_STYLES[self.style]
        chosen = {"S": style.S, "R": style.R} | {name: getattr(self, name) for name in ("Q", "S", "L", "R") if getattr(self, name) is not None}
        return {name: float(value) for name, value in chosen.items() if value is not None}
