"""Units: the table's factors and its aliases (the conversion a session's channel map asks for, on
ingest, is tests/pipeline/test_ingest_units.py's).

The constants here are written out independently of ``schemas.units`` (definitions of the mile,
the standard gravity, the degree), so a wrong factor in the table fails a test.
"""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from schemas.signals import SIGNALS
from schemas.units import ALIASES, UNITS, canonical_unit, si_factor

# --------------------------------------------------------------------------- the table itself

# Measured values in a sane range: zero, or 1e-9 .. 1e9 in magnitude of either sign (no subnormals,
# where relative precision is lost by any multiplication).
_magnitudes = st.floats(min_value=1e-9, max_value=1e9, allow_nan=False, allow_infinity=False)
VALUES = st.one_of(st.just(0.0), _magnitudes, _magnitudes.map(lambda v: -v))


@given(
    unit=st.sampled_from(sorted(UNITS)),
    value=VALUES,
)
def test_every_unit_round_trips_through_si(unit, value):
    factor = si_factor(unit)
    assert factor == UNITS[unit][1]
    assert math.isfinite(factor) and factor > 0
    back = (value * factor) / factor
    assert math.isclose(back, value, rel_tol=1e-12, abs_tol=0.0)


@given(
    alias=st.sampled_from(sorted(ALIASES)),
    value=VALUES,
)
def test_aliases_convert_exactly_like_their_unit(alias, value):
    assert value * si_factor(alias) == value * si_factor(ALIASES[alias])


@pytest.mark.parametrize(
    ("value", "unit", "si", "dimension"),
    [
        (36.0, "km/h", 10.0, "speed"),
        (1.0, "mph", 1609.344 / 3600.0, "speed"),  # international mile, 1609.344 m exactly
        (1.0, "mph", 0.44704, "speed"),
        (1.0, "g", 9.80665, "acceleration"),  # standard gravity (CGPM 1901)
        (180.0, "deg", math.pi, "angle"),
        (90.0, "deg/s", math.pi / 2, "angular_rate"),
        (1500.0, "ms", 1.5, "time"),
        (2.5, "m/s", 2.5, "speed"),
        (2.5, "m/s^2", 2.5, "acceleration"),
        (2.5, "rad/s", 2.5, "angular_rate"),
        (2.5, "rad", 2.5, "angle"),
        (2.5, "m", 2.5, "length"),
        (2.5, "s", 2.5, "time"),
    ],
)
def test_known_conversions(value, unit, si, dimension):
    assert value * si_factor(unit) == pytest.approx(si, rel=1e-12)
    assert UNITS[unit][0] == dimension


def test_every_dimension_in_the_table_is_one_a_signal_uses():
    """A unit no signal can use is dead weight, a signal no unit measures cannot be mapped."""
    table = {dimension for dimension, _ in UNITS.values()}
    signals = {s.dimension for s in SIGNALS.values()}
    assert signals <= table
    assert table <= signals


@pytest.mark.parametrize(("alias", "spelling"), sorted(ALIASES.items()))
def test_alias_maps_to_the_tables_spelling(alias, spelling):
    assert spelling in UNITS
    assert canonical_unit(alias) == spelling
    assert canonical_unit(f"  {alias} ") == spelling


@pytest.mark.parametrize("unit", sorted(UNITS))
def test_table_spelling_is_its_own_canonical_unit(unit):
    assert canonical_unit(unit) == unit


@pytest.mark.parametrize(
    "unit",
    ["kph", "kmh", "m/s2", "m/s**2", "m/s²", "°/s", "°"],
)
def test_the_documented_spellings_are_known(unit):
    assert canonical_unit(unit) is not None


@pytest.mark.parametrize("unit", ["furlong/fortnight", "kmh/s", "", "   ", "KM/H", "m/s/s", "degree", "rpm"])
def test_unknown_unit_is_none_and_has_no_factor(unit):
    assert canonical_unit(unit) is None
    with pytest.raises(KeyError):
        si_factor(unit)
