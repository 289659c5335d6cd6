"""Units a logger may declare, each with its dimension and its factor to SI.

A unit outside this table is an error, never a guess. Aliases are spellings of the same unit.
"""

from __future__ import annotations

import math

#: One km/h in m/s: the one place km/h meets SI (scenario files, bundled speeds and loggers' units).
KMH = 1.0 / 3.6

# unit -> (dimension, factor to the SI unit of that dimension)
UNITS: dict[str, tuple[str, float]] = {
    "s": ("time", 1.0),
    "ms": ("time", 1e-3),
    "m/s": ("speed", 1.0),
    "km/h": ("speed", KMH),
    "mph": ("speed", 0.44704),
    "m/s^2": ("acceleration", 1.0),
    "g": ("acceleration", 9.80665),
    "rad/s": ("angular_rate", 1.0),
    "deg/s": ("angular_rate", math.pi / 180.0),
    "rad": ("angle", 1.0),
    "deg": ("angle", math.pi / 180.0),
    "m": ("length", 1.0),
}

ALIASES: dict[str, str] = {
    "kph": "km/h",
    "kmh": "km/h",
    "m/s2": "m/s^2",
    "m/s**2": "m/s^2",
    "m/s²": "m/s^2",
    "°/s": "deg/s",
    "°": "deg",
}


def canonical_unit(unit: str) -> str | None:
    """The table's spelling of ``unit`` or None when it is unknown."""
    unit = unit.strip()
    unit = ALIASES.get(unit, unit)
    return unit if unit in UNITS else None


def si_factor(unit: str) -> float:
    """Factor that turns a value in ``unit`` into SI; KeyError for an unknown unit."""
    return UNITS[canonical_unit(unit) or unit][1]
