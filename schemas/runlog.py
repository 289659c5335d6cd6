"""Schemas for a run log: its raw channels, its canonical samples, its timing and its gaps.

All runs of a session are validated together, in one frame indexed by (run, row) -- ``run``
numbers the runs, ``row`` counts samples from 1 as they stand in the run file -- so one pass
reports every failure of every run and the cost of validation does not grow with the number of
files.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import pandera.pandas as pa

from schemas.checks import presence_schema
from schemas.signals import SIGNALS
from schemas.units import canonical_unit


@dataclass(frozen=True)
class RunLogRules:
    """Limits a run log must keep. The defaults are the rules of the two field tests.

    Attributes
    ----------
    max_speed_mps : float
        Highest plausible longitudinal speed (70 m/s = 252 km/h); speed must also be >= 0.
    max_abs_ay_mps2 : float
        Highest plausible |lateral acceleration| (15 m/s^2, about 1.5 g: beyond any road tyre).
    max_abs_yaw_rate_radps : float
        Highest plausible |yaw rate| (2.5 rad/s, a spin).
    min_sample_rate_hz : float
        Lowest nominal sample rate (1 / median interval); 20 Hz resolves a lane change.
    max_jitter : float
        An interval may be shorter than the nominal one by at most this fraction. A longer interval
        beyond the same fraction is a gap of missing samples.
    max_gap_s : float
        Longest run of missing samples (empty cells, or a time gap) that is filled by linear
        interpolation; a longer one rejects the run.
    mdf_dropout_factor : float
        In an MDF4 channel, an interval longer than this many times the channel's median interval
        is a dropout: the resampled points within it are missing samples. Bus channels (CAN)
        arrive with jitter of twice their period and more, so this is looser than ``max_jitter``.
    """

    max_speed_mps: float = 70.0
    max_abs_ay_mps2: float = 15.0
    max_abs_yaw_rate_radps: float = 2.5
    min_sample_rate_hz: float = 20.0
    max_jitter: float = 0.5
    max_gap_s: float = 0.1
    mdf_dropout_factor: float = 3.0


def raw_header_schema() -> pa.DataFrameSchema:
    """Indexed by (run, raw channel): is each mapped channel in the run file?"""
    return presence_schema("required_column", "the mapped channel is not in the run file", "run file")


def file_units_schema() -> pa.DataFrameSchema:
    """Indexed by (run, raw channel): the unit session.toml declares and the unit the file states.

    A file that states a unit drivefeel knows must agree with the declaration; a unit outside
    the table cannot be judged and passes.
    """

    def agrees(declared: pd.Series) -> pd.Series:
        return pd.Series(
            [
                canonical_unit(logged) is None or canonical_unit(logged) == canonical_unit(d)
                for d, logged in zip(declared, declared.index.get_level_values("logged"))
            ],
            index=declared.index,
        )

    return pa.DataFrameSchema(
        {"declared": pa.Column(str, pa.Check(agrees, name="unit_matches_file", error="the file states another unit for this channel"))},
        name="run file",
    )


#: What a time cell must hold, by ``[format] time`` (elapsed times are the numeric rule's).
CLOCK_TEXT = {
    "unix": "must be a Unix time, a number in the t_s channel's unit",
    "iso8601": "must be an ISO-8601 date-time, e.g. 2026-11-20T10:15:00.125 (or with an offset, +01:00)",
}


def clock_schema(time_format: str) -> pa.DataFrameSchema:
    """Indexed by (run, row): can the run's clock read its time cell?"""
    return presence_schema("time_readable", CLOCK_TEXT[time_format], "run file")


def raw_channels_schema(raw_names: list[str]) -> pa.DataFrameSchema:
    """Every mapped raw channel must hold numbers (empty cells are missing samples, checked later).

    One check, not a coercion to float: pandera reports a failed coercion twice (the coercion and
    the type), and a bad cell is one failure."""
    number = pa.Check(lambda s: s.isna() | pd.to_numeric(s, errors="coerce").notna(), name="numeric", error="must be a number")
    return pa.DataFrameSchema({name: pa.Column(object, number, nullable=True) for name in raw_names}, name="run file")


def intervals(t_s: pd.Series) -> pd.Series:
    """Sample intervals within each run (NaN at a run's first sample); a run's rows are contiguous."""
    t = t_s.to_numpy(dtype=float)
    runs = t_s.index.get_level_values("run").to_numpy()
    dt = np.empty_like(t)
    dt[:1] = np.nan
    np.subtract(t[1:], t[:-1], out=dt[1:])
    dt[1:][runs[1:] != runs[:-1]] = np.nan
    return pd.Series(dt, index=t_s.index)


def nominal_interval(t_s: pd.Series) -> pd.Series:
    """Each run's median sample interval, broadcast to its samples."""
    dt = intervals(t_s)
    runs = t_s.index.get_level_values("run").to_numpy()
    return pd.Series(dt.groupby(runs, sort=False).transform("median").to_numpy(), index=t_s.index)


def _finite() -> pa.Check:
    return pa.Check(np.isfinite, name="finite", error="must be a finite number")


def _within(low: float, high: float, rule: str, unit: str) -> pa.Check:
    # Infinite values are the finite check's to report.
    return pa.Check(
        lambda s: s.between(low, high) | ~np.isfinite(s), name=rule, error=f"must lie in [{low:g}, {high:g}] {unit}"
    )


def run_log_schema(rules: RunLogRules) -> pa.DataFrameSchema:
    """Canonical samples after unit conversion; missing values (NaN) are left to ``gaps_schema``."""
    jitter_floor = 1.0 - rules.max_jitter
    limits = {
        "vx_mps": [_within(0.0, rules.max_speed_mps, "speed_range", "m/s")],
        "ay_mps2": [_within(-rules.max_abs_ay_mps2, rules.max_abs_ay_mps2, "lateral_acceleration_range", "m/s^2")],
        "yaw_rate_radps": [
            _within(-rules.max_abs_yaw_rate_radps, rules.max_abs_yaw_rate_radps, "yaw_rate_range", "rad/s")
        ],
    }
    columns = {
        "t_s": pa.Column(
            float,
            [
                _finite(),
                pa.Check(
                    lambda t: intervals(t).fillna(np.inf) > 0,
                    name="time_strictly_increasing",
                    error="time must increase from sample to sample",
                ),
                pa.Check(
                    lambda t: intervals(t).fillna(np.inf) >= jitter_floor * nominal_interval(t),
                    name="sample_jitter",
                    error=f"an interval is shorter than {jitter_floor:g} x the run's median interval",
                ),
            ],
            nullable=False,
        )
    }
    for name, signal in SIGNALS.items():
        if name != "t_s":
            columns[name] = pa.Column(
                float, [_finite(), *limits.get(name, [])], nullable=True, required=signal.required
            )
    return pa.DataFrameSchema(columns, name="run log")


def timing_schema(rules: RunLogRules) -> pa.DataFrameSchema:
    """One row per run (index run) with its nominal sample rate."""
    return pa.DataFrameSchema(
        {
            "sample_rate_hz": pa.Column(
                float,
                pa.Check(
                    lambda s: s >= rules.min_sample_rate_hz,
                    name="min_sample_rate",
                    error=f"nominal sample rate must be at least {rules.min_sample_rate_hz:g} Hz",
                ),
            )
        },
        name="run log",
    )


def gaps_schema(rules: RunLogRules) -> pa.DataFrameSchema:
    """One row per gap of missing samples, indexed by (run, column, row where it starts)."""
    return pa.DataFrameSchema(
        {
            "missing_s": pa.Column(
                float,
                pa.Check(
                    lambda s: s <= rules.max_gap_s + 1e-9,
                    name="max_gap",
                    error=f"gaps of missing samples longer than {rules.max_gap_s:g} s are not interpolated",
                ),
            ),
            "time_s": pa.Column(float),
        },
        name="run log",
    )
